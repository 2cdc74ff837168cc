// Penalty boundary of the SDPH solids at a wall (PHYSICS.md section 9, paper eqs. 25-28);
// LAMMPS-free.
//
// The paper's force on particle i from the boundary points j of a wall is
//   f_i = -eps 2h sum_j (1/|r_ij|) ((v_i - v_j^B) . n_j) W_ij A_j n_j    if v_i . n_j < 0,
// with boundary points of weight A_j (their spacing^(D-1)) on the wall surface.  Here the
// sum over points is replaced by its limit for vanishing point spacing, the integral over
// the (locally plane) wall surface:
//   sum_j A_j W_ij / |r_ij|   ->   integral over the plane of W(|r|) / |r| dA.
// It depends only on the distance d of the particle from the plane, has a closed form for
// the cubic B-spline, and is free of the "bumpy wall" of discrete points (a particle
// between two points would feel less than one above a point; the limit does not depend on
// where the particle is along the wall, which makes the wall smooth, isotropic along its
// surface and cheaper: one evaluation per wall instead of a sum over points).
#pragma once

namespace sdph {
namespace wall_penalty {

  // The kernel is the cubic B-spline of sdph_kernel.h, W(r) = sigma_D w(r/h) with
  // w(q) = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), (2 - q)^3 / 4 (1 <= q < 2), 0 beyond.

  // The wall kernel: the paper's factor 2h sum_j A_j W_ij / |r_ij| in the limit of a dense
  // set of boundary points on an infinite plane (line in 2-D) at distance d from the
  // particle,
  //   K(d) = 2h * integral over the plane of W(|r|)/|r| dA          [1/m].
  // 3-D: with s the in-plane radius, r dr = s ds, so K = 2h 2 pi int_d^2h W(r) dr
  //      = (4/h) J3(d/h),  J3(a) = int_a^2 w(q) dq.
  // 2-D: ds = r dr / sqrt(r^2 - d^2) on both halves of the line, so
  //      K = 2h 2 sigma_2 int_d^2h W/sigma_2 / sqrt(r^2 - d^2) dr = (40/(7 pi h)) J2(d/h),
  //      J2(a) = int_a^2 w(q) / sqrt(q^2 - a^2) dq (closed form below).
  // K is exactly 0 for d >= 2h, positive and decreasing for d < 2h; it is finite at d = 0
  // in 3-D (3/h) and grows like ln(h/d) in 2-D.  |d| is used (the integral is symmetric).
  double wall_kernel(double d, double h, int dimension);

  // J3 and J2 above (dimensionless).
  double plane_integral_3d(double a);
  double line_integral_2d(double a);

  // Rate k [1/s] at which a penalty of strength eps [m/s] damps the velocity relative to
  // the wall at distance d: k = eps K(d).
  inline double damping_rate(double eps, double d, double h, int dimension)
  {
    return eps * wall_kernel(d, h, dimension);
  }

  // How the damping acceleration a = -k u of a relative velocity u is applied over a time
  // step dt.  Explicit: the paper's force as written, a = -k u; stable only for k dt < 2 and
  // it reverses u for k dt > 1.  Exponential: the exact solution of du/dt = -k u over the
  // step, a = -(1 - exp(-k dt))/dt u, identical to the explicit force for k dt << 1 and never
  // overshooting (|u| shrinks by exp(-k dt)) however stiff the wall.  Returns the factor c
  // with a = -c u.
  enum class Stepping { exponential, explicit_euler };
  double step_rate(double k, double dt, Stepping stepping);

  // The normal part of a wall: the paper's one-sided damper (eq. 28), or a repulsive
  // boundary force with a critical damper, which carries a static load.  The paper's damper
  // only removes the velocity towards the wall: under a steady load (a bed's weight) a
  // particle creeps towards it at a / (eps K(d)), so a damper-only floor sinks slowly.  The
  // repulsion holds it where it balances the load; its damper is two-sided at the rate
  // 2 sqrt(k(d)) (k the repulsion's spring rate below: critical damping), so that a particle
  // settles at the balance within about 1/sqrt(k) instead of creeping to it under the
  // paper's much stronger damper (bottom row of a 16-row 2-D bed at its balance, q = 0.46,
  // h = 8.55 mm, K = 1.06 m2/s2: k = 8.2e4 /s2, 2 sqrt(k) = 570 /s, while eps K(d) =
  // 1.9e5 /s would make the creep time eps K(d) / k = 2.3 s).
  enum class Normal { damper, repulsive };

