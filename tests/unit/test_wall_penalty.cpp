// Penalty wall kernel and acceleration (sdph_wall_penalty.h, PHYSICS.md section 9).
#include "sdph_kernel.h"
#include "sdph_wall_penalty.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wp = sdph::wall_penalty;

namespace {

constexpr double h = 8.55e-3;    // the paper's smoothing length

// The paper's sum over boundary points, 2h sum_j A_j W(|r_ij|)/|r_ij|, for points on a
// line (2-D, A_j = a) or a square grid (3-D, A_j = a^2) of spacing a in the plane z = 0,
// offset by half a spacing from the foot of the particle, which sits at height d.
double boundary_point_sum(double d, double a, int dimension)
{
  const int n = static_cast<int>(std::ceil(2.0 * h / a)) + 1;
  double sum = 0.0;
  for (int i = -n; i < n; i++) {
    const double s1 = (i + 0.5) * a;
    if (dimension == 2) {
      const double r = std::sqrt(d * d + s1 * s1);
      sum += a * sdph::cubic_spline(r, h, dimension) / r;
    } else {
      for (int j = -n; j < n; j++) {
        const double s2 = (j + 0.5) * a;
        const double r = std::sqrt(d * d + s1 * s1 + s2 * s2);
        sum += a * a * sdph::cubic_spline(r, h, dimension) / r;
      }
    }
  }
  return 2.0 * h * sum;
}

// Simpson's rule for a smooth function on [lo, hi] with n (even) intervals.
template <typename F> double simpson(F f, double lo, double hi, int n)
{
  const double step = (hi - lo) / n;
  double sum = f(lo) + f(hi);
  for (int k = 1; k < n; k++) sum += (k % 2 ? 4.0 : 2.0) * f(lo + k * step);
  return sum * step / 3.0;
}

}    // namespace

// The normalisation of the cubic spline: int W dV = 1 (checks sigma_D, which sets the
// magnitude of every wall force).
TEST(WallPenaltyKernel, CubicSplineIsNormalised)
{
  const double two_d = simpson(
      [](double r) {
        return 2.0 * M_PI * r * sdph::cubic_spline(r, h, 2);
      },
      0.0, 2.0 * h, 2000);
  const double three_d = simpson(
      [](double r) {
        return 4.0 * M_PI * r * r * sdph::cubic_spline(r, h, 3);
      },
      0.0, 2.0 * h, 2000);
  EXPECT_NEAR(two_d, 1.0, 1e-10);
  EXPECT_NEAR(three_d, 1.0, 1e-10);
}

// The closed form is the limit of the paper's boundary-point sum for a dense set of points.
TEST(WallPenaltyKernel, ClosedFormEqualsDenseBoundaryPointSum)
{
  for (double a : {0.05, 0.3, 0.7, 1.0, 1.2, 1.6, 1.9}) {
    const double d = a * h;
    // 2-D: the spacing must resolve the 1/r peak of width d.
    const double exact2 = wp::wall_kernel(d, h, 2);
    const double sum2 = boundary_point_sum(d, std::min(d, h) / 400.0, 2);
    EXPECT_NEAR(sum2, exact2, 1e-5 * exact2) << "2-D, d/h = " << a;
    const double exact3 = wp::wall_kernel(d, h, 3);
    const double sum3 = boundary_point_sum(d, std::min(d, h) / 60.0, 3);
    EXPECT_NEAR(sum3, exact3, 1e-4 * exact3) << "3-D, d/h = " << a;
  }
}

// The paper's coarse boundary points (spacing of the particles, h = 1.5 spacing) give
// a wall kernel that depends on where the particle sits along the wall; the integral is
// their average over that position.
TEST(WallPenaltyKernel, CoarsePointsScatterAroundTheIntegral)
{
  const double spacing = h / 1.5;
  const double d = 0.5 * spacing;
  double lo = 1e300, hi = 0.0, mean = 0.0;
  const int samples = 64;
  for (int k = 0; k < samples; k++) {
    // Shift the particle along the line by a fraction of the point spacing.
    const double shift = (k + 0.5) / samples * spacing;
    double sum = 0.0;
    for (int j = -10; j <= 10; j++) {
      const double s = j * spacing - shift;
      const double r = std::sqrt(d * d + s * s);
      sum += spacing * sdph::cubic_spline(r, h, 2) / r;
    }
    sum *= 2.0 * h;
    lo = std::min(lo, sum);
    hi = std::max(hi, sum);
    mean += sum / samples;
  }
  const double exact = wp::wall_kernel(d, h, 2);
  EXPECT_NEAR(mean, exact, 1e-3 * exact);
  EXPECT_GT(hi / lo, 1.05) << "coarse points make a bumpy wall";
}

