#include "sdph_grains.h"

#include <gtest/gtest.h>

#include <cmath>

// Hand-computed: a 285 um grain of 3060 kg/m3 (paper case A).
TEST(Grains, MonodisperseSphereMass)
{
  const double d = 285e-6;
  EXPECT_NEAR(sdph::mean_grain_mass(d, 0.0, 3060.0, 3), 3060.0 * M_PI / 6.0 * d * d * d, 1e-22);
  EXPECT_NEAR(sdph::mean_grain_mass(d, 0.0, 3060.0, 3), 3.7095e-8, 1e-11);
}

TEST(Grains, MonodisperseDiscMassPerUnitDepth)
{
  const double d = 285e-6;
  EXPECT_NEAR(sdph::mean_grain_mass(d, 0.0, 3060.0, 2), 1.952095e-4, 1e-10);
}

// The mean of d^3 over a normal distribution exceeds d_mean^3 by 3 d_mean var.
TEST(Grains, VarianceRaisesMeanMassByTheThirdMoment)
{
  const double d = 1e-3, var = 1e-8;
  const double mono = sdph::mean_grain_volume(d, 0.0, 3);
  const double poly = sdph::mean_grain_volume(d, var, 3);
  EXPECT_NEAR(poly / mono, 1.0 + 3.0 * var / (d * d), 1e-12);
  EXPECT_NEAR(sdph::mean_grain_volume(d, var, 2) / sdph::mean_grain_volume(d, 0.0, 2),
              1.0 + var / (d * d), 1e-12);
}
