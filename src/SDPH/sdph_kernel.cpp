#include "sdph_kernel.h"

#include <cmath>

namespace sdph {

double cubic_spline_norm(double h, int dimension)
{
  if (dimension == 2) return 10.0 / (7.0 * M_PI * h * h);
  return 1.0 / (M_PI * h * h * h);
}

double cubic_spline(double r, double h, int dimension)
{
  const double q = r / h;
  const double norm = cubic_spline_norm(h, dimension);
  if (q < 1.0) return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) {
    const double s = 2.0 - q;
    return norm * 0.25 * s * s * s;
  }
  return 0.0;
}

double cubic_spline_derivative(double r, double h, int dimension)
{
  const double q = r / h;
  const double norm = cubic_spline_norm(h, dimension) / h;
  if (q < 1.0) return norm * (-3.0 * q + 2.25 * q * q);
  if (q < 2.0) {
    const double s = 2.0 - q;
    return -norm * 0.75 * s * s;
  }
  return 0.0;
}

double cubic_spline_gradient_factor(double r, double h, int dimension)
{
  const double q = r / h;
  const double norm = cubic_spline_norm(h, dimension) / (h * h);
  if (q < 1.0) return norm * (-3.0 + 2.25 * q);
  if (q < 2.0) {
    const double s = 2.0 - q;
    return -norm * 0.75 * s * s / q;
  }
  return 0.0;
}

double wendland_c2_norm(double h, int dimension)
{
  if (dimension == 2) return 7.0 / (4.0 * M_PI * h * h);
  return 21.0 / (16.0 * M_PI * h * h * h);
}

double wendland_c2(double r, double h, int dimension)
{
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  return wendland_c2_norm(h, dimension) * s * s * s * s * (2.0 * q + 1.0);
}

double wendland_c2_derivative(double r, double h, int dimension)
{
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  return -5.0 * q * wendland_c2_norm(h, dimension) * s * s * s / h;
}

double wendland_c2_gradient_factor(double r, double h, int dimension)
{
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  return -5.0 * wendland_c2_norm(h, dimension) * s * s * s / (h * h);
}

}    // namespace sdph
