/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: SDPH project (smoothed discrete particle hydrodynamics
   package for LAMMPS; see LICENSE and doc/Packages_sdph.rst)
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   SDPH package for LAMMPS: the output of fix fvm/gas that does not touch the atoms: VTK
   files of the grid, the gas state gathered for restart files and repartitions, and the
   global diagnostics of its output vector (doc/fix_fvm_gas.rst "Output").
------------------------------------------------------------------------- */

#ifndef LMP_FVM_GAS_OUTPUT_H
#define LMP_FVM_GAS_OUTPUT_H

#include "sdph_evaporation.h"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sdph {
namespace fvm {

  class Exchange;
  class GasEnergy;
  class GasSolver;
  class KEpsilonTransport;
  class GasSpecies;

  // What fix fvm/gas keeps from gas step to gas step besides the fields, saved with them.
  struct GasRunRecord {
    bool have_state = false;            // the fields hold a solution
    std::int64_t last_gas_step = -1;    // time step of the last gas solve
    double mass_in_total = 0.0, mass_out_total = 0.0;
    double last_imbalance = 0.0, last_res_u = 0.0, last_res_c = 0.0;
    std::int64_t last_force_step = -1;     // time step of the stored coupling forces
    std::int64_t natoms_at_force = -1;     // atom count then
    double heat_to_solids = 0.0;           // J given to the particles of this rank (energy yes)
    double heat_boundary = 0.0;            // J that entered the gas through the box faces (global)
    std::int64_t unconverged_steps = 0;    // gas steps whose SIMPLEC stopped unconverged
    // species: kg of vapour in through the inlets, out through the outlets, deposited by the
    // particles, since the start (global)
    double vapour_in_total = 0.0, vapour_out_total = 0.0, vapour_deposited_total = 0.0;
  };

  // The gas state as one list: a header (grid, record), every field over global slots of
  // (N0+1) x (N1+1) x (N2+1) (cells use [0,N), faces [0,N] along their axis, as fix
  // ttm/grid does), the energy scalars, the species scalars.  On rank 0 only (restart files)
  // or on every rank (a repartition after balance).  With k-epsilon turbulence the fields k,
  // eps and their cell masses follow, and the header's dimension element carries
  // kTurbulentStateFlag (a laminar list is as before, so laminar restarts of older versions
  // stay readable).  Collective.
  std::vector<double> gather_gas_state(GasSolver &solver, GasEnergy *energy, GasSpecies *species,
                                       bool ideal_gas, const GasRunRecord &record, MPI_Comm world,
                                       bool on_every_rank, KEpsilonTransport *turbulence = nullptr);
  // Each rank takes its own block of such a list (the fields' ghosts refilled; the
  // turbulence hands mu_eff to the solver again).  Returns false, changing nothing, when the
  // list is of another grid or other energy / species / ideal-gas / turbulence settings.
  bool load_gas_state(GasSolver &solver, GasEnergy *energy, GasSpecies *species, bool ideal_gas,
                      const double *list, int me, GasRunRecord &record,
                      KEpsilonTransport *turbulence = nullptr);
  constexpr int kTurbulentStateFlag = 100;
  // Whether a gas state list holds k-epsilon fields.
  inline bool gas_state_is_turbulent(const double *list)
  {
    return static_cast<int>(list[3]) >= kTurbulentStateFlag;
  }

  // VTK output: every rank writes its owned cells as one .vti piece; rank 0 writes the .pvti
  // that assembles them and the .pvd time series.  Returns the name of a file that could not
  // be opened on this rank (empty: all written).
  class GasVtkWriter {
   public:
    explicit GasVtkWriter(std::string prefix) : prefix_(std::move(prefix)) {}
    // k-epsilon: k, eps and mu_t of each cell in the files too (nullptr: laminar)
    void set_turbulence(const KEpsilonTransport *turbulence) { turbulence_ = turbulence; }
    // species: the cell fields Y_<name> (vapour mass fraction) and RH_<name> (relative
    // humidity X_v p_abs / p_sat(T_g)) are written too, with these properties
    void set_species_output(const std::string &name, const LiquidProperties &liquid,
                            double absolute_pressure, double air_molar_mass);
    std::string write(const GasSolver &solver, const GasEnergy *energy, const GasSpecies *species,
                      std::int64_t step, double time, MPI_Comm world);
    const std::string &prefix() const { return prefix_; }

   private:
    std::string prefix_;
    const KEpsilonTransport *turbulence_ = nullptr;
    std::vector<std::pair<double, std::string>> series_;
    std::string species_name_;
    LiquidProperties liquid_;
    double absolute_pressure_ = 0.0, air_molar_mass_ = 0.0;
    std::string write_piece(const GasSolver &solver, const GasEnergy *energy,
                            const GasSpecies *species, std::int64_t step, int rank,
                            const int extent[6]) const;
    std::string write_assembly(const GasSolver &solver, const GasEnergy *energy,
                               const GasSpecies *species, std::int64_t step, int nprocs,
                               const std::vector<int> &extents);
  };

  // Plane average of a cell field at a height along the vertical axis (y in 2-D, z in 3-D),
  // interpolated linearly between cell layers; also the mean gas fraction there.  Collective.
  double plane_average(const GasSolver &solver, const std::vector<double> &field, double height,
                       double &alpha_mean, MPI_Comm world);
  // Pressure drop p(lo) - p(hi) between two heights; with alpha_mean the mean gas fraction of
  // the cells whose centres lie between them.  Collective.
  double pressure_drop(const GasSolver &solver, double lo, double hi, double *alpha_mean,
                       MPI_Comm world);
  // Gas momentum sum rho alpha u V over the solved faces, per axis.  Collective.
  void gas_momentum(const GasSolver &solver, double momentum[3], MPI_Comm world);

}    // namespace fvm
}    // namespace sdph

#endif
