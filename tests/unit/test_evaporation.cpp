// Evaporation of wet grains (PHYSICS.md section 7; src/SDPH/sdph_evaporation.h).
#include "sdph_evaporation.h"
#include "sdph_grains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace {

// The shipped water of potentials/sdph_liquids.sdph.
sdph::LiquidProperties water()
{
  return {"water", 0.018015, 998.0,  2.257e6, 10.196, 1730.63,
          -39.724, 273.15,   373.15, 2.6e-5,  1996.0};
}

const double kR = sdph::kUniversalGasConstant;

// dm/dt of a grain of liquid mass m in still dry gas (Sh = 2, C_g = 0) at fixed T_s.
double still_dry_gas_rate(const sdph::LiquidProperties &liquid, sdph::WetGrain grain,
                          double liquid_mass, double relative_variance, double surface_temp,
                          int dimension)
{
  grain.liquid_mass = liquid_mass;
  const sdph::GrainSize size = sdph::grain_size_from_volume(
      sdph::wet_grain_volume(grain, liquid.density), relative_variance, dimension);
  const double kc = sdph::mass_transfer_coefficient(2.0, liquid.vapour_diffusivity, size.dmean);
  const double area = sdph::grain_exchange_area(size.dmean, dimension);
  return sdph::grain_evaporation_rate(liquid, grain, surface_temp, kc, area, 0.0, 0.0).mass_rate;
}

}    // namespace

// Antoine against tabulated saturation pressures of water (CRC Handbook / IAPWS-95: 20 C
// 2339 Pa, 60 C 19946 Pa, 100 C 101325 Pa).  Measured: -0.45 %, -0.43 %, -0.04 %; the fit's
// stated accuracy over 1-100 C is about 0.5 %, the tolerance 0.6 %.
TEST(Evaporation, AntoineMatchesTabulatedWaterVapourPressure)
{
  const sdph::LiquidProperties w = water();
  const double table[][2] = {{293.15, 2339.0}, {333.15, 19946.0}, {373.15, 101325.0}};
  for (const auto &row : table)
    EXPECT_NEAR(sdph::saturation_pressure(w, row[0]) / row[1], 1.0, 6e-3) << row[0] << " K";
  // The formula itself: log10(p) = A - B / (C + T).
  EXPECT_NEAR(std::log10(sdph::antoine_saturation_pressure(10.0, 1700.0, -40.0, 340.0)),
              10.0 - 1700.0 / 300.0, 1e-13);
}

TEST(Evaporation, ConcentrationsMoleFractionAndMixtureMolarMass)
{
  const sdph::LiquidProperties w = water();
  const double ps = sdph::saturation_pressure(w, 330.0);
  EXPECT_NEAR(sdph::surface_vapour_concentration(w, 330.0), ps / (kR * 330.0), 1e-14);
  EXPECT_NEAR(sdph::gas_vapour_concentration(0.02, 101325.0, 393.15),
              0.02 * 101325.0 / (kR * 393.15), 1e-14);
  // Y = 0.01: X = 0.555093 / (0.555093 + 34.179536) = 0.01598097 (0.01/0.018015, 0.99/0.0289647)
  EXPECT_NEAR(sdph::vapour_mole_fraction(0.01, 0.018015), 0.01598097, 1e-8);
  EXPECT_EQ(sdph::vapour_mole_fraction(0.0, 0.018015), 0.0);
  EXPECT_EQ(sdph::vapour_mole_fraction(1.0, 0.018015), 1.0);
  // M_mix = X M_v + (1-X) M_air (the same mixture counted in moles)
  const double x = sdph::vapour_mole_fraction(0.3, 0.018015);
  EXPECT_NEAR(sdph::mixture_molar_mass(0.3, 0.018015),
              x * 0.018015 + (1 - x) * sdph::kMolarMassDryAir, 1e-15);
}

// Ranz-Marshall and the exchange areas, hand values.
TEST(Evaporation, SherwoodAndExchangeArea)
{
  const double sc = sdph::schmidt_number(1.7895e-5, 1.225, 2.6e-5);
  EXPECT_NEAR(sc, 0.561852, 1e-6);
  EXPECT_NEAR(sdph::ranz_marshall_sherwood(0.0, sc), 2.0, 1e-15);
  EXPECT_NEAR(sdph::ranz_marshall_sherwood(16.0, sc), 2.0 + 0.6 * 4.0 * std::cbrt(sc), 1e-14);
  EXPECT_NEAR(sdph::mass_transfer_coefficient(2.0, 2.6e-5, 1e-4), 0.52, 1e-14);
  EXPECT_NEAR(sdph::grain_exchange_area(1e-3, 3), M_PI * 1e-6, 1e-20);
  EXPECT_NEAR(sdph::grain_exchange_area(1e-3, 2), M_PI * 1e-3, 1e-18);
  // With a distribution: pi E[d^2] for spheres, pi E[d] for discs.
  EXPECT_NEAR(sdph::mean_grain_exchange_area(1e-3, 1e-8, 3), M_PI * 1.01e-6, 1e-20);
  EXPECT_NEAR(sdph::mean_grain_exchange_area(1e-3, 1e-8, 2), M_PI * 1e-3, 1e-18);
}

