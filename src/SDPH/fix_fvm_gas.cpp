/* ----------------------------------------------------------------------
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
   SDPH package for LAMMPS: fix fvm/gas (doc/fix_fvm_gas.rst).
   The grid is split over the ranks like the atoms: every rank owns the cells whose centres
   lie in its sub-domain plus kGhost ghost layers, exchanged with the six brick neighbours
   (comm->procneigh) by fvm_mpi_exchange.  A coupling pass (couple) is the numbered steps of
   PHYSICS.md section 8, each a call into the LAMMPS-free units.
------------------------------------------------------------------------- */

#include "fix_fvm_gas.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "timer.h"
#include "update.h"
#include "variable.h"

#include "fvm_mpi_exchange.h"
#include "sdph_drag.h"
#include "sdph_fvm_cell_scalar.h"
#include "sdph_fvm_energy.h"
#include "sdph_fvm_kepsilon.h"
#include "sdph_fvm_solver.h"
#include "sdph_fvm_species.h"
#include "sdph_grains.h"
#include "sdph_heat.h"
#include "sdph_interphase.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unistd.h>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;
using sdph::fvm::Bc;
using sdph::fvm::Block;
using sdph::fvm::kFaceNames;

namespace {
constexpr int kVectorSize = 17;            // elements 1-17
constexpr int kEnergyVectorSize = 6;       // 18-23: energy yes (0 otherwise)
constexpr int kUnconvergedElement = 23;    // 24: gas steps whose SIMPLEC stopped unconverged
constexpr int kTurbulenceElement = 24;     // 25-28: turbulence kepsilon (0 otherwise)
constexpr int kTurbulenceVectorSize = 4;
constexpr int kSpeciesFirstElement = 28;    // 29-32: species (0 otherwise)
constexpr int kSpeciesVectorSize = 4;
constexpr int kEvaporationElement = 32;    // 33-36: evaporation (species with wet groups)
constexpr int kEvaporationVectorSize = 4;
constexpr double kStandardAtmosphere = 101325.0;    // Pa
}    // namespace

// one coupled particle in a coupling pass (couple)
struct FixFVMGas::ParticleCoupling {
  int i;
  double vs;          // solids volume (per unit depth in 2-D)
  double kfull;       // drag coefficient K of the particle [kg/s]
  double k;           // K after partial elimination over the particle step [kg/s]
  double beta;        // beta_gs at the particle [kg/m3/s]
  double vstar[3];    // velocity predicted without drag
  // gas state at the particle, for the drag and the heat exchange
  double alpha_g, slip, rho_g;
  // species: the gas temperature and vapour mass fraction at the particle (for the vapour
  // concentration C_g of the evaporation, PHYSICS.md section 7; 0 without species)
  double temp_g, y_g;
  sdph::fvm::ParticleStencils st;    // its generic form (3-D) in pcs_generic
};

struct FixFVMGas::AtomArrays {
  double **x, **v, **f;
  double *rmass;
  const int *mask;
  const double *dmean;     // atom_style sdph (nullptr for DEM spheres: 2 radius)
  const double *radius;    // DEM spheres (also with atom_style hybrid sdph sphere)
  const double *dvar;
  const double *theta;
  double *dtheta, *dtemp;
  const double *rho_s_type;    // per type from pair sdph/ktgf (nullptr: keyword or DEM)
  const double *c_s_type;      // energy yes: per type from the pair (nullptr: keyword)
  double *temp;                // energy yes: the particles' temperature
  AtomVecSDPH *sdph;           // atom_style sdph (its wet state), nullptr for DEM spheres
  const double *fvol0;         // the volatile fraction of wet groups (nullptr: DEM spheres)
  // a DEM sphere: atom_style sphere, or with atom_style hybrid sdph sphere an atom without
  // grains (dmean 0, as create_atoms and the data file leave the spheres)
  bool is_dem(int i) const { return !dmean || (radius && !(dmean[i] > 0.0)); }
  double diameter(int i) const { return is_dem(i) ? 2.0 * radius[i] : dmean[i]; }
  // a group of wet grains (set_sdph fvol0 > 0), which fix fvm/gas dries with species
  bool is_wet(int i) const { return fvol0 && !is_dem(i) && fvol0[i] > 0.0; }
};

/* ---------------------------------------------------------------------- */

FixFVMGas::FixFVMGas(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg),
    set(sdph::fvm::parse_fvm_gas_settings(lmp, narg, arg)), signature_at_force{std::nan(""), 0.0}
{
  restart_global = 1;
  restart_peratom = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = kEvaporationElement + kEvaporationVectorSize;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  if (comm->style != 0) error->all(FLERR, "fix fvm/gas: needs comm_style brick");
  if (set.vtk_every > 0) {
    vtk = std::make_unique<sdph::fvm::GasVtkWriter>(set.vtk_prefix);
    if (set.species)
      vtk->set_species_output(set.species_name, set.liquid, absolute_pressure(), air_molar_mass());
  }
  create_grid();
  create_energy();
  create_turbulence();
  create_species();

  FixFVMGas::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < kStored; k++) stored[i][k] = 0.0;
}

FixFVMGas::~FixFVMGas()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(stored);
}

void FixFVMGas::grow_arrays(int nmax)
{
  memory->grow(stored, nmax, kStored, "fvm/gas:stored");
}

void FixFVMGas::set_arrays(int i)
{
  for (int k = 0; k < kStored; k++) stored[i][k] = 0.0;
}

void FixFVMGas::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < kStored; k++) stored[j][k] = stored[i][k];
}

int FixFVMGas::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < kStored; k++) buf[k] = stored[i][k];
  return kStored;
}

int FixFVMGas::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < kStored; k++) stored[nlocal][k] = buf[k];
  return kStored;
}

int FixFVMGas::pack_restart(int i, double *buf)
{
  buf[0] = kStored + 1;
  for (int k = 0; k < kStored; k++) buf[k + 1] = stored[i][k];
  return kStored + 1;
}

void FixFVMGas::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  // a file of an earlier version holds fewer columns (no stored coupling state: the atom
  // gets one on its next step)
  const int ncolumns = std::min(static_cast<int>(extra[nlocal][m]) - 1, static_cast<int>(kStored));
  m++;
  for (int k = 0; k < ncolumns; k++) stored[nlocal][k] = extra[nlocal][m++];
  for (int k = ncolumns; k < kStored; k++) stored[nlocal][k] = 0.0;
}

int FixFVMGas::size_restart(int)
{
  return kStored + 1;
}

int FixFVMGas::maxsize_restart()
{
  return kStored + 1;
}

int FixFVMGas::setmask()
{
  // DEM spheres with energy yes: this fix integrates their temperature d_temp; wet groups
  // lose their liquid at the start of a step
  return POST_FORCE | ((set.energy && !set.sdph_atoms) || evaporating() ? INITIAL_INTEGRATE : 0);
}

// DEM spheres (energy yes): predictor of the trapezoidal rule, T* = T + dt Q_prev / (m c_s),
// as fix sdph does for temp; post_force adds dt/2 (Q - Q_prev) / (m c_s).
void FixFVMGas::initial_integrate(int)
{
  if (have_wet_atoms && evaporating()) evaporate();
  if (!energy_eq || set.sdph_atoms) return;
  double *temp = particle_temp();
  const double *c_s_type = pair_c_s();
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      temp[i] += dt * stored[i][kHeat] / (atom->rmass[i] * particle_c_s(i, c_s_type));
}

/* ----------------------------------------------------------------------
   per-atom data
------------------------------------------------------------------------- */

double *FixFVMGas::particle_temp() const
{
  if (set.sdph_atoms) return AtomVecSDPH::of(atom)->temp;
  int flag = -1, cols = -1;
  const int index = atom->find_custom("temp", flag, cols);
  if (index < 0 || flag != 1 || cols != 0)
    error->all(FLERR,
               "fix fvm/gas: energy yes with atom_style sphere needs the per-atom temperature "
               "d_temp (define fix ID all property/atom d_temp before fix fvm/gas, and set it)");
  return atom->dvector[index];
}

const double *FixFVMGas::pair_c_s() const
{
  if (set.c_s > 0.0) return nullptr;
  Pair *pair = force->pair_match("sdph/ktgf", 1);
  int dm = 0;
  const double *c = pair ? static_cast<double *>(pair->extract("c_s", dm)) : nullptr;
  if (!c) error->all(FLERR, "fix fvm/gas: energy yes needs c/s (keyword, or pair sdph/ktgf)");
  return c;
}

const double *FixFVMGas::pair_rho_s() const
{
  if (!set.sdph_atoms || set.rho_s > 0.0) return nullptr;
  Pair *pair = force->pair_match("sdph/ktgf", 1);
  int dm = 0;
  const double *r = pair ? static_cast<double *>(pair->extract("rho_s", dm)) : nullptr;
  if (!r) error->all(FLERR, "fix fvm/gas: no rho_s from pair sdph/ktgf");
  return r;
}