TEST(WallPenaltyKernel, VanishesBeyondTwoHAndIsPositiveAndDecreasingInside)
{
  for (int dimension : {2, 3}) {
    EXPECT_EQ(wp::wall_kernel(2.0 * h, h, dimension), 0.0);
    EXPECT_EQ(wp::wall_kernel(2.0 * h * (1 + 1e-12), h, dimension), 0.0);
    EXPECT_EQ(wp::wall_kernel(5.0 * h, h, dimension), 0.0);
    EXPECT_EQ(wp::wall_kernel(-5.0 * h, h, dimension), 0.0);
    double previous = wp::wall_kernel(1e-4 * h, h, dimension);
    for (int k = 1; k < 2000; k++) {
      const double d = (1e-4 + k * 1e-3) * h;
      const double value = wp::wall_kernel(d, h, dimension);
      ASSERT_GT(value, 0.0) << dimension << "-D, d/h = " << d / h;
      ASSERT_LT(value, previous) << dimension << "-D, d/h = " << d / h;
      previous = value;
    }
    // Continuous across q = 1 (the kernel's pieces) and towards 2h.
    EXPECT_NEAR(wp::wall_kernel(h * (1 - 1e-9), h, dimension), wp::wall_kernel(h, h, dimension),
                1e-7 * wp::wall_kernel(h, h, dimension));
    EXPECT_LT(wp::wall_kernel(1.999 * h, h, dimension), 1e-7 * wp::wall_kernel(h, h, dimension));
    // Symmetric in d.
    EXPECT_EQ(wp::wall_kernel(-0.7 * h, h, dimension), wp::wall_kernel(0.7 * h, h, dimension));
  }
  // 3-D: finite on the wall, K(0) = (4/h) int_0^2 w = 3/h; 2-D: grows like ln(h/d) with
  // the slope 40/(7 pi h).
  EXPECT_NEAR(wp::wall_kernel(0.0, h, 3), 3.0 / h, 1e-12 / h);
  const double slope = wp::wall_kernel(1e-7 * h, h, 2) - wp::wall_kernel(1e-6 * h, h, 2);
  EXPECT_NEAR(slope, 40.0 / (7.0 * M_PI * h) * std::log(10.0), 1e-6 / h);
}

// A particle moving towards the wall under the continuous damper du/dt = -eps K(d) u with
// dd/dt = u loses du = eps K(d) dd: over the whole range it can lose at most
// eps int_0^2h K dd = eps * 4 int_0^2 J3 = 1.4 eps (3-D) and
// eps * (40/(7 pi)) int_0^2 J2 = eps (40/(7 pi)) (pi/2) (3/4) = (15/7) eps (2-D).
TEST(WallPenaltyKernel, StoppingCapacityMatchesTheAnalyticIntegral)
{
  auto capacity = [](int dimension) {
    // Substitute d = 2h t^2 to resolve the logarithm at d = 0 in 2-D.
    return simpson(
        [dimension](double t) {
          return wp::wall_kernel(2.0 * h * t * t, h, dimension) * 4.0 * h * t;
        },
        0.0, 1.0, 20000);
  };
  EXPECT_NEAR(capacity(3), 1.4, 1e-8);
  EXPECT_NEAR(capacity(2), 15.0 / 7.0, 1e-6);
}

