// Pair conductivities of the SPH conduction sums (Cleary & Monaghan 1999; PHYSICS.md
// section 2); LAMMPS-free.  The pair sums
//   (1/rho_i) div(k grad q)_i = sum_j m_j / (rho_i rho_j) K_ij (q_i - q_j)
//                               (r_ij . grad_i W_ij) / (r_ij^2 + eta^2)
// with K_ij one of the two below; for k_i = k_j = k both are 2 k.
#pragma once

namespace sdph {

// Heat of the grains (paper eq. 16): K_ij = 4 k_i k_j / (k_i + k_j), twice the harmonic mean
// (the poorer conductor limits the flux; right for a jump in material).  0 when both are 0.
inline double harmonic_pair_conductivity(double k_i, double k_j)
{
  const double sum = k_i + k_j;
  return sum > 0.0 ? 4.0 * k_i * k_j / sum : 0.0;
}

// Granular temperature: K_ij = k_i + k_j, twice the arithmetic mean.  k_Theta ~ sqrt(Theta)
// vanishes at a particle at rest, where the harmonic mean would be 0 too: fluctuation energy
// could never diffuse into a quiescent region (PHYSICS.md section 2).  V: a double, or the
// pair sdph/ktgf's two-pair Lanes.
template <class V> inline V arithmetic_pair_conductivity(V k_i, V k_j)
{
  return k_i + k_j;
}

}    // namespace sdph