// d^2-law: a pure-liquid grain (f_v0 = 1) at 50 C in still dry gas (Sh = 2), its liquid mass
// integrated with RK4 through the full chain (V_g -> d -> k_c, A_g -> dm/dt) until 90 % of the
// mass is gone, d^2(t) against d2_law_diameter_squared at every step.  The 2-D disc of unit
// depth obeys the same law (dm/dt = -2 pi D_v M_w C_s const., m = rho_l pi d^2 / 4, so
// d(d^2)/dt = -8 D_v M_w C_s / rho_l as in 3-D).  Measured worst relative error 8.9e-12 (3-D)
// and 8.3e-14 (2-D, constant rate: round-off) (RK4, 400 steps); tolerance 5e-11 (the issue asks
// for 1 %).
TEST(Evaporation, PureLiquidGrainFollowsTheD2Law)
{
  const sdph::LiquidProperties w = water();
  const double d0 = 100e-6, ts = 323.15;
  for (int dim : {3, 2}) {
    const double m0 = w.density * sdph::mean_grain_volume(d0, 0.0, dim);
    sdph::WetGrain grain;
    ASSERT_EQ(sdph::make_wet_grain(d0, 0.0, m0, 1.0, w.density, dim, grain), "");
    EXPECT_EQ(grain.core_volume, 0.0);
    EXPECT_EQ(grain.core_mass, 0.0);
    // time until 10 % of the mass is left: d^2 = d0^2 0.1^(2/D)
    const double probe = 0.1;    // s: d^2 falls by 17 % of d0^2 (no clip at 0)
    const double slope = (d0 * d0 - sdph::d2_law_diameter_squared(w, d0, ts, probe)) / probe;
    const double t90 = d0 * d0 * (1.0 - std::pow(0.1, 2.0 / dim)) / slope;
    const int steps = 400;
    const double dt = t90 / steps;
    auto rate = [&](double m) {
      return still_dry_gas_rate(w, grain, m, 0.0, ts, dim);
    };
    double m = m0, worst = 0.0;
    int compared = 0;
    for (int k = 1; k <= steps; ++k) {
      const double k1 = rate(m), k2 = rate(m + 0.5 * dt * k1), k3 = rate(m + 0.5 * dt * k2),
                   k4 = rate(m + dt * k3);
      m += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
      grain.liquid_mass = m;
      const double d =
          sdph::grain_size_from_volume(sdph::wet_grain_volume(grain, w.density), 0.0, dim).dmean;
      const double law = sdph::d2_law_diameter_squared(w, d0, ts, k * dt);
      worst = std::max(worst, std::fabs(d * d / law - 1.0));
      ++compared;
    }
    EXPECT_EQ(compared, steps);
    EXPECT_NEAR(m / m0, 0.1, 1e-9) << dim << "-D";
    EXPECT_LT(worst, 5e-11) << dim << "-D";
    std::printf("[ d2-law %d-D ] worst relative error of d^2: %.2e over %d steps\n", dim, worst,
                compared);
  }
  // The slope itself, by hand: 8 D_v M_w p_sat / (rho_l R T), p_sat(50 C) from Antoine.
  const double ps = std::pow(10.0, 10.196 - 1730.63 / (323.15 - 39.724));
  EXPECT_NEAR(1e-6 - sdph::d2_law_diameter_squared(w, 1e-3, ts, 1.0),
              8 * 2.6e-5 * 0.018015 * ps / (998.0 * kR * 323.15), 1e-21);
  EXPECT_EQ(sdph::d2_law_diameter_squared(w, 1e-4, ts, 1.0), 0.0);    // gone after 0.58 s
}

// The dry core stays: a wet grain (f_v0 = 0.1, core 1435 kg/m3, 460 um, sd 10 % of d) dried
// with explicit steps to the end keeps exactly its core mass, and d and dvar end at the core's
// (d_core = d0 (V_core/V0)^(1/3), dvar_core = (dvar0/d0^2) d_core^2), in 3-D and 2-D.
TEST(Evaporation, WetGrainDriesToItsCore)
{
  const sdph::LiquidProperties w = water();
  const double d0 = 460e-6, dvar0 = std::pow(0.1 * d0, 2), f = 0.1, rho_core = 1435.0;
  const double r = dvar0 / (d0 * d0), ts = 340.0;
  for (int dim : {3, 2}) {
    const double v0 = sdph::mean_grain_volume(d0, dvar0, dim);
    const double m0 = sdph::wet_grain_density(rho_core, w.density, f) * v0;
    sdph::WetGrain grain;
    ASSERT_EQ(sdph::make_wet_grain(d0, dvar0, m0, f, w.density, dim, grain), "");
    EXPECT_NEAR(grain.core_volume, grain.core_mass / rho_core, 1e-15 * v0);
    const sdph::GrainSize start =
        sdph::grain_size_from_volume(sdph::wet_grain_volume(grain, w.density), r, dim);
    EXPECT_NEAR(start.dmean / d0, 1.0, 1e-14);
    EXPECT_NEAR(start.dvar / dvar0, 1.0, 1e-13);
    const double rate0 = still_dry_gas_rate(w, grain, grain.liquid_mass, r, ts, dim);
    ASSERT_LT(rate0, 0.0);
    const double dt = 0.02 * grain.liquid_mass / -rate0;    // about 50 steps at the first rate
    int steps = 0, limited = 0;
    double vapour = 0.0;
    while (grain.liquid_mass > 0.0 && steps < 10000) {
      const double rate = still_dry_gas_rate(w, grain, grain.liquid_mass, r, ts, dim);
      const sdph::EvaporationStep step = sdph::advance_grain_liquid(grain, rate, dt);
      vapour += step.vapour_mass;
      limited += step.limited;
      ++steps;
    }
    EXPECT_GT(steps, 40);
    EXPECT_EQ(limited, 1);    // only the last step is cut at the core
    EXPECT_EQ(grain.liquid_mass, 0.0);
    EXPECT_EQ(sdph::wet_grain_mass(grain), grain.core_mass);
    EXPECT_NEAR(vapour / (f * m0), 1.0, 1e-13);    // all the liquid went to the gas, no more
    const sdph::GrainSize end =
        sdph::grain_size_from_volume(sdph::wet_grain_volume(grain, w.density), r, dim);
    const double core_ratio =
        (1.0 - f) / rho_core * sdph::wet_grain_density(rho_core, w.density, f);
    const double d_core = d0 * std::pow(core_ratio, 1.0 / dim);
    EXPECT_NEAR(end.dmean / d_core, 1.0, 1e-14) << dim << "-D";
    EXPECT_NEAR(end.dvar / (r * d_core * d_core), 1.0, 1e-14) << dim << "-D";
    EXPECT_LT(end.dmean, d0);
    // A dry grain asked to evaporate: rate 0, regime dry; the step changes nothing.
    const sdph::EvaporationRate dry =
        sdph::grain_evaporation_rate(w, grain, ts, 0.1, 1e-6, 0.0, 0.0);
    EXPECT_EQ(dry.regime, sdph::EvaporationRegime::dry);
    EXPECT_EQ(dry.mass_rate, 0.0);
  }
}

