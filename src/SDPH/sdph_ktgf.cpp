#include "sdph_ktgf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdph {

// Each g0 closure's formula is written once, in sdph_ktgf.h's detail templates (value and
// slope together, on double or Lanes); the value and the slope alone are taken from them.
double lun_radial_distribution(double alpha, double alpha_max)
{
  double g0, dg0;
  detail::lun_radial_distribution_and_derivative(alpha, alpha_max, g0, dg0);
  return g0;
}

double lun_radial_distribution_derivative(double alpha, double alpha_max)
{
  double g0, dg0;
  detail::lun_radial_distribution_and_derivative(alpha, alpha_max, g0, dg0);
  return dg0;
}

void lun_radial_distribution_and_derivative(double alpha, double alpha_max, double &g0, double &dg0)
{
  detail::lun_radial_distribution_and_derivative(alpha, alpha_max, g0, dg0);
}

double carnahan_starling_radial_distribution(double alpha, double /*alpha_max*/)
{
  double g0, dg0;
  detail::carnahan_starling_radial_distribution_and_derivative(alpha, g0, dg0);
  return g0;
}

double carnahan_starling_radial_distribution_derivative(double alpha, double /*alpha_max*/)
{
  double g0, dg0;
  detail::carnahan_starling_radial_distribution_and_derivative(alpha, g0, dg0);
  return dg0;
}

void carnahan_starling_radial_distribution_and_derivative(double alpha, double /*alpha_max*/,
                                                          double &g0, double &dg0)
{
  detail::carnahan_starling_radial_distribution_and_derivative(alpha, g0, dg0);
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
  return detail::kinetic_pressure(alpha, rho_s, e, g0, theta);
}

double kinetic_pressure_derivative(double alpha, double rho_s, double e, double g0, double dg0,
                                   double theta)
{
  return detail::kinetic_pressure_derivative(alpha, rho_s, e, g0, dg0, theta);
}

double collisional_viscosity(double alpha, double rho_s, double d, double g0, double e,
                             double theta)
{
  return detail::collisional_viscosity_of_root(alpha, rho_s, d, g0, e, std::sqrt(theta / M_PI));
}

double kinetic_viscosity(double alpha, double rho_s, double d, double g0, double e, double theta)
{
  return detail::kinetic_viscosity_of_root(alpha, rho_s, d, g0, e, std::sqrt(M_PI * theta));
}

double bulk_viscosity(double alpha, double rho_s, double d, double g0, double e, double theta)
{
  return detail::bulk_viscosity_of_root(alpha, rho_s, d, g0, e, std::sqrt(theta / M_PI));
}

double granular_conductivity(double alpha, double rho_s, double d, double g0, double e,
                             double theta)
{
  return detail::granular_conductivity_of_roots(alpha, rho_s, d, g0, e, std::sqrt(M_PI * theta),
                                                std::sqrt(theta / M_PI));
}

double collisional_dissipation(double alpha, double rho_s, double d, double g0, double e,
                               double theta)
{
  return detail::collisional_dissipation(alpha, rho_s, d, g0, e, theta);
}

double drag_fluctuation_exchange(double beta_gs, double theta)
{
  return -3.0 * beta_gs * theta;
}

// The packing law's formula is written once, in sdph_ktgf.h's detail template (pressure and
// slope together, as evaluate_solids_state takes them); the value and the slope alone are
// taken from it.
double packing_pressure(double alpha, double alpha_max, const PackingLaw &law)
{
  double p, dp;
  detail::packing_pressure_and_derivative(alpha, alpha_max, law, p, dp);
  return p;
}

double packing_pressure_derivative(double alpha, double alpha_max, const PackingLaw &law)
{
  double p, dp;
  detail::packing_pressure_and_derivative(alpha, alpha_max, law, p, dp);
  return dp;
}

double schaeffer_viscosity(double p_fr, double friction_angle, double i2d, double mu_max)
{
  return schaeffer_viscosity_from_sine(p_fr, std::sin(friction_angle), i2d, mu_max);
}

SolidsState evaluate_solids_state(const SolidsMaterial &material, const ClosureSettings &settings,
                                  double rho, double theta, double d)
{
  return evaluate_solids_state_of(material, settings, rho, theta, d);
}

double haff_cooling_time(double alpha, double d, double g0, double e, double theta0)
{
  return d * detail::sqrt_pi / (4.0 * (1.0 - e * e) * g0 * alpha * std::sqrt(theta0));
}

}    // namespace sdph
