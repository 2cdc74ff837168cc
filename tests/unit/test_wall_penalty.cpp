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
