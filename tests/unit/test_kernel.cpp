// Cubic B-spline kernel: hand values, unit integral, derivative, compact support.
#include "sdph_kernel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace sdph;

TEST(Kernel, HandValues)
{
  const double h = 8.55e-3;
  const double norm2 = 10.0 / (7.0 * M_PI * h * h), norm3 = 1.0 / (M_PI * h * h * h);
  EXPECT_DOUBLE_EQ(cubic_spline(0.0, h, 2), norm2);
  EXPECT_DOUBLE_EQ(cubic_spline(0.0, h, 3), norm3);
  EXPECT_DOUBLE_EQ(cubic_spline(h, h, 2), 0.25 * norm2);    // both branches
  EXPECT_DOUBLE_EQ(cubic_spline(0.5 * h, h, 3), norm3 * (1 - 0.375 + 0.09375));
  EXPECT_DOUBLE_EQ(cubic_spline(1.5 * h, h, 2), norm2 * 0.25 * 0.125);
  EXPECT_EQ(cubic_spline(2.0 * h, h, 2), 0.0);
  EXPECT_EQ(cubic_spline(3.0 * h, h, 3), 0.0);
  EXPECT_DOUBLE_EQ(cubic_spline_derivative(h, h, 2), -0.75 * norm2 / h);
  EXPECT_EQ(cubic_spline_derivative(0.0, h, 3), 0.0);
  EXPECT_EQ(cubic_spline_derivative(2.0 * h, h, 3), 0.0);
}

// The kernel integrates to one over the plane (2-D) and over space (3-D).
TEST(Kernel, UnitIntegral)
{
  const double h = 0.7;
  const int n = 20000;
  const double dr = 2.0 * h / n;
  double plane = 0.0, space = 0.0;
  for (int k = 0; k < n; k++) {
    const double r = (k + 0.5) * dr;
    plane += 2.0 * M_PI * r * cubic_spline(r, h, 2) * dr;
    space += 4.0 * M_PI * r * r * cubic_spline(r, h, 3) * dr;
  }
  EXPECT_NEAR(plane, 1.0, 1e-7);
  EXPECT_NEAR(space, 1.0, 1e-7);
}

TEST(Kernel, DerivativeMatchesFiniteDifference)
{
  const double h = 1.3, eps = 1e-6;
  for (int dim : {2, 3})
    for (double q : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
      const double r = q * h;
      const double fd =
          (cubic_spline(r + eps, h, dim) - cubic_spline(r - eps, h, dim)) / (2.0 * eps);
      EXPECT_NEAR(cubic_spline_derivative(r, h, dim), fd, 1e-7) << "dim " << dim << " q " << q;
      EXPECT_LT(cubic_spline_derivative(r, h, dim), 0.0);
    }
}

TEST(Kernel, GradientFactorIsDerivativeOverDistance)
{
  const double h = 0.9;
  for (int dim : {2, 3}) {
    for (double q : {0.2, 0.8, 1.2, 1.7})
      EXPECT_NEAR(cubic_spline_gradient_factor(q * h, h, dim),
                  cubic_spline_derivative(q * h, h, dim) / (q * h), 1e-12);
    EXPECT_DOUBLE_EQ(cubic_spline_gradient_factor(0.0, h, dim),
                     -3.0 * cubic_spline_norm(h, dim) / (h * h));
    EXPECT_EQ(cubic_spline_gradient_factor(2.0 * h, h, dim), 0.0);
  }
}

TEST(Kernel, WendlandC2HandValuesIntegralAndDerivative)
{
  const double h = 0.8;
  EXPECT_DOUBLE_EQ(wendland_c2(0.0, h, 2), 7.0 / (4.0 * M_PI * h * h));
  EXPECT_DOUBLE_EQ(wendland_c2(h, h, 3), 21.0 / (16.0 * M_PI * h * h * h) * 0.0625 * 3.0);
  EXPECT_EQ(wendland_c2(2.0 * h, h, 2), 0.0);
  const int n = 20000;
  const double dr = 2.0 * h / n;
  double plane = 0.0, space = 0.0;
  for (int k = 0; k < n; k++) {
    const double r = (k + 0.5) * dr;
    plane += 2.0 * M_PI * r * wendland_c2(r, h, 2) * dr;
    space += 4.0 * M_PI * r * r * wendland_c2(r, h, 3) * dr;
  }
  EXPECT_NEAR(plane, 1.0, 1e-7);
  EXPECT_NEAR(space, 1.0, 1e-7);
  for (int dim : {2, 3})
    for (double q : {0.1, 0.7, 1.3, 1.9}) {
      const double r = q * h, eps = 1e-6;
      const double fd = (wendland_c2(r + eps, h, dim) - wendland_c2(r - eps, h, dim)) / (2 * eps);
      EXPECT_NEAR(wendland_c2_derivative(r, h, dim), fd, 1e-7);
      EXPECT_NEAR(wendland_c2_gradient_factor(r, h, dim), wendland_c2_derivative(r, h, dim) / r,
                  1e-12);
      EXPECT_EQ(kernel_gradient_factor(Kernel::WendlandC2, r, h, dim),
                wendland_c2_gradient_factor(r, h, dim));
      EXPECT_EQ(kernel_gradient_factor(Kernel::CubicSpline, r, h, dim),
                cubic_spline_gradient_factor(r, h, dim));
    }
}

