// Gas energy equation (T1-15) of SDPH-FVM on the gas solver's grid (PHYSICS.md section 6);
// LAMMPS-free.
//
//   d(alpha_g rho_g c_p T_g)/dt + div(alpha_g rho_g c_p v_g T_g)
//       = div(alpha_g k_g grad T_g) + sum_i h_gs,i (T_s,i - T_g)
//
// Discretisation (doc/fix_fvm_gas.rst, "Heat transfer"):
//  - cell-centred T_g on the solver's pressure cells, finite volumes in conservative form;
//  - the face mass fluxes are those of the gas step, F = rho_g alpha_face u A (the same
//    expression the solver's mass balance uses), held constant over the gas step; the gas
//    fraction of the cells goes linearly from the previous step's to the current one;
//  - explicit (forward Euler) in time, first-order upwind convection, central conduction,
//    sub-cycled inside the gas step so that every cell keeps a positive weight on its own old
//    value (bounded, no new extrema);
//  - the interphase heat arrives as an *energy* per cell [J] (deposited by the particles with
//    the same weights that interpolate T_g back to them), added as it is.
// Because every face flux is added to one cell and subtracted from the other, and the heat
// from the particles is added as an energy, the total gas enthalpy changes by exactly the
// boundary fluxes plus the deposited heat, to round-off, whatever the sub-cycling.
//
// Ideal gas (low-Mach form, doc/fix_fvm_gas_energy.rst "Ideal-gas density"): rho_g =
// p_ref M / (R T_g) per cell, p_ref the constant thermodynamic pressure (the domain needs an
// outlet), the solver's pressure the dynamic part.  set_ideal_density() gives the solver the
// density of the current T before a gas step (lagged by one gas step), inlets the density at
// their inlet temperature.  The energy step then uses the cell mass alpha rho V of the
// solver's continuity: it goes linearly from the previous step's alpha_prev rho_prev V to the
// current alpha rho V, so a uniform temperature stays uniform as the gas expands.
#pragma once

#include "sdph_evaporation.h"
#include "sdph_fvm_solver.h"

#include <array>
#include <vector>

namespace sdph {
namespace fvm {

  // Thermal boundary condition of one box face.  Walls: adiabatic (no flux) or at a fixed
  // temperature (conduction through the half cell next to the wall).  Inlets: the gas enters
  // at `temp`, or at patch_temp[p] through patch p (same patch order as FaceBc::patches).
  // Outlets: zero gradient (the gas leaves at the temperature of its cell).
  struct ThermalBc {
    bool fixed = false;    // wall only: fixed temperature instead of adiabatic
    double temp = 0.0;     // wall (fixed) or inlet temperature [K]
    std::vector<double> patch_temp;
  };

  constexpr double kGasConstant = kUniversalGasConstant;    // J/mol/K, one R for the package

  // Density of an ideal gas at pressure p [Pa], molar mass M [kg/mol], temperature T [K].
  inline double ideal_gas_density(double p, double molar_mass, double temp)
  {
    return p * molar_mass / (kGasConstant * temp);
  }

  struct EnergyReport {
    int substeps = 0;
    double boundary_heat = 0.0;     // J that entered the gas through the box faces in this step
    double deposited_heat = 0.0;    // J deposited by the particles in this step
  };

  class GasEnergy {
   public:
    GasEnergy(const GasSolver &solver, double cp, double k, double initial_temp,
              const std::array<ThermalBc, 6> &bc);

    // Advance T over the gas step dt with the solver's current velocities and face fractions,
    // the cell gas fraction going from alpha_prev to solver.alpha.  Adds `pending` [J per
    // cell, owned cells] and clears it; sets alpha_prev = solver.alpha and fills the ghosts of
    // T.
    EnergyReport step(double dt);

    // Halo exchange of T plus its boundary ghosts (inlet temperature, or the cell's own).
    void update_ghosts();
    // Owned enthalpy of the gas relative to 0 K, sum alpha rho c_p T V [J] (not summed over
    // ranks).
    double local_enthalpy() const;
    // Owned sums of alpha V T and alpha V (for the mean gas temperature).
    void local_means(double &alpha_v_t, double &alpha_v) const;
    // Inlet temperature of boundary face slot ijk (the patch of GasSolver::inlet_patch).
    double inlet_temperature(int axis, int side, const int ijk[3]) const;
    // Ideal gas: set solver.rho (and the inlet densities, at the inlet temperatures) from T
    // at the thermodynamic pressure p_ref [Pa] and molar mass [kg/mol], and mark the
    // solver's density variable.  `solver` must be the solver this equation was made with.
    void set_ideal_density(GasSolver &solver, double p_ref, double molar_mass) const;

    const GasSolver &s;
    double cp, k;
    std::array<ThermalBc, 6> bc;
    std::vector<double> T;             // cell temperature [K]
    std::vector<double> alpha_prev;    // cell gas fraction at which T was last advanced
    std::vector<double> rho_prev;      // cell gas density at which T was last advanced
    std::vector<double> pending;       // J per cell waiting for the next gas step

   private:
    std::vector<double> energy, flux_sum, outflow, conductance;
    double capacity(std::size_t q, double w) const;
    double face_flux(int d, int i, int j, int kk, double alpha_low, double alpha_high,
                     double &draw_low, double &draw_high, bool &boundary) const;
    int substep_count(double dt);
    void substep(int m, int nsub, double h, double sums[2]);
  };

}    // namespace fvm
}    // namespace sdph