TEST(WallPenaltyAcceleration, NormalPartActsOnlyTowardsTheWall)
{
  wp::Parameters p;
  p.eps = 1.0e3;
  p.eps_tangential = 0.0;
  p.h = h;
  p.dimension = 3;
  p.stepping = wp::Stepping::explicit_euler;
  const double n[3] = {0.0, 0.0, 1.0};
  const double d = 0.8 * h;
  const double k = p.eps * wp::wall_kernel(d, h, 3);
  double a[3];

  const double towards[3] = {0.3, -0.2, -1.5};
  EXPECT_TRUE(wp::wall_acceleration(towards, n, d, 1e-5, p, a));
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
  EXPECT_DOUBLE_EQ(a[2], k * 1.5);    // eq. 28: -eps K (v.n) n

  const double away[3] = {0.3, -0.2, 1.5};
  EXPECT_FALSE(wp::wall_acceleration(away, n, d, 1e-5, p, a));
  EXPECT_EQ(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], 0.0);

  const double parallel[3] = {0.3, -0.2, 0.0};
  EXPECT_FALSE(wp::wall_acceleration(parallel, n, d, 1e-5, p, a));

  // Beyond 2h nothing, whatever the velocity.
  EXPECT_FALSE(wp::wall_acceleration(towards, n, 2.0 * h, 1e-5, p, a));
  EXPECT_EQ(a[2], 0.0);
}

TEST(WallPenaltyAcceleration, TangentialPartIsNoSlipPenaltyOnBothSides)
{
  wp::Parameters p;
  p.eps = 1.0e3;
  p.eps_tangential = 250.0;
  p.h = h;
  p.dimension = 2;
  p.stepping = wp::Stepping::explicit_euler;
  // An inclined wall, normal (1, 1)/sqrt 2.
  const double n[3] = {M_SQRT1_2, M_SQRT1_2, 0.0};
  const double d = 0.4 * h;
  const double kt = p.eps_tangential * wp::wall_kernel(d, h, 2);
  for (double vn : {-0.5, 0.0, 0.5}) {
    const double vt = 2.0;    // along (1, -1)/sqrt 2
    const double v[3] = {(vn + vt) * M_SQRT1_2, (vn - vt) * M_SQRT1_2, 0.0};
    double a[3];
    EXPECT_TRUE(wp::wall_acceleration(v, n, d, 1e-5, p, a));
    const double an = a[0] * n[0] + a[1] * n[1];
    const double at = (a[0] - a[1]) * M_SQRT1_2;
    EXPECT_NEAR(at, -kt * vt, 1e-12 * kt * vt) << "v.n = " << vn;
    const double kn = vn < 0 ? p.eps * wp::wall_kernel(d, h, 2) : 0.0;
    EXPECT_NEAR(an, -kn * vn, 1e-9 * (kn + kt)) << "v.n = " << vn;
  }
}

// Exponential stepping: one step multiplies the relative velocity by exp(-k dt) exactly,
// so even a rigid wall never reverses it; the explicit force reverses it for k dt > 1.
TEST(WallPenaltyAcceleration, ExponentialSteppingNeverOvershoots)
{
  const double dt = 1e-5;
  for (double kdt : {1e-6, 1e-2, 0.5, 1.0, 3.0, 50.0, 1e5}) {
    const double k = kdt / dt;
    const double c = wp::step_rate(k, dt, wp::Stepping::exponential);
    EXPECT_NEAR(1.0 - c * dt, std::exp(-kdt), 1e-14) << "k dt = " << kdt;
    EXPECT_LE(c, k * (1 + 1e-15));
    EXPECT_EQ(wp::step_rate(k, dt, wp::Stepping::explicit_euler), k);
  }
  EXPECT_NEAR(wp::step_rate(1e-3 / dt, dt, wp::Stepping::exponential), 1e-3 / dt, 1e-3 * 1e-3 / dt);
  EXPECT_EQ(wp::step_rate(0.0, dt, wp::Stepping::exponential), 0.0);
  EXPECT_DOUBLE_EQ(wp::step_rate(INFINITY, dt, wp::Stepping::exponential), 1.0 / dt);
}

namespace {

// The distance at which the repulsion balances an acceleration `load` pressing a particle
// on the wall (bisection: the repulsion decreases with d).
double balance_distance(double load, double stiffness)
{
  double lo = 1e-6 * h, hi = 2.0 * h;
  for (int k = 0; k < 100; k++) {
    const double mid = 0.5 * (lo + hi);
    (wp::repulsive_acceleration(mid, h, stiffness) > load ? lo : hi) = mid;
  }
  return lo;
}

}    // namespace

