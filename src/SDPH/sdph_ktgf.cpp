#include "sdph_ktgf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdph {

namespace {
  constexpr double sqrt_pi = 1.7724538509055160273;

  // x^y; by multiplications when y is a small whole number (the packing law's usual n = 2,
  // p = 5), which is several times cheaper than std::pow and differs from it by round-off
  double power(double x, double y)
  {
    if (y >= 0.0 && y <= 8.0 && y == std::floor(y)) {
      double result = 1.0, base = x;
      for (int k = static_cast<int>(y); k > 0; k >>= 1) {
        if (k & 1) result *= base;
        base *= base;
      }
      return result;
    }
    return std::pow(x, y);
  }

  // p_fr and d p_fr / d alpha together: the two powers are shared (the public functions
  // evaluate them in each call, and the pressure beyond alpha_cap calls the derivative as
  // well).  Same values bit for bit.
  void packing_pressure_and_derivative(double alpha, double alpha_max, const PackingLaw &law,
                                       double &p, double &dp)
  {
    p = dp = 0.0;
    if (alpha <= law.alpha_min) return;
    const double alpha_cap = alpha_max - law.gap;
    const double a = std::min(alpha, alpha_cap);
    const double pa = law.coefficient * power(a - law.alpha_min, law.exponent_n) /
        power(alpha_max - a, law.exponent_p);
    dp = pa * (law.exponent_n / (a - law.alpha_min) + law.exponent_p / (alpha_max - a));
    p = alpha <= alpha_cap ? pa : pa + dp * (alpha - alpha_cap);
  }
}    // namespace

double lun_radial_distribution(double alpha, double alpha_max)
{
  return 1.0 / (1.0 - std::cbrt(alpha / alpha_max));
}

double lun_radial_distribution_derivative(double alpha, double alpha_max)
{
  double g0, dg0;
  lun_radial_distribution_and_derivative(alpha, alpha_max, g0, dg0);
  return dg0;
}

void lun_radial_distribution_and_derivative(double alpha, double alpha_max, double &g0, double &dg0)
{
  // d/da [1 - (a/am)^(1/3)]^(-1) = g0^2 (1/3) (a/am)^(-2/3) / am, with g0 from the same
  // cube root (the same bits as lun_radial_distribution)
  const double ratio = std::cbrt(alpha / alpha_max);
  g0 = 1.0 / (1.0 - ratio);
  dg0 = g0 * g0 / (3.0 * alpha_max * ratio * ratio);
}

double carnahan_starling_radial_distribution(double alpha, double /*alpha_max*/)
{
  const double void_fraction = 1.0 - alpha;
  return (1.0 - 0.5 * alpha) / (void_fraction * void_fraction * void_fraction);
}

double carnahan_starling_radial_distribution_derivative(double alpha, double /*alpha_max*/)
{
  const double void_fraction = 1.0 - alpha;
  const double v2 = void_fraction * void_fraction;
  return (2.5 - alpha) / (v2 * v2);
}

void carnahan_starling_radial_distribution_and_derivative(double alpha, double alpha_max,
                                                          double &g0, double &dg0)
{
  g0 = carnahan_starling_radial_distribution(alpha, alpha_max);
  dg0 = carnahan_starling_radial_distribution_derivative(alpha, alpha_max);
}

ClosureTable<RadialDistribution> radial_distributions()
{
  static constexpr ClosureRow<RadialDistribution> rows[] = {
      {"lun",
       {lun_radial_distribution, lun_radial_distribution_derivative,
        lun_radial_distribution_and_derivative}},
      {"carnahan-starling",
       {carnahan_starling_radial_distribution, carnahan_starling_radial_distribution_derivative,
        carnahan_starling_radial_distribution_and_derivative}},
  };
  return rows;
}

double kinetic_pressure(double alpha, double rho_s, double e, double g0, double theta)
{
  return alpha * rho_s * theta + 2.0 * rho_s * (1.0 + e) * alpha * alpha * g0 * theta;
}