// The inline pair-loop form (constants hoisted, argument r^2) is the same function up to
// round-off, on both sides of the cubic spline's q = 1 and of the support edge q = 2.
TEST(Kernel, HoistedGradientFactorMatches)
{
  const double h = 8.55e-3;
  const GradientFactor<Kernel::WendlandC2> wendland2(h, 2), wendland3(h, 3);
  const GradientFactor<Kernel::CubicSpline> cubic2(h, 2), cubic3(h, 3);
  for (double q : {0.0, 0.1, 0.7, 0.999, 1.001, 1.3, 1.9, 1.999, 2.0, 2.5}) {
    const double r = q * h, rsq = r * r;
    // relative to the value at r = 0: near q = 2 the factor is a small difference
    auto expect_matches = [&](const auto &hoisted, double (*direct)(double, double, int), int dim) {
      EXPECT_NEAR(hoisted(rsq), direct(r, h, dim), 1e-12 * std::fabs(direct(0.0, h, dim)))
          << "q " << q << ", dimension " << dim;
    };
    expect_matches(wendland2, wendland_c2_gradient_factor, 2);
    expect_matches(wendland3, wendland_c2_gradient_factor, 3);
    expect_matches(cubic2, cubic_spline_gradient_factor, 2);
    expect_matches(cubic3, cubic_spline_gradient_factor, 3);
  }
  EXPECT_EQ(wendland2(4.0 * h * h * (1 + 1e-12)), 0.0);
  EXPECT_EQ(cubic3(4.0 * h * h * (1 + 1e-12)), 0.0);
}

#ifdef SDPH_LANES
// the two-pair form of the pair loops (sdph_lanes.h) gives each lane the scalar's bits
TEST(Kernel, GradientFactorInLanesIsTheScalarBitForBit)
{
  const double h = 8.55e-3;
  const GradientFactor<Kernel::WendlandC2> wendland(h, 2);
  const GradientFactor<Kernel::CubicSpline> cubic(h, 3);
  int compared = 0;
  for (int k = 0; k <= 60; k++) {
    // q from 0 to 2.4 in uneven steps, both lanes different, q = 1 and 2 included
    const double q0 = 0.04 * k, q1 = 2.4 - 0.037 * k;
    const double rsq0 = q0 * h * q0 * h, rsq1 = q1 * h * q1 * h;
    for (int which = 0; which < 2; which++) {
      const Lanes lanes = which ? cubic(Lanes{rsq0, rsq1}) : wendland(Lanes{rsq0, rsq1});
      const double scalar0 = which ? cubic(rsq0) : wendland(rsq0);
      const double scalar1 = which ? cubic(rsq1) : wendland(rsq1);
      // q = 0: the cubic's unused outer branch is -inf, the selected one finite
      EXPECT_EQ(std::memcmp(&lanes[0], &scalar0, sizeof scalar0), 0) << "q " << q0;
      EXPECT_EQ(std::memcmp(&lanes[1], &scalar1, sizeof scalar1), 0) << "q " << q1;
      compared += 2;
    }
  }
  EXPECT_EQ(compared, 244);
  // std::min's choice in each lane, -0 and NaN included
  const Lanes low = lane_min(Lanes{-0.0, 3.0}, Lanes{0.0, std::nan("")});
  const double min0 = std::min(-0.0, 0.0), min1 = std::min(3.0, std::nan(""));
  EXPECT_EQ(std::memcmp(&low[0], &min0, sizeof min0), 0);
  EXPECT_EQ(std::memcmp(&low[1], &min1, sizeof min1), 0);
  EXPECT_TRUE(std::signbit(low[0]));
}
#endif
