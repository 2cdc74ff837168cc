#include "sdph_evaporation.h"

#include "sdph_grains.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sdph {

namespace {

  // "" when value > 0 (and finite), else "<what> must be positive (got <value>)".
  std::string require_positive(double value, const char *what)
  {
    if (std::isfinite(value) && value > 0.0) return "";
    std::ostringstream text;
    text << what << " must be positive (got " << value << ")";
    return text.str();
  }

  // The words of a line with its '#' comment cut.
  std::vector<std::string> words_of(const std::string &line)
  {
    std::istringstream stream(line.substr(0, line.find('#')));
    std::vector<std::string> words;
    for (std::string word; stream >> word;) words.push_back(word);
    return words;
  }

  // The whole word as a finite number, or false.
  bool parse_number(const std::string &word, double &value)
  {
    char *end = nullptr;
    errno = 0;
    value = std::strtod(word.c_str(), &end);
    return end != word.c_str() && *end == '\0' && errno == 0 && std::isfinite(value);
  }

  constexpr int kLiquidLineWords = 11;
  const char *const kLiquidLineFormat = "name M_v rho_l h_fg A B C T_vap T_bp D_v c_pv (11 words)";

}    // namespace

std::string validate_liquid_properties(const LiquidProperties &l)
{
  const std::pair<double, const char *> positive[] = {
      {l.molar_mass, "molar mass M_v"},
      {l.density, "liquid density rho_l"},
      {l.latent_heat, "latent heat h_fg"},
      {l.antoine_b, "Antoine B"},
      {l.vaporisation_temp, "vaporisation temperature T_vap"},
      {l.boiling_temp, "boiling temperature T_bp"},
      {l.vapour_diffusivity, "vapour diffusivity D_v"},
      {l.vapour_heat_capacity, "vapour heat capacity c_p,v"}};
  for (const auto &entry : positive) {
    const std::string problem = require_positive(entry.first, entry.second);
    if (!problem.empty()) return problem;
  }
  std::ostringstream text;
  if (!std::isfinite(l.antoine_a) || !std::isfinite(l.antoine_c)) {
    text << "Antoine A and C must be finite (got " << l.antoine_a << ", " << l.antoine_c << ")";
    return text.str();
  }
  if (!(l.boiling_temp > l.vaporisation_temp)) {
    text << "boiling temperature T_bp " << l.boiling_temp
         << " K must exceed the vaporisation temperature T_vap " << l.vaporisation_temp << " K";
    return text.str();
  }
  if (!(l.antoine_c + l.vaporisation_temp > 0.0)) {
    text << "Antoine C " << l.antoine_c << " K puts the pole -C at or above T_vap "
         << l.vaporisation_temp << " K (p_sat must rise with T over the active range)";
    return text.str();
  }
  return "";
}

std::string parse_liquid_properties(const std::vector<std::string> &lines, const std::string &name,
                                    LiquidProperties &liquid)
{
  bool found = false;
  LiquidProperties result;
  for (const std::string &line : lines) {
    const std::vector<std::string> words = words_of(line);
    if (words.empty()) continue;
    if (words.size() != kLiquidLineWords)
      return "bad line '" + line + "' in liquids file: " + std::to_string(words.size()) +
          " words, a line is " + kLiquidLineFormat;
    double v[kLiquidLineWords - 1];
    for (int k = 1; k < kLiquidLineWords; ++k)
      if (!parse_number(words[k], v[k - 1]))
        return "bad line '" + line + "' in liquids file: '" + words[k] +
            "' is not a finite number (a line is " + kLiquidLineFormat + ")";
    if (words[0] != name) continue;
    if (found) return "liquid " + name + " appears twice in liquids file";
    found = true;
    result = {name, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]};
  }
  if (!found) return "no liquid " + name + " in liquids file";
  const std::string problem = validate_liquid_properties(result);
  if (!problem.empty()) return "liquid " + name + ": " + problem;
  liquid = result;
  return "";
}

double antoine_saturation_pressure(double a, double b, double c, double temp)
{
  return std::pow(10.0, a - b / (c + temp));
}