// normal repulsive (Monaghan & Kajtar 2009 boundary force, smooth-wall form): the value
// K Phi(d/h)/d with the Wendland C4 shape Phi(q) = (1 + 5q/2 + 2q^2)(2 - q)^5/32, repulsion
// only, exactly zero from 2h on and on or beyond the wall.
TEST(WallPenaltyRepulsion, ValueRangeAndSign)
{
  const double stiffness = 4.9;    // g (H + 2h) of a 0.48 m bed
  EXPECT_DOUBLE_EQ(wp::repulsion_shape(0.0), 1.0);
  EXPECT_DOUBLE_EQ(wp::repulsion_shape(1.0), 5.5 / 32.0);
  EXPECT_DOUBLE_EQ(wp::repulsion_shape(0.5), 2.75 * std::pow(1.5, 5) / 32.0);
  EXPECT_EQ(wp::repulsion_shape(2.0), 0.0);
  EXPECT_LT(wp::repulsion_shape(1.999), 1e-12) << "Phi and Phi' vanish at q = 2";
  const double d = 0.3 * h;
  EXPECT_DOUBLE_EQ(wp::repulsive_acceleration(d, h, stiffness),
                   stiffness * (1.0 + 0.75 + 0.18) * std::pow(1.7, 5) / 32.0 / d);
  for (double outside : {-0.5 * h, 0.0, 2.0 * h, 2.0001 * h, 5.0 * h})
    EXPECT_EQ(wp::repulsive_acceleration(outside, h, stiffness), 0.0) << outside / h;
  // Positive and strictly decreasing inside; it grows without bound at the wall.
  int checked = 0;
  double previous = INFINITY;
  for (double q = 0.01; q < 1.995; q += 0.01, checked++) {
    const double a = wp::repulsive_acceleration(q * h, h, stiffness);
    ASSERT_GT(a, 0.0) << "q = " << q;
    ASSERT_LT(a, previous) << "q = " << q;
    previous = a;
  }
  EXPECT_EQ(checked, 199);
  EXPECT_GT(wp::repulsive_acceleration(1e-6 * h, h, stiffness), 1e5 * stiffness / h);

  // In wall_acceleration it adds along the normal, whatever the velocity; the damper mode
  // (default) has none.
  wp::Parameters p;
  p.h = h;
  p.eps_tangential = 0.0;
  p.normal = wp::Normal::repulsive;
  p.stiffness = stiffness;
  const double n[3] = {0.0, M_SQRT1_2, M_SQRT1_2}, rest[3] = {0.0, 0.0, 0.0};
  const double away[3] = {0.0, 0.2, 0.2}, towards[3] = {0.0, -0.2, -0.2};
  double a[3];
  const double push = wp::repulsive_acceleration(d, h, stiffness);
  EXPECT_TRUE(wp::wall_acceleration(rest, n, d, 1e-5, p, a));
  EXPECT_EQ(a[0], 0.0);
  EXPECT_DOUBLE_EQ(a[1], push * M_SQRT1_2);
  EXPECT_DOUBLE_EQ(a[2], push * M_SQRT1_2);
  // its damper is critical, 2 sqrt(k(d)), on both sides (v.n = +-0.2 sqrt 2)
  const double damping = wp::step_rate(2.0 * std::sqrt(wp::repulsion_spring_rate(d, h, stiffness)),
                                       1e-5, wp::Stepping::exponential);
  for (const double *v : {away, towards}) {
    EXPECT_TRUE(wp::wall_acceleration(v, n, d, 1e-5, p, a));
    const double vn = v[1] * n[1] + v[2] * n[2];
    EXPECT_NEAR(a[1] * n[1] + a[2] * n[2], push - damping * vn, 1e-12 * push) << vn;
    EXPECT_NEAR(a[1], a[2], 1e-12 * push) << "along the normal";
  }
  p.normal = wp::Normal::damper;
  EXPECT_FALSE(wp::wall_acceleration(rest, n, d, 1e-5, p, a));
}

