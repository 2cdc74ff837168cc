// Cubic B-spline SPH kernel (Monaghan 2005), PHYSICS.md section 2; LAMMPS-free.
#pragma once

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

}    // namespace sdph