double saturation_pressure(const LiquidProperties &liquid, double temp)
{
  return antoine_saturation_pressure(liquid.antoine_a, liquid.antoine_b, liquid.antoine_c, temp);
}

double surface_vapour_concentration(const LiquidProperties &liquid, double surface_temp)
{
  return saturation_pressure(liquid, surface_temp) / (kUniversalGasConstant * surface_temp);
}

double gas_vapour_concentration(double mole_fraction, double absolute_pressure, double gas_temp)
{
  return mole_fraction * absolute_pressure / (kUniversalGasConstant * gas_temp);
}

double vapour_mole_fraction(double mass_fraction, double vapour_molar_mass, double air_molar_mass)
{
  const double vapour_moles = mass_fraction / vapour_molar_mass;
  return vapour_moles / (vapour_moles + (1.0 - mass_fraction) / air_molar_mass);
}

double mixture_molar_mass(double mass_fraction, double vapour_molar_mass, double air_molar_mass)
{
  return 1.0 / (mass_fraction / vapour_molar_mass + (1.0 - mass_fraction) / air_molar_mass);
}

double schmidt_number(double mu_gas, double rho_gas, double diffusivity)
{
  return mu_gas / (rho_gas * diffusivity);
}

double ranz_marshall_sherwood(double reynolds, double schmidt)
{
  return 2.0 + 0.6 * std::sqrt(reynolds) * std::cbrt(schmidt);
}

double mass_transfer_coefficient(double sherwood, double diffusivity, double diameter)
{
  return sherwood * diffusivity / diameter;
}

double grain_exchange_area(double diameter, int dimension)
{
  return dimension == 2 ? M_PI * diameter : M_PI * diameter * diameter;
}

double mean_grain_exchange_area(double dmean, double dvar, int dimension)
{
  return dimension == 2 ? M_PI * dmean : M_PI * (dmean * dmean + dvar);
}

std::string make_wet_grain(double dmean0, double dvar0, double grain_mass0,
                           double volatile_fraction0, double liquid_density, int dimension,
                           WetGrain &grain)
{
  std::ostringstream text;
  if (!(volatile_fraction0 >= 0.0 && volatile_fraction0 <= 1.0)) {
    text << "volatile fraction " << volatile_fraction0 << " must be in [0,1]";
    return text.str();
  }
  for (const std::string &problem : {require_positive(grain_mass0, "initial grain mass"),
                                     require_positive(dmean0, "initial mean diameter"),
                                     require_positive(liquid_density, "liquid density rho_l")})
    if (!problem.empty()) return problem;
  if (!(dvar0 >= 0.0) || !std::isfinite(dvar0)) {
    text << "initial diameter variance " << dvar0 << " must be >= 0";
    return text.str();
  }
  const double volume0 = mean_grain_volume(dmean0, dvar0, dimension);
  const double liquid = volatile_fraction0 * grain_mass0;
  double core_volume = volume0 - liquid / liquid_density;
  // A pure-liquid grain (m_0 = rho_l V_g) leaves a core volume of round-off: that is zero.
  if (std::fabs(core_volume) <= 1e-12 * volume0) core_volume = 0.0;
  if (core_volume < 0.0) {
    text << "the liquid of the grain (f_v0 m_0 / rho_l = " << liquid / liquid_density
         << ") exceeds its volume " << volume0;
    return text.str();
  }
  grain = {grain_mass0 - liquid, core_volume, liquid, liquid};
  return "";
}

WetGrain wet_grain_of_particle(double particle_mass, double grains_per_particle, double grain_mass0,
                               double volatile_fraction0, double core_density)
{
  WetGrain grain;
  grain.core_mass = (1.0 - volatile_fraction0) * grain_mass0;
  grain.core_volume = grain.core_mass > 0.0 ? grain.core_mass / core_density : 0.0;
  grain.liquid_capacity = volatile_fraction0 * grain_mass0;
  double liquid = particle_mass / grains_per_particle - grain.core_mass;
  // n (core + 0) / n - core is not 0 in floating point: a residue below 1e-12 m_0 is round-off
  // of rmass, so the dried grain is exactly its core (and the full one at its capacity).
  const double round_off = 1e-12 * grain_mass0;
  if (liquid < round_off) liquid = 0.0;
  if (liquid > grain.liquid_capacity - round_off) liquid = grain.liquid_capacity;
  grain.liquid_mass = liquid;
  return grain;
}

