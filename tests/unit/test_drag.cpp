// Gidaspow drag and its average over a diameter distribution (PHYSICS.md section 5).
#include "sdph_drag.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sdph;

// Dense limit: the blend is Ergun to within the switch (phi(0.55) = 3.5e-3).
TEST(Drag, DenseBedIsErgun)
{
  GasTransport g;
  const double as = 0.55, d = 285e-6, slip = 0.1;
  const double ergun = 150 * as * as * g.mu_g / ((1 - as) * d * d) + 1.75 * as * g.rho_g * slip / d;
  EXPECT_NEAR(beta_ergun(as, d, slip, g) / ergun, 1.0, 1e-14);
  EXPECT_NEAR(gidaspow_switch(0.55), 0.00346, 2e-5);
  EXPECT_NEAR(beta_gidaspow(as, d, slip, g) / ergun, 1.0, 0.01);
  EXPECT_NEAR(gidaspow_switch(0.2), 0.5, 1e-15);
}

// Dilute limit: the drag on one grain is the Schiller-Naumann force 3 pi mu d u (1+0.15 Re^0.687).
TEST(Drag, DiluteLimitIsSchillerNaumann)
{
  GasTransport g;
  const double as = 1e-9, d = 285e-6, slip = 1.3;
  const double re = g.rho_g * d * slip / g.mu_g;
  const double vgrain = M_PI * d * d * d / 6.0;
  // force on one grain = beta * slip * vgrain / alpha_s
  const double force = beta_gidaspow(as, d, slip, g) * slip * vgrain / as;
  const double sn = 3.0 * M_PI * g.mu_g * d * slip * (1.0 + 0.15 * std::pow(re, 0.687));
  // phi(0) = 0.994: the residual Ergun share of the blend stays below 1e-3
  EXPECT_NEAR(force / sn, 1.0, 1e-3);
  // Newton regime
  const double fast = 300.0 / (g.rho_g * d / g.mu_g) * 5;    // Re = 1500
  EXPECT_NEAR(beta_wen_yu(as, d, fast, g) * fast * vgrain / as /
                  (0.44 * 0.5 * g.rho_g * fast * fast * M_PI * d * d / 4),
              1.0, 1e-6);
}

// The quadrature equals a brute-force integral over the normal distribution, and collapses
// to one evaluation at zero variance.
TEST(Drag, GroupAverageMatchesDirectIntegration)
{
  GasTransport g;
  const double dm = 285e-6, var = std::pow(0.15 * dm, 2), slip = 0.3;
  for (double as : {0.05, 0.3, 0.55}) {
    for (int dim : {2, 3}) {
      double num = 0, den = 0;
      const double sd = std::sqrt(var);
      for (int k = -4000; k <= 4000; k++) {
        const double x = k * 1e-3, w = std::exp(-0.5 * x * x);
        const double d = dm + sd * x;
        const double v = dim == 2 ? d * d : d * d * d;
        num += w * v * beta_gidaspow(as, d, slip, g);
        den += w * v;
      }
      EXPECT_NEAR(beta_group(as, dm, var, slip, dim, g) / (num / den), 1.0, 2e-3)
          << "alpha_s " << as << " dim " << dim;
    }
    EXPECT_EQ(beta_group(as, dm, 0.0, slip, 3, g), beta_gidaspow(as, dm, slip, g));
    // smaller grains drag more per volume, so the spread changes the mean
    EXPECT_GT(std::fabs(beta_group(as, dm, var, slip, 3, g) / beta_gidaspow(as, dm, slip, g) - 1),
              1e-3);
  }
}

// The blend reuses the switch and the voidage power of the solids fraction across the
// quadrature's diameters: it stays the blend of the two public closures.
TEST(Drag, GidaspowIsTheBlendOfErgunAndWenYu)
{
  GasTransport g;
  for (double as : {1e-6, 0.05, 0.2, 0.3, 0.55})
    for (double slip : {0.0, 0.3, 40.0})
      for (double d : {50e-6, 285e-6}) {
        const double phi = gidaspow_switch(as);
        EXPECT_DOUBLE_EQ(beta_gidaspow(as, d, slip, g),
                         (1.0 - phi) * beta_ergun(as, d, slip, g) +
                             phi * beta_wen_yu(as, d, slip, g))
            << as << " " << slip << " " << d;
      }
}