// The regimes: inactive below T_vap, diffusion (both signs), condensation clipped at capacity,
// boiling at T_bp with the heat into h_fg and T_s held.
TEST(Evaporation, RegimesOfTheRateLaw)
{
  const sdph::LiquidProperties w = water();
  sdph::WetGrain grain;
  ASSERT_EQ(sdph::make_wet_grain(500e-6, 0.0, 2e-10, 0.1, w.density, 3, grain), "");
  const double kc = 0.1, area = 1e-6;
  // Below T_vap nothing happens, even in dry gas.
  auto cold = sdph::grain_evaporation_rate(w, grain, 270.0, kc, area, 0.0, 0.0);
  EXPECT_EQ(cold.regime, sdph::EvaporationRegime::inactive);
  EXPECT_EQ(cold.mass_rate, 0.0);
  // Diffusion: -k_c A M_w (C_s - C_g).
  const double cs = sdph::surface_vapour_concentration(w, 320.0), cg = 0.3 * cs;
  auto evap = sdph::grain_evaporation_rate(w, grain, 320.0, kc, area, cg, 5.0);
  EXPECT_EQ(evap.regime, sdph::EvaporationRegime::diffusion);
  EXPECT_NEAR(evap.mass_rate, -kc * area * w.molar_mass * (cs - cg), 1e-22);
  EXPECT_FALSE(evap.temperature_held);
  // Condensation (C_g > C_s) at full capacity: clipped, reported.
  auto full = sdph::grain_evaporation_rate(w, grain, 320.0, kc, area, 2.0 * cs, 0.0);
  EXPECT_EQ(full.regime, sdph::EvaporationRegime::saturated);
  EXPECT_TRUE(full.clipped);
  EXPECT_EQ(full.mass_rate, 0.0);
  // ... allowed while there is capacity, and the step stops at the capacity.
  grain.liquid_mass = 0.5 * grain.liquid_capacity;
  auto wet = sdph::grain_evaporation_rate(w, grain, 320.0, kc, area, 2.0 * cs, 0.0);
  EXPECT_EQ(wet.regime, sdph::EvaporationRegime::diffusion);
  EXPECT_NEAR(wet.mass_rate, kc * area * w.molar_mass * cs, 1e-22);
  const auto step = sdph::advance_grain_liquid(grain, wet.mass_rate, 1e9);
  EXPECT_TRUE(step.limited);
  EXPECT_EQ(grain.liquid_mass, grain.liquid_capacity);
  EXPECT_NEAR(step.vapour_mass, -0.5 * grain.liquid_capacity, 1e-25);
  // Boiling: dm/dt = -Q / h_fg, T_s held; the grain's temperature rate is then 0 to round-off.
  const double q = 3e-3;
  auto boil = sdph::grain_evaporation_rate(w, grain, 373.15, kc, area, 0.0, q);
  EXPECT_EQ(boil.regime, sdph::EvaporationRegime::boiling);
  EXPECT_TRUE(boil.temperature_held);
  EXPECT_NEAR(boil.mass_rate, -q / w.latent_heat, 1e-24);
  const double dTdt = sdph::grain_temperature_rate(sdph::wet_grain_mass(grain), 840.0, q,
                                                   boil.mass_rate, w.latent_heat);
  EXPECT_LT(std::fabs(dTdt), 1e-12 * q / (sdph::wet_grain_mass(grain) * 840.0));
  // At T_bp with the grain losing heat (Q < 0) it is not boiling: the diffusion law.
  auto cooling = sdph::grain_evaporation_rate(w, grain, 373.15, kc, area, 0.0, -q);
  EXPECT_EQ(cooling.regime, sdph::EvaporationRegime::diffusion);
  EXPECT_FALSE(cooling.temperature_held);
}