double wet_grain_current_density(const WetGrain &grain, double liquid_density)
{
  return wet_grain_mass(grain) / wet_grain_volume(grain, liquid_density);
}

double wet_grain_density(double core_density, double liquid_density, double volatile_fraction)
{
  return 1.0 / ((1.0 - volatile_fraction) / core_density + volatile_fraction / liquid_density);
}

double wet_grain_volume(const WetGrain &grain, double liquid_density)
{
  return grain.core_volume + grain.liquid_mass / liquid_density;
}

GrainSize grain_size_from_volume(double volume, double relative_variance, int dimension)
{
  double dmean;
  if (dimension == 2)
    dmean = std::sqrt(4.0 * volume / (M_PI * (1.0 + relative_variance)));
  else
    dmean = std::cbrt(6.0 * volume / (M_PI * (1.0 + 3.0 * relative_variance)));
  return {dmean, relative_variance * dmean * dmean};
}

EvaporationRate grain_evaporation_rate(const LiquidProperties &liquid, const WetGrain &grain,
                                       double surface_temp, double mass_transfer_coeff,
                                       double exchange_area, double gas_concentration,
                                       double heat_to_grain)
{
  EvaporationRate rate;
  if (surface_temp < liquid.vaporisation_temp) return rate;    // inactive
  if (surface_temp >= liquid.boiling_temp && heat_to_grain > 0.0) {
    if (grain.liquid_mass <= 0.0) {
      rate.regime = EvaporationRegime::dry;
      return rate;
    }
    rate.regime = EvaporationRegime::boiling;
    rate.mass_rate = -heat_to_grain / liquid.latent_heat;
    rate.temperature_held = true;
    return rate;
  }
  const double driving =
      surface_vapour_concentration(liquid, surface_temp) - gas_concentration;    // C_s - C_g
  const double mass_rate = -mass_transfer_coeff * exchange_area * liquid.molar_mass * driving;
  if (mass_rate < 0.0 && grain.liquid_mass <= 0.0) {
    rate.regime = EvaporationRegime::dry;
  } else if (mass_rate > 0.0 && grain.liquid_mass >= grain.liquid_capacity) {
    rate.regime = EvaporationRegime::saturated;
    rate.clipped = true;
  } else {
    rate.regime = EvaporationRegime::diffusion;
    rate.mass_rate = mass_rate;
  }
  return rate;
}

EvaporationStep advance_grain_liquid(WetGrain &grain, double mass_rate, double dt)
{
  EvaporationStep step;
  const double wanted = grain.liquid_mass + mass_rate * dt;
  const double liquid = std::clamp(wanted, 0.0, grain.liquid_capacity);
  step.limited = liquid != wanted;
  step.liquid_change = liquid - grain.liquid_mass;
  step.vapour_mass = -step.liquid_change;
  step.applied_rate = dt > 0.0 ? step.liquid_change / dt : 0.0;
  grain.liquid_mass = liquid;
  return step;
}

double particle_vapour_release(double grains_per_particle, double grain_mass_rate)
{
  return -grains_per_particle * grain_mass_rate;
}

double grain_temperature_rate(double grain_mass, double heat_capacity, double heat_to_grain,
                              double mass_rate, double latent_heat)
{
  return (heat_to_grain + mass_rate * latent_heat) / (grain_mass * heat_capacity);
}

double vapour_enthalpy_flux(double vapour_release, double vapour_heat_capacity, double surface_temp,
                            double reference_temp)
{
  return vapour_release * vapour_heat_capacity * (surface_temp - reference_temp);
}

double kirchhoff_latent_heat(double latent_heat_at_reference, double vapour_heat_capacity,
                             double grain_heat_capacity, double surface_temp, double reference_temp)
{
  return latent_heat_at_reference +
      (vapour_heat_capacity - grain_heat_capacity) * (surface_temp - reference_temp);
}