double FixFVMGas::particle_c_s(int i, const double *c_s_type) const
{
  return c_s_type ? c_s_type[atom->type[i]] : set.c_s;
}

double FixFVMGas::particle_rho_s(int i, const AtomArrays &a) const
{
  if (a.is_dem(i)) {
    const double r = atom->radius[i];
    const double v = domain->dimension == 2 ? MY_PI * r * r : 4.0 * MY_PI / 3.0 * r * r * r;
    return atom->rmass[i] / v;
  }
  // a wet group: its grains' density now (they shrink and lighten as they dry)
  if (a.is_wet(i))
    return sdph::particle_grain_density(a.rmass[i], a.sdph->ngrain[i], a.dmean[i], a.dvar[i],
                                        domain->dimension);
  return core_density(i, a);
}

// the material density of the type (of the dry core of a wet group)
double FixFVMGas::core_density(int i, const AtomArrays &a) const
{
  return a.rho_s_type ? a.rho_s_type[atom->type[i]] : set.rho_s;
}

FixFVMGas::AtomArrays FixFVMGas::atom_arrays() const
{
  AtomArrays a{};
  a.x = atom->x;
  a.v = atom->v;
  a.f = atom->f;
  a.rmass = atom->rmass;
  a.mask = atom->mask;
  a.radius = atom->radius_flag ? atom->radius : nullptr;
  if (set.sdph_atoms) {
    auto *avec = AtomVecSDPH::of(atom);
    a.sdph = avec;
    a.fvol0 = avec->fvol0;
    a.dmean = avec->dmean;
    a.dvar = avec->dvar;
    a.theta = avec->theta;
    a.dtheta = avec->dtheta;
    a.dtemp = avec->dtemp;
  }
  a.rho_s_type = pair_rho_s();
  if (energy_eq) {
    a.c_s_type = pair_c_s();
    a.temp = particle_temp();
  }
  return a;
}

/* ----------------------------------------------------------------------
   the grid, its decomposition and the gas energy equation
------------------------------------------------------------------------- */

// Rank m along axis d owns the cells [bounds[d][m], bounds[d][m+1]): those whose centres lie
// in its subdomain shifted up by half the neighbour skin.  Between reneighbourings an atom can
// be up to half the skin beyond its subdomain; past the high side, in the upper half of the
// first cell the rank does not own, its stencil and the pressure gradient's face window would
// reach one face further than the halo (kGhost) holds.  The shift keeps such an atom in that
// cell's lower half; at the low side the halo has room for it (the shift is at most a quarter
// cell).  The split is the same on every rank, so are these.
std::array<std::vector<int>, 3> FixFVMGas::cell_bounds() const
{
  const double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  std::array<std::vector<int>, 3> bounds;
  for (int d = 0; d < domain->dimension; d++) {
    const int np = comm->procgrid[d];
    const double shift = std::min(0.5 * neighbor->skin * set.ncells[d] / prd[d], 0.25);    // cells
    bounds[d].resize(np + 1);
    for (int m = 0; m < np; m++)
      bounds[d][m] = static_cast<int>(std::ceil(split[d][m] * set.ncells[d] - 0.5 + shift));
    bounds[d][np] = set.ncells[d];
  }
  return bounds;
}

// After `balance` or `fix balance` moved the subdomain boundaries, the atoms are on their new
// ranks but the grid is not: gather the gas state, make the grid of the new split and load
// the state into it, as a restart does (doc/fix_fvm_gas.rst "Load balancing").
void FixFVMGas::follow_decomposition()
{
  const auto bounds = cell_bounds();
  if (bounds == grid_bounds) return;
  require_ghost_width(bounds, true);    // before the gather: the old grid stays usable
  const std::vector<double> state = sdph::fvm::gather_gas_state(
      *solver, energy_eq.get(), species_eq.get(), set.ideal_gas, record, world, true,
      turbulence.get());
  turbulence.reset();
  create_grid();
  species_eq.reset();
  energy_eq.reset();
  create_energy();
  create_turbulence();
  create_species();
  load_state(state.data());
}

// An atom whose stencil reaches beyond the cells this rank stores: named with the rank's owned
// cells and subdomain along each axis, so that a mismatch of the two (a decomposition the grid
// did not follow) shows in the message.
void FixFVMGas::stencil_outside_grid(int i, const double *x) const
{
  const Block &b = solver->block;
  std::string extents;
  for (int d = 0; d < domain->dimension; d++) {
    const double h = b.h[d], lo = b.origin[d] + b.lo[d] * h;
    extents += fmt::format("; {}: owned cells {}-{} of {} ({:.6g} to {:.6g} m, {} ghost cells "
                           "each side), subdomain {:.6g} to {:.6g} m",
                           "xyz"[d], b.lo[d], b.lo[d] + b.n[d] - 1, b.nglobal[d], lo,
                           lo + b.n[d] * h, sdph::fvm::kGhost, domain->sublo[d], domain->subhi[d]);
  }
  error->one(FLERR,
             "fix fvm/gas: atom {} at ({} {} {}) lies outside the grid cells its rank stores "
             "(step {}{})",
             atom->tag[i], x[0], x[1], x[2], update->ntimestep, extents);
}

// Every rank needs at least kGhost cells along each axis (the halo is that wide).  The bounds
// are the same on every rank, so all of them stop together.
void FixFVMGas::require_ghost_width(const std::array<std::vector<int>, 3> &bounds,
                                    bool rebalanced) const
{
  for (int d = 0; d < domain->dimension; d++)
    for (std::size_t m = 0; m + 1 < bounds[d].size(); m++) {
      const int cells = bounds[d][m + 1] - bounds[d][m];
      if (cells >= sdph::fvm::kGhost) continue;
      if (rebalanced)
        error->all(FLERR,
                   "fix fvm/gas: after balance / fix balance rank {} along {} would own {} cells "
                   "of the grid, fewer than the {} it needs (balance less finely, e.g. a larger "
                   "threshold, or use fewer ranks along that axis)",
                   m, "xyz"[d], cells, sdph::fvm::kGhost);
      error->all(FLERR,
                 "fix fvm/gas: every rank needs at least {} cells along each axis (use more cells "
                 "or fewer ranks along that axis)",
                 sdph::fvm::kGhost);
    }
}

void FixFVMGas::create_grid()
{
  Block b;
  b.dim = domain->dimension;
  grid_bounds = cell_bounds();
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  for (int d = 0; d < 3; d++) {
    b.origin[d] = domain->boxlo[d];
    if (d < b.dim) {
      b.nglobal[d] = set.ncells[d];
      b.h[d] = prd[d] / set.ncells[d];
      b.periodic[d] = domain->periodicity[d] != 0;
      const int me = comm->myloc[d];
      b.lo[d] = grid_bounds[d][me];
      b.n[d] = grid_bounds[d][me + 1] - grid_bounds[d][me];
    } else {
      b.nglobal[d] = 1;
      b.h[d] = 1.0;    // 2-D: a slice of unit depth
      b.lo[d] = 0;
      b.n[d] = 1;
    }
  }
  if (set.floor_set) {
    const int a = b.dim - 1;
    const double layer = (set.floor_height - b.origin[a]) / b.h[a];
    floor_layer = static_cast<int>(std::lround(layer));
    if (b.periodic[a] || std::fabs(layer - floor_layer) > 1e-6 || floor_layer < 1 ||
        floor_layer >= b.nglobal[a])
      error->all(FLERR,
                 "fix fvm/gas: floor {} must be a grid plane strictly inside the box along {} "
                 "(not periodic)",
                 set.floor_height, b.dim == 2 ? "y" : "z");
  }
  require_ghost_width(grid_bounds, false);

  std::array<sdph::fvm::FaceBc, 6> bc;
  for (int f = 0; f < 6; f++) {
    bc[f].type = set.faces[f].type;
    bc[f].pressure = set.faces[f].pressure;
  }
  for (const auto &p : set.patches) {
    sdph::fvm::InletPatch ip;
    for (int t = 0; t < 2; t++) {
      ip.lo[t] = p.lo[t];
      ip.hi[t] = p.hi[t];
    }
    bc[p.face].patches.push_back(ip);
  }
  sdph::fvm::GasProperties gas;
  gas.rho = set.rho_g;
  gas.mu = set.mu_g;
  for (int d = 0; d < 3; d++) gas.gravity[d] = set.gravity[d];
  sdph::fvm::SolverSettings solver_settings;
  solver_settings.tolerance = set.tolerance;
  solver_settings.max_iterations = set.max_iterations;
  solver_settings.relax_u = set.relax;
  // the waits for the grid's messages and reductions are timed as Comm, not Modify
  Timer *t = timer;
  exchange = std::make_unique<sdph::fvm::MpiExchange>(
      world, comm->procneigh, comm->procgrid, [t](bool before) {
        t->stamp(before ? Timer::MODIFY : Timer::COMM);
      });
  solver = std::make_unique<sdph::fvm::GasSolver>(b, bc, gas, solver_settings, *exchange);
  // start from the outlet pressure (or 0) everywhere
  double p0 = 0.0;
  for (const auto &face : set.faces)
    if (face.type == Bc::outlet) p0 = face.pressure;
  std::fill(solver->p.begin(), solver->p.end(), p0);
  const std::size_t n = solver->block.size;
  cell_solids.assign(n, 0.0);
  cell_gas_fraction.assign(n, 1.0);
  cell_heat_rate.assign(n, 0.0);
  drag.clear(solver->block);
  for (auto &g : pressure_gradient) g.assign(n, 0.0);
  // a patch that no face centre takes would be silently ignored
  std::vector<int> count(6, 0);
  for (std::size_t p = 0; p < set.patches.size(); p++) {
    const int face = set.patches[p].face;
    if (solver->patch_face_count(face / 2, face % 2, count[face]++) == 0)
      error->all(FLERR,
                 "fix fvm/gas: patch {} on {} covers no face centre of the grid (widen it, or use "
                 "finer cells)",
                 p + 1, kFaceNames[face]);
  }
  update_inlets(true);    // variables are evaluated on the gas steps (they may not exist yet)
}

