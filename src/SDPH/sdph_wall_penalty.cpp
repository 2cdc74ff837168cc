// Penalty boundary of the SDPH solids (PHYSICS.md section 9); see sdph_wall_penalty.h.
#include "sdph_wall_penalty.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdph {
namespace wall_penalty {

  namespace {

    constexpr double pi = 3.14159265358979323846;

    // Smallest distance (in units of h) the 2-D kernel is evaluated at: J2 grows like
    // ln(1/a), so a particle exactly on the wall line gets a large but finite rate.
    constexpr double min_distance_2d = 1.0e-12;

    // Antiderivatives G_n(q) = int q^n / sqrt(q^2 - a^2) dq, n = 0..3, with S = sqrt(q^2 - a^2):
    //   G0 = ln(q + S), G1 = S, G2 = (q S + a^2 G0)/2, G3 = S^3/3 + a^2 S.
    struct Antiderivatives {
      double g0, g1, g2, g3;
    };

    Antiderivatives antiderivatives(double q, double a)
    {
      const double s = std::sqrt(std::max(q * q - a * a, 0.0));
      const double a2 = a * a;
      Antiderivatives g;
      g.g0 = std::log(q + s);
      g.g1 = s;
      g.g2 = 0.5 * (q * s + a2 * g.g0);
      g.g3 = s * s * s / 3.0 + a2 * s;
      return g;
    }

    // Antiderivative of w(q)/sqrt(q^2 - a^2) on the inner piece w = 1 - 3/2 q^2 + 3/4 q^3 ...
    double inner_piece(double q, double a)
    {
      const auto g = antiderivatives(q, a);
      return g.g0 - 1.5 * g.g2 + 0.75 * g.g3;
    }

    // ... and on the outer piece w = (2 - q)^3 / 4 = 2 - 3 q + 3/2 q^2 - 1/4 q^3.
    double outer_piece(double q, double a)
    {
      const auto g = antiderivatives(q, a);
      return 2.0 * g.g0 - 3.0 * g.g1 + 1.5 * g.g2 - 0.25 * g.g3;
    }

  }    // namespace

  double plane_integral_3d(double a)
  {
    a = std::fabs(a);
    if (a >= 2.0) return 0.0;
    if (a >= 1.0) {
      const double t = 2.0 - a;
      return t * t * t * t / 16.0;
    }
    // int_a^1 (1 - 3/2 q^2 + 3/4 q^3) dq + int_1^2 (2-q)^3/4 dq, the latter = 1/16.
    return 0.75 - a + 0.5 * a * a * a - 0.1875 * a * a * a * a;
  }

  double line_integral_2d(double a)
  {
    a = std::max(std::fabs(a), min_distance_2d);
    if (a >= 2.0) return 0.0;
    double integral;
    if (a < 1.0)
      integral =
          inner_piece(1.0, a) - inner_piece(a, a) + outer_piece(2.0, a) - outer_piece(1.0, a);
    else
      integral = outer_piece(2.0, a) - outer_piece(a, a);
    // Close to a = 2 the integral is ~(2-a)^3.5 and the difference above loses its last
    // digits to round-off; it can never be negative.
    return std::max(integral, 0.0);
  }

  double wall_kernel(double d, double h, int dimension)
  {
    const double a = std::fabs(d) / h;
    if (a >= 2.0) return 0.0;
    if (dimension == 2) return 40.0 / (7.0 * pi * h) * line_integral_2d(a);
    return 4.0 / h * plane_integral_3d(a);
  }

  double step_rate(double k, double dt, Stepping stepping)
  {
    if (k <= 0.0) return 0.0;
    if (stepping == Stepping::explicit_euler || dt <= 0.0) return k;
    // (1 - exp(-k dt))/dt, accurate for small k dt; tends to 1/dt for a rigid wall.
    return -std::expm1(-k * dt) / dt;
  }

  double repulsion_shape(double q)
  {
    q = std::fabs(q);
    if (q >= 2.0) return 0.0;
    const double t = 2.0 - q, t2 = t * t;
    return (1.0 + 2.5 * q + 2.0 * q * q) * t2 * t2 * t / 32.0;
  }

  double repulsive_acceleration(double d, double h, double stiffness)
  {
    if (d <= 0.0 || d >= 2.0 * h) return 0.0;
    return stiffness * repulsion_shape(d / h) / d;
  }

  double repulsion_spring_rate(double d, double h, double stiffness)
  {
    if (d <= 0.0 || d >= 2.0 * h) return 0.0;
    const double q = d / h, t = 2.0 - q, t2 = t * t;
    const double minus_q_slope = 7.0 * q * q * (1.0 + 2.0 * q) * t2 * t2 / 32.0;    // -q^2 Phi'
    return stiffness / (h * h) * (repulsion_shape(q) + minus_q_slope) / (q * q);
  }

  double repulsion_limit_rate(double d, double h, double stiffness, double approach_speed)
  {
    const double k = repulsion_spring_rate(d, h, stiffness);
    if (k == 0.0) return 0.0;    // beyond the repulsion's reach (or beyond the wall)
    const double crossing = std::max(approach_speed, 0.0) / d;
    return std::max(k, crossing * crossing);
  }

  double repulsion_time_step_limit(double d, double h, double stiffness, double approach_speed)
  {
    const double rate = repulsion_limit_rate(d, h, stiffness, approach_speed);
    return rate > 0.0 ? 1.0 / std::sqrt(rate) : std::numeric_limits<double>::infinity();
  }

  bool wall_acceleration(const double v[3], const double n[3], double d, double dt,
                         const Parameters &p, double acceleration[3])
  {
    acceleration[0] = acceleration[1] = acceleration[2] = 0.0;
    const double kernel = wall_kernel(d, p.h, p.dimension);
    if (kernel <= 0.0) return false;

    const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    double tangential[3];
    for (int k = 0; k < 3; k++) tangential[k] = v[k] - vn * n[k];

    // Tangential part: the penalty on (v - v^B)_t, two-sided.
    const double ct = step_rate(p.eps_tangential * kernel, dt, p.stepping);
    // Normal part.  Damper, eq. 28: only for a particle moving towards the wall (relative
    // to it).  Repulsive: the repulsion and its critical damper, on both sides.
    double cn = 0.0, push = 0.0;
    if (p.normal == Normal::damper) {
      if (vn < 0.0) cn = step_rate(p.eps * kernel, dt, p.stepping);
    } else {
      push = repulsive_acceleration(d, p.h, p.stiffness);
      cn = step_rate(2.0 * std::sqrt(repulsion_spring_rate(d, p.h, p.stiffness)), dt, p.stepping);
    }

    bool nonzero = false;
    for (int k = 0; k < 3; k++) {
      acceleration[k] = -cn * vn * n[k] - ct * tangential[k];
      if (push != 0.0) acceleration[k] += push * n[k];
      if (acceleration[k] != 0.0) nonzero = true;
    }
    return nonzero;
  }

}    // namespace wall_penalty
}    // namespace sdph