double d2_law_diameter_squared(const LiquidProperties &liquid, double d0, double surface_temp,
                               double time)
{
  const double slope = 8.0 * liquid.vapour_diffusivity * liquid.molar_mass *
      saturation_pressure(liquid, surface_temp) /
      (liquid.density * kUniversalGasConstant * surface_temp);
  return std::max(d0 * d0 - slope * time, 0.0);
}

double particle_grain_density(double particle_mass, double grains_per_particle, double dmean,
                              double dvar, int dimension)
{
  return particle_mass / (grains_per_particle * mean_grain_volume(dmean, dvar, dimension));
}

double boiling_vapour_mass(double particle_mass, double heat_capacity, double temp,
                           double boiling_temp, double latent_heat)
{
  if (!(temp > boiling_temp)) return 0.0;
  const double sensible = heat_capacity * (temp - boiling_temp);
  return particle_mass * sensible / (latent_heat + sensible);
}

namespace {

  // dm/dt of the mean grain by Ranz-Marshall diffusion (eqs. 4-7), with the Sauter diameter
  // of the distribution for Re, Sh and k_c and its mean exchange area (PHYSICS.md section 6).
  EvaporationRate diffusion_rate(const LiquidProperties &liquid, const WetGrain &grain,
                                 const WetParticle &p, const GasAtParticle &gas, int dimension)
  {
    const double d32 = sauter_diameter(p.dmean, p.dvar, dimension);
    const double re = gas.density * d32 * gas.slip / gas.viscosity;
    const double sc = schmidt_number(gas.viscosity, gas.density, liquid.vapour_diffusivity);
    const double kc =
        mass_transfer_coefficient(ranz_marshall_sherwood(re, sc), liquid.vapour_diffusivity, d32);
    const double area = mean_grain_exchange_area(p.dmean, p.dvar, dimension);
    const double cg = gas_vapour_concentration(
        vapour_mole_fraction(gas.vapour_mass_fraction, liquid.molar_mass, gas.air_molar_mass),
        gas.absolute_pressure, gas.temp);
    return grain_evaporation_rate(liquid, grain, p.temp, kc, area, cg, 0.0);
  }

}    // namespace

std::string check_wet_particle(const WetParticle &p, double liquid_density, int dimension)
{
  std::ostringstream text;
  if (!(p.volatile_fraction0 >= 0.0 && p.volatile_fraction0 <= 1.0)) {
    text << "volatile fraction fvol0 " << p.volatile_fraction0 << " must be in [0,1]";
    return text.str();
  }
  if (!(p.grain_mass0 > 0.0) || !std::isfinite(p.grain_mass0)) {
    text << "a wet group (fvol0 " << p.volatile_fraction0 << ") needs mgrain0 > 0 (got "
         << p.grain_mass0 << ")";
    return text.str();
  }
  const double core = (1.0 - p.volatile_fraction0) * p.grain_mass0;
  const double per_grain = p.mass / p.grains;
  if (per_grain < core - 1e-9 * p.grain_mass0 || per_grain > p.grain_mass0 * (1.0 + 1e-9)) {
    text << "mass / ngrain " << per_grain << " is outside [core, mgrain0] = [" << core << ", "
         << p.grain_mass0 << "]";
    return text.str();
  }
  const WetGrain grain =
      wet_grain_of_particle(p.mass, p.grains, p.grain_mass0, p.volatile_fraction0, p.core_density);
  const double expected = wet_grain_volume(grain, liquid_density);
  const double volume = mean_grain_volume(p.dmean, p.dvar, dimension);
  if (!(std::fabs(volume - expected) <= 1e-6 * expected)) {
    text << "grain volume " << volume << " of dmean " << p.dmean << " and dvar " << p.dvar
         << " is not that of its core and liquid, " << expected
         << " (set the group with set_sdph mass/wet rho_s rho_l, rho_s the core density)";
    return text.str();
  }
  return "";
}

