// Kinetic theory of granular flow (KTGF) closures of the solid pseudo-fluid, PHYSICS.md
// section 3 (Lun et al. 1984, Gidaspow 1992, Schaeffer 1987, Johnson & Jackson 1987);
// LAMMPS-free.  Symbols: alpha = solids volume fraction alpha_s, rho_s = grain material
// density, e = restitution coefficient e_ss, d = grain diameter, theta = granular
// temperature Theta, g0 = radial distribution at contact.  SI units.
#pragma once

#include "sdph_closure_table.h"

#include <cmath>
#include <limits>

namespace sdph {

// ---- radial distribution function g0(alpha) at contact --------------------------------

// A g0 closure: its value and its slope d g0 / d alpha, and both from one evaluation (the
// same bits as the two calls; the Lun form shares its cube root, a third of the stress pass's
// closure time).
struct RadialDistribution {
  double (*value)(double alpha, double alpha_max);
  double (*derivative)(double alpha, double alpha_max);
  void (*value_and_derivative)(double alpha, double alpha_max, double &g0, double &dg0);
  bool operator==(const RadialDistribution &other) const
  {
    return value == other.value && derivative == other.derivative;
  }
};

// Lun / Sinclair-Jackson: g0 = [1 - (alpha/alpha_max)^(1/3)]^(-1), the paper's
// g0 = (s + d)/s with s/d = (alpha_max/alpha)^(1/3) - 1 (PHYSICS.md section 3).  Requires
// 0 <= alpha < alpha_max; the derivative alpha > 0.
double lun_radial_distribution(double alpha, double alpha_max);
double lun_radial_distribution_derivative(double alpha, double alpha_max);
void lun_radial_distribution_and_derivative(double alpha, double alpha_max, double &g0,
                                            double &dg0);
// Carnahan-Starling: g0 = (1 - alpha/2) / (1 - alpha)^3, independent of alpha_max.
// Requires alpha < 1.
double carnahan_starling_radial_distribution(double alpha, double alpha_max);
double carnahan_starling_radial_distribution_derivative(double alpha, double alpha_max);
void carnahan_starling_radial_distribution_and_derivative(double alpha, double alpha_max,
                                                          double &g0, double &dg0);

// The g0 closures by name: lun, carnahan-starling.
ClosureTable<RadialDistribution> radial_distributions();

// ---- KTGF closures (per unit volume of mixture) ---------------------------------------

// p_kin = alpha rho_s Theta + 2 rho_s (1 + e) alpha^2 g0 Theta                    (T1-25)
double kinetic_pressure(double alpha, double rho_s, double e, double g0, double theta);
// d p_kin / d alpha at constant Theta, with dg0 = d g0 / d alpha.
double kinetic_pressure_derivative(double alpha, double rho_s, double e, double g0, double dg0,
                                   double theta);
// mu_col = (4/5) alpha rho_s d g0 (1 + e) sqrt(Theta/pi)                          (T1-27)
double collisional_viscosity(double alpha, double rho_s, double d, double g0, double e,
                             double theta);
// mu_kin = 10 rho_s d sqrt(pi Theta) / (96 alpha (1+e) g0) [1 + (4/5) g0 alpha (1+e)]^2
// (T1-28).  Singular as alpha -> 0: the caller passes alpha >= a floor.
double kinetic_viscosity(double alpha, double rho_s, double d, double g0, double e, double theta);
// lambda_s = (4/3) alpha rho_s d g0 (1 + e) sqrt(Theta/pi)                        (T1-30)
double bulk_viscosity(double alpha, double rho_s, double d, double g0, double e, double theta);
// k_Theta = (150/384) rho_s d sqrt(pi Theta) / ((1+e) g0) [1 + (6/5) alpha g0 (1+e)]^2
//           + 2 rho_s alpha^2 d (1+e) g0 sqrt(Theta/pi)                            (T1-22)
double granular_conductivity(double alpha, double rho_s, double d, double g0, double e,
                             double theta);
// gamma_Theta = 12 (1 - e^2) g0 / (d sqrt(pi)) rho_s alpha^2 Theta^(3/2)          (T1-23,
// with alpha^2 as in Lun et al. and the Fluent theory guide; the paper prints alpha)
double collisional_dissipation(double alpha, double rho_s, double d, double g0, double e,
                               double theta);
// phi_gs = -3 beta_gs Theta: exchange of fluctuating energy with the gas            (T1-24)
double drag_fluctuation_exchange(double beta_gs, double theta);

// ---- frictional / packing regime ------------------------------------------------------

// Johnson & Jackson packing pressure p_fr = Fr (alpha - alpha_min)^n / (alpha_max - alpha)^p
// for alpha_min < alpha < alpha_cap, continued linearly (value and slope at alpha_cap)
// beyond alpha_cap = alpha_max - gap so that it stays finite (PHYSICS.md section 3).
struct PackingLaw {
  double coefficient = 0.05;    // Fr [Pa]
  double exponent_n = 2.0;
  double exponent_p = 5.0;
  double alpha_min = 0.5;    // onset of enduring contacts (alpha_s,min = alpha_s,fr)
  double gap = 0.02;         // alpha_cap = alpha_max - gap
};
double packing_pressure(double alpha, double alpha_max, const PackingLaw &law);
double packing_pressure_derivative(double alpha, double alpha_max, const PackingLaw &law);

// Second invariant of the deviatoric strain rate D (symmetric 3x3):
//   I_2D = 1/6 [(Dxx-Dyy)^2 + (Dyy-Dzz)^2 + (Dzz-Dxx)^2] + Dxy^2 + Dyz^2 + Dzx^2.
// Inline, as the three below: the pair calls them for every particle and step.
inline double deviatoric_second_invariant(const double D[3][3])
{
  const double a = D[0][0] - D[1][1], b = D[1][1] - D[2][2], c = D[2][2] - D[0][0];
  return (a * a + b * b + c * c) / 6.0 + D[0][1] * D[0][1] + D[1][2] * D[1][2] + D[2][0] * D[2][0];
}
// Schaeffer: mu_fr = p_fr sin(phi) / (2 sqrt(I_2D)), capped at mu_max        (T1-29)
// (the cap is also the value for a bed at rest, I_2D -> 0).
double schaeffer_viscosity(double p_fr, double friction_angle, double i2d, double mu_max);
// The same with sin(phi) given (a pair style evaluates it once per type, not per particle).
inline double schaeffer_viscosity_from_sine(double p_fr, double sin_friction_angle, double i2d,
                                            double mu_max)
{
  if (p_fr <= 0.0) return 0.0;
  const double numerator = p_fr * sin_friction_angle;
  // mu = numerator / (2 sqrt(I2D)) >= mu_max  <=>  numerator^2 >= 4 mu_max^2 I2D
  if (numerator * numerator >= 4.0 * mu_max * mu_max * i2d) return mu_max;
  return numerator / (2.0 * std::sqrt(i2d));
}

// ---- everything a particle needs, from its state --------------------------------------

struct SolidsMaterial {
  double rho_s = 0.0;             // grain material density [kg/m3]
  double restitution = 0.0;       // e_ss
  double friction_angle = 0.0;    // phi [rad]
  double alpha_max = 0.63;        // maximum packing fraction
  double heat_capacity = 0.0;     // c_s [J/kg/K]
  double conductivity = 0.0;      // kappa_s [W/m/K]
};

struct ClosureSettings {
  RadialDistribution g0_model = {lun_radial_distribution, lun_radial_distribution_derivative,
                                 lun_radial_distribution_and_derivative};
  bool kinetic_pressure = true;    // Lun pressure (T1-25)
  bool viscosity = true;           // mu_col + mu_kin and lambda_s
  bool friction = true;            // Schaeffer frictional viscosity
  bool packing = true;             // Johnson-Jackson packing pressure
  bool conduction = true;          // k_Theta
  bool dissipation = true;         // gamma_Theta
  PackingLaw packing_law;
  double alpha_floor = 1e-3;    // guard of 1/alpha in mu_kin and of dg0/dalpha
  double mu_fr_max = 100.0;     // cap of the frictional viscosity [Pa s] (MFiX mu_s_max)
};

struct SolidsState {
  double alpha = 0.0;    // alpha_s = rho / rho_s
  double g0 = 1.0;
  double kinetic_pressure = 0.0;
  double packing_pressure = 0.0;
  double pressure = 0.0;           // p_s = kinetic + packing
  double sound_speed2 = 0.0;       // c^2 = d p_s / d rho at constant Theta
  double shear_viscosity = 0.0;    // mu_col + mu_kin (the frictional part needs grad v)
  double bulk_viscosity = 0.0;     // lambda_s
  double conductivity = 0.0;       // k_Theta
  double dissipation = 0.0;        // gamma_Theta [W/m3]
};

// Closures at a particle of SPH density rho, granular temperature theta (negative values
// are read as 0) and grain diameter d.  alpha is clipped to alpha_cap for g0 so that g0
// stays finite in an over-packed particle.
SolidsState evaluate_solids_state(const SolidsMaterial &material, const ClosureSettings &settings,
                                  double rho, double theta, double d);

// Haff's homogeneous cooling time tau of dTheta/dt = -(2/3) gamma_Theta / (alpha rho_s):
//   Theta(t) = Theta0 / (1 + t/tau)^2,  tau = d sqrt(pi) / (4 (1-e^2) g0 alpha sqrt(Theta0)).
double haff_cooling_time(double alpha, double d, double g0, double e, double theta0);

// Explicit time-step limits (PHYSICS.md section 2): sound/advection C h / (c + |v|),
// diffusion C_d h^2 / nu for a diffusivity nu (viscosity / rho, conductivity / capacity).
inline double sound_speed_time_step(double h, double c, double speed, double cfl)
{
  const double signal = c + speed;
  if (signal <= 0.0) return std::numeric_limits<double>::infinity();
  return cfl * h / signal;
}
inline double diffusion_time_step(double h, double diffusivity, double coefficient)
{
  if (diffusivity <= 0.0) return std::numeric_limits<double>::infinity();
  return coefficient * h * h / diffusivity;
}

}    // namespace sdph