  // The repulsive boundary force of Monaghan & Kajtar (2009, "SPH particle boundary forces
  // for arbitrary boundaries", Comput. Phys. Commun. 180, 1811-1820, eq. 3.1): a boundary
  // particle k pushes a particle a with the acceleration
  //   (K / beta) (r_ak / r_ak^2) Phi(r_ak / h) 2 m_k / (m_a + m_k),
  // Phi a Wendland C4 shape, beta the ratio of particle to boundary-point spacing.  Within a
  // boundary spacing of the wall their sum is dominated by the point at the foot of the
  // perpendicular, which makes the force grow without bound at the wall; this smooth wall
  // keeps that point only (one evaluation, no bumps along the wall, no boundary spacing):
  //   a(d) = K Phi(d/h) / d  along n,   Phi(q) = (1 + 5q/2 + 2q^2) (2 - q)^5 / 32 (q < 2),
  // with Phi(0) = 1 (MK's normalisation 1.77 and their 1/beta are absorbed in K), Phi and
  // Phi' zero at q = 2.  K [m^2/s^2] is a velocity squared.  Repulsion only: a > 0 for
  // 0 < d < 2h; zero for d >= 2h and for d <= 0 (a particle on or beyond the wall, where the
  // foot-point force would pull it outwards).
  double repulsion_shape(double q);
  double repulsive_acceleration(double d, double h, double stiffness);

  // Spring rate per unit mass of the repulsion, k(d) = -da/dd
  //   = (K / h^2) [Phi(q) + 7 q^2 (1 + 2q) (2 - q)^4 / 32] / q^2   [1/s^2]
  // (Phi'(q) = -7 q (1 + 2q) (2 - q)^4 / 32), positive and decreasing with d: the closest
  // particle is the stiffest.
  double repulsion_spring_rate(double d, double h, double stiffness);

  // Time-step limit of the repulsion: leap-frog and velocity Verlet follow an oscillation
  // of frequency omega = sqrt(k) stably for omega dt < 2; the limit is half of that,
  //   dt_wall = 1 / sqrt(k(d))   (about six steps per period).  Infinite where k = 0.
  // For a particle approaching the wall at the normal speed u_a > 0 (within 2h), also the time
  // d / u_a it takes to reach the wall at that speed: k(d) grows without bound as d -> 0, so a
  // fast particle's limit can fall by more than half in one step, faster than a timestep that
  // follows it (fix sdph/dt) can; with d / u_a a step covers at most its fraction of the gap
  // (the advection part of the pair's limit, PHYSICS.md section 2, for the wall).
  double repulsion_time_step_limit(double d, double h, double stiffness,
                                   double approach_speed = 0.0);
  // the same as a rate, 1 / dt_wall^2 (0: no limit): max(k(d), (u_a / d)^2)
  double repulsion_limit_rate(double d, double h, double stiffness, double approach_speed);

  // K tied to the bed, so that it needs no tuning: Monaghan & Kajtar take K = g D for fluid
  // of depth D at rest in a tank.  Here D = H + 2h, H the extent of the particles along
  // gravity (the bed's height) and 2h the layer the wall acts on (a single particle then
  // still gets K = 2 g h).  Under its full hydrostatic load a bottom particle of spacing dx
  // (column weight per particle m g H / dx) stands where Phi(q)/q = (h/dx) H/(H + 2h),
  // q = 0.47 (d = 0.71 dx) for h = 1.5 dx and a 0.5 m bed, near the natural place of a
  // first row (dx/2).
  inline double hydrostatic_stiffness(double g, double height, double h)
  {
    return g * (height + 2.0 * h);
  }

  struct Parameters {
    double eps = 1.0e3;           // penalty of the normal part, per unit mass [m/s]
    double eps_tangential = 0;    // penalty of the tangential part (0 = free slip) [m/s]
    double h = 0.0;               // smoothing length [m]
    int dimension = 3;
    Stepping stepping = Stepping::exponential;
    Normal normal = Normal::damper;
    double stiffness = 0.0;    // K of the repulsion (Normal::repulsive) [m^2/s^2]
  };

  // Acceleration [m/s^2] of a particle at distance d from a wall with unit normal n
  // (pointing from the wall into the particles' side), moving with velocity v relative to
  // the wall (v = v_i - v^B), over a time step dt:
  //   normal part     -c(eps K(d)) (v.n) n          only if v.n < 0 (moving towards the wall)
  //     with Normal::repulsive instead
  //                   [repulsive_acceleration(d) - c(2 sqrt(k(d))) (v.n)] n   (both signs)
  //   tangential part -c(eps_t K(d)) (v - (v.n) n)  whenever d < 2h (two-sided: the no-slip
  //                                                  constraint (v - v^B)_t = 0 has no sign)
  // with c the step_rate of the chosen stepping.  Zero for d >= 2h.  Returns true when the
  // acceleration is non-zero.
  bool wall_acceleration(const double v[3], const double n[3], double d, double dt,
                         const Parameters &parameters, double acceleration[3]);

}    // namespace wall_penalty
}    // namespace sdph