ParticleEvaporationStep evaporate_particle(const LiquidProperties &liquid, const WetParticle &p,
                                           const GasAtParticle &gas, int dimension, double dt)
{
  ParticleEvaporationStep out;
  out.mass = p.mass;
  out.temp = p.temp;
  out.dmean = p.dmean;
  out.dvar = p.dvar;
  WetGrain grain =
      wet_grain_of_particle(p.mass, p.grains, p.grain_mass0, p.volatile_fraction0, p.core_density);
  const double latent = kirchhoff_latent_heat(liquid.latent_heat, gas.heat_capacity,
                                              p.heat_capacity, p.temp, liquid.boiling_temp);
  const double liquid_before = grain.liquid_mass;
  if (p.temp >= liquid.boiling_temp) {
    out.regime = grain.liquid_mass > 0.0 ? EvaporationRegime::boiling : EvaporationRegime::dry;
    const double wanted =
        boiling_vapour_mass(p.mass, p.heat_capacity, p.temp, liquid.boiling_temp, latent);
    if (out.regime == EvaporationRegime::dry || wanted == 0.0) return out;
    advance_grain_liquid(grain, -std::min(wanted / p.grains, grain.liquid_mass), 1.0);
  } else {
    const EvaporationRate rate = diffusion_rate(liquid, grain, p, gas, dimension);
    out.regime = rate.regime;
    out.clipped = rate.clipped;
    if (rate.mass_rate == 0.0) return out;
    advance_grain_liquid(grain, rate.mass_rate, dt);
  }
  // v from the liquid's change (not m - m', which would add round-off of the whole mass)
  out.vapour_mass = p.grains * (liquid_before - grain.liquid_mass);
  out.mass = p.mass - out.vapour_mass;
  // a grain without core that lost all its liquid is gone: mass 0, the caller stops
  if (grain.core_mass <= 0.0 && grain.liquid_mass <= 0.0) out.mass = 0.0;
  if (out.mass > 0.0) out.temp = p.temp - out.vapour_mass * latent / (out.mass * p.heat_capacity);
  out.vapour_enthalpy = out.vapour_mass * gas.heat_capacity * p.temp;
  out.latent_heat_held = out.vapour_mass *
      kirchhoff_latent_heat(liquid.latent_heat, gas.heat_capacity, p.heat_capacity, 0.0,
                            liquid.boiling_temp);
  const double relative_variance = p.dvar / (p.dmean * p.dmean);
  const GrainSize size =
      grain_size_from_volume(wet_grain_volume(grain, liquid.density), relative_variance, dimension);
  out.dmean = size.dmean;
  out.dvar = size.dvar;
  return out;
}

WetBulb wet_bulb_temperature(const LiquidProperties &liquid, double heat_transfer_coeff,
                             double mass_transfer_coeff, double gas_temp, double gas_concentration)
{
  WetBulb result;
  std::ostringstream text;
  if (!(heat_transfer_coeff > 0.0) || !(mass_transfer_coeff > 0.0)) {
    text << "wet bulb: the transfer coefficients must be positive (h " << heat_transfer_coeff
         << ", k_c " << mass_transfer_coeff << ")";
    result.error = text.str();
    return result;
  }
  // f(T) = h (T_g - T) - k_c M_w (C_s(T) - C_g) h_fg falls with T (C_s rises).
  auto imbalance = [&](double temp) {
    return heat_transfer_coeff * (gas_temp - temp) -
        mass_transfer_coeff * liquid.molar_mass *
        (surface_vapour_concentration(liquid, temp) - gas_concentration) * liquid.latent_heat;
  };
  double low = -liquid.antoine_c + 1.0, high = gas_temp;
  if (!(high > low) || !(imbalance(high) < 0.0) || !(imbalance(low) > 0.0)) {
    text << "wet bulb: no root in (" << low << ", " << high
         << ") K (a gas at or above saturation, C_s(T_g) <= C_g, has no wet-bulb depression)";
    result.error = text.str();
    return result;
  }
  // Bisection until the bracket holds no double between its ends (at most ~60 halvings).
  for (;;) {
    const double mid = 0.5 * (low + high);
    if (mid <= low || mid >= high) break;
    ++result.iterations;
    (imbalance(mid) > 0.0 ? low : high) = mid;
  }
  result.temperature = std::fabs(imbalance(low)) < std::fabs(imbalance(high)) ? low : high;
  return result;
}

}    // namespace sdph
