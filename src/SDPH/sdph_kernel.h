// SPH kernels, support 2h: the cubic B-spline (Monaghan 2005; PHYSICS.md section 2) and,
// as an option, the Wendland C2 kernel (Wendland 1995, Dehnen & Aly 2012); LAMMPS-free.
#pragma once

#include "sdph_lanes.h"

#include <algorithm>
#include <cmath>

namespace sdph {

// Normalisation sigma_D of the cubic B-spline with smoothing length h (support 2h):
// 10/(7 pi h^2) in 2-D, 1/(pi h^3) in 3-D.  `dimension` is 2 or 3.
double cubic_spline_norm(double h, int dimension);

// W(r, h) = sigma_D * { 1 - 3/2 q^2 + 3/4 q^3   (0 <= q < 1)
//                       1/4 (2 - q)^3           (1 <= q < 2)
//                       0                       (q >= 2) },   q = r/h.
double cubic_spline(double r, double h, int dimension);

// dW/dr (<= 0).  The kernel gradient is grad_i W_ij = (x_i - x_j) / r * dW/dr.
double cubic_spline_derivative(double r, double h, int dimension);

// (1/r) dW/dr, finite at r = 0 (coincident particles): grad_i W_ij = (x_i - x_j) * this.
double cubic_spline_gradient_factor(double r, double h, int dimension);

// Wendland C2 with support 2h: W = a_D (1 - q/2)^4 (2q + 1), a_D = 7/(4 pi h^2) in 2-D,
// 21/(16 pi h^3) in 3-D.  Its Fourier transform is positive, so it has no pairing /
// compressive instability at large h / dx (Dehnen & Aly 2012), unlike the B-spline.
double wendland_c2_norm(double h, int dimension);    // a_D
double wendland_c2(double r, double h, int dimension);
double wendland_c2_derivative(double r, double h, int dimension);
double wendland_c2_gradient_factor(double r, double h, int dimension);

enum class Kernel { CubicSpline, WendlandC2 };
// (1/r) dW/dr of the chosen kernel
inline double kernel_gradient_factor(Kernel kernel, double r, double h, int dimension)
{
  return kernel == Kernel::CubicSpline ? cubic_spline_gradient_factor(r, h, dimension)
                                       : wendland_c2_gradient_factor(r, h, dimension);
}

// (1/r) dW/dr of one kernel for a fixed h and dimension, for pair loops: the constants that
// depend on h only (normalisation, 1/h) are computed once, and the call is inline, so the
// loop pays one sqrt and a few multiplications per pair.  Same values as
// kernel_gradient_factor up to round-off (1/h is multiplied, not divided).
template <Kernel K> class GradientFactor {
 public:
  GradientFactor(double h, int dimension) :
      inv_h(1.0 / h),
      coefficient(K == Kernel::WendlandC2 ? -5.0 * wendland_c2_norm(h, dimension) / (h * h)
                                          : cubic_spline_norm(h, dimension) / (h * h))
  {
  }

  // rsq = r^2; zero for r >= 2h.  V: a double, or Lanes (sdph_lanes.h) for two pairs
  template <class V> V operator()(V rsq) const
  {
    const V q = lane_sqrt(rsq) * inv_h;
    if constexpr (K == Kernel::WendlandC2) {
      // -5 a_D / h^2 (1 - q/2)^3, the clamp makes it 0 beyond the support without a branch
      const V s = lane_max(1.0 - 0.5 * q, V{});
      return coefficient * s * s * s;
    } else {
      // sigma_D / h^2 {-3 + 9/4 q  (q < 1);  -3/4 (2 - q)^2 / q  (1 <= q < 2)}, both
      // branches evaluated and one selected: which one a neighbour needs is unpredictable,
      // and a missed branch costs more than the division (the unused -inf at q = 0 is
      // discarded); the clamp gives (-)0 beyond the support
      const V inner = coefficient * (-3.0 + 2.25 * q);
      const V s = lane_max(2.0 - q, V{});
      const V outer = -coefficient * 0.75 * s * s / q;
      return q < 1.0 ? inner : outer;
    }
  }

 private:
  double inv_h, coefficient;
};

}    // namespace sdph