// turbulence kepsilon: k and eps from turbulence/initial, mu_eff handed to the solver
void FixFVMGas::create_turbulence()
{
  if (!set.kepsilon) return;
  turbulence = std::make_unique<sdph::fvm::KEpsilonTransport>(
      *solver, set.k_eps, set.turbulence_inlet, set.k_initial, set.eps_initial);
  // the wall viscosity reads the cell-centre speeds with the boundary faces (an inlet's
  // velocity), as after a restart or a move of the grid (load_gas_state): without the ghosts a
  // fresh grid's first step differed from one moved by balance before it (5e-6 in k)
  solver->update_ghosts();
  turbulence->update_solver();
  particle_turbulence.clear(solver->block);
  if (vtk) vtk->set_turbulence(turbulence.get());
}

// Pi_k, Pi_eps: beta (K = beta V_s / alpha_s per particle) and alpha_s rho_s per cell, with
// the cell weights of the coupling; the ghosts are summed into their owners in advance_gas
void FixFVMGas::deposit_turbulence_sources(std::size_t npc)
{
  const Block &b = solver->block;
  const double vcell = b.cell_volume();
  std::fill(particle_turbulence.beta.begin(), particle_turbulence.beta.end(), 0.0);
  std::fill(particle_turbulence.solids_mass.begin(), particle_turbulence.solids_mass.end(), 0.0);
  for (std::size_t n = 0; n < npc; n++) {
    const ParticleCoupling &pc = pcs[n];
    const double kfull =
        sdph::particle_drag_coefficient(pc.beta, pc.vs, sdph::particle_solids_fraction(pc.alpha_g));
    sdph::fvm::deposit_cell(b, pc.st, kfull / vcell, particle_turbulence.beta);
    sdph::fvm::deposit_cell(b, pc.st, atom->rmass[pc.i] / vcell, particle_turbulence.solids_mass);
  }
}

// k and eps over the gas step just solved (sdph_fvm_kepsilon.h), with the particles of the
// coupling (two-way coupling only: one-way particles do not act on the gas)
void FixFVMGas::advance_turbulence(double dt_gas)
{
  const Block &b = solver->block;
  const bool particles = set.two_way;
  if (particles) {
    double *fields[2] = {particle_turbulence.beta.data(), particle_turbulence.solids_mass.data()};
    exchange->add_halo(b, fields, 2);
  }
  const sdph::fvm::TurbulenceReport tr =
      turbulence->step(dt_gas, particles ? &particle_turbulence : nullptr);
  turbulence_clips[0] += tr.k_clips;
  turbulence_clips[1] += tr.eps_clips;
  if (!tr.converged && comm->me == 0)
    error->warning(FLERR,
                   "fix fvm/gas: turbulence kepsilon: the k or eps solve stopped at {} / {} "
                   "iterations at step {}",
                   tr.iterations_k, tr.iterations_eps, update->ntimestep);
}

void FixFVMGas::create_energy()
{
  if (!set.energy) return;
  if (!set.sdph_atoms) particle_temp();    // d_temp of fix property/atom must exist
  std::array<sdph::fvm::ThermalBc, 6> tbc;
  for (int f = 0; f < 6; f++) {
    const auto &spec = set.faces[f].thermal;
    tbc[f].temp = set.temp_g0;
    tbc[f].fixed =
        spec.kind == sdph::fvm::ThermalKind::temperature && set.faces[f].type == Bc::wall;
    if (spec.kind == sdph::fvm::ThermalKind::temperature) tbc[f].temp = spec.temp;
  }
  std::vector<int> count(6, 0);
  for (const auto &p : set.patches) count[p.face]++;
  for (int f = 0; f < 6; f++) tbc[f].patch_temp.assign(count[f], tbc[f].temp);
  energy_eq = std::make_unique<sdph::fvm::GasEnergy>(*solver, set.cp_g, set.k_g, set.temp_g0, tbc);
  update_inlet_temperatures(true);
  if (set.ideal_gas && !set.species) {
    set_ideal_density();
    solver->rho_old = solver->rho;
    for (int d = 0; d < 3; d++) solver->rho_face_old[d] = solver->rho_face[d];
    energy_eq->rho_prev = solver->rho;
  }
}

// The vapour transport (species, PHYSICS.md section 7): the inlets at their species/inlet Y
// (patches without one follow their face; faces without one, species/init Y).  After
// create_energy: with rho/g ideal the density needs T and Y.
void FixFVMGas::create_species()
{
  if (!set.species) return;
  std::array<sdph::fvm::SpeciesBc, 6> sbc;
  std::vector<int> count(6, 0);
  for (const auto &p : set.patches) count[p.face]++;
  for (int f = 0; f < 6; f++) {
    sbc[f].y = set.face_y[f] >= 0.0 ? set.face_y[f] : set.species_y0;
    sbc[f].patch_y.assign(count[f], sbc[f].y);
  }
  for (const auto &[index, y] : set.species_patches) {
    const int face = set.patches[index].face;
    int within = 0;    // the patch's index among those of its face
    for (int q = 0; q < index; q++) within += set.patches[q].face == face ? 1 : 0;
    sbc[face].patch_y[within] = y;
  }
  species_eq = std::make_unique<sdph::fvm::GasSpecies>(*solver, set.liquid.vapour_diffusivity,
                                                       set.species_y0, sbc);
  if (set.ideal_gas) {
    set_ideal_density();
    solver->rho_old = solver->rho;
    for (int d = 0; d < 3; d++) solver->rho_face_old[d] = solver->rho_face[d];
    energy_eq->rho_prev = species_eq->rho_prev = solver->rho;
  }
}

// rho/g ideal: the solver's density from T_g (and with species the mixture molar mass of Y)
void FixFVMGas::set_ideal_density()
{
  if (species_eq)
    species_eq->set_ideal_density(*solver, *energy_eq, set.p_ref, set.molar_mass,
                                  set.liquid.molar_mass);
  else
    energy_eq->set_ideal_density(*solver, set.p_ref, set.molar_mass);
}

double FixFVMGas::absolute_pressure() const
{
  return set.ideal_gas ? set.p_ref : kStandardAtmosphere;
}

double FixFVMGas::air_molar_mass() const
{
  return set.ideal_gas ? set.molar_mass : sdph::kMolarMassDryAir;
}

/* ----------------------------------------------------------------------
   run set-up: checks, inlet values, the first coupling
------------------------------------------------------------------------- */

void FixFVMGas::init()
{
  const Block &b = solver->block;
  for (int d = 0; d < b.dim; d++)
    if (std::fabs(domain->boxlo[d] - b.origin[d]) > 1e-12 * std::fabs(b.h[d]) ||
        std::fabs(domain->prd[d] - b.h[d] * b.nglobal[d]) > 1e-9 * domain->prd[d])
      error->all(FLERR, "fix fvm/gas: the box changed since the grid was made");
  if (set.sdph_atoms && set.rho_s <= 0.0 && !force->pair_match("sdph/ktgf", 1))
    error->all(FLERR, "fix fvm/gas: atom_style sdph needs rho/s (keyword, or pair sdph/ktgf)");
  if (energy_eq) pair_c_s();    // energy yes: c_s from the keyword or pair sdph/ktgf
  check_variables();
  if (vtk) check_vtk_directory();
}

// The VTK pieces are written by every rank on output steps: a missing or read-only folder
// stops the run now, on all ranks, instead of one rank on the first output step.
void FixFVMGas::check_vtk_directory() const
{
  const std::string &prefix = vtk->prefix();
  const auto slash = prefix.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : prefix.substr(0, slash + 1);
  int bad = access(dir.c_str(), W_OK) != 0 ? 1 : 0, any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR,
               "fix fvm/gas: vtk {}: the folder {} does not exist or is not writable (create it "
               "before the run)",
               prefix, dir);
}

