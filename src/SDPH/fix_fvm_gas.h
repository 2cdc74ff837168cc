/* -*- c++ -*- ----------------------------------------------------------
   SDPH package for LAMMPS: smoothed discrete particle hydrodynamics.
   fix fvm/gas: embedded finite-volume gas solver on a Cartesian grid split over the MPI
   ranks like the atoms, coupled both ways with an atom group (atom_style sdph or DEM
   spheres); see doc/fix_fvm_gas.rst and PHYSICS.md sections 4, 5 and 8.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fvm/gas,FixFVMGas);
// clang-format on
#else

#ifndef LMP_FIX_FVM_GAS_H
#define LMP_FIX_FVM_GAS_H

#include "fix.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sdph {
namespace fvm {
  class GasSolver;
  class GasEnergy;
  class Exchange;
  struct GenericStencils;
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

 private:
  enum class Mode { sdph, dem };
  Mode mode;
  int nevery;
  int ncells[3];
  double cell_size[3];
  bool by_size;
  double kernel;
  double alpha_min;
  bool two_way;
  double rho_s_keyword;
  double dp_lo, dp_hi;
  bool dp_set;
  double floor_height = 0.0;    // keyword floor: no solids deposit below this grid plane
  bool floor_set = false;
  int floor_layer = 0;    // its global index along the vertical axis (0: no floor)
  int vtk_every;
  std::string vtk_prefix;
  std::vector<std::pair<double, std::string>> vtk_series;

  // boundary specification (6 faces) and the equal-style variables of inlet velocities
  struct VelocitySpec {
    double value = 0.0;
    std::string variable;    // empty: constant
  };
  struct PatchSpec {
    int face;
    double lo[2], hi[2];
    VelocitySpec velocity;
  };
  int bc_type[6];
  VelocitySpec bc_velocity[6];
  double bc_pressure[6];
  std::vector<PatchSpec> patches;
  double gravity[3];
  double rho_g, mu_g;
  double tolerance;
  int max_iterations;
  double relax;

  std::unique_ptr<sdph::fvm::Exchange> exchange;
  std::unique_ptr<sdph::fvm::GasSolver> solver;
  bool have_state;         // gas fields hold a solution (else alpha_old comes from the atoms)
  bigint last_gas_step;    // time step of the last gas solve

  // diagnostics
  double mass_in_total, mass_out_total, last_imbalance, last_res_u, last_res_c;
  int last_iterations, last_pressure_iterations;
  // this rank's part of the last coupling's force on the gas group and clamped cells,
  // summed over the ranks only when an output asks (compute_vector is collective), not on
  // every step
  double coupling_partial[4];    // force x y z, clamped cells
  double coupling_total[4];
  bool coupling_summed;
  void record_coupling_force(const double fsum[3]);
  const double *coupling_totals();

  std::vector<double> work_s;    // deposit buffer
  // per coupled particle: stencils, drag and gas state of one coupling pass; kept from step
  // to step so that its storage is allocated once
  struct ParticleCoupling;
  std::vector<ParticleCoupling> pcs;
  // their stencils' generic form (3-D; in 2-D only for the outer ghost layers of the block)
  std::vector<sdph::fvm::GenericStencils> pcs_generic;

  // Per atom: the coupling force and the dtheta source applied at step last_force_step.
  // A run's setup at that same step (a second `run`, or after read_restart) re-applies
  // them instead of recomputing from the full-step velocity, so that split runs continue
  // exactly like unbroken ones.
  double **stored;
  bigint last_force_step;
  bigint natoms_at_force;          // atom count when the forces were stored
  double signature_at_force[2];    // position_signature at the end of the last run (NaN: unknown)
  void position_signature(double *signature) const;
  static constexpr int kStored = 5;    // force (3), dtheta source, heat into the particle [W]

  // heat transfer (energy yes; doc/fix_fvm_gas.rst "Heat transfer", PHYSICS.md section 6)
  bool energy;
  double cp_g, k_g, temp_g0, c_s_keyword;
  struct ThermalSpec {
    int kind = 0;    // 0: default, 1: adiabatic wall, 2: temperature
    double temp = 0.0;
    std::string variable;    // v_name: equal-style variable evaluated on gas steps
  };
  ThermalSpec temp_bc[6];
  std::vector<std::pair<int, ThermalSpec>> temp_patches;    // (patch index from 0, temperature)
  std::vector<std::pair<int, int>> patch_where;             // patch index -> (face, index)
  std::string first_energy_keyword;
  int heat_groupbit;    // particles that exchange heat with the gas (heat_group, default all)
  std::unique_ptr<sdph::fvm::GasEnergy> energy_eq;
  double heat_to_solids;    // J given to the particles of this rank (summed on output)
  double heat_boundary;     // J that entered the gas through the box faces (global)
  int last_substeps;
  // rho_g ideal p_ref M: low-Mach ideal-gas density p_ref M / (R T_g) (needs energy yes)
  bool ideal_gas;
  double p_ref, molar_mass;
  // DEM spheres (energy yes): the temperature is the custom per-atom d_temp of fix
  // property/atom; this fix integrates it (trapezoidal, like fix sdph does temp)
  double *particle_temp() const;
  // dmean: the per-atom mean diameters of atom_style sdph, nullptr for DEM spheres
  double particle_diameter(int i, const double *dmean) const;
  const double *sdph_dmean() const;
  int energy_keyword(int narg, char **arg, int iarg);
  void create_energy();
  void update_inlet_temperatures(bool constants_only);
  const double *pair_c_s() const;
  double particle_c_s(int i, const double *c_s_type) const;
  double energy_vector(int n);

  void create_grid();
  // the cells of each rank along each axis, from the subdomain split (comm->xsplit, ...)
  std::array<std::vector<int>, 3> cell_bounds() const;
  std::array<std::vector<int>, 3> grid_bounds;    // those the grid was made with
  void require_ghost_width(const std::array<std::vector<int>, 3> &bounds, bool rebalanced) const;
  void follow_decomposition();
  std::vector<double> global_state(bool on_every_rank);
  void load_state(const double *list);
  void update_inlets(bool constants_only = false);
  void couple(bool allow_solve);
  double particle_rho_s(int i, const double *rho_s_type) const;
  void check_finite(const char *where);
  void write_vtk();
  double plane_average(const std::vector<double> &f, double height, double &alpha_mean) const;
  void gas_momentum(double *mom) const;
  double pressure_drop(double *alpha_mean) const;

 public:
  // Read access to the gas solver (grid block and fields), for compute fvm/bubble.
  const sdph::fvm::GasSolver *gas_solver() const { return solver.get(); }
  // The gas energy equation (energy yes; nullptr otherwise).
  const sdph::fvm::GasEnergy *gas_energy() const { return energy_eq.get(); }
};

}    // namespace LAMMPS_NS

#endif
#endif
