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

  struct Parameters {
    double eps = 1.0e3;           // penalty of the normal part, per unit mass [m/s]
    double eps_tangential = 0;    // penalty of the tangential part (0 = free slip) [m/s]
    double h = 0.0;               // smoothing length [m]
    int dimension = 3;
    Stepping stepping = Stepping::exponential;
  };

  // Acceleration [m/s^2] of a particle at distance d from a wall with unit normal n
  // (pointing from the wall into the particles' side), moving with velocity v relative to
  // the wall (v = v_i - v^B), over a time step dt:
  //   normal part     -c(eps K(d)) (v.n) n          only if v.n < 0 (moving towards the wall)
  //   tangential part -c(eps_t K(d)) (v - (v.n) n)  whenever d < 2h (two-sided: the no-slip
  //                                                  constraint (v - v^B)_t = 0 has no sign)
  // with c the step_rate of the chosen stepping.  Zero for d >= 2h.  Returns true when the
  // acceleration is non-zero.
  bool wall_acceleration(const double v[3], const double n[3], double d, double dt,
                         const Parameters &parameters, double acceleration[3]);

}    // namespace wall_penalty
}    // namespace sdph
