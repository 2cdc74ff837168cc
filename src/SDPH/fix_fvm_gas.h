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
   SDPH package for LAMMPS: fix fvm/gas, the embedded finite-volume gas solver on a
   Cartesian grid split over the MPI ranks like the atoms, coupled both ways with an atom
   group (atom_style sdph or DEM spheres); doc/fix_fvm_gas.rst, PHYSICS.md sections 4-8.
   The style class is glue: the keywords are parsed by fvm_gas_settings, the halo exchange
   is fvm_mpi_exchange, the output fvm_gas_output, and the physics lives in the LAMMPS-free
   units sdph_fvm_solver, sdph_fvm_energy, sdph_fvm_species, sdph_fvm_coupling,
   sdph_interphase, sdph_drag and sdph_heat.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fvm/gas,FixFVMGas);
// clang-format on
#else

#ifndef LMP_FIX_FVM_GAS_H
#define LMP_FIX_FVM_GAS_H

#include "fix.h"
#include "fvm_gas_output.h"
#include "fvm_gas_settings.h"
#include "sdph_evaporation.h"
#include "sdph_fvm_coupling.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sdph {
namespace fvm {
  class GasEnergy;
  class GasSpecies;
}    // namespace fvm
}    // namespace sdph

namespace LAMMPS_NS {

class FixFVMGas : public Fix {
 public:
  FixFVMGas(class LAMMPS *, int, char **);
  ~FixFVMGas() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_run() override;
  void initial_integrate(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // Read access to the gas solver (grid block and fields), for compute fvm/bubble.
  const sdph::fvm::GasSolver *gas_solver() const { return solver.get(); }
  // The gas is solved every this many steps.
  int gas_every() const { return set.nevery; }
  // The gas energy equation (energy yes; nullptr otherwise).
  const sdph::fvm::GasEnergy *gas_energy() const { return energy_eq.get(); }
  // The vapour transport (species; nullptr otherwise).
  const sdph::fvm::GasSpecies *gas_species() const { return species_eq.get(); }
  // The absolute pressure of the gas for the vapour's partial pressure X_v p_abs (PHYSICS.md
  // section 7): p_ref of rho/g ideal, else one standard atmosphere.
  double absolute_pressure() const;
  // The molar mass of the dry gas the vapour mixes with (X_v, M_mix): that of rho/g ideal, else
  // dry air's.
  double air_molar_mass() const;

 private:
  sdph::fvm::FvmGasSettings set;
  int floor_layer = 0;    // global index of the floor plane along the vertical axis (0: none)

  std::unique_ptr<sdph::fvm::Exchange> exchange;
  std::unique_ptr<sdph::fvm::GasSolver> solver;
  std::unique_ptr<sdph::fvm::GasEnergy> energy_eq;
  // turbulence kepsilon (nullptr: laminar), the particles' beta and alpha_s rho_s per cell
  // for its Pi_k, Pi_eps, and the clips of k and eps since the fix was made
  std::unique_ptr<sdph::fvm::KEpsilonTransport> turbulence;
  sdph::fvm::ParticleTurbulenceSources particle_turbulence;
  double turbulence_clips[2] = {0.0, 0.0};
  std::unique_ptr<sdph::fvm::GasSpecies> species_eq;
  std::unique_ptr<sdph::fvm::GasVtkWriter> vtk;
  std::array<std::vector<int>, 3> grid_bounds;    // the cells of each rank the grid was made with
  sdph::fvm::GasRunRecord record;
  int last_iterations = 0, last_pressure_iterations = 0, last_substeps = 0;
  // the gas steps of the current run, and those of them whose SIMPLEC did not converge
  bigint gas_steps_this_run = 0, unconverged_at_run_start = 0;
  double worst_residuals[2] = {0.0, 0.0};

  // this rank's part of the last coupling's force on the gas group and clamped cells,
  // summed over the ranks only when an output asks (compute_vector is collective), not on
  // every step
  double coupling_partial[4] = {0.0, 0.0, 0.0, 0.0};    // force x y z, clamped cells
  double coupling_total[4] = {0.0, 0.0, 0.0, 0.0};
  bool coupling_summed = true;
  void record_coupling_force(const double fsum[3]);
  const double *coupling_totals();

  // the buffers of a coupling pass, allocated once: cell fields, the drag handed to the gas
  // step, the pressure gradient read back, and per coupled particle its stencils, drag and
  // gas state (their generic 3-D form apart, so that the compact ones are dense)
  std::vector<double> cell_solids, cell_gas_fraction, cell_heat_rate;
  sdph::fvm::DragSources drag;
  sdph::fvm::FaceFields pressure_gradient;
  struct ParticleCoupling;
  std::vector<ParticleCoupling> pcs;
  std::vector<sdph::fvm::GenericStencils> pcs_generic;
  std::vector<double> heat_now, conductance;

  // Per atom: the coupling force and the dtheta source applied at record.last_force_step.
  // A run's setup at that same step (a second `run`, or after read_restart) re-applies
  // them instead of recomputing from the full-step velocity, so that split runs continue
  // exactly like unbroken ones.
  // Evaporation (wet groups with species) adds: the momentum of the vapour released since the
  // last gas step (handed to the gas with the drag), the latent heat held by the vapour the
  // atom released (h_fg,0 v, cumulative) and its condensation clips.
  enum StoredColumn {
    kForceX,
    kForceY,
    kForceZ,
    kThetaSource,
    kHeat,
    kVapourMomentumX,
    kVapourMomentumY,
    kVapourMomentumZ,
    kLatentHeld,
    kClips,
    // the coupling state of the last gas step (every N > 1, energy no: the particles' drag
    // between gas steps, see `couple_between_gas_steps`), and whether it is set (0: the atom
    // is new since, or came from a restart file of an earlier version)
    kGasVelocityX,
    kGasVelocityY,
    kGasVelocityZ,
    kPressureGradientX,
    kPressureGradientY,
    kPressureGradientZ,
    kDrag,
    kBeta,
    kSolidsVolume,
    kHaveCouplingState,
    kStored
  };
  double **stored = nullptr;
  double signature_at_force[2];    // position_signature at the end of the last run (NaN: unknown)
  void position_signature(double *signature) const;
  bool reapply_stored_forces();

  // the per-atom arrays one coupling pass reads and writes, looked up once per pass (the
  // dynamic_cast of the atom style showed in the profile of the coupling loops)
  struct AtomArrays;
  AtomArrays atom_arrays() const;
  double *particle_temp() const;
  const double *pair_c_s() const;
  const double *pair_rho_s() const;
  double particle_c_s(int i, const double *c_s_type) const;
  double particle_rho_s(int i, const AtomArrays &a) const;

  // evaporation of wet groups (species; PHYSICS.md section 7, doc/fix_fvm_gas_energy.rst)
  struct VapourField {
    const sdph::LiquidProperties *liquid = nullptr;    // nullptr: no species, no evaporation
    std::vector<double> *pending = nullptr;            // kg of vapour per cell for the gas step
    double absolute_pressure = 0.0;
  };
  VapourField vapour_field() const;
  bool evaporating() const;
  double core_density(int i, const AtomArrays &a) const;
  void check_wet_atoms();
  void check_fix_order() const;
  void evaporate();
  void release_vapour(const ParticleCoupling &pc, const AtomArrays &a, const VapourField &vf,
                      int &boiling);
  int boiling_last_step = 0;      // this rank's boiling groups at the last evaporation
  bool have_wet_atoms = false;    // the fix group held wet groups at the run's setup
  double evaporation_vector(int n);

  // the steps of a coupling pass (couple)
  void couple(bool allow_solve);
  bool couple_between_gas_steps(bool allow_solve, bool gas_step) const;
  void apply_stored_coupling(const AtomArrays &a);
  void add_coupling_force(int i, double k, const double *ug, const double *vstar, double vs,
                          const double *gradp, double beta, const AtomArrays &a, double fsum[3]);
  std::size_t make_stencils(const AtomArrays &a, bool only_without_state = false);
  void deposit_gas_fraction(std::size_t npc);
  void interpolate_gas_state(std::size_t npc, const sdph::fvm::FaceFields &u_gas,
                             const AtomArrays &a);
  void compute_drag(std::size_t npc, const AtomArrays &a);
  void deposit_drag(std::size_t npc);
  void exchange_heat(std::size_t npc, bool allow_solve, const AtomArrays &a);
  void advance_gas();
  void advance_species(double dt_gas);
  void apply_to_particles(std::size_t npc, bool allow_solve, const AtomArrays &a);

  void create_grid();
  void create_energy();
  void create_turbulence();
  void advance_turbulence(double dt_gas);
  void deposit_turbulence_sources(std::size_t npc);
  double turbulence_vector(int n);
  void create_species();
  void set_ideal_density();
  // the cells of each rank along each axis, from the subdomain split (comm->xsplit, ...)
  std::array<std::vector<int>, 3> cell_bounds() const;
  void stencil_outside_grid(int i, const double *x) const;    // error->one with the extents
  void require_ghost_width(const std::array<std::vector<int>, 3> &bounds, bool rebalanced) const;
  void follow_decomposition();
  void load_state(const double *list);
  void update_inlets(bool constants_only = false);
  void update_inlet_temperatures(bool constants_only);
  void check_variables() const;
  void check_vtk_directory() const;
  void check_particle_temperatures() const;
  void check_finite(const char *where);
  void require_finite_cells(const std::vector<double> &field, const char *what);
  double energy_vector(int n);
  double species_vector(int n);
};

}    // namespace LAMMPS_NS

#endif
#endif
