// Evaporation of the volatile liquid of wet grains (PHYSICS.md section 7: paper eqs. 3-9 as
// corrected there; Ranz & Marshall 1952); LAMMPS-free.
//
// A grain is a dry core plus a volatile liquid.  Everything here is per grain (the group's
// mean grain; a particle stands for n grains, n constant): the style class multiplies the
// mass rate by n, deposits the vapour on the grid and updates the particle (design note in
// the report of issue 17, part 1).
//
// Conventions (those of sdph_grains.h): 3-D grains are spheres; a 2-D run is a slice of unit
// depth, grains are discs there, so masses, volumes, areas and rates of a 2-D run are per
// metre of depth.  SI units throughout, temperatures in K.
#pragma once

#include <string>
#include <vector>

namespace sdph {

constexpr double kUniversalGasConstant = 8.314462618;    // R [J/mol/K]
constexpr double kMolarMassDryAir = 0.0289647;           // M_air [kg/mol]

// Properties of one volatile liquid (one line of potentials/sdph_liquids.sdph).
struct LiquidProperties {
  std::string name;
  double molar_mass = 0.0;              // M_v [kg/mol]
  double density = 0.0;                 // rho_l [kg/m3]
  double latent_heat = 0.0;             // h_fg [J/kg]
  double antoine_a = 0.0;               // log10(p_sat/Pa) = A - B / (C + T/K)
  double antoine_b = 0.0;               // [K]
  double antoine_c = 0.0;               // [K]
  double vaporisation_temp = 0.0;       // T_vap [K]: no mass transfer below
  double boiling_temp = 0.0;            // T_bp [K]: the grain boils at and above
  double vapour_diffusivity = 0.0;      // D_v of the vapour in the gas [m2/s]
  double vapour_heat_capacity = 0.0;    // c_p,v [J/kg/K]
};

// "" when the properties are usable, else what is wrong (for error->all of the style class,
// which prefixes command and keyword): a value not finite, M_v, rho_l, h_fg, B, D_v or c_p,v
// not positive, T_vap not positive, T_bp <= T_vap, or the Antoine pole -C at or above T_vap
// (p_sat would not be a rising function of T over the active range).
std::string validate_liquid_properties(const LiquidProperties &liquid);

// The liquid `name` from the lines of a liquids file (potentials/sdph_liquids.sdph; the file
// I/O is the caller's).  A line is
//   name  M_v[kg/mol] rho_l[kg/m3] h_fg[J/kg] A B[K] C[K] T_vap[K] T_bp[K] D_v[m2/s] c_pv[J/kg/K]
// '#' starts a comment, blank lines are skipped.  Returns "" and sets `liquid`, or the error:
// a malformed line (word count, a word that is not a number), the name absent or twice, or the
// validation error of the liquid found.
std::string parse_liquid_properties(const std::vector<std::string> &lines, const std::string &name,
                                    LiquidProperties &liquid);

// Antoine saturation pressure [Pa]: log10(p_sat/Pa) = A - B / (C + T/K).
double antoine_saturation_pressure(double a, double b, double c, double temp);
double saturation_pressure(const LiquidProperties &liquid, double temp);

// Vapour concentrations [mol/m3] (eq. 6): at the grain's surface C_s = p_sat(T_s) / (R T_s);
// in the gas C_g = X_v p_abs / (R T_g).
double surface_vapour_concentration(const LiquidProperties &liquid, double surface_temp);
double gas_vapour_concentration(double mole_fraction, double absolute_pressure, double gas_temp);

// Mole fraction of the vapour from its mass fraction Y in a vapour-air mixture,
// X_v = (Y/M_v) / (Y/M_v + (1-Y)/M_air), and the mixture molar mass 1/(Y/M_v + (1-Y)/M_air).
double vapour_mole_fraction(double mass_fraction, double vapour_molar_mass,
                            double air_molar_mass = kMolarMassDryAir);
double mixture_molar_mass(double mass_fraction, double vapour_molar_mass,
                          double air_molar_mass = kMolarMassDryAir);

// Schmidt number Sc = mu_g / (rho_g D_v).
double schmidt_number(double mu_gas, double rho_gas, double diffusivity);
// Ranz-Marshall Sherwood number Sh = 2 + 0.6 Re^(1/2) Sc^(1/3) (eq. 7), Re = rho_g d |v_g - v_s|
// / mu_g of the grain.
double ranz_marshall_sherwood(double reynolds, double schmidt);
// Mass-transfer coefficient k_c = Sh D_v / d [m/s].
double mass_transfer_coefficient(double sherwood, double diffusivity, double diameter);

// Exchange area of one grain of diameter d: pi d^2 (3-D sphere), pi d (2-D disc of unit depth).
double grain_exchange_area(double diameter, int dimension);
// Mean exchange area of a grain of a normal diameter distribution (mean dmean, variance dvar):
// pi (dmean^2 + dvar) (3-D), pi dmean (2-D); the grain's area when dvar = 0.
double mean_grain_exchange_area(double dmean, double dvar, int dimension);

// The liquid state of one grain: dry core plus liquid.  The liquid never leaves [0, capacity]:
// capacity is the initial liquid f_v0 m_0 (the pores and film it came from).
struct WetGrain {
  double core_mass = 0.0;          // (1 - f_v0) m_0 [kg]
  double core_volume = 0.0;        // V_core [m3]
  double liquid_mass = 0.0;        // m_liq [kg]
  double liquid_capacity = 0.0;    // f_v0 m_0 [kg]
};

// The wet grain of initial mean diameter dmean0, variance dvar0, mass m_0 and volatile mass
// fraction f_v0: m_liq = capacity = f_v0 m_0, V_core = V_g(dmean0, dvar0) - m_liq / rho_l.
// Returns "" or the error: f_v0 outside [0, 1], m_0 or dmean0 not positive, dvar0 negative,
// or a liquid volume larger than the grain (a negative core volume beyond round-off; a pure
// liquid grain, f_v0 = 1 and m_0 = rho_l V_g, gets V_core = 0).
std::string make_wet_grain(double dmean0, double dvar0, double grain_mass0,
                           double volatile_fraction0, double liquid_density, int dimension,
                           WetGrain &grain);

// The wet grain of a particle from its per-atom state: particle mass m_p (rmass), grains n,
// initial grain mass m_0 and volatile fraction f_v0, core density rho_core (the type's rho_s):
// core (1 - f_v0) m_0 of volume core/rho_core, capacity f_v0 m_0, liquid m_p/n - core held in
// [0, capacity], snapped to 0 or to the capacity within 1e-12 m_0 (round-off of
// m_p = n m).  rmass stays the one record of the liquid left.
WetGrain wet_grain_of_particle(double particle_mass, double grains_per_particle, double grain_mass0,
                               double volatile_fraction0, double core_density);
// Mean density of the grain now, m / V_g (what alpha_s = rho / rho_grain needs while it dries).
double wet_grain_current_density(const WetGrain &grain, double liquid_density);

// Mean density of a grain with core density rho_core and volatile mass fraction f_v0:
// 1 / ((1 - f_v0)/rho_core + f_v0/rho_l).  m_0 = this times V_g(dmean0, dvar0).
double wet_grain_density(double core_density, double liquid_density, double volatile_fraction);

// Grain volume V_g = V_core + m_liq / rho_l and mass m = core + liquid.
double wet_grain_volume(const WetGrain &grain, double liquid_density);
inline double wet_grain_mass(const WetGrain &grain)
{
  return grain.core_mass + grain.liquid_mass;
}

// Mean diameter and variance of the grains of mean volume V_g (sdph_grains.h conventions) with
// sqrt(dvar)/dmean = sqrt(relative_variance) held (the shrinking grain):
//   3-D: V_g = pi/6 dmean^3 (1 + 3 r),  2-D: V_g = pi/4 dmean^2 (1 + r),  dvar = r dmean^2.
struct GrainSize {
  double dmean = 0.0;
  double dvar = 0.0;
};
GrainSize grain_size_from_volume(double volume, double relative_variance, int dimension);

enum class EvaporationRegime {
  inactive,     // T_s < T_vap: no mass transfer
  diffusion,    // T_vap <= T_s < T_bp: dm/dt = -k_c A_g M_w (C_s - C_g), either sign
  boiling,      // T_s >= T_bp with heat arriving: dm/dt = -Q / h_fg, T_s held
  dry,          // evaporation asked of a grain without liquid: rate 0
  saturated     // condensation asked of a grain at capacity: rate 0, clipped
};

struct EvaporationRate {
  double mass_rate = 0.0;    // dm/dt of one grain [kg/s]: < 0 evaporation, > 0 condensation
  EvaporationRegime regime = EvaporationRegime::inactive;
  bool clipped = false;             // condensation refused (regime saturated): count it
  bool temperature_held = false;    // boiling: hold T_s (dT_s/dt = 0)
};

// Mass rate of one grain (eqs. 4-5 and the regimes of PHYSICS.md section 7): surface
// temperature T_s, mass-transfer coefficient k_c, exchange area A_g, vapour concentration of
// the gas C_g [mol/m3], and the heat reaching the grain Q [W] (convection; used when boiling).
// At T_s >= T_bp with Q > 0 the grain boils; with Q <= 0 it is cooling and the diffusion law
// applies.
EvaporationRate grain_evaporation_rate(const LiquidProperties &liquid, const WetGrain &grain,
                                       double surface_temp, double mass_transfer_coeff,
                                       double exchange_area, double gas_concentration,
                                       double heat_to_grain);

// One time step of the grain's liquid: m_liq += mass_rate dt, held in [0, capacity] (the grain
// never loses more than its liquid, never holds more than its capacity; at the end the liquid
// is exactly 0 and the grain exactly its core).
struct EvaporationStep {
  double liquid_change = 0.0;    // m_liq(new) - m_liq(old) [kg]
  double vapour_mass = 0.0;      // vapour released to the gas, -liquid_change [kg]
  double applied_rate = 0.0;     // liquid_change / dt: the rate to use in the energy terms
  bool limited = false;          // the step was cut at 0 or at the capacity
};
EvaporationStep advance_grain_liquid(WetGrain &grain, double mass_rate, double dt);

// Vapour released by a particle of n grains, S_p = -n dm/dt [kg/s] (deposited on the grid it
// is the S of eq. 10 and of the gas continuity).
double particle_vapour_release(double grains_per_particle, double grain_mass_rate);

// Grain temperature rate with the latent heat (corrected eq. 9):
// m c_s dT_s/dt = Q_conv + (dm/dt) h_fg.
double grain_temperature_rate(double grain_mass, double heat_capacity, double heat_to_grain,
                              double mass_rate, double latent_heat);

// Enthalpy the vapour brings to the gas [W]: S c_p,v (T_s - T_ref) (vapour enters at T_s).
double vapour_enthalpy_flux(double vapour_release, double vapour_heat_capacity, double surface_temp,
                            double reference_temp);

// Latent heat at T_s for a budget that closes exactly (Kirchhoff's law with the grain's c_s for
// the liquid's heat capacity): h_fg + (c_p,v - c_s)(T_s - T_ref), h_fg read as the value at
// T_ref.  Why: with the grain's enthalpy m c_s (T_s - T_ref), vapour entering the gas with
// c_p,v (T_s - T_ref) and the latent heat stored as (vapour mass) h_fg, the terms of PHYSICS.md
// section 7 as written leave (dm/dt)(c_s - c_p,v)(T_s - T_ref) per grain unbalanced (2.6 % of
// h_fg for water on a 840 J/kg/K core 50 K from T_ref); with this latent heat in
// grain_temperature_rate the total is conserved to round-off (tests/unit/test_evaporation.cpp).
// It equals h_fg at T_s = T_ref; the style class chooses (design note of issue 17).
double kirchhoff_latent_heat(double latent_heat_at_reference, double vapour_heat_capacity,
                             double grain_heat_capacity, double surface_temp,
                             double reference_temp);

// The d^2-law of an isolated grain of pure liquid (f_v0 = 1) at fixed T_s in still dry gas
// (Sh = 2):  d^2 = d_0^2 - 8 D_v M_w p_sat(T_s) t / (rho_l R T_s).  The same law holds for the
// 2-D disc of unit depth with Sh = 2 (dm/dt = -2 pi D_v M_w C_s is constant there, m = rho_l pi
// d^2 / 4), so `dimension` is not an argument.  Clipped at 0 (the grain is gone).
double d2_law_diameter_squared(const LiquidProperties &liquid, double d0, double surface_temp,
                               double time);

// Mean density of the grains of a particle now, m_p / (n V_g(dmean, dvar)): the rho_s of a wet
// group in alpha_s = rho / rho_s (pair sdph/ktgf) and in its solids volume (fix fvm/gas), since
// the grain's density changes as its liquid goes (dmean and dvar follow the grain volume).
double particle_grain_density(double particle_mass, double grains_per_particle, double dmean,
                              double dvar, int dimension);

// Boiling (PHYSICS.md section 7): a wet particle of mass m, heat capacity c_s and temperature
// T > T_bp releases the vapour v that brings it back to T_bp with the latent heat L (the heat
// that raised it above T_bp goes into the latent heat): (m - v) c_s (T - T_bp) = v L, i.e.
// v = m c_s (T - T_bp) / (L + c_s (T - T_bp)); 0 at or below T_bp.
double boiling_vapour_mass(double particle_mass, double heat_capacity, double temp,
                           double boiling_temp, double latent_heat);

// The wet state of one particle (atom_style sdph: rmass, ngrain, mgrain0, fvol0, dmean, dvar,
// temp; core density = the type's rho_s, c_s the type's heat capacity).
struct WetParticle {
  double mass = 0.0, grains = 0.0, grain_mass0 = 0.0, volatile_fraction0 = 0.0;
  double core_density = 0.0, dmean = 0.0, dvar = 0.0, temp = 0.0, heat_capacity = 0.0;
};
// The gas at the particle (interpolated from the grid) for its mass transfer.
struct GasAtParticle {
  double temp = 0.0;                        // T_g [K]
  double vapour_mass_fraction = 0.0;        // Y
  double density = 0.0, viscosity = 0.0;    // rho_g, mu_g
  double slip = 0.0;                        // |v_g - v_s| [m/s]
  double absolute_pressure = 0.0;           // p_abs [Pa]
  double heat_capacity = 0.0;               // c_p,g: the vapour's in the gas energy equation
  double air_molar_mass = kMolarMassDryAir;
};
// "" when the wet state of a particle is usable, else what is wrong (the caller names the atom):
// f_v0 outside [0, 1], m_0 not positive, a particle mass per grain outside [core, m_0] (beyond
// 1e-9 m_0), or a grain volume V_g(dmean, dvar) that is not the core's (1 - f_v0) m_0 / rho_core
// plus the liquid's m_liq / rho_l within 1e-6 (the state set_sdph mass/wet makes).
std::string check_wet_particle(const WetParticle &p, double liquid_density, int dimension);

// One particle time step of evaporation (PHYSICS.md section 7 with its energy balance made
// exact, doc/fix_fvm_gas_energy.rst "Evaporation"): below T_vap nothing; T_vap <= T < T_bp
// Ranz-Marshall diffusion (Sh of the grain's Reynolds number rho_g d32 slip / mu_g, k_c = Sh
// D_v / d32, the mean exchange area of the distribution, C_g of Y, p_abs and T_g), the
// liquid held in [0, capacity]; T >= T_bp boiling (boiling_vapour_mass).  The vapour v leaves
// at T with the grain's sensible enthalpy c_s T and takes the latent heat
//   L(T) = kirchhoff_latent_heat(h_fg, c_p,g, c_s, T, T_bp)   (h_fg of the file is at T_bp),
// so m' c_s T' = m c_s T - v (c_s T + L); the gas receives v c_p,g T, and h_fg,0 v (the latent
// heat at 0 K, the reference of every enthalpy here) is held by the vapour:
//   m c_s T = m' c_s T' + vapour_enthalpy + latent_heat_held   (exactly, per step).
// The grain then has V_g = V_core + m_liq / rho_l with sqrt(dvar)/dmean kept.  A grain without
// core (f_v0 = 1) that loses all its liquid returns mass 0 (temp unchanged): the caller stops.
struct ParticleEvaporationStep {
  double vapour_mass = 0.0;         // v [kg] released over the step (< 0: condensed)
  double mass = 0.0, temp = 0.0;    // the particle after the step
  double dmean = 0.0, dvar = 0.0;
  double vapour_enthalpy = 0.0;     // v c_p,g T [J] to the gas
  double latent_heat_held = 0.0;    // v h_fg,0 [J]
  EvaporationRegime regime = EvaporationRegime::inactive;
  bool clipped = false;    // condensation refused (grain at capacity)
};
ParticleEvaporationStep evaporate_particle(const LiquidProperties &liquid, const WetParticle &p,
                                           const GasAtParticle &gas, int dimension, double dt);

// Wet-bulb temperature of a wet grain: the root of the steady balance
//   h (T_g - T_wb) = k_c M_w (C_s(T_wb) - C_g) h_fg
// with heat-transfer coefficient h [W/m2/K] and k_c [m/s] per unit exchange area, found by
// bisection on (-C + 1 K, T_g) to round-off (-C is Antoine's pole, p_sat -> 0 there; the root
// may lie below T_vap, where the rate law itself would be inactive: the caller compares).  `error` is "" or why no root exists
// (the gas is saturated, C_s(T_g) <= C_g; non-positive coefficients).
struct WetBulb {
  double temperature = 0.0;
  std::string error;
  int iterations = 0;
};
WetBulb wet_bulb_temperature(const LiquidProperties &liquid, double heat_transfer_coeff,
                             double mass_transfer_coeff, double gas_temp, double gas_concentration);

}    // namespace sdph