// Every v_name of an inlet velocity or temperature must be an equal-style variable.
void FixFVMGas::check_variables() const
{
  auto check = [&](const std::string &name, const std::string &where) {
    if (name.empty()) return;
    const int iv = input->variable->find(name.c_str());
    if (iv < 0 || !input->variable->equalstyle(iv))
      error->all(FLERR, "fix fvm/gas: {}: variable {} is not an equal-style variable", where, name);
  };
  if (energy_eq) {
    for (int f = 0; f < 6; f++)
      check(set.faces[f].thermal.variable, std::string("temp/bc ") + kFaceNames[f]);
    for (const auto &[index, spec] : set.temp_patches)
      check(spec.variable, "temp/patch " + std::to_string(index + 1));
  }
  for (int f = 0; f < 6; f++)
    check(set.faces[f].velocity.variable, std::string("bc ") + kFaceNames[f] + " inlet");
  for (const auto &p : set.patches)
    check(p.velocity.variable, std::string("patch on ") + kFaceNames[p.face]);
}

void FixFVMGas::update_inlets(bool constants_only)
{
  auto value = [&](const sdph::fvm::VelocitySpec &v, const std::string &where) {
    if (v.variable.empty() || constants_only) return v.value;
    const int iv = input->variable->find(v.variable.c_str());
    if (iv < 0) error->all(FLERR, "fix fvm/gas: variable {} does not exist", v.variable);
    const double u = input->variable->compute_equal(iv);
    if (!std::isfinite(u))
      error->all(FLERR, "fix fvm/gas: {}: velocity v_{} is not finite", where, v.variable);
    if (!(u >= 0.0 && u <= sdph::fvm::kMaxInletVelocity))
      error->all(FLERR, "fix fvm/gas: {}: velocity v_{} = {} must be in [0,{}] m/s", where,
                 v.variable, u, sdph::fvm::kMaxInletVelocity);
    return u;
  };
  for (int f = 0; f < 6; f++)
    if (set.faces[f].type == Bc::inlet)
      solver->bc[f].velocity =
          value(set.faces[f].velocity, std::string("bc ") + kFaceNames[f] + " inlet");
  std::vector<int> count(6, 0);
  for (const auto &p : set.patches)
    solver->bc[p.face].patches[count[p.face]++].velocity =
        value(p.velocity, std::string("patch on ") + kFaceNames[p.face]);
}

// Inlet and patch temperatures from their constants, or (on gas steps) their equal-style
// variables; patches without their own temperature follow their face.
void FixFVMGas::update_inlet_temperatures(bool constants_only)
{
  auto value = [&](const sdph::fvm::ThermalSpec &t, const std::string &where) {
    if (t.variable.empty()) return t.temp;
    if (constants_only) return set.temp_g0;
    const int iv = input->variable->find(t.variable.c_str());
    if (iv < 0 || !input->variable->equalstyle(iv))
      error->all(FLERR, "fix fvm/gas: {}: variable {} is not an equal-style variable", where,
                 t.variable);
    const double v = input->variable->compute_equal(iv);
    if (!(v > 0.0) || !std::isfinite(v))
      error->all(FLERR, "fix fvm/gas: {}: temperature v_{} = {} is not > 0", where, t.variable, v);
    return v;
  };
  for (int f = 0; f < 6; f++)
    if (set.faces[f].thermal.kind == sdph::fvm::ThermalKind::temperature)
      energy_eq->bc[f].temp = value(set.faces[f].thermal, std::string("temp/bc ") + kFaceNames[f]);
  for (int f = 0; f < 6; f++)
    std::fill(energy_eq->bc[f].patch_temp.begin(), energy_eq->bc[f].patch_temp.end(),
              energy_eq->bc[f].temp);
  for (const auto &[index, spec] : set.temp_patches) {
    const int face = set.patches[index].face;
    int within = 0;    // the patch's index among those of its face
    for (int q = 0; q < index; q++) within += set.patches[q].face == face ? 1 : 0;
    energy_eq->bc[face].patch_temp[within] = value(spec, "temp/patch " + std::to_string(index + 1));
  }
}

// energy yes: the particles' temperatures must be set (> 0 K): temp of atom_style sdph,
// d_temp of DEM spheres.
void FixFVMGas::check_particle_temperatures() const
{
  const double *temp = particle_temp();
  bigint bad = 0, nbad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !(temp[i] > 0.0)) bad++;
  MPI_Allreduce(&bad, &nbad, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nbad && set.sdph_atoms)
    error->all(FLERR,
               "fix fvm/gas: energy yes: {} atoms of the group have temp <= 0 K: set their "
               "temperature (set_sdph group-ID temp T, or the data file) before the run",
               nbad);
  if (nbad)
    error->all(FLERR,
               "fix fvm/gas: {} atoms of the group have d_temp <= 0 K: set the temperature of "
               "the spheres (set group ID d_temp T) before the run",
               nbad);
}

void FixFVMGas::setup(int)
{
  follow_decomposition();    // a `balance` command since the last run
  if (energy_eq) check_particle_temperatures();
  if (set.sdph_atoms) check_wet_atoms();
  unconverged_at_run_start = record.unconverged_steps;
  gas_steps_this_run = 0;
  worst_residuals[0] = worst_residuals[1] = 0.0;
  if (reapply_stored_forces()) return;
  couple(false);
}

// A setup at the step of the stored forces re-applies them (see `stored`), unless atoms were
// added or deleted since (create_atoms, delete_atoms: they have no stored force) or moved
// (displace_atoms, set) or replaced one for one: a signature of the group's positions is
// compared with the one taken with the stored forces (not in restart files: after
// read_restart the positions are those of the stored forces).
bool FixFVMGas::reapply_stored_forces()
{
  double signature[2];
  position_signature(signature);
  const bool moved = std::isfinite(signature_at_force[0]) &&
      std::fabs(signature[0] - signature_at_force[0]) > 1e-12 * signature[1];
  if (record.last_force_step != update->ntimestep || record.natoms_at_force != atom->natoms ||
      moved)
    return false;
  const AtomArrays a = atom_arrays();
  double fsum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(a.mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++) {
      a.f[i][d] += stored[i][kForceX + d];
      fsum[d] += stored[i][kForceX + d];
    }
    if (!a.is_dem(i)) a.dtheta[i] += stored[i][kThetaSource];
    if (energy_eq && set.sdph_atoms)
      a.dtemp[i] += stored[i][kHeat] / (a.rmass[i] * particle_c_s(i, a.c_s_type));
  }
  record_coupling_force(fsum);
  return true;
}

// the positions of the stored forces: x changes only in initial_integrate, so those at the
// end of a run are those of its last post_force (taken once per run, not every step)
void FixFVMGas::post_run()
{
  position_signature(signature_at_force);
  // the gas steps of this run that stopped before SIMPLEC converged (each was warned about
  // on its step; this line also reaches a run whose screen is off, through the log)
  const bigint unconverged = record.unconverged_steps - unconverged_at_run_start;
  if (unconverged > 0 && comm->me == 0)
    error->warning(FLERR,
                   "fix fvm/gas: {} of the {} gas steps of this run stopped at {} SIMPLEC "
                   "iterations before the residuals reached tol {} (largest residuals {:.3e} "
                   "{:.3e}; more iterations, a smaller timestep or every 1 help)",
                   unconverged, gas_steps_this_run, set.max_iterations, set.tolerance,
                   worst_residuals[0], worst_residuals[1]);
}

// sum over the group of a fixed linear form of the unwrapped positions (a periodic wrap at
// setup does not count as a move), and its scale
void FixFVMGas::position_signature(double *signature) const
{
  double local[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    double x[3];
    domain->unmap(atom->x[i], atom->image[i], x);
    local[0] += x[0] + 1.618 * x[1] + 2.718 * x[2];
    local[1] += std::fabs(x[0]) + 1.618 * std::fabs(x[1]) + 2.718 * std::fabs(x[2]);
  }
  MPI_Allreduce(local, signature, 2, MPI_DOUBLE, MPI_SUM, world);
}

void FixFVMGas::post_force(int)
{
  follow_decomposition();    // fix balance: the subdomains may have moved in pre_exchange
  couple(true);
}

/* ----------------------------------------------------------------------
   one coupling pass (PHYSICS.md section 8; DESIGN.md "One time step", step 4)
------------------------------------------------------------------------- */

