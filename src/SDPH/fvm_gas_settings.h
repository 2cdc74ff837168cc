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
   SDPH package for LAMMPS: the settings of fix fvm/gas (doc/fix_fvm_gas.rst,
   doc/fix_fvm_gas_energy.rst) as a plain struct, and their parser.  The fix reads them;
   only the parser knows the keywords.
------------------------------------------------------------------------- */

#ifndef LMP_FVM_GAS_SETTINGS_H
#define LMP_FVM_GAS_SETTINGS_H

#include "sdph_drag.h"
#include "sdph_evaporation.h"
#include "sdph_fvm_grid.h"
#include "sdph_fvm_kepsilon.h"
#include "sdph_fvm_turbulence.h"
#include "sdph_heat.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace sdph {
namespace fvm {

  extern const char *const kFaceNames[6];    // xlo xhi ylo yhi zlo zhi

  // The largest inlet velocity [m/s], of constants and of variables alike: the gas is
  // incompressible (low Mach), so an inlet far beyond the speed of sound is a mistake, and
  // 1e308 would overflow the gas step.
  constexpr double kMaxInletVelocity = 1e4;

  // An inlet velocity: a constant, or an equal-style variable evaluated on gas steps.
  struct VelocitySpec {
    double value = 0.0;
    std::string variable;    // empty: constant
  };

  // The thermal condition of a face or patch (energy yes).
  enum class ThermalKind {
    unset,         // the default of the face type: adiabatic wall, inlet at temp/g
    adiabatic,     // wall without heat flux
    temperature    // fixed wall temperature, or the inlet gas temperature
  };
  struct ThermalSpec {
    ThermalKind kind = ThermalKind::unset;
    double temp = 0.0;
    std::string variable;    // v_name: equal-style variable evaluated on gas steps
  };

  struct PatchSpec {
    int face = 0;
    double lo[2] = {0.0, 0.0}, hi[2] = {0.0, 0.0};
    VelocitySpec velocity;
  };

  struct FaceSpec {
    Bc type = Bc::wall;
    VelocitySpec velocity;    // inlet
    double pressure = 0.0;    // outlet
    ThermalSpec thermal;      // temp/bc
  };

  // Everything the fix's keywords set, with the defaults of the manual pages.
  struct FvmGasSettings {
    bool sdph_atoms = true;    // atom_style sdph, or hybrid sdph sphere (else DEM spheres)
    int nevery = 1;
    int ncells[3] = {0, 0, 0};    // the grid (from cells, or from size and the box)
    double kernel = 1.0;
    double alpha_gas_min = 0.25;    // alpha/gas/min: floor of the cells' gas fraction
    bool two_way = true;
    double rho_s = -1.0;    // rho/s (<= 0: per type from pair sdph/ktgf)
    bool dp_set = false;
    double dp_lo = 0.0, dp_hi = 0.0;
    bool floor_set = false;
    double floor_height = 0.0;
    int vtk_every = 0;
    std::string vtk_prefix;
    std::array<FaceSpec, 6> faces;
    std::vector<PatchSpec> patches;
    double gravity[3] = {0.0, 0.0, 0.0};
    double rho_g = 1.225, mu_g = 1.7895e-5;
    double tolerance = 1e-5;
    int max_iterations = 200;
    double relax = 0.9;
    sdph::DragLaw drag = sdph::beta_gidaspow;                 // drag: a row of sdph::drag_laws()
    sdph::NusseltCorrelation nusselt = sdph::gunn_nusselt;    // nusselt: nusselt_correlations()

    // heat transfer (energy yes)
    bool energy = false;
    double cp_g = 1006.43, k_g = 0.0242, temp_g0 = 293.15, c_s = -1.0;
    std::vector<std::pair<int, ThermalSpec>> temp_patches;    // (patch index from 0, temperature)
    int heat_groupbit = 0;     // heat/group (0: every particle of the fix group)
    bool ideal_gas = false;    // rho/g ideal p_ref M
    double p_ref = 0.0, molar_mass = 0.0;

    // gas turbulence (PHYSICS.md 7b; doc/fix_fvm_gas.rst "Turbulence")
    bool kepsilon = false;                   // turbulence kepsilon (else laminar)
    sdph::KEpsilonConstants k_eps;           // turbulence/constants, turbulence/wall
    TurbulenceInletSpec turbulence_inlet;    // turbulence/inlet I l
    double k_initial = 1e-6;                 // turbulence/initial k eps [m2/s2, m2/s3]
    double eps_initial = -1.0;               // <= 0: C_mu^(3/4) k^(3/2) / l of the inlet l
    // vapour transport (species NAME FILE LIQUID, doc/fix_fvm_gas_energy.rst "Species")
    bool species = false;
    std::string species_name;    // the vapour's name in the output (e.g. H2O)
    std::string liquid_file;     // the liquids file it was read from
    // the liquid (rho_l, h_fg, Antoine, T_vap, T_bp) and its vapour (D_v, M_v, c_p,v)
    sdph::LiquidProperties liquid;
    double species_y0 = 0.0;    // species/init: initial vapour mass fraction
    // species/inlet FACE Y: the inlet's vapour mass fraction (-1: unset, species/init Y)
    double face_y[6] = {-1.0, -1.0, -1.0, -1.0, -1.0, -1.0};
    std::vector<std::pair<int, double>> species_patches;    // (patch index from 0, Y)
  };

  // Parse the keywords of `fix ID group fvm/gas ...` (arg[3..narg)) and check them against
  // the box; errors through LAMMPS's error->all, naming command and keyword.
  FvmGasSettings parse_fvm_gas_settings(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

  // The liquid `name` of a liquids file (potentials/sdph_liquids.sdph, found like a potential
  // file), read on rank 0 and broadcast, parsed and validated by sdph::parse_liquid_properties;
  // an error stops every rank with "ERROR: <where>: ..." (collective).
  sdph::LiquidProperties read_liquid_properties(LAMMPS_NS::LAMMPS *lmp, const std::string &file,
                                                const std::string &name, const std::string &where);

}    // namespace fvm
}    // namespace sdph

#endif