double kinetic_pressure_derivative(double alpha, double rho_s, double e, double g0, double dg0,
                                   double theta)
{
  return rho_s * theta * (1.0 + 2.0 * (1.0 + e) * (2.0 * alpha * g0 + alpha * alpha * dg0));
}

namespace {
  // The closures with their square roots of Theta as arguments: evaluate_solids_state takes
  // sqrt(Theta/pi) and sqrt(pi Theta) once for its four closures instead of six times (each
  // a division and a sqrt).  The products are those of the public functions, factor for
  // factor in the same order, so the results are the same bits.
  double collisional_viscosity_of_root(double alpha, double rho_s, double d, double g0, double e,
                                       double root_theta_over_pi)
  {
    return 0.8 * alpha * rho_s * d * g0 * (1.0 + e) * root_theta_over_pi;
  }

  double kinetic_viscosity_of_root(double alpha, double rho_s, double d, double g0, double e,
                                   double root_pi_theta)
  {
    const double bracket = 1.0 + 0.8 * g0 * alpha * (1.0 + e);
    return 10.0 * rho_s * d * root_pi_theta / (96.0 * alpha * (1.0 + e) * g0) * bracket * bracket;
  }

  double bulk_viscosity_of_root(double alpha, double rho_s, double d, double g0, double e,
                                double root_theta_over_pi)
  {
    return 4.0 / 3.0 * alpha * rho_s * d * g0 * (1.0 + e) * root_theta_over_pi;
  }

  double granular_conductivity_of_roots(double alpha, double rho_s, double d, double g0, double e,
                                        double root_pi_theta, double root_theta_over_pi)
  {
    const double bracket = 1.0 + 1.2 * alpha * g0 * (1.0 + e);
    return 150.0 * rho_s * d * root_pi_theta / (384.0 * (1.0 + e) * g0) * bracket * bracket +
        2.0 * rho_s * alpha * alpha * d * (1.0 + e) * g0 * root_theta_over_pi;
  }
}    // namespace

double collisional_viscosity(double alpha, double rho_s, double d, double g0, double e,
                             double theta)
{
  return collisional_viscosity_of_root(alpha, rho_s, d, g0, e, std::sqrt(theta / M_PI));
}

double kinetic_viscosity(double alpha, double rho_s, double d, double g0, double e, double theta)
{
  return kinetic_viscosity_of_root(alpha, rho_s, d, g0, e, std::sqrt(M_PI * theta));
}

double bulk_viscosity(double alpha, double rho_s, double d, double g0, double e, double theta)
{
  return bulk_viscosity_of_root(alpha, rho_s, d, g0, e, std::sqrt(theta / M_PI));
}

double granular_conductivity(double alpha, double rho_s, double d, double g0, double e,
                             double theta)
{
  return granular_conductivity_of_roots(alpha, rho_s, d, g0, e, std::sqrt(M_PI * theta),
                                        std::sqrt(theta / M_PI));
}

double collisional_dissipation(double alpha, double rho_s, double d, double g0, double e,
                               double theta)
{
  return 12.0 * (1.0 - e * e) * g0 / (d * sqrt_pi) * rho_s * alpha * alpha * theta *
      std::sqrt(theta);
}

double drag_fluctuation_exchange(double beta_gs, double theta)
{
  return -3.0 * beta_gs * theta;
}

double packing_pressure(double alpha, double alpha_max, const PackingLaw &law)
{
  if (alpha <= law.alpha_min) return 0.0;
  const double alpha_cap = alpha_max - law.gap;
  const double a = std::min(alpha, alpha_cap);
  const double p = law.coefficient * power(a - law.alpha_min, law.exponent_n) /
      power(alpha_max - a, law.exponent_p);
  if (alpha <= alpha_cap) return p;
  return p + packing_pressure_derivative(alpha_cap, alpha_max, law) * (alpha - alpha_cap);
}