// One rate step of a particle of n grains: the liquid the particle loses is the vapour the gas
// gains (S), also when the step is cut at the core; the latent heat taken from the grains is
// that vapour times h_fg (with the applied, not the asked rate); the vapour brings
// S c_p,v (T_s - T_ref) to the gas.
TEST(Evaporation, OneStepConservesWaterAndLatentHeat)
{
  const sdph::LiquidProperties w = water();
  const double n = 220.0, dt = 1e-3;
  int checked = 0;
  for (double asked_fraction : {0.3, 2.5}) {    // a plain step, and one cut at the core
    sdph::WetGrain grain;
    ASSERT_EQ(sdph::make_wet_grain(460e-6, 0.0, 1e-7, 0.1, w.density, 3, grain), "");
    const double rate = -asked_fraction * grain.liquid_mass / dt;
    const double particle_liquid_before = n * grain.liquid_mass;
    const sdph::EvaporationStep step = sdph::advance_grain_liquid(grain, rate, dt);
    const double particle_liquid_after = n * grain.liquid_mass;
    const double gas_gain = sdph::particle_vapour_release(n, step.applied_rate) * dt;
    EXPECT_NEAR(particle_liquid_before - particle_liquid_after, gas_gain,
                1e-15 * particle_liquid_before);
    EXPECT_EQ(step.limited, asked_fraction > 1.0);
    // latent heat: what the grains lose in their energy equals what the vapour carries
    const double latent_from_grains = -n * step.applied_rate * w.latent_heat * dt;
    EXPECT_NEAR(latent_from_grains, gas_gain * w.latent_heat, 1e-15 * latent_from_grains);
    // energy of the grains: m c_s dT = (Q + dm/dt h_fg) dt, with Q = 0 pure latent cooling
    const double m = sdph::wet_grain_mass(grain);
    const double cooling = n * m * 840.0 *
        sdph::grain_temperature_rate(m, 840.0, 0.0, step.applied_rate, w.latent_heat) * dt;
    EXPECT_NEAR(cooling, -latent_from_grains, 1e-14 * latent_from_grains);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  EXPECT_NEAR(sdph::vapour_enthalpy_flux(2e-6, 1996.0, 340.0, 298.15), 2e-6 * 1996.0 * 41.85,
              1e-15);
}

// Wet-bulb temperature of water in dry air at 1 atm against the psychrometric (thermodynamic)
// wet bulb of ASHRAE Handbook Fundamentals 2017, ch. 1, eq. 35 with W = 0 and its
// Hyland-Wexler p_ws: 20 C -> 5.836 C, 120 C -> 34.505 C (computed with those formulas).
// The Lewis relation h = k_c rho_a c_pa (rho_a = M_air (p - p_sat) / (R T_wb) the dry air at
// the surface, c_pa = 1006) makes our balance ASHRAE's up to p_sat and the latent heat: with
// ASHRAE's h_fg(t*) = 2501 - 2.326 t* kJ/kg the measured difference is +0.054 K and +0.063 K
// (Antoine 0.4-0.7 % low there), tolerance 0.15 K.  The shipped constant h_fg (2.257e6, at
// 100 C) makes the grain +0.76 K and +1.16 K warmer, tolerance 1.5 K.  At the root the
// balance holds to round-off (1e-13 relative; measured <= 1.9e-15).
TEST(Evaporation, WetBulbOfWaterInDryAir)
{
  const double p = 101325.0, kc = 0.05, cpa = 1006.0;
  const double reference[][2] = {{293.15, 5.836362 + 273.15}, {393.15, 34.504982 + 273.15}};
  int checked = 0;
  for (const auto &row : reference) {
    const double tg = row[0], twb_ref = row[1];
    for (bool ashrae_latent : {true, false}) {
      sdph::LiquidProperties w = water();
      if (ashrae_latent) w.latent_heat = (2501.0 - 2.326 * (twb_ref - 273.15)) * 1e3;
      const double rho_a =
          sdph::kMolarMassDryAir * (p - sdph::saturation_pressure(w, twb_ref)) / (kR * twb_ref);
      const double h = kc * rho_a * cpa;
      const sdph::WetBulb wb = sdph::wet_bulb_temperature(w, h, kc, tg, 0.0);
      ASSERT_EQ(wb.error, "");
      EXPECT_GT(wb.iterations, 30);
      const double diff = wb.temperature - twb_ref;
      EXPECT_NEAR(diff, ashrae_latent ? 0.06 : 1.0, ashrae_latent ? 0.09 : 0.5) << tg;
      const double heat = h * (tg - wb.temperature);
      const double latent =
          kc * w.molar_mass * sdph::surface_vapour_concentration(w, wb.temperature) * w.latent_heat;
      EXPECT_LT(std::fabs(heat - latent), 1e-13 * heat);
      std::printf("[ wet bulb ] T_g %.2f K, h_fg %.4g: T_wb %.4f K, ASHRAE %.4f K, diff %+.3f K,"
                  " imbalance %.1e\n",
                  tg, w.latent_heat, wb.temperature, twb_ref, diff, (heat - latent) / heat);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
  // A saturated gas has no wet-bulb depression: an error, not a made-up root.
  const sdph::LiquidProperties w = water();
  const double cs = sdph::surface_vapour_concentration(w, 320.0);
  EXPECT_NE(sdph::wet_bulb_temperature(w, 10.0, 0.01, 320.0, 1.01 * cs).error.find("no root"),
            std::string::npos);
  EXPECT_NE(sdph::wet_bulb_temperature(w, -1.0, 0.01, 320.0, 0.0).error.find("positive"),
            std::string::npos);
}

// Every bad liquid property is refused with a message naming it.
TEST(Evaporation, LiquidValidationNamesTheBadProperty)
{
  EXPECT_EQ(sdph::validate_liquid_properties(water()), "");
  const std::vector<std::pair<std::function<void(sdph::LiquidProperties &)>, std::string>> bad = {
      {[](sdph::LiquidProperties &l) {
         l.vapour_diffusivity = -2.6e-5;
       },
       "vapour diffusivity"},
      {[](sdph::LiquidProperties &l) {
         l.vapour_diffusivity = 0.0;
       },
       "vapour diffusivity"},
      {[](sdph::LiquidProperties &l) {
         l.boiling_temp = 273.15;
       },
       "must exceed"},
      {[](sdph::LiquidProperties &l) {
         l.boiling_temp = 250.0;
       },
       "must exceed"},
      {[](sdph::LiquidProperties &l) {
         l.density = 0.0;
       },
       "liquid density"},
      {[](sdph::LiquidProperties &l) {
         l.density = -998.0;
       },
       "liquid density"},
      {[](sdph::LiquidProperties &l) {
         l.molar_mass = 0.0;
       },
       "molar mass"},
      {[](sdph::LiquidProperties &l) {
         l.latent_heat = -1.0;
       },
       "latent heat"},
      {[](sdph::LiquidProperties &l) {
         l.vapour_heat_capacity = 0.0;
       },
       "vapour heat capacity"},
      {[](sdph::LiquidProperties &l) {
         l.antoine_b = NAN;
       },
       "Antoine B"},
      {[](sdph::LiquidProperties &l) {
         l.antoine_a = INFINITY;
       },
       "Antoine A"},
      {[](sdph::LiquidProperties &l) {
         l.antoine_c = -300.0;
       },
       "pole"},
      {[](sdph::LiquidProperties &l) {
         l.vaporisation_temp = 0.0;
       },
       "vaporisation temperature"},
  };
  int checked = 0;
  for (const auto &entry : bad) {
    sdph::LiquidProperties l = water();
    entry.first(l);
    const std::string message = sdph::validate_liquid_properties(l);
    EXPECT_NE(message.find(entry.second), std::string::npos) << message;
    ++checked;
  }
  EXPECT_EQ(checked, 13);
}

TEST(Evaporation, WetGrainInputErrors)
{
  sdph::WetGrain g;
  EXPECT_NE(sdph::make_wet_grain(1e-4, 0, 1e-9, 1.2, 998, 3, g).find("volatile fraction 1.2"),
            std::string::npos);
  EXPECT_NE(sdph::make_wet_grain(1e-4, 0, 1e-9, -0.1, 998, 3, g).find("[0,1]"), std::string::npos);
  EXPECT_NE(sdph::make_wet_grain(1e-4, 0, 0.0, 0.1, 998, 3, g).find("initial grain mass"),
            std::string::npos);
  EXPECT_NE(sdph::make_wet_grain(0.0, 0, 1e-9, 0.1, 998, 3, g).find("initial mean diameter"),
            std::string::npos);
  EXPECT_NE(sdph::make_wet_grain(1e-4, -1e-12, 1e-9, 0.1, 998, 3, g).find("variance"),
            std::string::npos);
  // 1e-9 kg of liquid in a 100 um sphere of 5.2e-13 m3: 1e-12 m3 of water does not fit.
  EXPECT_NE(sdph::make_wet_grain(1e-4, 0, 1e-9, 1.0, 998, 3, g).find("exceeds its volume"),
            std::string::npos);
  EXPECT_EQ(sdph::make_wet_grain(1e-4, 0, 1e-9, 0.0, 998, 3, g), "");    // dry grain: fine
  EXPECT_EQ(g.liquid_capacity, 0.0);
}

// The liquids file format: the shipped file parses to the water above; malformed lines, unknown
// or repeated names and invalid values give messages.
TEST(Evaporation, LiquidsFileParser)
{
  const std::string here = __FILE__;
  const std::string root = here.substr(0, here.rfind("tests/unit/"));
  std::ifstream file(root + "potentials/sdph_liquids.sdph");
  ASSERT_TRUE(file.good()) << root;
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  sdph::LiquidProperties l;
  ASSERT_EQ(sdph::parse_liquid_properties(lines, "water", l), "");
  const sdph::LiquidProperties w = water();
  EXPECT_EQ(l.name, "water");
  const double got[] = {l.molar_mass,          l.density,      l.latent_heat,
                        l.antoine_a,           l.antoine_b,    l.antoine_c,
                        l.vaporisation_temp,   l.boiling_temp, l.vapour_diffusivity,
                        l.vapour_heat_capacity};
  const double want[] = {w.molar_mass,          w.density,      w.latent_heat,
                         w.antoine_a,           w.antoine_b,    w.antoine_c,
                         w.vaporisation_temp,   w.boiling_temp, w.vapour_diffusivity,
                         w.vapour_heat_capacity};
  for (int k = 0; k < 10; ++k) EXPECT_EQ(got[k], want[k]) << k;

  const std::string good = "water 0.018015 998 2.257e6 10.196 1730.63 -39.724 273.15 373.15 "
                           "2.6e-5 1996  # comment";
  const std::string ethanol = "ethanol 0.04607 789 8.46e5 9.93 1592.9 -46.98 273.15 351.4 "
                              "1.2e-5 1420";
  auto error_of = [](const std::vector<std::string> &text, const std::string &name) {
    sdph::LiquidProperties out;
    return sdph::parse_liquid_properties(text, name, out);
  };
  EXPECT_EQ(error_of({"", "  # only a comment", good, ethanol}, "water"), "");
  EXPECT_EQ(error_of({good, ethanol}, "ethanol"), "");
  struct BadCase {
    std::vector<std::string> lines;
    std::string name, expected;
  };
  const std::string prefix = "water 0.018015 998 ";
  const std::vector<BadCase> cases = {
      {{good}, "acetone", "no liquid acetone"},
      {{good, good, ethanol}, "water", "appears twice"},
      {{prefix + "2.257e6"}, "water", "4 words"},
      {{prefix + "2.257e6 10.196 1730.63 -39.724 273.15 373.15 2.6e-5 1996 7"},
       "water",
       "12 words"},
      {{prefix + "2.257e6 10.196 1730.63 -39.724 273.15 373.15 2.6e-5x 1996"},
       "water",
       "'2.6e-5x' is not a finite number"},
      {{prefix + "nan 10.196 1730.63 -39.724 273.15 373.15 2.6e-5 1996"},
       "water",
       "'nan' is not a finite number"},
      {{prefix + "2.257e6 10.196 1730.63 -39.724 273.15 373.15 -2.6e-5 1996"},
       "water",
       "liquid water: vapour diffusivity D_v must be positive"},
      {{prefix + "2.257e6 10.196 1730.63 -39.724 373.15 273.15 2.6e-5 1996"},
       "water",
       "liquid water: boiling temperature T_bp 273.15 K must exceed"},
  };
  int checked = 0;
  for (const BadCase &entry : cases) {
    const std::string message = error_of(entry.lines, entry.name);
    EXPECT_NE(message.find(entry.expected), std::string::npos) << message;
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

// The enthalpy budget of one explicit step of an evaporating grain (n = 1), the grain's
// temperature advanced with its post-step mass (m' c_s dT = (Q + dm/dt L) dt):
//   grain m c_s (T_s - T_ref), gas -Q dt + S c_p,v (T_s - T_ref) dt, vapour latent S h_fg dt.
// With L = kirchhoff_latent_heat the total changes by round-off only (measured <= 6.5e-16 of the
// latent heat moved; tolerance 1e-14); with L = h_fg as PHYSICS.md section 7 writes it, by
// dm (c_s - c_p,v)(T_s - T_ref), here 2.6 % of the latent heat: a finding for the lead.
TEST(Evaporation, EnthalpyBudgetClosesWithKirchhoffLatentHeat)
{
  const sdph::LiquidProperties w = water();
  const double c_s = 840.0, t_ref = 298.15, dt = 1e-3, q = 2e-4;
  int checked = 0;
  for (double ts : {298.15, 348.15, 373.15}) {
    for (bool kirchhoff : {true, false}) {
      sdph::WetGrain grain;
      ASSERT_EQ(sdph::make_wet_grain(460e-6, 0.0, 1e-7, 0.1, w.density, 3, grain), "");
      const double m = sdph::wet_grain_mass(grain);
      const double enthalpy_before = m * c_s * (ts - t_ref);
      const auto step = sdph::advance_grain_liquid(grain, -1e-6, dt);
      const double m_new = sdph::wet_grain_mass(grain);
      const double latent = kirchhoff
          ? sdph::kirchhoff_latent_heat(w.latent_heat, w.vapour_heat_capacity, c_s, ts, t_ref)
          : w.latent_heat;
      const double dT = sdph::grain_temperature_rate(m_new, c_s, q, step.applied_rate, latent) * dt;
      const double grain_change = m_new * c_s * (ts + dT - t_ref) - enthalpy_before;
      const double vapour_release = sdph::particle_vapour_release(1.0, step.applied_rate);
      const double gas_change =
          (-q + sdph::vapour_enthalpy_flux(vapour_release, w.vapour_heat_capacity, ts, t_ref)) * dt;
      const double latent_stored = step.vapour_mass * w.latent_heat;
      const double total = grain_change + gas_change + latent_stored;
      const double expected_residual =
          kirchhoff ? 0.0 : step.liquid_change * (c_s - w.vapour_heat_capacity) * (ts - t_ref);
      EXPECT_NEAR(total, expected_residual, 1e-14 * latent_stored) << ts << " K " << kirchhoff;
      if (!kirchhoff && ts == 348.15) {
        EXPECT_NEAR(std::fabs(total) / latent_stored, 0.0256, 1e-3);    // 57.8 / 2257 kJ/kg
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
  EXPECT_EQ(sdph::kirchhoff_latent_heat(2.257e6, 1996.0, 840.0, 300.0, 300.0), 2.257e6);
}

// The per-atom route (rmass, ngrain, m_0, f_v0, the type's core density) rebuilds the grain of
// make_wet_grain at the start, and after a step the particle mass n m carries the liquid left;
// the grain's density goes from rho_wet to rho_core as it dries.
TEST(Evaporation, WetGrainFromTheParticleState)
{
  const sdph::LiquidProperties w = water();
  const double d0 = 460e-6, dvar0 = 4e-10, f = 0.1, rho_core = 1435.0, n = 220.0;
  int checked = 0;
  for (int dim : {3, 2}) {
    const double rho_wet = sdph::wet_grain_density(rho_core, w.density, f);
    const double m0 = rho_wet * sdph::mean_grain_volume(d0, dvar0, dim);
    sdph::WetGrain made;
    ASSERT_EQ(sdph::make_wet_grain(d0, dvar0, m0, f, w.density, dim, made), "");
    sdph::WetGrain rebuilt = sdph::wet_grain_of_particle(n * m0, n, m0, f, rho_core);
    EXPECT_NEAR(rebuilt.core_volume / made.core_volume, 1.0, 1e-14);
    EXPECT_NEAR(rebuilt.liquid_mass / made.liquid_mass, 1.0, 1e-12);
    EXPECT_EQ(rebuilt.liquid_capacity, made.liquid_capacity);
    EXPECT_NEAR(sdph::wet_grain_current_density(rebuilt, w.density) / rho_wet, 1.0, 1e-13);
    sdph::advance_grain_liquid(made, -0.4 * made.liquid_mass, 1.0);
    rebuilt = sdph::wet_grain_of_particle(n * sdph::wet_grain_mass(made), n, m0, f, rho_core);
    EXPECT_NEAR(rebuilt.liquid_mass / made.liquid_mass, 1.0, 1e-11);
    sdph::advance_grain_liquid(made, -2.0 * made.liquid_mass, 1.0);    // dried to the core
    rebuilt = sdph::wet_grain_of_particle(n * sdph::wet_grain_mass(made), n, m0, f, rho_core);
    EXPECT_EQ(rebuilt.liquid_mass, 0.0);
    EXPECT_NEAR(sdph::wet_grain_current_density(rebuilt, w.density) / rho_core, 1.0, 1e-14);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  // A pure-liquid grain has no core: its density is rho_l throughout.
  const sdph::WetGrain drop = sdph::wet_grain_of_particle(3e-9, 3.0, 1e-9, 1.0, 1435.0);
  EXPECT_EQ(drop.core_volume, 0.0);
  EXPECT_NEAR(sdph::wet_grain_current_density(drop, w.density), w.density, 1e-12);
}

namespace {

// A particle of 50 wet grains (dmean 1 mm, 10 % spread, 20 % water on a 2500 kg/m3 core) and
// the gas at it: dry air at 400 K, 1 m/s slip.
sdph::WetParticle wet_particle(double temp, int dimension)
{
  sdph::WetParticle p;
  p.grains = 50.0;
  p.volatile_fraction0 = 0.2;
  p.core_density = 2500.0;
  p.dmean = 1e-3;
  p.dvar = 1e-8;
  p.temp = temp;
  p.heat_capacity = 840.0;
  const double volume = sdph::mean_grain_volume(p.dmean, p.dvar, dimension);
  p.grain_mass0 = sdph::wet_grain_density(2500.0, 998.0, 0.2) * volume;
  p.mass = p.grains * p.grain_mass0;
  return p;
}

sdph::GasAtParticle dry_air(double temp)
{
  sdph::GasAtParticle g;
  g.temp = temp;
  g.vapour_mass_fraction = 0.0;
  g.density = 1.0;
  g.viscosity = 2.3e-5;
  g.slip = 1.0;
  g.absolute_pressure = 101325.0;
  g.heat_capacity = 1010.0;
  return g;
}

}    // namespace

// One particle step in each regime: the enthalpy identity m c_s T = m' c_s T' + v c_p,g T +
// v h_fg,0 holds to round-off (measured 1e-16 relative; tolerance 1e-14), diffusion gives
// v = -n dm/dt dt of the Ranz-Marshall rate with the Sauter diameter, boiling brings the
// particle back to T_bp exactly, and the size follows the grain volume with sqrt(dvar)/dmean
// kept.
TEST(Evaporation, ParticleStepClosesTheEnthalpyBudget)
{
  const sdph::LiquidProperties w = water();
  for (int dim : {2, 3}) {
    for (double temp : {250.0, 330.0, 373.16, 380.0}) {
      const sdph::WetParticle p = wet_particle(temp, dim);
      const sdph::GasAtParticle g = dry_air(400.0);
      const double dt = 1e-3;
      const sdph::ParticleEvaporationStep s = sdph::evaporate_particle(w, p, g, dim, dt);
      const double before = p.mass * p.heat_capacity * p.temp;
      const double after =
          s.mass * p.heat_capacity * s.temp + s.vapour_enthalpy + s.latent_heat_held;
      EXPECT_NEAR(after, before, 1e-14 * before) << dim << "-D at " << temp << " K";
      EXPECT_NEAR(s.vapour_mass, p.mass - s.mass, 1e-15 * p.mass);
      EXPECT_NEAR(s.latent_heat_held, s.vapour_mass * (2.257e6 - (1010.0 - 840.0) * 373.15),
                  1e-9 * std::fabs(s.latent_heat_held) + 1e-30);
      if (temp < 273.15) {
        EXPECT_EQ(s.regime, sdph::EvaporationRegime::inactive);
        EXPECT_EQ(s.vapour_mass, 0.0);
        continue;
      }
      EXPECT_GT(s.vapour_mass, 0.0);
      EXPECT_NEAR(std::sqrt(s.dvar) / s.dmean, 0.1, 1e-13);
      const sdph::WetGrain left =
          sdph::wet_grain_of_particle(s.mass, p.grains, p.grain_mass0, 0.2, 2500.0);
      EXPECT_NEAR(sdph::mean_grain_volume(s.dmean, s.dvar, dim),
                  sdph::wet_grain_volume(left, 998.0), 1e-12 * sdph::wet_grain_volume(left, 998.0));
      if (temp >= 373.15) {
        EXPECT_EQ(s.regime, sdph::EvaporationRegime::boiling);
        EXPECT_NEAR(s.temp, 373.15, 1e-10);
        continue;
      }
      EXPECT_EQ(s.regime, sdph::EvaporationRegime::diffusion);
      const double d32 = sdph::sauter_diameter(p.dmean, p.dvar, dim);
      const double re = 1.0 * d32 * 1.0 / 2.3e-5;
      const double kc = sdph::mass_transfer_coefficient(
          sdph::ranz_marshall_sherwood(re, sdph::schmidt_number(2.3e-5, 1.0, w.vapour_diffusivity)),
          w.vapour_diffusivity, d32);
      const double rate = kc * sdph::mean_grain_exchange_area(p.dmean, p.dvar, dim) * w.molar_mass *
          sdph::surface_vapour_concentration(w, temp);
      EXPECT_NEAR(s.vapour_mass, p.grains * rate * dt, 1e-12 * s.vapour_mass) << dim << " " << temp;
      EXPECT_LT(s.temp, temp);
    }
  }
}

// Boiling of a particle far above T_bp with little liquid: it dries to its core exactly and
// keeps the rest of the heat (T stays above T_bp); a dry particle does nothing.
TEST(Evaporation, BoilingParticleDriesToItsCoreAndStops)
{
  const sdph::LiquidProperties w = water();
  // 2000 K: c_s (T - T_bp) = 1.37e6 J/kg, more than the 20 % liquid can take
  sdph::WetParticle p = wet_particle(2000.0, 3);
  const sdph::GasAtParticle g = dry_air(2000.0);
  const sdph::ParticleEvaporationStep s = sdph::evaporate_particle(w, p, g, 3, 1e-3);
  EXPECT_EQ(s.regime, sdph::EvaporationRegime::boiling);
  EXPECT_NEAR(s.mass, p.grains * 0.8 * p.grain_mass0, 1e-15 * p.mass);
  EXPECT_NEAR(s.vapour_mass, p.grains * 0.2 * p.grain_mass0, 1e-15 * p.mass);
  EXPECT_GT(s.temp, 373.15);
  // the core: V_core = 0.8 m_0 / 2500
  EXPECT_NEAR(sdph::mean_grain_volume(s.dmean, s.dvar, 3), 0.8 * p.grain_mass0 / 2500.0,
              1e-12 * p.grain_mass0 / 2500.0);
  p.mass = s.mass;
  p.temp = s.temp;
  p.dmean = s.dmean;
  p.dvar = s.dvar;
  const sdph::ParticleEvaporationStep again = sdph::evaporate_particle(w, p, g, 3, 1e-3);
  EXPECT_EQ(again.regime, sdph::EvaporationRegime::dry);
  EXPECT_EQ(again.vapour_mass, 0.0);
  EXPECT_EQ(again.temp, p.temp);
  EXPECT_EQ(sdph::boiling_vapour_mass(1.0, 840.0, 370.0, 373.15, 2.257e6), 0.0);
  // 1 kg at 1 K above T_bp: v = 840 / (2.257e6 + 840)
  EXPECT_NEAR(sdph::boiling_vapour_mass(1.0, 840.0, 374.15, 373.15, 2.257e6),
              840.0 / (2.257e6 + 840.0), 1e-18);
  EXPECT_NEAR(sdph::particle_grain_density(2.0, 4.0, 1e-3, 0.0, 3), 0.5 / (M_PI / 6 * 1e-9), 1e-6);
}

// The wet state check: the particle set_sdph mass/wet makes passes; each inconsistency is named.
TEST(Evaporation, WetParticleCheckNamesTheInconsistency)
{
  for (int dim : {2, 3}) {
    const sdph::WetParticle good = wet_particle(300.0, dim);
    EXPECT_EQ(sdph::check_wet_particle(good, 998.0, dim), "");
    auto problem = [&](auto change) {
      sdph::WetParticle p = good;
      change(p);
      return sdph::check_wet_particle(p, 998.0, dim);
    };
    EXPECT_NE(problem([](auto &p) {
                p.volatile_fraction0 = 1.2;
              }).find("must be in [0,1]"),
              std::string::npos);
    EXPECT_NE(problem([](auto &p) {
                p.grain_mass0 = 0.0;
              }).find("needs mgrain0 > 0"),
              std::string::npos);
    EXPECT_NE(problem([](auto &p) {
                p.mass *= 1.01;
              }).find("outside [core, mgrain0]"),
              std::string::npos);
    EXPECT_NE(problem([](auto &p) {
                p.mass *= 0.5;
              }).find("outside [core, mgrain0]"),
              std::string::npos);
    EXPECT_NE(problem([](auto &p) {
                p.dmean *= 1.001;
              }).find("is not that of its core"),
              std::string::npos);
    EXPECT_NE(problem([](auto &p) {
                p.core_density = 3000.0;
              }).find("set_sdph mass/wet"),
              std::string::npos);
  }
}
