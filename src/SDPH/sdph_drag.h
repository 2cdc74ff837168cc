// Gas-solid drag (PHYSICS.md section 5): Gidaspow (1992) blend of Ergun and Wen-Yu with the
// Huilin-Gidaspow switch function, and its average over a grain-diameter distribution
// (paper eq. 20); LAMMPS-free.
#pragma once

namespace sdph {

struct GasTransport {
  double rho_g = 1.225;       // kg/m3
  double mu_g = 1.7895e-5;    // Pa s
};

// Ergun (1952) drag coefficient beta [kg/m3/s] per unit mixture volume (T1-10).
double beta_ergun(double alpha_s, double d, double slip, const GasTransport &gas);
// Wen & Yu (1966) with the Schiller-Naumann drag coefficient (T1-11, T1-12).
double beta_wen_yu(double alpha_s, double d, double slip, const GasTransport &gas);
// Huilin-Gidaspow switch phi (T1-14): 0 dense (Ergun), 1 dilute (Wen-Yu).
double gidaspow_switch(double alpha_s);
// Blended Gidaspow beta (T1-13).
double beta_gidaspow(double alpha_s, double d, double slip, const GasTransport &gas);

// Drag of a group of grains with normally distributed diameters (mean dmean, variance dvar),
// as the solids-volume-weighted mean E[beta(d) V(d)] / E[V(d)] (eq. 20: the force on the
// group is the sum over its grains divided by their mass).  V(d) ~ d^3 in 3-D and ~ d^2 in
// 2-D (sdph_grains.h).  Five-point Gauss-Hermite quadrature; one evaluation when dvar = 0.
// Diameters of the quadrature are kept above 1 % of dmean (the normal law's tail).
double beta_group(double alpha_s, double dmean, double dvar, double slip, int dimension,
                  const GasTransport &gas);

}    // namespace sdph