void FixFVMGas::couple(bool allow_solve)
{
  const bigint step = update->ntimestep;
  const bool gas_step = allow_solve && (step % set.nevery == 0);
  // The drag coefficient comes from the gas velocity before this step's solve: the current
  // field on a gas step; in a setup right after a gas step of the same time step (when no
  // stored forces can be re-applied) the field saved before that solve.
  const bool use_old = !gas_step && record.have_state && record.last_gas_step == step;
  const AtomArrays a = atom_arrays();

  if (couple_between_gas_steps(allow_solve, gas_step)) {
    apply_stored_coupling(a);
  } else {
    // 1. particles -> grid: stencils, solids volumes, the gas fraction of the cells
    const std::size_t npc = make_stencils(a);
    deposit_gas_fraction(npc);
    // 2. the gas state at the particles and their drag, partially eliminated over the
    //    particle step (PHYSICS.md section 5), handed to the gas on gas steps
    interpolate_gas_state(npc, use_old ? solver->u_old : solver->u, a);
    compute_drag(npc, a);
    if (gas_step && set.two_way) deposit_drag(npc);
    // 2b. gas-solids heat (energy yes, PHYSICS.md section 6)
    if (energy_eq) exchange_heat(npc, allow_solve, a);
    // 3. the gas step with those sources (the vapour's momentum is handed over with the drag)
    if (gas_step) {
      advance_gas();
      for (std::size_t n = 0; n < npc; n++)
        for (int d = 0; d < 3; d++) stored[pcs[n].i][kVapourMomentumX + d] = 0.0;
    }
    // 4. grid -> particles: drag, pressure-gradient force, phi_gs and heat
    apply_to_particles(npc, allow_solve, a);
  }
  record.last_force_step = step;
  record.natoms_at_force = atom->natoms;

  if (allow_solve && vtk && step % set.vtk_every == 0) {
    const double time = update->atime + (step - update->atimestep) * update->dt;
    const std::string failed =
        vtk->write(*solver, energy_eq.get(), species_eq.get(), step, time, world);
    if (!failed.empty()) error->one(FLERR, "fix fvm/gas: cannot open VTK file {}", failed);
  }
}

// Between gas steps (every N > 1) the gas is frozen, and so is what a particle sees of it:
// the gas velocity, pressure gradient, drag coefficient K and beta at the particle are those
// of the last gas step (the coupling interval of CFD-DEM couplings).  Only the predicted
// velocity v* is the step's, so the drag stays implicit (partially eliminated, PHYSICS.md
// section 5).  This skips the stencils, interpolations and drag closures of N-1 of every N
// steps (bench/README.md "Speed").  With energy yes every step is a full coupling: the heat
// exchange's trapezoidal rule takes the particle temperature of each step.
bool FixFVMGas::couple_between_gas_steps(bool allow_solve, bool gas_step) const
{
  return allow_solve && !gas_step && set.nevery > 1 && !energy_eq;
}

// The drag and pressure-gradient force K'(v_g - v*) - V_s grad P on atom i and its phi_gs
// (T1-24), added to the atom, stored for a re-application and summed into fsum: on a gas step
// with the gas of this step, between gas steps with the atom's stored coupling state.
void FixFVMGas::add_coupling_force(int i, double k, const double *ug, const double *vstar,
                                   double vs, const double *gradp, double beta, const AtomArrays &a,
                                   double fsum[3])
{
  const int dim = domain->dimension;
  for (int d = 0; d < dim; d++) {
    const double fd = sdph::coupling_force(k, ug[d], vstar[d], vs, gradp[d]);
    if (!std::isfinite(fd))
      error->one(FLERR, "fix fvm/gas: non-finite coupling force on atom {} at step {}",
                 atom->tag[i], update->ntimestep);
    a.f[i][d] += fd;
    fsum[d] += fd;
    stored[i][kForceX + d] = fd;
  }
  for (int d = dim; d < 3; d++) stored[i][kForceX + d] = 0.0;
  stored[i][kThetaSource] = 0.0;
  if (!a.is_dem(i)) {
    stored[i][kThetaSource] = sdph::drag_fluctuation_theta_rate(beta, a.theta[i], atom->rho[i]);
    a.dtheta[i] += stored[i][kThetaSource];
  }
}

// The coupling force of a step between gas steps from each atom's stored coupling state; an
// atom without one (added since the last gas step, or read from a restart file) gets it from
// the frozen gas fields, as on a gas step.
void FixFVMGas::apply_stored_coupling(const AtomArrays &a)
{
  const int dim = domain->dimension;
  const double dt = update->dt;
  double fsum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(a.mask[i] & groupbit)) continue;
    const double *st = stored[i];
    if (st[kHaveCouplingState] == 0.0) continue;
    const double k = sdph::partially_eliminated_drag(st[kDrag], dt, a.rmass[i]);
    double vstar[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < dim; d++)
      vstar[d] = sdph::predicted_velocity(a.v[i][d], a.f[i][d], a.rmass[i], dt);
    add_coupling_force(i, k, st + kGasVelocityX, vstar, st[kSolidsVolume], st + kPressureGradientX,
                       st[kBeta], a, fsum);
  }
  const std::size_t npc = make_stencils(a, true);
  if (npc == 0) {
    record_coupling_force(fsum);
    return;
  }
  interpolate_gas_state(npc, solver->u, a);
  compute_drag(npc, a);
  apply_to_particles(npc, true, a);    // records the force of these atoms: add the others'
  for (int d = 0; d < 3; d++) coupling_partial[d] += fsum[d];
}

// The stencils and solids volume of each coupled particle (only_without_state: of those
// without a stored coupling state), deposited as the solids volume fraction of the cells.
// The buffer pcs only grows: its first npc entries are this pass's.
std::size_t FixFVMGas::make_stencils(const AtomArrays &a, bool only_without_state)
{
  const int nlocal = atom->nlocal;
  if (pcs.size() < static_cast<std::size_t>(nlocal)) {
    pcs.resize(nlocal);
    pcs_generic.resize(nlocal);
  }
  const Block &b = solver->block;
  const double vcell = b.cell_volume();
  std::size_t npc = 0;
  std::fill(cell_solids.begin(), cell_solids.end(), 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(a.mask[i] & groupbit)) continue;
    if (only_without_state && stored[i][kHaveCouplingState] != 0.0) continue;
    ParticleCoupling &pc = pcs[npc++];
    pc.i = i;
    if (!sdph::fvm::make_particle_stencils(*solver, a.x[i], set.kernel, pc.st, pcs_generic[npc - 1],
                                           floor_layer))
      stencil_outside_grid(i, a.x[i]);
    pc.vs = a.rmass[i] / particle_rho_s(i, a);
    sdph::fvm::deposit_cell(b, pc.st, pc.vs / vcell, cell_solids);
  }
  return npc;
}

// The gas fraction of the cells (floored), handed to the solver; before the first gas step
// it is also the previous step's.
void FixFVMGas::deposit_gas_fraction(std::size_t)
{
  const Block &b = solver->block;
  exchange->add_halo(b, cell_solids.data());
  coupling_partial[3] =
      sdph::fvm::gas_fraction_from_solids(b, cell_solids, set.alpha_gas_min, cell_gas_fraction);
  solver->set_gas_fraction(cell_gas_fraction);
  if (!record.have_state) {
    solver->keep_gas_fraction_as_previous();
    if (energy_eq) energy_eq->alpha_prev = solver->alpha;
    if (turbulence) turbulence->alpha_prev = solver->alpha;
    if (species_eq) species_eq->alpha_prev = solver->alpha;
  }
}

// Separate loops over the particles (gas state, drag closure, partial elimination, deposit):
// each body is short enough for the processor to overlap the latency chains (interpolation
// sums, square root, divisions) of consecutive particles, which one fused loop with the
// closure's pow and atan calls and the deposit in the middle does not allow (measured on
// examples/bubble-orifice: the whole coupling pass about 10 % faster split than fused).
void FixFVMGas::interpolate_gas_state(std::size_t npc, const sdph::fvm::FaceFields &u_gas,
                                      const AtomArrays &a)
{
  const sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  for (std::size_t n = 0; n < npc; n++) {
    ParticleCoupling &pc = pcs[n];
    pc.alpha_g = sdph::particle_gas_fraction(sdph::fvm::interpolate_cell(b, pc.st, s.alpha));
    double ug[3];
    sdph::fvm::interpolate_faces(b, pc.st, u_gas, ug);
    pc.slip = sdph::slip_speed(ug, a.v[pc.i], b.dim);
    pc.rho_g = set.ideal_gas ? sdph::fvm::interpolate_cell(b, pc.st, s.rho) : set.rho_g;
    pc.temp_g = pc.y_g = 0.0;
    if (species_eq) {
      pc.temp_g = sdph::fvm::interpolate_cell(b, pc.st, energy_eq->T);
      pc.y_g = sdph::fvm::interpolate_cell(b, pc.st, species_eq->Y);
    }
  }
}