// The spring rate k(d) = -da/dd in closed form equals the numerical slope; it is positive
// and decreasing (the closest particle is the stiffest), and dt_wall = 1/sqrt(k).
TEST(WallPenaltyRepulsion, SpringRateIsTheSlopeAndSetsTheTimeStepLimit)
{
  const double stiffness = 3.0;
  int checked = 0;
  double previous = INFINITY;
  for (double q = 0.02; q < 1.98; q += 0.02, checked++) {
    const double d = q * h, step = 1e-5 * d;
    const double slope = (wp::repulsive_acceleration(d + step, h, stiffness) -
                          wp::repulsive_acceleration(d - step, h, stiffness)) /
        (2.0 * step);
    const double k = wp::repulsion_spring_rate(d, h, stiffness);
    ASSERT_NEAR(k, -slope, 1e-6 * k) << "q = " << q;    // central difference: 1.1e-7 at q = 1.92
    ASSERT_GT(k, 0.0);
    ASSERT_LT(k, previous);
    previous = k;
    EXPECT_DOUBLE_EQ(wp::repulsion_time_step_limit(d, h, stiffness), 1.0 / std::sqrt(k));
  }
  EXPECT_EQ(checked, 98);
  EXPECT_EQ(wp::repulsion_spring_rate(2.0 * h, h, stiffness), 0.0);
  EXPECT_EQ(wp::repulsion_time_step_limit(2.0 * h, h, stiffness), INFINITY);
}

// What the limit means: a particle held by the repulsion against a load g_load, released
// 5 % off its balance, oscillates boundedly under leap-frog at the limit dt_wall, and is
// thrown off (beyond the wall's range or through the wall) at 2.1 dt_wall (above the
// stability bound omega dt = 2).
TEST(WallPenaltyRepulsion, LeapFrogIsStableAtTheLimitAndNotAtTwiceIt)
{
  const double stiffness = 4.9, load = 800.0;    // m2/s2, m/s2 (a bottom row)
  const double balance = balance_distance(load, stiffness);
  const double limit = wp::repulsion_time_step_limit(balance, h, stiffness);
  auto largest_excursion = [&](double dt) {
    double d = 1.05 * balance, v = 0.0, largest = 0.0;
    for (int step = 0; step < 2000; step++) {
      v += dt * (wp::repulsive_acceleration(d, h, stiffness) - load);
      d += dt * v;
      largest = std::max(largest, std::fabs(d - balance) / balance);
      if (d <= 0.0 || d >= 2.0 * h) return 1e300;
    }
    return largest;
  };
  const double stable = largest_excursion(limit), unstable = largest_excursion(2.1 * limit);
  // (1e300: thrown beyond the range or through the wall)
  std::printf("[ measured ] repulsion at balance d = %.4f h, dt_wall = %.4g s: largest "
              "excursion %.4f of d at dt_wall, %g at 2.1 dt_wall\n",
              balance / h, limit, stable, unstable);
  EXPECT_LT(stable, 0.06);    // the 5 % start, measured 0.05
  EXPECT_GT(unstable, 1.0);
}

// K = g (H + 2h): a bottom particle under its column's full weight (dx = h/1.5, a 0.5 m
// bed) balances at Phi(q)/q = (h/dx) H/(H + 2h), near q = 0.47, about 0.7 dx.
TEST(WallPenaltyRepulsion, HydrostaticStiffnessHoldsTheBottomRowNearHalfASpacing)
{
  const double g = 9.81, height = 0.5, dx = h / 1.5;
  const double stiffness = wp::hydrostatic_stiffness(g, height, h);
  EXPECT_DOUBLE_EQ(stiffness, g * (height + 2.0 * h));
  // column weight per bottom particle / its mass = g H / dx
  const double load = g * height / dx;
  const double lo = balance_distance(load, stiffness);
  std::printf("[ measured ] bottom row under the full load stands at %.4f h = %.4f dx\n", lo / h,
              lo / dx);
  EXPECT_NEAR(lo / h, 0.47, 0.005);    // measured 0.4715
}