double packing_pressure_derivative(double alpha, double alpha_max, const PackingLaw &law)
{
  if (alpha <= law.alpha_min) return 0.0;
  const double a = std::min(alpha, alpha_max - law.gap);
  const double p = law.coefficient * power(a - law.alpha_min, law.exponent_n) /
      power(alpha_max - a, law.exponent_p);
  return p * (law.exponent_n / (a - law.alpha_min) + law.exponent_p / (alpha_max - a));
}

double schaeffer_viscosity(double p_fr, double friction_angle, double i2d, double mu_max)
{
  return schaeffer_viscosity_from_sine(p_fr, std::sin(friction_angle), i2d, mu_max);
}

SolidsState evaluate_solids_state(const SolidsMaterial &material, const ClosureSettings &settings,
                                  double rho, double theta, double d)
{
  SolidsState s;
  const double rho_s = material.rho_s, e = material.restitution;
  const double alpha_max = material.alpha_max;
  theta = std::max(theta, 0.0);
  s.alpha = rho / rho_s;

  // g0 and its slope at alpha clipped into [alpha_floor, alpha_cap]: finite at the packing
  // limit (PHYSICS.md: cap g0 as alpha -> alpha_max) and in empty regions.
  const double alpha_cap = alpha_max - settings.packing_law.gap;
  const double alpha_g0 = std::clamp(s.alpha, settings.alpha_floor, alpha_cap);
  double dg0;
  settings.g0_model.value_and_derivative(alpha_g0, alpha_max, s.g0, dg0);
  const bool g0_varies = s.alpha > settings.alpha_floor && s.alpha < alpha_cap;
  if (!g0_varies) dg0 = 0.0;

  double dp_dalpha = 0.0;
  if (settings.kinetic_pressure) {
    s.kinetic_pressure = kinetic_pressure(s.alpha, rho_s, e, s.g0, theta);
    dp_dalpha += kinetic_pressure_derivative(s.alpha, rho_s, e, s.g0, dg0, theta);
  }
  if (settings.packing) {
    double dp_fr;
    packing_pressure_and_derivative(s.alpha, alpha_max, settings.packing_law, s.packing_pressure,
                                    dp_fr);
    dp_dalpha += dp_fr;
  }
  s.pressure = s.kinetic_pressure + s.packing_pressure;
  s.sound_speed2 = dp_dalpha / rho_s;    // d p / d rho = (d p / d alpha) / rho_s

  const bool transport = (settings.viscosity || settings.conduction) && theta > 0.0;
  const double root_theta_over_pi = transport ? std::sqrt(theta / M_PI) : 0.0;
  const double root_pi_theta = transport ? std::sqrt(M_PI * theta) : 0.0;
  if (settings.viscosity && theta > 0.0) {
    const double alpha_guarded = std::max(s.alpha, settings.alpha_floor);
    s.shear_viscosity =
        collisional_viscosity_of_root(s.alpha, rho_s, d, s.g0, e, root_theta_over_pi) +
        kinetic_viscosity_of_root(alpha_guarded, rho_s, d, s.g0, e, root_pi_theta);
    s.bulk_viscosity = bulk_viscosity_of_root(s.alpha, rho_s, d, s.g0, e, root_theta_over_pi);
  }
  if (settings.conduction && theta > 0.0)
    s.conductivity = granular_conductivity_of_roots(s.alpha, rho_s, d, s.g0, e, root_pi_theta,
                                                    root_theta_over_pi);
  if (settings.dissipation && theta > 0.0)
    s.dissipation = collisional_dissipation(s.alpha, rho_s, d, s.g0, e, theta);
  return s;
}

double haff_cooling_time(double alpha, double d, double g0, double e, double theta0)
{
  return d * sqrt_pi / (4.0 * (1.0 - e * e) * g0 * alpha * std::sqrt(theta0));
}

}    // namespace sdph
