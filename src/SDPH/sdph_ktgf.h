// Kinetic theory of granular flow (KTGF) closures of the solid pseudo-fluid, PHYSICS.md
// section 3 (Lun et al. 1984, Gidaspow 1992, Schaeffer 1987, Johnson & Jackson 1987);
// LAMMPS-free.  Symbols: alpha = solids volume fraction alpha_s, rho_s = grain material
// density, e = restitution coefficient e_ss, d = grain diameter, theta = granular
// temperature Theta, g0 = radial distribution at contact.  SI units.
#pragma once

#include "sdph_closure_table.h"
#include "sdph_lanes.h"

#include <cmath>
#include <limits>
#include <type_traits>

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
// Inline, as the three below: the pair calls them for every particle and step.  Templates on
// double or Lanes (two particles, sdph_lanes.h), as the closures of evaluate_solids_state.
template <class V> inline V deviatoric_second_invariant(const V D[3][3])
{
  const V a = D[0][0] - D[1][1], b = D[1][1] - D[2][2], c = D[2][2] - D[0][0];
  return (a * a + b * b + c * c) / 6.0 + D[0][1] * D[0][1] + D[1][2] * D[1][2] + D[2][0] * D[2][0];
}
// Schaeffer: mu_fr = p_fr sin(phi) / (2 sqrt(I_2D)), capped at mu_max        (T1-29)
// (the cap is also the value for a bed at rest, I_2D -> 0).
double schaeffer_viscosity(double p_fr, double friction_angle, double i2d, double mu_max);
// The same with sin(phi) given (a pair style evaluates it once per type, not per particle).
template <class V>
inline V schaeffer_viscosity_from_sine(V p_fr, double sin_friction_angle, V i2d, double mu_max)
{
  const V numerator = p_fr * sin_friction_angle;
  // mu = numerator / (2 sqrt(I2D)) >= mu_max  <=>  numerator^2 >= 4 mu_max^2 I2D
  const auto capped = numerator * numerator >= 4.0 * mu_max * mu_max * i2d;
  const auto inert = p_fr <= 0.0;
  if constexpr (std::is_same_v<V, double>)
    if (inert) return 0.0;
  // a bed at rest is capped: then no lane needs the square root and division
  if (lane_all(inert | capped)) return lane_select(inert, V{}, lanes_of<V>(mu_max));
  return lane_select(inert, V{},
                     lane_select(capped, lanes_of<V>(mu_max), numerator / (2.0 * lane_sqrt(i2d))));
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

template <class V> struct SolidsStateOf {
  V alpha{};    // alpha_s = rho / rho_s
  V g0 = lanes_of<V>(1.0);
  V kinetic_pressure{};
  V packing_pressure{};
  V pressure{};           // p_s = kinetic + packing
  V sound_speed2{};       // c^2 = d p_s / d rho at constant Theta
  V shear_viscosity{};    // mu_col + mu_kin (the frictional part needs grad v)
  V bulk_viscosity{};     // lambda_s
  V conductivity{};       // k_Theta
  V dissipation{};        // gamma_Theta [W/m3]
};
using SolidsState = SolidsStateOf<double>;

// Closures at a particle of SPH density rho, granular temperature theta (negative values
// are read as 0) and grain diameter d.  alpha is clipped to alpha_cap for g0 so that g0
// stays finite in an over-packed particle.
SolidsState evaluate_solids_state(const SolidsMaterial &material, const ClosureSettings &settings,
                                  double rho, double theta, double d);
// The same as a template: on double it is evaluate_solids_state, inline; on Lanes it gives
// two particles of one material the bits of two calls (below the declarations).
template <class V>
SolidsStateOf<V> evaluate_solids_state_of(const SolidsMaterial &material,
                                          const ClosureSettings &settings, V rho, V theta, V d);

// Haff's homogeneous cooling time tau of dTheta/dt = -(2/3) gamma_Theta / (alpha rho_s):
//   Theta(t) = Theta0 / (1 + t/tau)^2,  tau = d sqrt(pi) / (4 (1-e^2) g0 alpha sqrt(Theta0)).
double haff_cooling_time(double alpha, double d, double g0, double e, double theta0);

// Explicit time-step limits (PHYSICS.md section 2): sound/advection C h / (c + |v|),
// diffusion C_d h^2 / nu for a diffusivity nu (viscosity / rho, conductivity / capacity).
template <class V> inline V sound_speed_time_step(double h, V c, V speed, double cfl)
{
  const V signal = c + speed;
  if constexpr (std::is_same_v<V, double>)
    if (signal <= 0.0) return std::numeric_limits<double>::infinity();
  return lane_select(signal <= 0.0, lanes_of<V>(std::numeric_limits<double>::infinity()),
                     cfl * h / signal);
}
template <class V> inline V diffusion_time_step(double h, V diffusivity, double coefficient)
{
  if constexpr (std::is_same_v<V, double>)
    if (diffusivity <= 0.0) return std::numeric_limits<double>::infinity();
  return lane_select(diffusivity <= 0.0, lanes_of<V>(std::numeric_limits<double>::infinity()),
                     coefficient * h * h / diffusivity);
}

// ---- the templates of evaluate_solids_state ------------------------------------------
// Each lane does the scalar closure's operations in the same order; a branch of the scalar
// form is a lane_select there, its two sides evaluated.

namespace detail {
  constexpr double sqrt_pi = 1.7724538509055160273;

  // x^y; by multiplications when y is a small whole number (the packing law's usual n = 2,
  // p = 5), which is several times cheaper than std::pow and differs from it by round-off
  template <class V> inline V power(V x, double y)
  {
    if (y >= 0.0 && y <= 8.0 && y == std::floor(y)) {
      V result = lanes_of<V>(1.0), base = x;
      for (int k = static_cast<int>(y); k > 0; k >>= 1) {
        if (k & 1) result *= base;
        base *= base;
      }
      return result;
    }
    if constexpr (std::is_same_v<V, double>)
      return std::pow(x, y);
    else
      return V{std::pow(x[0], y), std::pow(x[1], y)};
  }

  // p_fr and d p_fr / d alpha together: the two powers are shared (the public functions
  // evaluate them in each call, and the pressure beyond alpha_cap calls the derivative as
  // well).  Same values bit for bit.
  template <class V>
  inline void packing_pressure_and_derivative(V alpha, double alpha_max, const PackingLaw &law,
                                              V &p, V &dp)
  {
    p = dp = V{};
    // the scalar form returns 0 for alpha <= alpha_min; a NaN alpha goes on, as there
    const auto inert = alpha <= law.alpha_min;
    if (lane_all(inert)) return;
    const double alpha_cap = alpha_max - law.gap;
    const V a = lane_min(alpha, lanes_of<V>(alpha_cap));
    const V pa = law.coefficient * power(a - law.alpha_min, law.exponent_n) /
        power(alpha_max - a, law.exponent_p);
    const V dpa = pa * (law.exponent_n / (a - law.alpha_min) + law.exponent_p / (alpha_max - a));
    dp = lane_select(inert, V{}, dpa);
    p = lane_select(inert, V{},
                    lane_select(alpha <= alpha_cap, pa, pa + dpa * (alpha - alpha_cap)));
  }

  template <class V> inline V kinetic_pressure(V alpha, double rho_s, double e, V g0, V theta)
  {
    return alpha * rho_s * theta + 2.0 * rho_s * (1.0 + e) * alpha * alpha * g0 * theta;
  }

  template <class V>
  inline V kinetic_pressure_derivative(V alpha, double rho_s, double e, V g0, V dg0, V theta)
  {
    return rho_s * theta * (1.0 + 2.0 * (1.0 + e) * (2.0 * alpha * g0 + alpha * alpha * dg0));
  }

  // The closures with their square roots of Theta as arguments: evaluate_solids_state takes
  // sqrt(Theta/pi) and sqrt(pi Theta) once for its four closures instead of six times (each
  // a division and a sqrt).  The products are those of the public functions, factor for
  // factor in the same order, so the results are the same bits.
  template <class V>
  inline V collisional_viscosity_of_root(V alpha, double rho_s, V d, V g0, double e,
                                         V root_theta_over_pi)
  {
    return 0.8 * alpha * rho_s * d * g0 * (1.0 + e) * root_theta_over_pi;
  }

  template <class V>
  inline V kinetic_viscosity_of_root(V alpha, double rho_s, V d, V g0, double e, V root_pi_theta)
  {
    const V bracket = 1.0 + 0.8 * g0 * alpha * (1.0 + e);
    return 10.0 * rho_s * d * root_pi_theta / (96.0 * alpha * (1.0 + e) * g0) * bracket * bracket;
  }

  template <class V>
  inline V bulk_viscosity_of_root(V alpha, double rho_s, V d, V g0, double e, V root_theta_over_pi)
  {
    return 4.0 / 3.0 * alpha * rho_s * d * g0 * (1.0 + e) * root_theta_over_pi;
  }

  template <class V>
  inline V granular_conductivity_of_roots(V alpha, double rho_s, V d, V g0, double e,
                                          V root_pi_theta, V root_theta_over_pi)
  {
    const V bracket = 1.0 + 1.2 * alpha * g0 * (1.0 + e);
    return 150.0 * rho_s * d * root_pi_theta / (384.0 * (1.0 + e) * g0) * bracket * bracket +
        2.0 * rho_s * alpha * alpha * d * (1.0 + e) * g0 * root_theta_over_pi;
  }

  template <class V>
  inline V collisional_dissipation(V alpha, double rho_s, V d, V g0, double e, V theta)
  {
    return 12.0 * (1.0 - e * e) * g0 / (d * sqrt_pi) * rho_s * alpha * alpha * theta *
        lane_sqrt(theta);
  }

  template <class V> inline V cube_root(V x)
  {
    if constexpr (std::is_same_v<V, double>)
      return std::cbrt(x);
    else
      return V{std::cbrt(x[0]), std::cbrt(x[1])};
  }

  // the two g0 closures of the table, on double or Lanes (the public functions are these)
  template <class V>
  inline void lun_radial_distribution_and_derivative(V alpha, double alpha_max, V &g0, V &dg0)
  {
    // d/da [1 - (a/am)^(1/3)]^(-1) = g0^2 (1/3) (a/am)^(-2/3) / am, with g0 from the same
    // cube root
    const V ratio = cube_root(alpha / alpha_max);
    g0 = 1.0 / (1.0 - ratio);
    dg0 = g0 * g0 / (3.0 * alpha_max * ratio * ratio);
  }

  template <class V>
  inline void carnahan_starling_radial_distribution_and_derivative(V alpha, V &g0, V &dg0)
  {
    const V void_fraction = 1.0 - alpha;
    g0 = (1.0 - 0.5 * alpha) / (void_fraction * void_fraction * void_fraction);
    const V v2 = void_fraction * void_fraction;
    dg0 = (2.5 - alpha) / (v2 * v2);
  }

  inline void radial_distribution_at(const RadialDistribution &model, double alpha,
                                     double alpha_max, double &g0, double &dg0)
  {
    model.value_and_derivative(alpha, alpha_max, g0, dg0);
  }
#ifdef SDPH_LANES
  // the table's closures in lanes; another g0 closure by its scalar function, lane by lane
  inline void radial_distribution_at(const RadialDistribution &model, Lanes alpha, double alpha_max,
                                     Lanes &g0, Lanes &dg0)
  {
    if (model.value_and_derivative == sdph::lun_radial_distribution_and_derivative) {
      lun_radial_distribution_and_derivative(alpha, alpha_max, g0, dg0);
    } else if (model.value_and_derivative ==
               sdph::carnahan_starling_radial_distribution_and_derivative) {
      carnahan_starling_radial_distribution_and_derivative(alpha, g0, dg0);
    } else {
      double g[2], dg[2];
      for (int k = 0; k < 2; k++) model.value_and_derivative(alpha[k], alpha_max, g[k], dg[k]);
      g0 = Lanes{g[0], g[1]};
      dg0 = Lanes{dg[0], dg[1]};
    }
  }
#endif
}    // namespace detail

template <class V>
SDPH_ALWAYS_INLINE SolidsStateOf<V> evaluate_solids_state_of(const SolidsMaterial &material,
                                                             const ClosureSettings &settings, V rho,
                                                             V theta, V d)
{
  SolidsStateOf<V> s;
  const double rho_s = material.rho_s, e = material.restitution;
  const double alpha_max = material.alpha_max;
  theta = lane_max(theta, V{});
  s.alpha = rho / rho_s;

  // g0 and its slope at alpha clipped into [alpha_floor, alpha_cap]: finite at the packing
  // limit (PHYSICS.md: cap g0 as alpha -> alpha_max) and in empty regions.
  const double alpha_cap = alpha_max - settings.packing_law.gap;
  const V alpha_g0 = lane_clamp(s.alpha, settings.alpha_floor, alpha_cap);
  V dg0;
  detail::radial_distribution_at(settings.g0_model, alpha_g0, alpha_max, s.g0, dg0);
  const auto g0_varies = (s.alpha > settings.alpha_floor) & (s.alpha < alpha_cap);
  dg0 = lane_select(g0_varies, dg0, V{});

  V dp_dalpha{};
  if (settings.kinetic_pressure) {
    s.kinetic_pressure = detail::kinetic_pressure(s.alpha, rho_s, e, s.g0, theta);
    dp_dalpha += detail::kinetic_pressure_derivative(s.alpha, rho_s, e, s.g0, dg0, theta);
  }
  if (settings.packing) {
    V dp_fr;
    detail::packing_pressure_and_derivative(s.alpha, alpha_max, settings.packing_law,
                                            s.packing_pressure, dp_fr);
    dp_dalpha += dp_fr;
  }
  s.pressure = s.kinetic_pressure + s.packing_pressure;
  s.sound_speed2 = dp_dalpha / rho_s;    // d p / d rho = (d p / d alpha) / rho_s

  const auto hot = theta > 0.0;
  if (!lane_any(hot)) return s;
  if (settings.viscosity || settings.conduction) {
    const V root_theta_over_pi = lane_sqrt(theta / M_PI);
    const V root_pi_theta = lane_sqrt(M_PI * theta);
    if (settings.viscosity) {
      const V alpha_guarded = lane_max(s.alpha, lanes_of<V>(settings.alpha_floor));
      s.shear_viscosity = lane_select(
          hot,
          detail::collisional_viscosity_of_root(s.alpha, rho_s, d, s.g0, e, root_theta_over_pi) +
              detail::kinetic_viscosity_of_root(alpha_guarded, rho_s, d, s.g0, e, root_pi_theta),
          V{});
      s.bulk_viscosity = lane_select(
          hot, detail::bulk_viscosity_of_root(s.alpha, rho_s, d, s.g0, e, root_theta_over_pi), V{});
    }
    if (settings.conduction)
      s.conductivity =
          lane_select(hot,
                      detail::granular_conductivity_of_roots(s.alpha, rho_s, d, s.g0, e,
                                                             root_pi_theta, root_theta_over_pi),
                      V{});
  }
  if (settings.dissipation)
    s.dissipation =
        lane_select(hot, detail::collisional_dissipation(s.alpha, rho_s, d, s.g0, e, theta), V{});
  return s;
}

}    // namespace sdph
