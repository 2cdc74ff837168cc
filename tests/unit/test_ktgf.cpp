// KTGF closures (PHYSICS.md section 3) against values computed by hand (an independent
// evaluation of the printed formulas for alpha = 0.4, alpha_max = 0.63, rho_s = 3060,
// e = 0.9, d = 285 um, Theta = 0.01: the paper's case-A grains).
#include "sdph_ktgf.h"
#include "sdph_time_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace sdph;

namespace {
const double a = 0.4, am = 0.63, rs = 3060.0, e = 0.9, d = 285e-6, th = 0.01;
const double g0 = 7.116829521015729;    // [1 - (0.4/0.63)^(1/3)]^-1
constexpr double rel = 1e-12;
}    // namespace

TEST(KTGF, RadialDistributionHandValues)
{
  EXPECT_NEAR(lun_radial_distribution(a, am), g0, rel * g0);
  // (1 - 0.2) / 0.6^3 = 3.7037...
  EXPECT_NEAR(carnahan_starling_radial_distribution(a, am), 3.7037037037037046, rel * 4);
  EXPECT_DOUBLE_EQ(lun_radial_distribution(0.0, am), 1.0);
  EXPECT_DOUBLE_EQ(carnahan_starling_radial_distribution(0.0, am), 1.0);
  // the paper's form (s + d)/s with s/d = (alpha_max/alpha)^(1/3) - 1 is the same function
  const double s_over_d = std::cbrt(am / a) - 1.0;
  EXPECT_NEAR(lun_radial_distribution(a, am), (s_over_d + 1.0) / s_over_d, 1e-12);
}

// Each row's derivative is the slope of its value (central differences, error ~1e-9 relative).
TEST(KTGF, RadialDistributionDerivatives)
{
  int checked = 0;
  for (const auto &row : radial_distributions())
    for (double alpha : {0.05, 0.3, 0.55, 0.6}) {
      const double eps = 1e-7;
      const double fd =
          (row.closure.value(alpha + eps, am) - row.closure.value(alpha - eps, am)) / (2 * eps);
      EXPECT_NEAR(row.closure.derivative(alpha, am), fd, 1e-6 * std::fabs(fd)) << row.name;
      // the pair's one-call form gives the same bits as the two calls
      double g0 = 0.0, dg0 = 0.0;
      row.closure.value_and_derivative(alpha, am, g0, dg0);
      EXPECT_EQ(g0, row.closure.value(alpha, am)) << row.name;
      EXPECT_EQ(dg0, row.closure.derivative(alpha, am)) << row.name;
      checked++;
    }
  EXPECT_EQ(checked, 2 * 4);
}

// The g0 table: every row found by its name, with the named functions; an unknown name (also
// the old aliases "cs" and "sinclair-jackson") gives nullptr and the list of valid names.
TEST(KTGF, RadialDistributionTableSelectsByName)
{
  const auto table = radial_distributions();
  ASSERT_EQ(table.size(), 2u);
  const auto *lun = table.find("lun");
  ASSERT_NE(lun, nullptr);
  EXPECT_EQ(lun->closure.value, &lun_radial_distribution);
  EXPECT_EQ(lun->closure.derivative, &lun_radial_distribution_derivative);
  const auto *cs = table.find("carnahan-starling");
  ASSERT_NE(cs, nullptr);
  EXPECT_EQ(cs->closure.value, &carnahan_starling_radial_distribution);
  EXPECT_EQ(cs->closure.derivative, &carnahan_starling_radial_distribution_derivative);
  for (const char *unknown : {"cs", "sinclair-jackson", "Lun", "", "lun "})
    EXPECT_EQ(table.find(unknown), nullptr) << "'" << unknown << "'";
  EXPECT_EQ(table.names(), "lun, carnahan-starling");
  // the default of the pair is the paper's (Lun), and a row's index identifies its closure
  EXPECT_EQ(table.index_of(ClosureSettings().g0_model), 0u);
  EXPECT_EQ(table.index_of(cs->closure), 1u);
  EXPECT_EQ(table.index_of({lun_radial_distribution, carnahan_starling_radial_distribution,
                            lun_radial_distribution_and_derivative}),
            table.size());
  EXPECT_EQ(lun->closure.value_and_derivative, &lun_radial_distribution_and_derivative);
  EXPECT_EQ(cs->closure.value_and_derivative,
            &carnahan_starling_radial_distribution_and_derivative);
}