void FixFVMGas::compute_drag(std::size_t npc, const AtomArrays &a)
{
  const int dim = solver->block.dim;
  const double dt = update->dt;
  sdph::GasTransport tr;
  tr.mu_g = set.mu_g;
  for (std::size_t n = 0; n < npc; n++) {
    ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    const double di = a.diameter(i);
    if (di <= 0.0) error->one(FLERR, "fix fvm/gas: atom {} has dmean <= 0", atom->tag[i]);
    tr.rho_g = pc.rho_g;
    pc.beta = sdph::beta_group(sdph::particle_solids_fraction(pc.alpha_g), di,
                               a.dvar ? a.dvar[i] : 0.0, pc.slip, dim, tr, set.drag);
  }
  for (std::size_t n = 0; n < npc; n++) {
    ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    pc.kfull =
        sdph::particle_drag_coefficient(pc.beta, pc.vs, sdph::particle_solids_fraction(pc.alpha_g));
    pc.k = sdph::partially_eliminated_drag(pc.kfull, dt, a.rmass[i]);
    for (int d = 0; d < dim; d++)
      pc.vstar[d] = sdph::predicted_velocity(a.v[i][d], a.f[i][d], a.rmass[i], dt);
  }
}

// The drag onto the faces: the implicit coefficient k and the source k v* of each particle
void FixFVMGas::deposit_drag(std::size_t npc)
{
  const Block &b = solver->block;
  const double dt_gas = update->dt * set.nevery;
  for (int d = 0; d < b.dim; d++) {
    std::fill(drag.k[d].begin(), drag.k[d].end(), 0.0);
    std::fill(drag.s[d].begin(), drag.s[d].end(), 0.0);
  }
  for (std::size_t n = 0; n < npc; n++) {
    const ParticleCoupling &pc = pcs[n];
    double ks[3];
    // with the momentum S v_s of the vapour released since the last gas step (PHYSICS.md 7)
    for (int d = 0; d < b.dim; d++)
      ks[d] = pc.k * pc.vstar[d] + stored[pc.i][kVapourMomentumX + d] / dt_gas;
    sdph::fvm::deposit_faces(b, pc.st, pc.k, drag.k, ks, drag.s);
  }
  if (turbulence) deposit_turbulence_sources(npc);
}

// Gas-solids heat (energy yes): Q = G (T_g - T_s) [W] into particle i, with G = h_gs V_s /
// alpha_s (T1-18/19), T_g taken cell by cell over the particle's stencil.  Over a step fix
// sdph gives the particle dt/2 (Q_prev + Q) (trapezoidal rule); exactly that energy is taken
// from the gas cells (the Q half from each cell by its own share, the Q_prev half with the
// particle's weights).  On the gas side G is reduced by the relaxation factor of the cell's
// exchange rate over the gas step (sdph_interphase.h heat_relaxation_factor); each cell of
// the stencil gives heat according to its own temperature (a cell at the solids temperature
// gives none, which keeps T_g bounded next to a hot jet).
void FixFVMGas::exchange_heat(std::size_t npc, bool allow_solve, const AtomArrays &a)
{
  const sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  const double dt = update->dt;
  const double pr = sdph::prandtl_number(set.cp_g, set.mu_g, set.k_g);
  heat_now.resize(npc);
  conductance.resize(npc);
  std::fill(cell_heat_rate.begin(), cell_heat_rate.end(), 0.0);
  for (std::size_t n = 0; n < npc; n++) {
    const auto &pc = pcs[n];
    const int i = pc.i;
    // the exchange area and Nu of the group's grains: its Sauter diameter (PHYSICS.md 6)
    const double d = sdph::sauter_diameter(a.diameter(i), a.is_dem(i) ? 0.0 : a.dvar[i], b.dim);
    const double re = sdph::superficial_reynolds_number(
        pc.alpha_g, sdph::slip_reynolds_number(pc.rho_g, d, pc.slip, set.mu_g));
    const double nu = set.nusselt(pc.alpha_g, re, pr);
    conductance[n] = sdph::particle_heat_conductance(set.k_g, pc.alpha_g, nu, pc.vs, d);
    if (set.heat_groupbit && !(a.mask[i] & set.heat_groupbit)) conductance[n] = 0.0;
    sdph::fvm::deposit_cell(b, pc.st, conductance[n], cell_heat_rate);
  }
  exchange->add_halo(b, cell_heat_rate.data());
  const double vcell = b.cell_volume();
  for (int k = 0; k < b.n[2]; k++)
    for (int j = 0; j < b.n[1]; j++)
      for (int i = 0; i < b.n[0]; i++) {
        const std::size_t c = b.idx(i, j, k);
        cell_heat_rate[c] =
            sdph::cell_heat_exchange_rate(cell_heat_rate[c], s.alpha[c], s.rho[c], set.cp_g, vcell);
      }
  exchange->fill_halo(b, cell_heat_rate.data());
  std::vector<double> &pend = energy_eq->pending;
  const double dt_gas = dt * set.nevery;
  for (std::size_t n = 0; n < npc; n++) {
    const int i = pcs[n].i;
    double q = 0.0;
    sdph::fvm::for_each_cell_node(b, pcs[n].st, [&](std::size_t c, double w) {
      const double relax = sdph::heat_relaxation_factor(dt_gas * cell_heat_rate[c]);
      const double qc =
          sdph::cell_heat_to_particle(w, conductance[n], relax, energy_eq->T[c], a.temp[i]);
      q += qc;
      if (allow_solve) pend[c] -= 0.5 * dt * qc;
    });
    heat_now[n] = q;
    if (!std::isfinite(q))
      error->one(FLERR, "fix fvm/gas: non-finite gas-solids heat on atom {} at step {}",
                 atom->tag[i], update->ntimestep);
  }
  if (!allow_solve) return;
  // the previous step's half, spread with the particle's weights
  for (std::size_t n = 0; n < npc; n++) {
    const double e = 0.5 * dt * (stored[pcs[n].i][kHeat] + heat_now[n]);
    sdph::fvm::deposit_cell(b, pcs[n].st, -0.5 * dt * stored[pcs[n].i][kHeat], pend);
    record.heat_to_solids += e;
  }
  exchange->add_halo(b, pend.data());
}

// The gas step (momentum, pressure correction, then energy) with the sources deposited.
void FixFVMGas::advance_gas()
{
  const Block &b = solver->block;
  const bigint step = update->ntimestep;
  const double dt_gas = update->dt * set.nevery;
  update_inlets();
  if (energy_eq) {
    update_inlet_temperatures(false);
    // ideal gas: the density of the current T_g (one gas step behind the energy equation)
    if (set.ideal_gas) set_ideal_density();
  }
  // species: the vapour the particles deposited (pending, summed into the owners by the
  // deposit) is the continuity's mass source of this step
  if (species_eq) species_eq->mass_source(dt_gas, drag.mass);
  if (set.two_way) {    // the drag deposited, all components in one exchange
    double *fields[6];
    for (int d = 0; d < b.dim; d++) {
      fields[2 * d] = drag.k[d].data();
      fields[2 * d + 1] = drag.s[d].data();
    }
    exchange->add_halo(b, fields, 2 * b.dim);
  }
  const sdph::fvm::StepReport r = solver->step(dt_gas, drag);
  record.mass_in_total += r.mass_in;
  record.mass_out_total += r.mass_out;
  record.last_imbalance =
      ((r.mass_in - r.mass_out + r.mass_source) - (r.inventory_after - r.inventory_before)) /
      r.inventory_after;
  record.last_res_u = r.residual_u;
  record.last_res_c = r.residual_c;
  last_iterations = r.iterations;
  last_pressure_iterations = r.pressure_iterations;
  record.last_gas_step = step;
  record.have_state = true;
  check_finite("after the gas step");
  if (energy_eq) {
    const sdph::fvm::EnergyReport er = energy_eq->step(dt_gas);
    record.heat_boundary += er.boundary_heat;
    last_substeps = er.substeps;
    require_finite_cells(energy_eq->T, "gas temperature after the energy step");
  }
  if (turbulence) advance_turbulence(dt_gas);
  if (species_eq) advance_species(dt_gas);
  gas_steps_this_run++;
  if (!r.converged) {
    record.unconverged_steps++;
    worst_residuals[0] = std::max(worst_residuals[0], r.residual_u);
    worst_residuals[1] = std::max(worst_residuals[1], r.residual_c);
  }
  if (!r.converged && comm->me == 0)
    error->warning(FLERR,
                   "fix fvm/gas: SIMPLEC stopped at {} iterations at step {} (residuals {:.3e} "
                   "{:.3e})",
                   r.iterations, step, r.residual_u, r.residual_c);
}

