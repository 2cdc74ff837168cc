// Schumann's (1929) analytic solution for a packed bed heated by a gas stream; LAMMPS-free.
// Reference solution for the coupled gas-solids heat-transfer test (issue: heat transfer).
//
// Gas of temperature T_in enters at x = 0 a bed of solids at T_0, superficial velocity U.
// With no conduction and the gas heat capacity in the bed neglected against the transport
// term (Schumann's assumptions), in the variables
//   xi  = h_v x / (rho_g c_g U)                          (bed length in transfer units)
//   eta = h_v (t - x / u_i) / ((1 - eps) rho_s c_s)       (time in transfer units)
// (h_v the volumetric coefficient, u_i = U / eps the interstitial velocity), the scaled
// temperatures theta = (T - T_0) / (T_in - T_0) obey
//   d theta_g / d xi = theta_s - theta_g,  d theta_s / d eta = theta_g - theta_s,
//   theta_g(0, eta) = 1, theta_s(xi, 0) = 0,
// solved by the Anzelius-Schumann function
//   J(x, y) = 1 - int_0^x exp(-y - s) I_0(2 sqrt(y s)) ds
// as theta_g = J(xi, eta), theta_s = 1 - J(eta, xi).
#pragma once

namespace sdph {

double schumann_j(double x, double y);
double schumann_gas(double xi, double eta);      // theta_g; 0 for eta < 0 (front not arrived)
double schumann_solid(double xi, double eta);    // theta_s; 0 for eta < 0

}    // namespace sdph