TEST(KTGF, ClosureHandValues)
{
  EXPECT_NEAR(kinetic_pressure(a, rs, e, g0, th), 144.64718987259346, rel * 145);
  EXPECT_NEAR(collisional_viscosity(a, rs, d, g0, e, th), 0.2129028583418995, rel);
  EXPECT_NEAR(kinetic_viscosity(a, rs, d, g0, e, th), 0.08447739300607034, rel);
  EXPECT_NEAR(bulk_viscosity(a, rs, d, g0, e, th), 0.3548380972364991, rel);
  EXPECT_NEAR(granular_conductivity(a, rs, d, g0, e, th), 0.4634493565955605, rel);
  EXPECT_NEAR(collisional_dissipation(a, rs, d, g0, e, th), 15726.896276409934, rel * 15727);
  EXPECT_DOUBLE_EQ(drag_fluctuation_exchange(2.0e4, th), -600.0);
  // elastic grains do not dissipate
  EXPECT_EQ(collisional_dissipation(a, rs, d, g0, 1.0, th), 0.0);
}

TEST(KTGF, KineticPressureDerivativeMatchesFiniteDifference)
{
  const double eps = 1e-7;
  auto p = [](double alpha) {
    return kinetic_pressure(alpha, rs, e, lun_radial_distribution(alpha, am), th);
  };
  const double dg0 = lun_radial_distribution_derivative(a, am);
  const double fd = (p(a + eps) - p(a - eps)) / (2 * eps);
  EXPECT_NEAR(kinetic_pressure_derivative(a, rs, e, g0, dg0, th), fd, 1e-6 * fd);
}

TEST(KTGF, PackingPressureJohnsonJackson)
{
  PackingLaw law;    // Fr 0.05, n 2, p 5, alpha_min 0.5, gap 0.02
  EXPECT_EQ(packing_pressure(0.45, am, law), 0.0);
  EXPECT_EQ(packing_pressure(0.5, am, law), 0.0);
  EXPECT_NEAR(packing_pressure(0.55, am, law), 38.14697265625016, 1e-10);
  EXPECT_NEAR(packing_pressure(0.59, am, law), 3955.07812499998, 1e-8);
  // derivative
  for (double alpha : {0.52, 0.58, 0.6}) {
    const double eps = 1e-8;
    const double fd =
        (packing_pressure(alpha + eps, am, law) - packing_pressure(alpha - eps, am, law)) /
        (2 * eps);
    EXPECT_NEAR(packing_pressure_derivative(alpha, am, law), fd, 1e-5 * fd);
  }
  // beyond alpha_cap = 0.61 the law continues along its tangent: finite at alpha_max
  const double p_cap = packing_pressure(0.61, am, law);
  const double slope = packing_pressure_derivative(0.61, am, law);
  EXPECT_NEAR(packing_pressure(0.63, am, law), p_cap + 0.02 * slope, 1e-9 * p_cap);
  EXPECT_TRUE(std::isfinite(packing_pressure(0.7, am, law)));
  EXPECT_DOUBLE_EQ(packing_pressure_derivative(0.65, am, law), slope);
}