// Forces on the particles with the gas fields of this step: drag and pressure-gradient force
// (the pressure-force weights are the mean of the two cells' weights at each face, consistent
// with the face fractions, so that the pressure forces on gas and solids sum to -grad P over
// the box), phi_gs (T1-24) and the heat.
void FixFVMGas::apply_to_particles(std::size_t npc, bool allow_solve, const AtomArrays &a)
{
  const sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  const int dim = b.dim;
  const double dt = update->dt;
  sdph::fvm::face_pressure_gradients(s, pressure_gradient);
  double fsum[3] = {0.0, 0.0, 0.0};
  for (std::size_t n = 0; n < npc; n++) {
    const ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    double ug[3], gradp[3];
    sdph::fvm::interpolate_faces(b, pc.st, s.u, ug);
    sdph::fvm::interpolate_face_means(b, pc.st, pressure_gradient, gradp);
    add_coupling_force(i, pc.k, ug, pc.vstar, pc.vs, gradp, pc.beta, a, fsum);
    // the coupling state the steps up to the next gas step use (every N > 1)
    for (int d = 0; d < 3; d++) {
      stored[i][kGasVelocityX + d] = d < dim ? ug[d] : 0.0;
      stored[i][kPressureGradientX + d] = d < dim ? gradp[d] : 0.0;
    }
    stored[i][kDrag] = pc.kfull;
    stored[i][kBeta] = pc.beta;
    stored[i][kSolidsVolume] = pc.vs;
    stored[i][kHaveCouplingState] = 1.0;
    const double heat_prev = stored[i][kHeat];
    stored[i][kHeat] = 0.0;
    if (energy_eq) {
      stored[i][kHeat] = heat_now[n];
      const double capacity = a.rmass[i] * particle_c_s(i, a.c_s_type);
      if (set.sdph_atoms)
        a.dtemp[i] += stored[i][kHeat] / capacity;
      else if (allow_solve)    // DEM: corrector of the trapezoidal rule (initial_integrate)
        a.temp[i] += 0.5 * dt * (stored[i][kHeat] - heat_prev) / capacity;
    }
  }
  record_coupling_force(fsum);
}

/* ----------------------------------------------------------------------
   evaporation of wet groups (species; PHYSICS.md section 7, doc/fix_fvm_gas_energy.rst
   "Evaporation")
------------------------------------------------------------------------- */

FixFVMGas::VapourField FixFVMGas::vapour_field() const
{
  if (!species_eq) return {};
  return {&set.liquid, &species_eq->pending, absolute_pressure()};
}

// species with atom_style sdph: the wet groups of the fix group dry
bool FixFVMGas::evaporating() const
{
  return set.sdph_atoms && energy_eq && vapour_field().liquid;
}

// Every wet group of the fix group must be able to evaporate: an atom_style sdph group (not a
// DEM sphere) with a usable wet state, and a liquid from the species keyword.
void FixFVMGas::check_wet_atoms()
{
  const AtomArrays a = atom_arrays();
  const VapourField vf = vapour_field();
  int wet = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(a.mask[i] & groupbit) || !(a.fvol0[i] > 0.0)) continue;
    wet++;
    if (a.is_dem(i))
      error->one(FLERR,
                 "fix fvm/gas: atom {} is a DEM sphere with fvol0 {}: only atom_style sdph groups "
                 "(dmean > 0) evaporate",
                 atom->tag[i], a.fvol0[i]);
    if (!vf.liquid || !energy_eq)
      error->one(FLERR,
                 "fix fvm/gas: atom {} is wet (fvol0 {}) but there is no liquid data for its "
                 "evaporation: give the keywords energy yes and species NAME file LIQUID",
                 atom->tag[i], a.fvol0[i]);
    const sdph::WetParticle p{a.rmass[i], a.sdph->ngrain[i],  a.sdph->mgrain0[i],
                              a.fvol0[i], core_density(i, a), a.dmean[i],
                              a.dvar[i],  a.temp[i],          particle_c_s(i, a.c_s_type)};
    const std::string problem = sdph::check_wet_particle(p, vf.liquid->density, domain->dimension);
    if (!problem.empty())
      error->one(FLERR, "fix fvm/gas: wet atom {} (set_sdph fvol0, mgrain0): {}", atom->tag[i],
                 problem);
  }
  have_wet_atoms = exchange->max(wet) > 0;
  if (have_wet_atoms) check_fix_order();
}

// The liquid goes at the start of a step, before fix sdph's predictor takes the temperature
// rate: fix sdph must come after this fix (evaporate()).
void FixFVMGas::check_fix_order() const
{
  const int me = modify->find_fix(id);
  for (int k = 0; k < me; k++)
    if (strcmp(modify->fix[k]->style, "sdph") == 0)
      error->all(FLERR,
                 "fix fvm/gas: with evaporation define fix fvm/gas before fix {} (sdph): the "
                 "grains lose their liquid at the start of a step, before fix sdph integrates",
                 modify->fix[k]->id);
}

// At the start of a step (before fix sdph): each wet group of the fix group evaporates over the
// step with the gas of the last gas step at its position (sdph::evaporate_particle); the vapour,
// its enthalpy and momentum go to the gas with the weights of the drag and heat.  A mass change
// here, before the forces of the step, keeps a run split in two equal to an unbroken one.
void FixFVMGas::evaporate()
{
  const VapourField vf = vapour_field();
  const AtomArrays a = atom_arrays();
  const std::size_t npc = make_stencils(a);
  interpolate_gas_state(npc, solver->u, a);
  int boiling = 0;
  for (std::size_t n = 0; n < npc; n++)
    if (a.is_wet(pcs[n].i)) release_vapour(pcs[n], a, vf, boiling);
  double *fields[2] = {vf.pending->data(), energy_eq->pending.data()};
  exchange->add_halo(solver->block, fields, 2);
  boiling_last_step = boiling;
}

// One wet group: the new mass, temperature and grain size; rho follows the mass (the group's
// SPH volume m / rho is kept: its grains shrink in place); the temperature rate of the last
// step, which fix sdph applies once more, is rescaled so that it brings the same heat.
void FixFVMGas::release_vapour(const ParticleCoupling &pc, const AtomArrays &a,
                               const VapourField &vf, int &boiling)
{
  const Block &b = solver->block;
  const int i = pc.i;
  sdph::GasAtParticle gas;
  gas.temp = pc.temp_g;    // interpolate_gas_state
  gas.vapour_mass_fraction = pc.y_g;
  gas.density = pc.rho_g;
  gas.viscosity = set.mu_g;
  gas.slip = pc.slip;
  gas.absolute_pressure = vf.absolute_pressure;
  gas.heat_capacity = set.cp_g;
  gas.air_molar_mass = air_molar_mass();
  AtomVecSDPH &s = *a.sdph;
  const sdph::WetParticle p{a.rmass[i], s.ngrain[i],        s.mgrain0[i],
                            a.fvol0[i], core_density(i, a), a.dmean[i],
                            a.dvar[i],  a.temp[i],          particle_c_s(i, a.c_s_type)};
  const sdph::ParticleEvaporationStep step =
      sdph::evaporate_particle(*vf.liquid, p, gas, b.dim, update->dt);
  if (step.clipped) stored[i][kClips] += 1.0;
  if (step.regime == sdph::EvaporationRegime::boiling) boiling++;
  if (step.vapour_mass == 0.0) return;
  if (!(step.mass > 0.0))
    error->one(FLERR,
               "fix fvm/gas: atom {} (grains without a core, fvol0 1) has evaporated completely "
               "at step {}: give the grains a core (fvol0 < 1) or delete the group before",
               atom->tag[i], update->ntimestep);
  atom->rho[i] *= step.mass / p.mass;
  a.dtemp[i] *= p.mass / step.mass;
  a.rmass[i] = step.mass;
  a.temp[i] = step.temp;
  s.dmean[i] = step.dmean;
  s.dvar[i] = step.dvar;
  sdph::fvm::deposit_cell(b, pc.st, step.vapour_mass, *vf.pending);
  sdph::fvm::deposit_cell(b, pc.st, step.vapour_enthalpy, energy_eq->pending);
  for (int d = 0; d < b.dim; d++) stored[i][kVapourMomentumX + d] += step.vapour_mass * a.v[i][d];
  stored[i][kLatentHeld] += step.latent_heat_held;
}

// Thermo outputs of evaporation (vector elements 33-36, doc/fix_fvm_gas_energy.rst): liquid
// left in the fix group's wet groups [kg], latent heat held by the vapour they released [J,
// h_fg,0 per kg, cumulative], condensation clips (cumulative), groups boiling at the last step.
double FixFVMGas::evaporation_vector(int n)
{
  if (!set.sdph_atoms || n >= kEvaporationVectorSize) return 0.0;
  const AtomVecSDPH *avec = AtomVecSDPH::of(atom);
  double local[kEvaporationVectorSize] = {0.0, 0.0, 0.0, static_cast<double>(boiling_last_step)};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    local[0] += avec->liquid_mass(i);
    local[1] += stored[i][kLatentHeld];
    local[2] += stored[i][kClips];
  }
  double total[kEvaporationVectorSize];
  MPI_Allreduce(local, total, kEvaporationVectorSize, MPI_DOUBLE, MPI_SUM, world);
  return total[n];
}

void FixFVMGas::check_finite(const char *where)
{
  const sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  int bad = 0;
  for (int k = 0; k < b.n[2] && !bad; k++)
    for (int j = 0; j < b.n[1] && !bad; j++)
      for (int i = 0; i < b.n[0] && !bad; i++) {
        const std::size_t c = b.idx(i, j, k);
        if (!std::isfinite(s.p[c])) bad = 1;
        for (int d = 0; d < b.dim; d++)
          if (!std::isfinite(s.u[d][c])) bad = 2;
      }
  const int any = static_cast<int>(exchange->max(bad));    // timed as Comm, as the solver's
  if (any)
    error->all(FLERR, "fix fvm/gas: non-finite gas {} {} at step {} (residuals {} {})",
               any == 1 ? "pressure" : "velocity", where, update->ntimestep, record.last_res_u,
               record.last_res_c);
}

