#include "sdph_schumann.h"

#include <cmath>

namespace sdph {

namespace {

  // exp(-y - s) I_0(2 sqrt(y s)) without overflow: I_0(z) e^{-z} is bounded, so combine the
  // exponents first (the scaled Bessel function of the series below).
  double integrand(double y, double s)
  {
    const double z = 2.0 * std::sqrt(y * s);
    if (z < 700.0) return std::exp(-y - s) * std::cyl_bessel_i(0.0, z);
    // large z: I_0(z) ~ e^z / sqrt(2 pi z) (1 + 1/(8z) + 9/(128 z^2))
    const double series = 1.0 + 1.0 / (8.0 * z) + 9.0 / (128.0 * z * z);
    return std::exp(z - y - s) * series / std::sqrt(2.0 * M_PI * z);
  }

}    // namespace

double schumann_j(double x, double y)
{
  if (x <= 0.0) return 1.0;
  // composite Simpson on [0, x]; the integrand is smooth and bounded by 1
  const int intervals = 2 * (200 + static_cast<int>(50.0 * x));
  const double step = x / intervals;
  double sum = integrand(y, 0.0) + integrand(y, x);
  for (int k = 1; k < intervals; k++) sum += (k % 2 ? 4.0 : 2.0) * integrand(y, k * step);
  return 1.0 - sum * step / 3.0;
}

double schumann_gas(double xi, double eta)
{
  if (eta < 0.0) return 0.0;
  return schumann_j(xi, eta);
}

double schumann_solid(double xi, double eta)
{
  if (eta < 0.0) return 0.0;
  return 1.0 - schumann_j(eta, xi);
}

}    // namespace sdph