TEST(KTGF, SchaefferFrictionalViscosity)
{
  // simple shear dvx/dy = 2: D_xy = D_yx = 1, I_2D = 1
  const double D[3][3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 0}};
  EXPECT_DOUBLE_EQ(deviatoric_second_invariant(D), 1.0);
  // uniaxial D_xx = 3: I_2D = (9 + 0 + 9)/6 = 3
  const double U[3][3] = {{3, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_DOUBLE_EQ(deviatoric_second_invariant(U), 3.0);
  const double phi = 30.0 * M_PI / 180.0;
  EXPECT_NEAR(schaeffer_viscosity(100.0, phi, 1.0, 1e3), 100.0 * 0.5 / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(schaeffer_viscosity(100.0, phi, 1e-12, 1e3), 1e3);    // capped
  EXPECT_DOUBLE_EQ(schaeffer_viscosity(100.0, phi, 0.0, 1e3), 1e3);      // at rest
  EXPECT_EQ(schaeffer_viscosity(0.0, phi, 1.0, 1e3), 0.0);
}

TEST(KTGF, EvaluateSolidsStateCombinesTheClosures)
{
  SolidsMaterial m;
  m.rho_s = rs;
  m.restitution = e;
  m.alpha_max = am;
  ClosureSettings s;
  const SolidsState state = evaluate_solids_state(m, s, a * rs, th, d);
  EXPECT_NEAR(state.alpha, a, 1e-15);
  EXPECT_NEAR(state.g0, g0, rel * g0);
  EXPECT_NEAR(state.pressure, 144.64718987259346, rel * 145);    // below alpha_min: no packing
  EXPECT_NEAR(state.shear_viscosity, 0.2129028583418995 + 0.08447739300607034, rel);
  EXPECT_NEAR(state.bulk_viscosity, 0.3548380972364991, rel);
  EXPECT_NEAR(state.conductivity, 0.4634493565955605, rel);
  EXPECT_NEAR(state.dissipation, 15726.896276409934, rel * 15727);
  // c^2 = dp/drho by finite difference in rho
  const double eps = 1e-4;
  const double fd = (evaluate_solids_state(m, s, a * rs + eps, th, d).pressure -
                     evaluate_solids_state(m, s, a * rs - eps, th, d).pressure) /
      (2 * eps);
  EXPECT_NEAR(state.sound_speed2, fd, 1e-6 * fd);

  // switching terms off
  s.kinetic_pressure = s.viscosity = s.conduction = s.dissipation = false;
  const SolidsState off = evaluate_solids_state(m, s, a * rs, th, d);
  EXPECT_EQ(off.pressure, 0.0);
  EXPECT_EQ(off.shear_viscosity, 0.0);
  EXPECT_EQ(off.conductivity, 0.0);
  EXPECT_EQ(off.dissipation, 0.0);

  // packed particle at rest: packing pressure only; over-packed stays finite
  s = ClosureSettings();
  const SolidsState packed = evaluate_solids_state(m, s, 0.59 * rs, 0.0, d);
  EXPECT_NEAR(packed.pressure, 3955.07812499998, 1e-8);
  EXPECT_EQ(packed.dissipation, 0.0);
  const SolidsState over = evaluate_solids_state(m, s, 0.64 * rs, 1e-3, d);
  EXPECT_TRUE(std::isfinite(over.pressure) && std::isfinite(over.g0) && over.g0 > 0);
  // negative theta is read as zero
  EXPECT_EQ(evaluate_solids_state(m, s, a * rs, -1.0, d).pressure, 0.0);
}

// evaluate_solids_state shares the cube root of g0 and the powers of p_fr between a value
// and its slope: the same numbers, bit for bit, as the separate closure functions, in every
// regime (dilute floor, kinetic, packing, beyond alpha_cap) and for both g0 models.
TEST(KTGF, EvaluateSolidsStateEqualsTheSeparateClosures)
{
  SolidsMaterial m;
  m.rho_s = rs;
  m.restitution = e;
  m.alpha_max = am;
  int checked = 0;
  for (const auto &row : radial_distributions())
    for (double alpha : {1e-4, 0.1, a, 0.5, 0.55, 0.6, am - 0.02, 0.62, 0.64}) {
      const RadialDistribution model = row.closure;
      ClosureSettings s;
      s.g0_model = model;
      checked++;
      const SolidsState state = evaluate_solids_state(m, s, alpha * rs, th, d);
      const double cap = am - s.packing_law.gap;
      const double ag = std::clamp(state.alpha, s.alpha_floor, cap);
      const double g = model.value(ag, am);
      const double dg =
          (state.alpha > s.alpha_floor && state.alpha < cap) ? model.derivative(ag, am) : 0.0;
      const double p_fr = packing_pressure(state.alpha, am, s.packing_law);
      const double dp = kinetic_pressure_derivative(state.alpha, rs, e, g, dg, th) +
          packing_pressure_derivative(state.alpha, am, s.packing_law);
      EXPECT_EQ(state.g0, g) << alpha;
      EXPECT_EQ(state.packing_pressure, p_fr) << alpha;
      EXPECT_EQ(state.sound_speed2, dp / rs) << alpha;
    }
  EXPECT_EQ(checked, 2 * 9);
}

#ifdef SDPH_LANES
namespace {
// a g0 closure outside the table (a quadratic, say): the
// lanes take it by its scalar function, lane by lane
void other_radial_distribution(double alpha, double, double &g0, double &dg0)
{
  g0 = 1.0 + 2.0 * alpha * alpha;
  dg0 = 4.0 * alpha;
}
double other_value(double alpha, double am)
{
  double g, dg;
  other_radial_distribution(alpha, am, g, dg);
  return g;
}
double other_derivative(double alpha, double am)
{
  double g, dg;
  other_radial_distribution(alpha, am, g, dg);
  return dg;
}
bool same_bits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}
}    // namespace

// The stress pass evaluates two particles in the two lanes (sdph_lanes.h): each lane gives
// the bits of the scalar call, in every regime (below the alpha floor, kinetic, packing,
// beyond alpha_cap; Theta < 0, = 0, > 0), for the table's g0 closures and another one, with
// each closure term on and off; and the Schaeffer viscosity and the time-step limits too.
TEST(KTGF, SolidsStateInLanesIsTheScalarBitForBit)
{
  SolidsMaterial m;
  m.rho_s = rs;
  m.restitution = e;
  m.alpha_max = am;
  std::vector<RadialDistribution> models;
  for (const auto &row : radial_distributions()) models.push_back(row.closure);
  models.push_back({other_value, other_derivative, other_radial_distribution});
  const double alphas[] = {0.0, 1e-4, 0.1, a, 0.5, 0.55, 0.6, am - 0.02, 0.62, 0.64};
  const double thetas[] = {-1e-3, 0.0, 1e-6, th, 0.3};
  int compared = 0;
  for (const RadialDistribution &model : models)
    for (int off = -1; off < 6; off++) {    // off: the closure term switched off, -1 none
      ClosureSettings s;
      s.g0_model = model;
      bool *terms[] = {&s.kinetic_pressure, &s.viscosity,  &s.friction,
                       &s.packing,          &s.conduction, &s.dissipation};
      if (off >= 0) *terms[off] = false;
      for (int k = 0; k < 50; k++) {
        // two different particles in the two lanes
        const double rho[2] = {alphas[k % 10] * rs, alphas[(3 * k + 7) % 10] * rs};
        const double theta[2] = {thetas[k % 5], thetas[(k / 5 + 2) % 5]};
        const double dd[2] = {d, 1.5 * d};
        const auto two = evaluate_solids_state_of(m, s, Lanes{rho[0], rho[1]},
                                                  Lanes{theta[0], theta[1]}, Lanes{dd[0], dd[1]});
        for (int l = 0; l < 2; l++) {
          const SolidsState one = evaluate_solids_state(m, s, rho[l], theta[l], dd[l]);
          const double lane[] = {two.alpha[l],
                                 two.g0[l],
                                 two.kinetic_pressure[l],
                                 two.packing_pressure[l],
                                 two.pressure[l],
                                 two.sound_speed2[l],
                                 two.shear_viscosity[l],
                                 two.bulk_viscosity[l],
                                 two.conductivity[l],
                                 two.dissipation[l]};
          const double scalar[] = {
              one.alpha,        one.g0,           one.kinetic_pressure, one.packing_pressure,
              one.pressure,     one.sound_speed2, one.shear_viscosity,  one.bulk_viscosity,
              one.conductivity, one.dissipation};
          for (int f = 0; f < 10; f++, compared++)
            EXPECT_TRUE(same_bits(lane[f], scalar[f]))
                << "field " << f << ", rho " << rho[l] << ", theta " << theta[l] << ", off " << off;
        }
      }
    }
  EXPECT_EQ(compared, 3 * 7 * 50 * 2 * 10);

  // Schaeffer: inert (p_fr <= 0), capped (at rest) and flowing lanes, mixed and alike
  const double p_fr[] = {-1.0, 0.0, 2.0, 4e3};
  const double i2d[] = {0.0, 1e-8, 1e-2, 10.0};
  int schaeffer = 0;
  for (int k = 0; k < 16; k++) {
    const double p0 = p_fr[k % 4], p1 = p_fr[k / 4], i0 = i2d[k / 4], i1 = i2d[(k + 1) % 4];
    const Lanes two = schaeffer_viscosity_from_sine(Lanes{p0, p1}, 0.5, Lanes{i0, i1}, 100.0);
    EXPECT_TRUE(same_bits(two[0], schaeffer_viscosity_from_sine(p0, 0.5, i0, 100.0))) << k;
    EXPECT_TRUE(same_bits(two[1], schaeffer_viscosity_from_sine(p1, 0.5, i1, 100.0))) << k;
    schaeffer += 2;
  }
  EXPECT_EQ(schaeffer, 32);
  // the limits, with a zero signal or diffusivity in one lane
  const Lanes dt_sound = sound_speed_time_step(0.01, Lanes{0.0, 19.0}, Lanes{0.0, 1.0}, 0.25);
  const Lanes dt_diffusion = diffusion_time_step(0.01, Lanes{2.0, 0.0}, 0.125);
  EXPECT_TRUE(same_bits(dt_sound[0], sound_speed_time_step(0.01, 0.0, 0.0, 0.25)));
  EXPECT_TRUE(same_bits(dt_sound[1], sound_speed_time_step(0.01, 19.0, 1.0, 0.25)));
  EXPECT_TRUE(same_bits(dt_diffusion[0], diffusion_time_step(0.01, 2.0, 0.125)));
  EXPECT_TRUE(same_bits(dt_diffusion[1], diffusion_time_step(0.01, 0.0, 0.125)));
  EXPECT_TRUE(std::isinf(dt_sound[0]) && std::isinf(dt_diffusion[1]));
}
#endif

TEST(KTGF, HaffTimeAndTimeSteps)
{
  // tau = d sqrt(pi) / (4 (1-e^2) g0 alpha sqrt(Theta0))
  EXPECT_NEAR(haff_cooling_time(a, d, g0, e, th),
              285e-6 * 1.7724538509055160273 / (4 * 0.19 * g0 * 0.4 * 0.1), 1e-15);
  // consistency with the dissipation: dTheta/dt(0) = -(2/3) gamma/(alpha rho_s) = -2 Theta0/tau
  const double rate = -2.0 / 3.0 * collisional_dissipation(a, rs, d, g0, e, th) / (a * rs);
  EXPECT_NEAR(rate, -2.0 * th / haff_cooling_time(a, d, g0, e, th), 1e-10);
  EXPECT_DOUBLE_EQ(sound_speed_time_step(0.01, 19.0, 1.0, 0.25), 0.25 * 0.01 / 20.0);
  EXPECT_TRUE(std::isinf(sound_speed_time_step(0.01, 0.0, 0.0, 0.25)));
  EXPECT_DOUBLE_EQ(diffusion_time_step(0.01, 2.0, 0.125), 0.125 * 1e-4 / 2.0);
}

// fix sdph/dt's timestep: the fraction of the smallest limit, capped; no limit gives the cap
TEST(AdaptiveTimeStep, FractionOfTheLimitCappedAtDtMax)
{
  const double cases[][4] = {// limit, fraction, dt_max, expected
                             {1.55e-4, 0.8, 1.5e-4, 1.24e-4},
                             {3.0e-5, 0.8, 1.5e-4, 2.4e-5},
                             {1.55e-4, 1.0, 1.0e-4, 1.0e-4},
                             {std::numeric_limits<double>::infinity(), 0.5, 2e-4, 2e-4}};
  int checked = 0;
  for (const auto &c : cases) {
    EXPECT_DOUBLE_EQ(sdph::adaptive_time_step(c[0], c[1], c[2]), c[3]) << "limit " << c[0];
    checked++;
  }
  EXPECT_EQ(checked, 4);
}

// The end-of-run count of force computations over a limit: the smallest limit and its step,
// and the timestep of the excesses, a range when it changed during the run (fix sdph/dt)
TEST(TimeStepTally, CountsExcessesWithTheirTimesteps)
{
  sdph::TimeStepTally tally;
  EXPECT_FALSE(tally.record(5e-5, 6e-5, 1));
  EXPECT_TRUE(tally.record(5e-5, 4e-5, 2));
  EXPECT_TRUE(tally.record(5e-5, 3e-5, 3));
  EXPECT_FALSE(tally.record(5e-5, 5e-5, 4)) << "a timestep at the limit is inside it";
  EXPECT_EQ(tally.steps_over(), 2);
  EXPECT_EQ(tally.summary(),
            "the timestep 5e-05 s exceeded the time-step limit in 2 of the 4 "
            "force computations of this run (smallest limit 3e-05 s, on step 3)");
  EXPECT_TRUE(tally.record(8e-5, 7e-5, 5));
  EXPECT_EQ(tally.summary(),
            "the timestep (5e-05 to 8e-05 s) exceeded the time-step limit in 3 "
            "of the 5 force computations of this run (smallest limit 3e-05 s, "
            "on step 3)");
  tally.clear();
  EXPECT_EQ(tally.steps_over(), 0);
  EXPECT_TRUE(tally.record(2e-5, 1e-5, 9));
  EXPECT_EQ(tally.summary(),
            "the timestep 2e-05 s exceeded the time-step limit in 1 of the 1 "
            "force computations of this run (smallest limit 1e-05 s, on step 9)");
}
