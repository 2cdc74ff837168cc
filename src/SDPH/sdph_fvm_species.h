// Vapour species transport (paper eq. 10 with the gas fraction, PHYSICS.md section 7) on the
// gas solver's grid; LAMMPS-free.
//
//   d(alpha_g rho_g Y)/dt + div(alpha_g rho_g v_g Y) = div(alpha_g rho_g D_v grad Y) + S
//
// Y is the vapour mass fraction of the gas, S [kg/m3/s] the vapour the particles release.
// Discretisation: that of the gas energy (sdph_fvm_energy.h, doc/fix_fvm_gas_energy.rst):
//  - cell-centred Y on the solver's pressure cells, finite volumes in conservative form, with
//    the face mass fluxes F = rho_face alpha_face u A of the gas step (GasSolver::mass_flux),
//    held over the step; the cell's gas mass alpha rho V goes linearly from the previous
//    step's to the current one, as in the solver's continuity (which carries S as a source:
//    DragSources::mass), so a uniform Y stays uniform when vapour of that Y is added;
//  - explicit in time, first-order upwind convection, central diffusion with the face
//    coefficient alpha_face rho_face D_v A / h, sub-cycled so that every cell keeps a
//    positive weight on its own old value (bounded, no new extrema);
//  - the vapour from the particles arrives as a *mass* per cell [kg] in `pending`.
// Boundaries: walls take no vapour flux; inlets bring the gas at the inlet's Y (per face and
// per patch); outlets let the gas leave with its cell's Y (zero gradient).  Every face flux is
// added to one cell and subtracted from the other, so the vapour in the box changes by
// exactly (in through inlets) - (out through outlets) + deposited, to round-off.
#pragma once

#include "sdph_evaporation.h"
#include "sdph_fvm_solver.h"

#include <array>
#include <vector>

namespace sdph {
namespace fvm {

  class GasEnergy;

  // Relative humidity of gas of vapour mass fraction y at temperature T [K] and absolute
  // pressure p_abs [Pa]: the vapour's partial pressure X_v p_abs over p_sat(T) (Antoine,
  // PHYSICS.md section 7); above 1 for supersaturated gas.
  double relative_humidity(const LiquidProperties &liquid, double y, double temp, double p_abs,
                           double air_molar_mass);

  // Species condition of one box face: the vapour mass fraction of the gas entering through
  // an inlet face, or through its patch p (same patch order as FaceBc::patches).  Walls and
  // outlets take none.
  struct SpeciesBc {
    double y = 0.0;
    std::vector<double> patch_y;
  };

  struct SpeciesReport {
    int substeps = 0;
    double inflow = 0.0;       // kg of vapour that entered through inlets in this step
    double outflow = 0.0;      // kg of vapour that left through outlets in this step (net)
    double deposited = 0.0;    // kg of vapour deposited by the particles in this step
  };

  class GasSpecies {
   public:
    // diffusivity D_v [m2/s] of the vapour in the gas, initial mass fraction y0
    GasSpecies(const GasSolver &solver, double diffusivity, double initial_y,
               const std::array<SpeciesBc, 6> &bc);

    // Advance Y over the gas step dt with the solver's current velocities, face fractions and
    // densities, the cell gas mass going from the previous step's (alpha_prev rho_prev) to the
    // solver's (alpha rho).  Adds `pending` [kg per cell, owned cells] and clears it; sets
    // alpha_prev, rho_prev to the solver's and fills the ghosts of Y.  Call it after the
    // solver's step of the same dt, whose continuity took pending / dt as its mass source.
    SpeciesReport step(double dt);

    // Halo exchange of Y (between ranks and periodic images).
    void update_ghosts();
    // Owned vapour sum alpha rho Y V plus the pending vapour [kg] (not summed over ranks).
    double local_vapour_mass() const;
    // Vapour mass fraction of the gas entering through boundary face slot ijk.
    double inlet_mass_fraction(int axis, int side, const int ijk[3]) const;
    // The mass source of the solver's continuity for the coming step of length dt: pending /
    // dt [kg/s per cell] into `mass` (sized to the block).
    void mass_source(double dt, std::vector<double> &mass) const;
    // Ideal gas with vapour (PHYSICS.md section 7): the solver's density from the energy
    // equation's T and the mixture molar mass of Y, rho = p_ref M_mix / (R T),
    // M_mix = 1 / (Y/M_v + (1-Y)/M_air); inlets at their temperature and mass fraction.
    // Marks the solver's density variable.  `solver` must be the one both were made with.
    void set_ideal_density(GasSolver &solver, const GasEnergy &energy, double p_ref,
                           double air_molar_mass, double vapour_molar_mass) const;

    const GasSolver &s;
    double diffusivity;
    std::array<SpeciesBc, 6> bc;
    std::vector<double> Y;             // cell vapour mass fraction
    std::vector<double> alpha_prev;    // cell gas fraction at which Y was last advanced
    std::vector<double> rho_prev;      // cell gas density at which Y was last advanced
    std::vector<double> pending;       // kg of vapour per cell waiting for the next gas step

   private:
    std::vector<double> flux_sum, draw_sum;
    double cell_mass(std::size_t q, double w) const;
    double face_flux(int d, int i, int j, int kk, double alpha_low, double alpha_high,
                     double &draw_low, double &draw_high, int &boundary_kind) const;
    int substep_count(double dt);
    void substep(int m, int nsub, double h, double sums[3]);
  };

}    // namespace fvm
}    // namespace sdph