// A cell field of the energy or species step (T, Y) must be finite on every owned cell of
// every rank; `what` names the field and the step in the error.
void FixFVMGas::require_finite_cells(const std::vector<double> &field, const char *what)
{
  int bad = 0;
  sdph::fvm::for_each_owned_cell(solver->block, [&](std::size_t q) {
    if (!std::isfinite(field[q])) bad = 1;
  });
  if (exchange->max(bad) > 0)
    error->all(FLERR, "fix fvm/gas: non-finite {} at step {}", what, update->ntimestep);
}

/* ----------------------------------------------------------------------
   output: thermo, restart, memory
------------------------------------------------------------------------- */

double FixFVMGas::compute_scalar()
{
  return set.dp_set ? sdph::fvm::pressure_drop(*solver, set.dp_lo, set.dp_hi, nullptr, world) : 0.0;
}

// this rank's coupling force of the last coupling (or re-application of the stored forces)
void FixFVMGas::record_coupling_force(const double fsum[3])
{
  for (int d = 0; d < 3; d++) coupling_partial[d] = fsum[d];
  coupling_summed = false;
}

// the coupling force and clamped-cell count of the last coupling, summed over the ranks once
// per coupling, on the first output that asks (LAMMPS evaluates thermo and variables on
// every rank, so the reduction is collective as compute_vector must be)
const double *FixFVMGas::coupling_totals()
{
  if (!coupling_summed) {
    MPI_Allreduce(coupling_partial, coupling_total, 4, MPI_DOUBLE, MPI_SUM, world);
    coupling_summed = true;
  }
  return coupling_total;
}

double FixFVMGas::compute_vector(int n)
{
  switch (n) {
    case 0:
      return compute_scalar();
    case 1:
      return record.mass_in_total;
    case 2:
      return record.mass_out_total;
    case 3:
      return record.last_imbalance;
    case 4:
      return last_iterations;
    case 5:
      return record.last_res_u;
    case 6:
      return record.last_res_c;
    case 7:
      return solver->gas_mass();
    case 8:
      return last_pressure_iterations;
    case 9:
    case 10:
    case 11: {
      double m[3];
      sdph::fvm::gas_momentum(*solver, m, world);
      return m[n - 9];
    }
    case 12:
    case 13:
    case 14:
      return coupling_totals()[n - 12];
    case 15: {
      double am = 0.0;
      if (set.dp_set) sdph::fvm::pressure_drop(*solver, set.dp_lo, set.dp_hi, &am, world);
      return am;
    }
    case 16:
      return coupling_totals()[3];
    default:
      if (n == kUnconvergedElement) return static_cast<double>(record.unconverged_steps);
      if (n >= kEvaporationElement) return evaporation_vector(n - kEvaporationElement);
      if (n >= kSpeciesFirstElement) return species_vector(n - kSpeciesFirstElement);
      if (n >= kTurbulenceElement) return turbulence_vector(n - kTurbulenceElement);
      return n >= kVectorSize ? energy_vector(n - kVectorSize) : 0.0;
  }
}

// Thermo outputs of energy yes (vector elements 18-23, doc/fix_fvm_gas_energy.rst).
double FixFVMGas::energy_vector(int n)
{
  if (!energy_eq) return 0.0;
  switch (n) {
    case 0: {    // mean gas temperature, weighted by gas volume
      double m[2];
      energy_eq->local_means(m[0], m[1]);
      double t[2];
      MPI_Allreduce(m, t, 2, MPI_DOUBLE, MPI_SUM, world);
      return t[1] > 0 ? t[0] / t[1] : 0.0;
    }
    case 1:      // mean solids temperature, weighted by mass
    case 4: {    // solids enthalpy sum m c_s T
      const double *temp = particle_temp();
      const double *c_s_type = pair_c_s();
      double m[3] = {0, 0, 0};
      for (int i = 0; i < atom->nlocal; i++)
        if (atom->mask[i] & groupbit) {
          m[0] += atom->rmass[i] * temp[i];
          m[1] += atom->rmass[i];
          m[2] += atom->rmass[i] * particle_c_s(i, c_s_type) * temp[i];
        }
      double t[3];
      MPI_Allreduce(m, t, 3, MPI_DOUBLE, MPI_SUM, world);
      if (n == 4) return t[2];
      return t[1] > 0 ? t[0] / t[1] : 0.0;
    }
    case 2: {    // heat given to the solids so far
      double t = 0.0;
      MPI_Allreduce(&record.heat_to_solids, &t, 1, MPI_DOUBLE, MPI_SUM, world);
      return t;
    }
    case 3: {    // gas enthalpy (plus the heat deposited for the next gas step)
      const double e = energy_eq->local_enthalpy();
      double t = 0.0;
      MPI_Allreduce(&e, &t, 1, MPI_DOUBLE, MPI_SUM, world);
      return t;
    }
    case 5:
      return record.heat_boundary;
    default:
      return 0.0;
  }
}

// Thermo outputs of turbulence kepsilon (vector elements 25-28, doc/fix_fvm_gas.rst).
double FixFVMGas::turbulence_vector(int n)
{
  if (!turbulence) return 0.0;
  switch (n) {
    case 0:    // cells of k clipped so far
    case 1:    // ... of eps
      return turbulence_clips[n];
    case 2: {    // turbulent kinetic energy of the gas sum alpha rho k V [J]
      const double e = turbulence->local_kinetic_energy();
      double t = 0.0;
      MPI_Allreduce(&e, &t, 1, MPI_DOUBLE, MPI_SUM, world);
      return t;
    }
    case 3:    // max mu_t / mu_g
      return exchange->max(turbulence->local_max_viscosity_ratio());
    default:
      return 0.0;
  }
}

// Thermo outputs of species (vector elements 29-32, doc/fix_fvm_gas_energy.rst): vapour in the
// box [kg] (with that deposited for the next gas step), out through the outlets, in through
// the inlets and deposited by the particles, cumulative [kg].
double FixFVMGas::species_vector(int n)
{
  if (!species_eq) return 0.0;
  switch (n) {
    case 0: {
      const double m = species_eq->local_vapour_mass();
      double t = 0.0;
      MPI_Allreduce(&m, &t, 1, MPI_DOUBLE, MPI_SUM, world);
      return t;
    }
    case 1:
      return record.vapour_out_total;
    case 2:
      return record.vapour_in_total;
    case 3:
      return record.vapour_deposited_total;
    default:
      return 0.0;
  }
}

// The vapour step after the energy's, with the same face mass fluxes; the vapour deposited
// entered the continuity as its mass source.
void FixFVMGas::advance_species(double dt_gas)
{
  const sdph::fvm::SpeciesReport sr = species_eq->step(dt_gas);
  record.vapour_in_total += sr.inflow;
  record.vapour_out_total += sr.outflow;
  record.vapour_deposited_total += sr.deposited;
  require_finite_cells(species_eq->Y, "vapour mass fraction after the species step");
}

void FixFVMGas::write_restart(FILE *fp)
{
  const std::vector<double> list =
      sdph::fvm::gather_gas_state(*solver, energy_eq.get(), species_eq.get(), set.ideal_gas,
                                  record, world, false, turbulence.get());
  if (comm->me == 0) {
    const int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixFVMGas::restart(char *buf)
{
  load_state(reinterpret_cast<const double *>(buf));
}

void FixFVMGas::load_state(const double *list)
{
  const bool turbulent_state = sdph::fvm::gas_state_is_turbulent(list);
  if (turbulent_state && !turbulence)
    error->all(FLERR,
               "fix fvm/gas: the restart file holds a turbulence kepsilon state, but this fix "
               "is laminar (give turbulence kepsilon)");
  if (!turbulent_state && turbulence)
    error->all(FLERR,
               "fix fvm/gas: turbulence kepsilon, but the restart file holds a laminar gas "
               "state (no k and eps to continue from)");
  if (!sdph::fvm::load_gas_state(*solver, energy_eq.get(), species_eq.get(), set.ideal_gas, list,
                                 comm->me, record, turbulence.get()))
    error->all(FLERR,
               "fix fvm/gas: restart file has a different grid (or other energy / species / rho/g "
               "ideal settings)");
}

double FixFVMGas::memory_usage()
{
  // the solver's fields, energy's and species' (Y, alpha_prev, rho_prev, pending and work)
  const int fields = 40 + (species_eq ? 6 : 0);
  return static_cast<double>(solver->block.size) * sizeof(double) * fields +
      static_cast<double>(pcs.capacity()) *
      (sizeof(ParticleCoupling) + sizeof(sdph::fvm::GenericStencils));
}