// A particle approaching the wall at u_a: the limit is also the time d / u_a to reach the wall
// at that speed (receding, or at rest, the spring's alone).  What it is for: a particle thrown
// at 12 m/s against a soft wall (K = 1 m2/s2, the K = g (H + 2h) of a 0.1 m bed) comes within
// about 0.01 h of it, where k(d) grows so fast that the spring's limit alone falls by more
// than half in one step.  The particle under the wall's acceleration (repulsion and its
// critical damper), stepped by leap-frog with the timestep reset every step to half the limit
// of the step before (fix sdph/dt 1 0.5, capped at 1e-4 s), then never takes a step above the
// spring's limit at the position it arrives at (where dt/check compares it; measured 0.42 of
// it), and turns back short of the wall (0.0061 h, with a fixed step of 1e-7 s 0.0081 h);
// without the d / u_a term one step is 1.36 times that limit.
TEST(WallPenaltyRepulsion, ApproachingParticleLimitIsTheTimeToReachTheWall)
{
  const double stiffness = 1.0, u = 12.0;
  for (double q : {0.05, 0.5, 1.5}) {
    const double d = q * h, spring = wp::repulsion_time_step_limit(d, h, stiffness);
    EXPECT_DOUBLE_EQ(wp::repulsion_time_step_limit(d, h, stiffness, -u), spring) << "receding";
    EXPECT_DOUBLE_EQ(wp::repulsion_time_step_limit(d, h, stiffness, u), std::min(spring, d / u));
  }
  EXPECT_EQ(wp::repulsion_time_step_limit(2.0 * h, h, stiffness, u), INFINITY) << "out of reach";

  wp::Parameters p;
  p.h = h;
  p.normal = wp::Normal::repulsive;
  p.stiffness = stiffness;
  const double n[3] = {0.0, 0.0, 1.0};
  // closest approach from d = 2h at -u; dt_of(d, v, dt) gives the next step
  auto closest_approach = [&](auto dt_of, double &worst_ratio) {
    double d = 2.0 * h - 1e-12, v = -u, dt = 1e-4, closest = d;
    worst_ratio = 0.0;
    int steps = 0;
    // until it turns back (the critical damper leaves it creeping out)
    for (; steps < 1000000 && v < 0.0; steps++) {
      const double vel[3] = {0.0, 0.0, v};
      double a[3] = {0.0, 0.0, 0.0};
      wp::wall_acceleration(vel, n, d, dt, p, a);
      v += dt * a[2];
      d += dt * v;
      if (!(d > 0.0)) return -1.0;    // through the wall
      // the step against the limit where it arrives (the force computation after it: what
      // fix wall/penalty's dt/check compares)
      worst_ratio = std::max(worst_ratio, dt / wp::repulsion_time_step_limit(d, h, stiffness));
      closest = std::min(closest, d);
      dt = dt_of(d, v, dt);
    }
    EXPECT_GT(steps, 10);
    EXPECT_LT(steps, 1000000) << "never turned back";
    return closest;
  };
  double worst = 0.0, worst_without = 0.0, unused = 0.0;
  const double reference = closest_approach(
      [](double, double, double) {
        return 1e-7;
      },
      unused);
  const double closest = closest_approach(
      [&](double d, double v, double) {
        return std::min(1e-4, 0.5 * wp::repulsion_time_step_limit(d, h, stiffness, -v));
      },
      worst);
  const double closest_without = closest_approach(
      [&](double d, double, double) {
        return std::min(1e-4, 0.5 * wp::repulsion_time_step_limit(d, h, stiffness));
      },
      worst_without);
  std::printf("[ measured ] 12 m/s onto K = 1: closest approach %.4g h (fixed 1e-7 s: %.4g h), "
              "largest step / spring limit %.3f; without the d/u term %.3f (closest %.4g h)\n",
              closest / h, reference / h, worst, worst_without, closest_without / h);
  EXPECT_LT(reference, 0.03 * h) << "the scene is a close approach";
  // the coarse steps far out (0.14 h per step) damp less than the fine ones: measured 25 % closer
  EXPECT_NEAR(closest, reference, 0.5 * reference);
  EXPECT_LE(worst, 1.0) << "a step above the spring's limit";
  EXPECT_GT(worst_without, 1.0) << "the scene does not test the d/u term";
}
