/* ----------------------------------------------------------------------
   SDPH package for LAMMPS: fix fvm/gas (doc/fix_fvm_gas.rst).
   The grid is split over the ranks like the atoms: every rank owns the cells whose centres
   lie in its sub-domain plus kGhost ghost layers, exchanged with the six brick neighbours
   (comm->procneigh).  The physics lives in the LAMMPS-free sdph_fvm_*.cpp and sdph_drag.cpp.
------------------------------------------------------------------------- */

#include "fix_fvm_gas.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "math_const.h"
#include "memory.h"
#include "pair.h"
#include "timer.h"
#include "update.h"
#include "variable.h"

#include "sdph_drag.h"
#include "sdph_fvm_coupling.h"
#include "sdph_fvm_energy.h"
#include "sdph_fvm_solver.h"
#include "sdph_heat.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;
using sdph::fvm::Bc;
using sdph::fvm::Block;

namespace {

constexpr int kVectorSize = 17;
const char *face_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

// Halo exchange with the brick neighbours of LAMMPS's processor grid.  Along each axis both
// directions are posted at once (one message latency per axis instead of two, and all fields
// of a call in one message): the gas step of a small grid is bound by exchange latency.
// The waits for the messages and reductions are timed as Comm, not Modify (as pair
// sdph/ktgf does for its own): Modify is then the fix's own work on each rank, and the
// latency and the waits for a slower rank show as Comm.
class MpiExchange : public sdph::fvm::Exchange {
 public:
  MpiExchange(MPI_Comm world, const int procneigh[3][2], const int procgrid[3],
              LAMMPS_NS::Timer *timer) :
      world_(world),
      timer_(timer)
  {
    for (int d = 0; d < 3; d++) {
      nb_[d][0] = procneigh[d][0];
      nb_[d][1] = procneigh[d][1];
      grid_[d] = procgrid[d];
    }
  }
  void fill_halo(const Block &b, double *f) override { fill_halo(b, &f, 1); }
  void add_halo(const Block &b, double *f) override { add_halo(b, &f, 1); }
  void fill_halo(const Block &b, double *const *f, int count) override
  {
    fill_halo(b, f, count, sdph::fvm::kGhost);
  }
  void fill_halo(const Block &b, double *const *f, int count, int width) override
  {
    for (int d = 0; d < b.dim; d++) {
      const int n = b.n[d], g = std::min(width, b.g[d]);
      if (grid_[d] == 1) {
        if (b.periodic[d])
          for (int m = 0; m < count; m++) {
            sdph::fvm::copy_slab(b, f[m], d, n - g, -g, g, false);
            sdph::fvm::copy_slab(b, f[m], d, 0, n, g, false);
          }
        continue;
      }
      // my low owned slab -> the low neighbour's high ghosts, my high one -> the high's low
      exchange(b, f, count, d, 0, n - g, -g, n, g, false);
    }
  }
  void add_halo(const Block &b, double *const *f, int count) override
  {
    for (int d = b.dim - 1; d >= 0; d--) {
      const int n = b.n[d], g = b.g[d];
      if (grid_[d] == 1) {
        if (b.periodic[d]) {
          std::vector<double> zero(sdph::fvm::slab_size(b, d, g), 0.0);
          for (int m = 0; m < count; m++) {
            sdph::fvm::copy_slab(b, f[m], d, -g, n - g, g, true);
            sdph::fvm::copy_slab(b, f[m], d, n, 0, g, true);
            sdph::fvm::unpack_slab(b, f[m], d, -g, g, zero.data(), false);
            sdph::fvm::unpack_slab(b, f[m], d, n, g, zero.data(), false);
          }
        }
        continue;
      }
      // my low ghosts -> the low neighbour's high owned slab, my high ghosts -> the high's low
      exchange(b, f, count, d, -g, n, 0, n - g, g, true);
      int lo, hi;
      partners(b, d, lo, hi);
      std::vector<double> zero(sdph::fvm::slab_size(b, d, g), 0.0);
      for (int m = 0; m < count; m++) {
        if (lo != MPI_PROC_NULL) sdph::fvm::unpack_slab(b, f[m], d, -g, g, zero.data(), false);
        if (hi != MPI_PROC_NULL) sdph::fvm::unpack_slab(b, f[m], d, n, g, zero.data(), false);
      }
    }
  }
  void sum(double *v, int count) override
  {
    as_comm([&] {
      MPI_Allreduce(MPI_IN_PLACE, v, count, MPI_DOUBLE, MPI_SUM, world_);
    });
  }
  double max(double v) override
  {
    double r;
    as_comm([&] {
      MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, world_);
    });
    return r;
  }

 private:
  MPI_Comm world_;
  LAMMPS_NS::Timer *timer_;
  int nb_[3][2], grid_[3];
  std::vector<double> sbuf_, rbuf_;
  // the time so far as Modify, that of the wait as Comm
  template <class Wait> void as_comm(Wait &&wait)
  {
    timer_->stamp(LAMMPS_NS::Timer::MODIFY);
    wait();
    timer_->stamp(LAMMPS_NS::Timer::COMM);
  }
  void partners(const Block &b, int d, int &lo, int &hi) const
  {
    lo = (b.at_low(d) && !b.periodic[d]) ? MPI_PROC_NULL : nb_[d][0];
    hi = (b.at_high(d) && !b.periodic[d]) ? MPI_PROC_NULL : nb_[d][1];
  }
  // Along axis d: send the slabs [send_lo, +g) to the low neighbour and [send_hi, +g) to the
  // high one, receive theirs into [recv_lo, +g) (from the low) and [recv_hi, +g) (from the
  // high), copying or adding (g: the layers exchanged).  The tags tell the two directions
  // apart when both neighbours are the same rank (two ranks on a periodic axis).
  void exchange(const Block &b, double *const *f, int count, int d, int send_lo, int send_hi,
                int recv_lo, int recv_hi, int g, bool add)
  {
    int lo, hi;
    partners(b, d, lo, hi);
    const std::size_t m = sdph::fvm::slab_size(b, d, g), all = m * count;
    sbuf_.resize(2 * all);
    rbuf_.resize(2 * all);
    double *to_lo = sbuf_.data(), *to_hi = to_lo + all;
    double *from_lo = rbuf_.data(), *from_hi = from_lo + all;
    constexpr int kTagDown = 7301, kTagUp = 7302;    // sent to the low / to the high neighbour
    MPI_Request req[4];
    int nreq = 0;
    const int len = static_cast<int>(all);
    if (lo != MPI_PROC_NULL) MPI_Irecv(from_lo, len, MPI_DOUBLE, lo, kTagUp, world_, &req[nreq++]);
    if (hi != MPI_PROC_NULL)
      MPI_Irecv(from_hi, len, MPI_DOUBLE, hi, kTagDown, world_, &req[nreq++]);
    if (lo != MPI_PROC_NULL) {
      for (int k = 0; k < count; k++) sdph::fvm::pack_slab(b, f[k], d, send_lo, g, to_lo + k * m);
      MPI_Isend(to_lo, len, MPI_DOUBLE, lo, kTagDown, world_, &req[nreq++]);
    }
    if (hi != MPI_PROC_NULL) {
      for (int k = 0; k < count; k++) sdph::fvm::pack_slab(b, f[k], d, send_hi, g, to_hi + k * m);
      MPI_Isend(to_hi, len, MPI_DOUBLE, hi, kTagUp, world_, &req[nreq++]);
    }
    as_comm([&] {
      MPI_Waitall(nreq, req, MPI_STATUSES_IGNORE);
    });
    // the high side first: with fewer than 2 g cells the two slabs overlap and the sums keep
    // the order of the serial copies
    for (int k = 0; k < count; k++) {
      if (hi != MPI_PROC_NULL) sdph::fvm::unpack_slab(b, f[k], d, recv_hi, g, from_hi + k * m, add);
      if (lo != MPI_PROC_NULL) sdph::fvm::unpack_slab(b, f[k], d, recv_lo, g, from_lo + k * m, add);
    }
  }
};

}    // namespace

// one coupled particle in a coupling pass (couple)
struct FixFVMGas::ParticleCoupling {
  int i;
  double vs;          // solids volume (per unit depth in 2-D)
  double k;           // drag coefficient after partial elimination [kg/s]
  double beta;        // beta_gs at the particle [kg/m3/s]
  double vstar[3];    // velocity predicted without drag
  // gas state at the particle, for the drag and the heat exchange
  double alpha_g, slip, rho_g;
  sdph::fvm::ParticleStencils st;    // its generic form (3-D) in pcs_generic
};

/* ---------------------------------------------------------------------- */

FixFVMGas::FixFVMGas(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(Mode::sdph), nevery(1), by_size(false), kernel(1.0), alpha_min(0.25),
    two_way(true), rho_s_keyword(-1.0), dp_lo(0), dp_hi(0), dp_set(false), vtk_every(0),
    rho_g(1.225), mu_g(1.7895e-5), tolerance(1e-5), max_iterations(200), relax(0.9),
    have_state(false), last_gas_step(-1), mass_in_total(0), mass_out_total(0), last_imbalance(0),
    last_res_u(0), last_res_c(0), last_iterations(0), last_pressure_iterations(0),
    coupling_summed(true), stored(nullptr), last_force_step(-1),
    natoms_at_force(-1), signature_at_force{std::nan(""), 0.0}, energy(false), cp_g(1006.43),
    k_g(0.0242), temp_g0(293.15), c_s_keyword(-1.0), heat_groupbit(0), heat_to_solids(0.0),
    heat_boundary(0.0), last_substeps(0), ideal_gas(false), p_ref(0.0), molar_mass(0.0)
{
  const std::string cmd = "fix fvm/gas";
  restart_global = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = kVectorSize;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  for (int d = 0; d < 3; d++) {
    ncells[d] = 0;
    cell_size[d] = 0.0;
    gravity[d] = 0.0;
  }
  for (int k = 0; k < 4; k++) coupling_partial[k] = coupling_total[k] = 0.0;
  const int dim = domain->dimension;
  for (int f = 0; f < 6; f++) {
    bc_type[f] = static_cast<int>(Bc::wall);
    bc_pressure[f] = 0.0;
    if (domain->periodicity[f / 2]) bc_type[f] = static_cast<int>(Bc::periodic);
  }

  if (auto *avec = dynamic_cast<AtomVecSDPH *>(atom->avec)) {
    (void) avec;
    mode = Mode::sdph;
  } else if (atom->radius_flag && atom->rmass_flag) {
    mode = Mode::dem;
  } else {
    error->all(FLERR,
               cmd +
                   ": the group must be atom_style sdph or sphere (needs rmass and "
                   "dmean, or rmass and radius)");
  }

  auto parse_velocity = [&](const char *s) {
    VelocitySpec v;
    if (utils::strmatch(s, "^v_"))
      v.variable = s + 2;
    else
      v.value = utils::numeric(FLERR, s, false, lmp);
    return v;
  };
  auto face_index = [&](const char *s) {
    for (int f = 0; f < 6; f++)
      if (strcmp(s, face_names[f]) == 0) {
        if (f / 2 >= dim) error->all(FLERR, cmd + ": face {} does not exist in 2-D", s);
        return f;
      }
    error->all(FLERR, cmd + ": unknown face {} (xlo xhi ylo yhi zlo zhi)", s);
    return -1;
  };
  auto need = [&](int iarg, int count, const char *kw) {
    if (iarg + count >= narg) error->all(FLERR, cmd + ": keyword {} needs {} value(s)", kw, count);
  };

  // keywords that take one value > 0
  const std::pair<const char *, double *> positive_values[] = {
      {"rho_g", &rho_g}, {"mu_g", &mu_g}, {"rho_s", &rho_s_keyword}, {"tol", &tolerance}};

  int iarg = 3;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    double *positive_target = nullptr;
    for (const auto &[name, target] : positive_values)
      if (kw == name) positive_target = target;
    if (kw == "rho_g" && iarg + 1 < narg && strcmp(arg[iarg + 1], "ideal") == 0)
      positive_target = nullptr;    // rho_g ideal p_ref M: energy_keyword()
    if (positive_target) {
      need(iarg, 1, kw.c_str());
      *positive_target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (*positive_target <= 0.0) error->all(FLERR, cmd + ": {} must be > 0", kw);
      iarg += 2;
    } else if (kw == "cells") {
      need(iarg, dim, "cells");
      for (int d = 0; d < dim; d++)
        ncells[d] = utils::inumeric(FLERR, arg[iarg + 1 + d], false, lmp);
      for (int d = 0; d < dim; d++)
        if (ncells[d] < 1) error->all(FLERR, cmd + ": cells must be >= 1");
      by_size = false;
      iarg += 1 + dim;
    } else if (kw == "size") {
      need(iarg, dim, "size");
      for (int d = 0; d < dim; d++)
        cell_size[d] = utils::numeric(FLERR, arg[iarg + 1 + d], false, lmp);
      for (int d = 0; d < dim; d++)
        if (cell_size[d] <= 0.0) error->all(FLERR, cmd + ": size must be > 0");
      by_size = true;
      iarg += 1 + dim;
    } else if (kw == "every") {
      need(iarg, 1, "every");
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery < 1) error->all(FLERR, cmd + ": every must be >= 1");
      iarg += 2;
    } else if (kw == "gravity") {
      need(iarg, 3, "gravity");
      for (int d = 0; d < 3; d++) gravity[d] = utils::numeric(FLERR, arg[iarg + 1 + d], false, lmp);
      iarg += 4;
    } else if (kw == "iterations") {
      need(iarg, 1, "iterations");
      max_iterations = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (max_iterations < 1) error->all(FLERR, cmd + ": iterations must be >= 1");
      iarg += 2;
    } else if (kw == "relax") {
      need(iarg, 1, "relax");
      relax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (relax <= 0.0 || relax > 1.0) error->all(FLERR, cmd + ": relax must be in (0,1]");
      iarg += 2;
    } else if (kw == "kernel") {
      need(iarg, 1, "kernel");
      kernel = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kernel < 0.5 || kernel > 1.0) error->all(FLERR, cmd + ": kernel must be in [0.5,1]");
      iarg += 2;
    } else if (kw == "alpha_min") {
      need(iarg, 1, "alpha_min");
      alpha_min = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (alpha_min <= 0.0 || alpha_min >= 1.0)
        error->all(FLERR, cmd + ": alpha_min must be in (0,1)");
      iarg += 2;
    } else if (kw == "coupling") {
      need(iarg, 1, "coupling");
      const std::string c = arg[iarg + 1];
      if (c == "two")
        two_way = true;
      else if (c == "one")
        two_way = false;
      else
        error->all(FLERR, cmd + ": coupling must be two or one");
      iarg += 2;
    } else if (kw == "dp") {
      need(iarg, 2, "dp");
      dp_lo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      dp_hi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (dp_hi <= dp_lo) error->all(FLERR, cmd + ": dp needs lo < hi");
      dp_set = true;
      iarg += 3;
    } else if (kw == "floor") {
      need(iarg, 1, "floor");
      floor_height = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      floor_set = true;
      iarg += 2;
    } else if (kw == "vtk") {
      need(iarg, 2, "vtk");
      vtk_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      vtk_prefix = arg[iarg + 2];
      if (vtk_every < 1) error->all(FLERR, cmd + ": vtk interval must be >= 1");
      iarg += 3;
    } else if (kw == "bc") {
      need(iarg, 2, "bc");
      const int f = face_index(arg[iarg + 1]);
      if (domain->periodicity[f / 2])
        error->all(FLERR, cmd + ": bc on {}: the box is periodic along this axis", face_names[f]);
      const std::string type = arg[iarg + 2];
      if (type == "wall") {
        bc_type[f] = static_cast<int>(Bc::wall);
        iarg += 3;
      } else if (type == "inlet") {
        need(iarg, 3, "bc inlet");
        bc_type[f] = static_cast<int>(Bc::inlet);
        bc_velocity[f] = parse_velocity(arg[iarg + 3]);
        iarg += 4;
      } else if (type == "outlet") {
        need(iarg, 3, "bc outlet");
        bc_type[f] = static_cast<int>(Bc::outlet);
        bc_pressure[f] = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        iarg += 4;
      } else {
        error->all(FLERR, cmd + ": bc type {} unknown (wall, inlet, outlet)", type);
      }
    } else if (kw == "patch") {
      const int ntan = dim - 1;
      need(iarg, 2 + 2 * ntan, "patch");
      PatchSpec p;
      p.face = face_index(arg[iarg + 1]);
      for (int t = 0; t < ntan; t++) {
        p.lo[t] = utils::numeric(FLERR, arg[iarg + 2 + 2 * t], false, lmp);
        p.hi[t] = utils::numeric(FLERR, arg[iarg + 3 + 2 * t], false, lmp);
      }
      if (ntan == 1) p.lo[1] = p.hi[1] = 0.0;
      p.velocity = parse_velocity(arg[iarg + 2 + 2 * ntan]);
      patches.push_back(p);
      iarg += 3 + 2 * ntan;
    } else if (const int used = energy_keyword(narg, arg, iarg)) {
      iarg += used;
    } else {
      error->all(FLERR, cmd + ": unknown keyword {}", kw);
    }
  }

  // the grid must cover the box exactly
  const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
  for (int d = 0; d < dim; d++) {
    if (by_size) {
      const double count = prd[d] / cell_size[d];
      ncells[d] = static_cast<int>(std::lround(count));
      if (ncells[d] < 1 || std::fabs(count - ncells[d]) > 1e-6 * count)
        error->all(FLERR,
                   cmd +
                       ": size {} does not divide the box length {} along {} (the grid must "
                       "cover the box)",
                   cell_size[d], prd[d], "xyz"[d]);
    }
    if (ncells[d] < 1) error->all(FLERR, cmd + ": give the grid with cells or size");
  }
  for (const auto &p : patches) {
    if (bc_type[p.face] != static_cast<int>(Bc::inlet))
      error->all(FLERR, cmd + ": patch on {} needs bc {} inlet", face_names[p.face],
                 face_names[p.face]);
    const int a = p.face / 2;
    int t[2] = {a == 0 ? 1 : 0, a == 2 ? 1 : 2};
    for (int k = 0; k < dim - 1; k++) {
      const double lo = domain->boxlo[t[k]], hi = domain->boxhi[t[k]];
      const double eps = 1e-9 * (hi - lo);
      if (p.lo[k] >= p.hi[k] || p.lo[k] < lo - eps || p.hi[k] > hi + eps)
        error->all(FLERR, cmd + ": patch on {} extends outside the face ({} in [{},{}])",
                   face_names[p.face], "xyz"[t[k]], lo, hi);
    }
  }
  if (comm->style != 0) error->all(FLERR, cmd + ": needs comm_style brick");
  create_grid();
  create_energy();

  restart_peratom = 1;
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
  m++;
  for (int k = 0; k < kStored; k++) stored[nlocal][k] = extra[nlocal][m++];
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
  // DEM spheres with energy yes: this fix integrates their temperature d_temp
  return POST_FORCE | (energy && mode == Mode::dem ? INITIAL_INTEGRATE : 0);
}

// DEM spheres (energy yes): predictor of the trapezoidal rule, T* = T + dt Q_prev / (m c_s),
// as fix sdph does for temp; post_force adds dt/2 (Q - Q_prev) / (m c_s).
void FixFVMGas::initial_integrate(int)
{
  if (!energy_eq || mode != Mode::dem) return;
  double *temp = particle_temp();
  const double *c_s_type = pair_c_s();
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      temp[i] += dt * stored[i][4] / (atom->rmass[i] * particle_c_s(i, c_s_type));
}

double *FixFVMGas::particle_temp() const
{
  if (mode == Mode::sdph) return dynamic_cast<AtomVecSDPH *>(atom->avec)->temp;
  int flag = -1, cols = -1;
  const int index = atom->find_custom("temp", flag, cols);
  if (index < 0 || flag != 1 || cols != 0)
    error->all(FLERR,
               "fix fvm/gas: energy yes with atom_style sphere needs the per-atom temperature "
               "d_temp (define fix ID all property/atom d_temp before fix fvm/gas, and set it)");
  return atom->dvector[index];
}

// The atom style is looked up once per pass (sdph_dmean), not once per atom: the
// dynamic_cast showed in the profile of the coupling loops.
const double *FixFVMGas::sdph_dmean() const
{
  if (mode == Mode::dem) return nullptr;
  return dynamic_cast<AtomVecSDPH *>(atom->avec)->dmean;
}

double FixFVMGas::particle_diameter(int i, const double *dmean) const
{
  return dmean ? dmean[i] : 2.0 * atom->radius[i];
}

// Rank m along axis d owns the cells [bounds[d][m], bounds[d][m+1]): those whose centres lie
// in its subdomain.  The split is the same on every rank, so are these.
std::array<std::vector<int>, 3> FixFVMGas::cell_bounds() const
{
  const double *split[3] = {comm->xsplit, comm->ysplit, comm->zsplit};
  std::array<std::vector<int>, 3> bounds;
  for (int d = 0; d < domain->dimension; d++) {
    const int np = comm->procgrid[d];
    bounds[d].resize(np + 1);
    for (int m = 0; m < np; m++)
      bounds[d][m] = static_cast<int>(std::ceil(split[d][m] * ncells[d] - 0.5));
    bounds[d][np] = ncells[d];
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
  const std::vector<double> state = global_state(true);
  create_grid();
  energy_eq.reset();
  create_energy();
  load_state(state.data());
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
    if (d < b.dim) {
      b.nglobal[d] = ncells[d];
      b.origin[d] = domain->boxlo[d];
      b.h[d] = prd[d] / ncells[d];
      b.periodic[d] = domain->periodicity[d] != 0;
      const int me = comm->myloc[d];
      b.lo[d] = grid_bounds[d][me];
      b.n[d] = grid_bounds[d][me + 1] - grid_bounds[d][me];
    } else {
      b.nglobal[d] = 1;
      b.origin[d] = domain->boxlo[d];
      b.h[d] = 1.0;    // 2-D: a slice of unit depth
      b.lo[d] = 0;
      b.n[d] = 1;
    }
  }
  if (floor_set) {
    const int a = b.dim - 1;
    const double layer = (floor_height - b.origin[a]) / b.h[a];
    floor_layer = static_cast<int>(std::lround(layer));
    if (b.periodic[a] || std::fabs(layer - floor_layer) > 1e-6 || floor_layer < 1 ||
        floor_layer >= b.nglobal[a])
      error->all(FLERR,
                 "fix fvm/gas: floor {} must be a grid plane strictly inside the box along {} "
                 "(not periodic)",
                 floor_height, b.dim == 2 ? "y" : "z");
  }
  require_ghost_width(grid_bounds, false);

  std::array<sdph::fvm::FaceBc, 6> bc;
  for (int f = 0; f < 6; f++) {
    bc[f].type = static_cast<Bc>(bc_type[f]);
    bc[f].pressure = bc_pressure[f];
  }
  for (const auto &p : patches) {
    sdph::fvm::InletPatch ip;
    for (int t = 0; t < 2; t++) {
      ip.lo[t] = p.lo[t];
      ip.hi[t] = p.hi[t];
    }
    bc[p.face].patches.push_back(ip);
  }
  sdph::fvm::GasProperties gas;
  gas.rho = rho_g;
  gas.mu = mu_g;
  for (int d = 0; d < 3; d++) gas.gravity[d] = gravity[d];
  sdph::fvm::SolverSettings set;
  set.tolerance = tolerance;
  set.max_iterations = max_iterations;
  set.relax_u = relax;
  exchange = std::make_unique<MpiExchange>(world, comm->procneigh, comm->procgrid, timer);
  solver = std::make_unique<sdph::fvm::GasSolver>(b, bc, gas, set, *exchange);
  // start from the outlet pressure (or 0) everywhere
  double p0 = 0.0;
  for (int f = 0; f < 6; f++)
    if (bc_type[f] == static_cast<int>(Bc::outlet)) p0 = bc_pressure[f];
  std::fill(solver->p.begin(), solver->p.end(), p0);
  work_s.assign(solver->block.size, 0.0);
  update_inlets(true);    // variables are evaluated on the gas steps (they may not exist yet)
}

void FixFVMGas::init()
{
  const Block &b = solver->block;
  for (int d = 0; d < b.dim; d++)
    if (std::fabs(domain->boxlo[d] - b.origin[d]) > 1e-12 * std::fabs(b.h[d]) ||
        std::fabs(domain->prd[d] - b.h[d] * b.nglobal[d]) > 1e-9 * domain->prd[d])
      error->all(FLERR, "fix fvm/gas: the box changed since the grid was made");
  if (mode == Mode::sdph && rho_s_keyword <= 0.0 && !force->pair_match("sdph/ktgf", 1))
    error->all(FLERR, "fix fvm/gas: atom_style sdph needs rho_s (keyword, or pair sdph/ktgf)");
  if (energy_eq) {
    pair_c_s();    // energy yes: c_s from the keyword or pair sdph/ktgf
    auto check = [&](const ThermalSpec &t, const std::string &where) {
      if (t.variable.empty()) return;
      const int iv = input->variable->find(t.variable.c_str());
      if (iv < 0 || !input->variable->equalstyle(iv))
        error->all(FLERR, "fix fvm/gas: {}: variable {} is not an equal-style variable", where,
                   t.variable);
    };
    for (int f = 0; f < 6; f++) check(temp_bc[f], std::string("temp_bc ") + face_names[f]);
    for (const auto &[index, spec] : temp_patches)
      check(spec, "temp_patch " + std::to_string(index + 1));
  }
  for (int f = 0; f < 6; f++)
    if (!bc_velocity[f].variable.empty()) {
      const int iv = input->variable->find(bc_velocity[f].variable.c_str());
      if (iv < 0 || !input->variable->equalstyle(iv))
        error->all(FLERR, "fix fvm/gas: bc {} inlet: variable {} is not an equal-style variable",
                   face_names[f], bc_velocity[f].variable);
    }
  for (const auto &p : patches)
    if (!p.velocity.variable.empty()) {
      const int iv = input->variable->find(p.velocity.variable.c_str());
      if (iv < 0 || !input->variable->equalstyle(iv))
        error->all(FLERR, "fix fvm/gas: patch on {}: variable {} is not an equal-style variable",
                   face_names[p.face], p.velocity.variable);
    }
}

void FixFVMGas::update_inlets(bool constants_only)
{
  auto value = [&](const VelocitySpec &v) {
    if (v.variable.empty() || constants_only) return v.value;
    const int iv = input->variable->find(v.variable.c_str());
    if (iv < 0) error->all(FLERR, "fix fvm/gas: variable {} does not exist", v.variable);
    return input->variable->compute_equal(iv);
  };
  for (int f = 0; f < 6; f++)
    if (bc_type[f] == static_cast<int>(Bc::inlet)) {
      solver->bc[f].velocity = value(bc_velocity[f]);
      if (!std::isfinite(solver->bc[f].velocity))
        error->all(FLERR, "fix fvm/gas: bc {} inlet: velocity {} is not finite", face_names[f],
                   bc_velocity[f].variable.empty() ? "value" : "v_" + bc_velocity[f].variable);
    }
  std::vector<int> count(6, 0);
  for (const auto &p : patches) {
    const double v = value(p.velocity);
    if (!std::isfinite(v))
      error->all(FLERR, "fix fvm/gas: patch on {}: velocity {} is not finite", face_names[p.face],
                 p.velocity.variable.empty() ? "value" : "v_" + p.velocity.variable);
    solver->bc[p.face].patches[count[p.face]++].velocity = v;
  }
}

void FixFVMGas::setup(int)
{
  follow_decomposition();    // a `balance` command since the last run
  if (energy_eq && mode == Mode::dem) {
    const double *temp = particle_temp();
    bigint bad = 0, nbad = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && !(temp[i] > 0.0)) bad++;
    MPI_Allreduce(&bad, &nbad, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (nbad)
      error->all(FLERR,
                 "fix fvm/gas: {} atoms of the group have d_temp <= 0 K: set the temperature of "
                 "the spheres (set group ID d_temp T) before the run",
                 nbad);
  }
  // atoms added or deleted since (create_atoms, delete_atoms) have no stored force: recompute
  // ... and so have atoms moved (displace_atoms, set) or replaced one for one: compare a
  // signature of the group's positions with the one taken with the stored forces (not in
  // restart files: after read_restart the positions are those of the stored forces)
  double signature[2];
  position_signature(signature);
  const bool moved = std::isfinite(signature_at_force[0]) &&
      std::fabs(signature[0] - signature_at_force[0]) > 1e-12 * signature[1];
  if (last_force_step == update->ntimestep && natoms_at_force == atom->natoms && !moved) {
    double **f = atom->f;
    auto *avec = mode == Mode::sdph ? dynamic_cast<AtomVecSDPH *>(atom->avec) : nullptr;
    double fsum[3] = {0.0, 0.0, 0.0};
    const double *c_s_type = energy_eq ? pair_c_s() : nullptr;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(atom->mask[i] & groupbit)) continue;
      for (int d = 0; d < 3; d++) {
        f[i][d] += stored[i][d];
        fsum[d] += stored[i][d];
      }
      if (avec) avec->dtheta[i] += stored[i][3];
      if (energy_eq && avec)
        avec->dtemp[i] += stored[i][4] / (atom->rmass[i] * particle_c_s(i, c_s_type));
    }
    record_coupling_force(fsum);
    return;
  }
  couple(false);
}

// the positions of the stored forces: x changes only in initial_integrate, so those at the
// end of a run are those of its last post_force (taken once per run, not every step)
void FixFVMGas::post_run()
{
  position_signature(signature_at_force);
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

double FixFVMGas::particle_rho_s(int i, const double *rho_s_type) const
{
  if (mode == Mode::dem) {
    const double r = atom->radius[i];
    const double v = domain->dimension == 2 ? MY_PI * r * r : 4.0 * MY_PI / 3.0 * r * r * r;
    return atom->rmass[i] / v;
  }
  if (rho_s_type) return rho_s_type[atom->type[i]];
  return rho_s_keyword;
}

// One coupling pass (PHYSICS.md section 8): deposit the solids volume, the drag coefficient
// and the drag-free predicted velocity; solve the gas (on gas steps); interpolate the gas
// velocity and pressure gradient back with the same normalised weights; add drag, the
// pressure-gradient force and phi_gs.
void FixFVMGas::couple(bool allow_solve)
{
  sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  const int dim = b.dim;
  const double dt = update->dt;
  const bigint step = update->ntimestep;
  const bool gas_step = allow_solve && (step % nevery == 0);
  // the drag coefficient comes from the gas velocity before this step's solve: the current
  // field on a gas step; in a setup right after a gas step of the same time step (when no
  // stored forces can be re-applied) the field saved before that solve
  const bool use_old = !gas_step && have_state && last_gas_step == step;

  const double *rho_s_type = nullptr;
  if (mode == Mode::sdph && rho_s_keyword <= 0.0) {
    Pair *pair = force->pair_match("sdph/ktgf", 1);
    int dm = 0;
    if (pair) rho_s_type = static_cast<double *>(pair->extract("rho_s", dm));
    if (!rho_s_type) error->all(FLERR, "fix fvm/gas: no rho_s from pair sdph/ktgf");
  }
  auto *avec = mode == Mode::sdph ? dynamic_cast<AtomVecSDPH *>(atom->avec) : nullptr;

  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  const double *dmean = sdph_dmean();

  // 1. the particles' stencils, and the solids volume fraction at the cells.  The buffer pcs
  // only grows: its first npc entries are this pass's.
  if (pcs.size() < static_cast<std::size_t>(nlocal)) {
    pcs.resize(nlocal);
    pcs_generic.resize(nlocal);
  }
  std::size_t npc = 0;
  const double vcell = b.cell_volume();
  std::fill(work_s.begin(), work_s.end(), 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    ParticleCoupling &pc = pcs[npc++];
    pc.i = i;
    if (!sdph::fvm::make_particle_stencils(s, x[i], kernel, pc.st, pcs_generic[npc - 1],
                                           floor_layer))
      error->one(FLERR,
                 "fix fvm/gas: atom {} at ({} {} {}) lies outside the grid cells its rank "
                 "stores",
                 atom->tag[i], x[i][0], x[i][1], x[i][2]);
    pc.vs = rmass[i] / particle_rho_s(i, rho_s_type);
    sdph::fvm::deposit_cell(b, pc.st, pc.vs / vcell, work_s);
  }
  exchange->add_halo(b, work_s.data());
  int clamped = 0;
  for (int k = 0; k < b.n[2]; k++)
    for (int j = 0; j < b.n[1]; j++)
      for (int i = 0; i < b.n[0]; i++) {
        const std::size_t c = b.idx(i, j, k);
        double a = 1.0 - work_s[c];
        if (a < alpha_min) {
          a = alpha_min;
          clamped++;
        }
        s.alpha[c] = a;
      }
  s.update_ghosts();
  // face fractions: the mean of the two cells (a deposit straight onto the faces would pile
  // the solids of the half cell next to a wall or inlet onto the first interior face)
  for (int d = 0; d < dim; d++) {
    const int sd = b.stride[d];
    int hi[3] = {b.n[0], b.n[1], b.n[2]};
    hi[d] = b.face_end(d);
    for (int k = 0; k < hi[2]; k++)
      for (int j = 0; j < hi[1]; j++)
        for (int i = 0; i < hi[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          s.alpha_face[d][c] = 0.5 * (s.alpha[c] + s.alpha[c - sd]);
        }
  }
  if (!have_state) {
    s.alpha_old = s.alpha;
    for (int d = 0; d < dim; d++) s.alpha_face_old[d] = s.alpha_face[d];
    if (energy_eq) energy_eq->alpha_prev = s.alpha;
  }
  // the face fractions' ghosts: filled by the gas step, the only reader of them (the coupling
  // below reads the cells, whose ghosts were filled above)
  coupling_partial[3] = clamped;

  // 2. drag coefficient per particle, partially eliminated over the particle step; on gas
  // steps deposited onto the faces here (drag_k and drag_s for the gas solve in 3.)
  sdph::GasTransport tr;
  tr.rho_g = rho_g;
  tr.mu_g = mu_g;
  const auto &uref = use_old ? s.u_old : s.u;
  const bool deposit_drag = gas_step && two_way;
  if (gas_step)
    for (int d = 0; d < dim; d++) {
      std::fill(s.drag_k[d].begin(), s.drag_k[d].end(), 0.0);
      std::fill(s.drag_s[d].begin(), s.drag_s[d].end(), 0.0);
    }
  // Separate loops over the particles (gas state, drag closure, partial elimination, deposit):
  // each body is short enough for the processor to overlap the latency chains (interpolation
  // sums, square root, divisions) of consecutive particles, which one fused loop with the
  // closure's pow and atan calls and the deposit in the middle does not allow (measured on
  // examples/bubble-orifice: the whole coupling pass about 10 % faster split than fused).
  for (std::size_t n = 0; n < npc; n++) {
    ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    pc.alpha_g = std::min(sdph::fvm::interpolate_cell(b, pc.st, s.alpha), 1.0);
    double ug[3];
    sdph::fvm::interpolate_faces(b, pc.st, uref, ug);
    double slip2 = 0.0;
    for (int d = 0; d < dim; d++) {
      const double dv = ug[d] - v[i][d];
      slip2 += dv * dv;
    }
    pc.slip = std::sqrt(slip2);
    pc.rho_g = ideal_gas ? sdph::fvm::interpolate_cell(b, pc.st, s.rho) : rho_g;
  }
  for (std::size_t n = 0; n < npc; n++) {
    ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    const double as = std::max(1.0 - pc.alpha_g, 1e-12);
    const double di = particle_diameter(i, dmean);
    const double dvar = mode == Mode::sdph ? avec->dvar[i] : 0.0;
    if (di <= 0.0) error->one(FLERR, "fix fvm/gas: atom {} has dmean <= 0", atom->tag[i]);
    tr.rho_g = pc.rho_g;
    pc.beta = sdph::beta_group(as, di, dvar, pc.slip, dim, tr);
  }
  for (std::size_t n = 0; n < npc; n++) {
    ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    const double as = std::max(1.0 - pc.alpha_g, 1e-12);
    const double kfull = pc.beta * pc.vs / as;
    pc.k = kfull / (1.0 + kfull * dt / rmass[i]);
    for (int d = 0; d < dim; d++) pc.vstar[d] = v[i][d] + dt * f[i][d] / rmass[i];
  }
  if (deposit_drag)
    for (std::size_t n = 0; n < npc; n++) {
      const ParticleCoupling &pc = pcs[n];
      double ks[3];
      for (int d = 0; d < dim; d++) ks[d] = pc.k * pc.vstar[d];
      sdph::fvm::deposit_faces(b, pc.st, pc.k, s.drag_k, ks, s.drag_s);
    }

  // 2b. gas-solids heat (energy yes): Q = G (T_g - T_s) [W] into particle i, with
  // G = h_gs V_s / alpha_s (T1-18/19), T_g taken cell by cell over the particle's stencil.
  // Over a step fix sdph gives the particle dt/2 (Q_prev + Q) (trapezoidal rule); exactly
  // that energy is taken from the gas cells (the Q half from each cell by its own share, the
  // Q_prev half with the particle's weights).  On the gas side G is reduced to
  // G (1 - exp(-x)) / x, x = dt_gas S_c, S_c = sum G / (alpha_g rho_g c_p V) the exchange
  // rate of the cell: the exact relaxation of the gas towards solids of fixed temperature
  // over the gas step, so that fine dense grains (x >> 1) neither destabilise the explicit
  // gas update nor overshoot; G is unchanged where x << 1 (second order in x).
  std::vector<double> heat_now;
  const double *c_s_type = energy_eq ? pair_c_s() : nullptr;
  double *temp = energy_eq ? particle_temp() : nullptr;
  if (energy_eq) {
    const double pr = sdph::prandtl_number(cp_g, mu_g, k_g);
    heat_now.resize(npc);
    std::vector<double> conductance(npc);
    std::fill(work_s.begin(), work_s.end(), 0.0);
    for (std::size_t n = 0; n < npc; n++) {
      const auto &pc = pcs[n];
      const int i = pc.i;
      const double ag = pc.alpha_g;
      const double d = particle_diameter(i, dmean);
      const double re = pc.rho_g * d * pc.slip / mu_g;
      const double nu = sdph::gunn_nusselt(ag, re, pr);
      // h_gs V_s / alpha_s = 6 k_g alpha_g Nu V_s / d^2 (no 1/alpha_s singularity)
      conductance[n] = 6.0 * k_g * ag * nu * pc.vs / (d * d);
      if (heat_groupbit && !(atom->mask[i] & heat_groupbit)) conductance[n] = 0.0;
      sdph::fvm::deposit_cell(b, pc.st, conductance[n], work_s);
    }
    exchange->add_halo(b, work_s.data());
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          work_s[c] /= s.alpha[c] * s.rho[c] * cp_g * vcell;    // exchange rate S [1/s]
        }
    exchange->fill_halo(b, work_s.data());
    // Q_i = sum_c w_ic G_i r_c (T_c - T_s,i): each cell c of the particle's stencil gives
    // heat according to its own temperature (a cell at the solids temperature gives none,
    // which keeps T_g bounded next to a hot jet); r_c = (1 - exp(-x_c)) / x_c
    std::vector<double> &pend = energy_eq->pending;
    for (std::size_t n = 0; n < npc; n++) {
      const int i = pcs[n].i;
      double q = 0.0;
      sdph::fvm::for_each_cell_node(b, pcs[n].st, [&](std::size_t c, double w) {
        const double x = dt * nevery * work_s[c];
        const double relax = x > 1e-6 ? -std::expm1(-x) / x : 1.0 - 0.5 * x;
        const double qc = w * conductance[n] * relax * (energy_eq->T[c] - temp[i]);
        q += qc;
        if (allow_solve) pend[c] -= 0.5 * dt * qc;
      });
      heat_now[n] = q;
      if (!std::isfinite(q))
        error->one(FLERR, "fix fvm/gas: non-finite gas-solids heat on atom {} at step {}",
                   atom->tag[i], step);
    }
    if (allow_solve) {
      // the previous step's half, spread with the particle's weights
      for (std::size_t n = 0; n < npc; n++) {
        const double e = 0.5 * dt * (stored[pcs[n].i][4] + heat_now[n]);
        sdph::fvm::deposit_cell(b, pcs[n].st, -0.5 * dt * stored[pcs[n].i][4], pend);
        heat_to_solids += e;
      }
      exchange->add_halo(b, pend.data());
    }
  }

  // 3. the gas step
  if (gas_step) {
    update_inlets();
    if (energy_eq) {
      update_inlet_temperatures(false);
      // ideal gas: the density of the current T_g (one gas step behind the energy equation)
      if (ideal_gas) energy_eq->set_ideal_density(s, p_ref, molar_mass);
    }
    if (two_way) {    // the drag deposited in 2., all components in one exchange
      double *drag[6];
      for (int d = 0; d < dim; d++) {
        drag[2 * d] = s.drag_k[d].data();
        drag[2 * d + 1] = s.drag_s[d].data();
      }
      exchange->add_halo(b, drag, 2 * dim);
    }
    const sdph::fvm::StepReport r = s.step(dt * nevery);
    mass_in_total += r.mass_in;
    mass_out_total += r.mass_out;
    last_imbalance =
        ((r.mass_in - r.mass_out) - (r.inventory_after - r.inventory_before)) / r.inventory_after;
    last_res_u = r.residual_u;
    last_res_c = r.residual_c;
    last_iterations = r.iterations;
    last_pressure_iterations = r.pressure_iterations;
    last_gas_step = step;
    have_state = true;
    check_finite("after the gas step");
    if (energy_eq) {
      const sdph::fvm::EnergyReport er = energy_eq->step(dt * nevery);
      heat_boundary += er.boundary_heat;
      last_substeps = er.substeps;
      int bad = 0;
      for (int k = 0; k < b.n[2]; k++)
        for (int j = 0; j < b.n[1]; j++)
          for (int i = 0; i < b.n[0]; i++)
            if (!std::isfinite(energy_eq->T[b.idx(i, j, k)])) bad = 1;
      int any = 0;
      MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
      if (any)
        error->all(FLERR,
                   "fix fvm/gas: non-finite gas temperature after the energy step at step {}",
                   step);
    }
    if (!r.converged && comm->me == 0)
      error->warning(FLERR,
                     "fix fvm/gas: SIMPLEC stopped at {} iterations at step {} (residuals {:.3e} "
                     "{:.3e})",
                     r.iterations, step, r.residual_u, r.residual_c);
  }

  // 4. forces on the particles with the gas fields of this step
  double fsum[3] = {0.0, 0.0, 0.0};
  std::array<std::vector<double>, 3> &gp = s.drag_s;    // reuse as pressure-gradient buffers
  for (int d = 0; d < dim; d++) {
    const int sd = b.stride[d];
    std::vector<double> &g = gp[d];
    for (std::size_t c = static_cast<std::size_t>(sd); c < b.size; c++)
      g[c] = (s.p[c] - s.p[c - sd]) / b.h[d];
    // wall and inlet faces carry no momentum equation: extend the first interior gradient
    if (!b.periodic[d])
      for (int side = 0; side < 2; side++) {
        if ((side == 0 && !b.at_low(d)) || (side == 1 && !b.at_high(d))) continue;
        if (bc_type[2 * d + side] == static_cast<int>(Bc::outlet)) continue;
        int lo[3], hi[3];
        b.boundary_face_layer(d, side, lo, hi);
        for (int k = lo[2]; k < hi[2]; k++)
          for (int j = lo[1]; j < hi[1]; j++)
            for (int i = lo[0]; i < hi[0]; i++) {
              const std::size_t c = b.idx(i, j, k);
              g[c] = side == 0 ? g[c + sd] : g[c - sd];
            }
      }
  }
  // pressure-force weights: the mean of the two cells' weights at each face (consistent
  // with the face fractions above, so that the pressure forces on gas and solids sum to
  // -grad P over the box)
  for (std::size_t n = 0; n < npc; n++) {
    const ParticleCoupling &pc = pcs[n];
    const int i = pc.i;
    double ug[3], gradp[3];
    sdph::fvm::interpolate_faces(b, pc.st, s.u, ug);
    sdph::fvm::interpolate_face_means(b, pc.st, gp, gradp);
    for (int d = 0; d < dim; d++) {
      const double fd = pc.k * (ug[d] - pc.vstar[d]) - pc.vs * gradp[d];
      if (!std::isfinite(fd))
        error->one(FLERR, "fix fvm/gas: non-finite coupling force on atom {} at step {}",
                   atom->tag[i], step);
      f[i][d] += fd;
      fsum[d] += fd;
      stored[i][d] = fd;
    }
    for (int d = dim; d < 3; d++) stored[i][d] = 0.0;
    stored[i][3] = 0.0;
    if (avec) {
      // phi_gs = -3 beta Theta (T1-24) enters (3/2) rho dTheta/dt: dtheta += (2/3) phi_gs / rho
      stored[i][3] = -2.0 * pc.beta * avec->theta[i] / atom->rho[i];
      avec->dtheta[i] += stored[i][3];
    }
    const double heat_prev = stored[i][4];
    stored[i][4] = 0.0;
    if (energy_eq) {
      stored[i][4] = heat_now[n];
      if (avec)
        avec->dtemp[i] += stored[i][4] / (rmass[i] * particle_c_s(i, c_s_type));
      else if (allow_solve)    // DEM: corrector of the trapezoidal rule (initial_integrate)
        temp[i] += 0.5 * dt * (stored[i][4] - heat_prev) / (rmass[i] * particle_c_s(i, c_s_type));
    }
  }
  last_force_step = step;
  natoms_at_force = atom->natoms;
  record_coupling_force(fsum);

  if (allow_solve && vtk_every > 0 && step % vtk_every == 0) write_vtk();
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
               any == 1 ? "pressure" : "velocity", where, update->ntimestep, last_res_u,
               last_res_c);
}

void FixFVMGas::gas_momentum(double *mom) const
{
  const sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  double m[3] = {0.0, 0.0, 0.0};
  for (int d = 0; d < b.dim; d++)
    for (int k = 0; k < b.n[2] + (d == 2 ? b.face_end(2) - b.n[2] : 0); k++)
      for (int j = 0; j < b.n[1] + (d == 1 ? b.face_end(1) - b.n[1] : 0); j++)
        for (int i = 0; i < b.n[0] + (d == 0 ? b.face_end(0) - b.n[0] : 0); i++)
          if (s.face_solved(d, i, j, k)) {
            const std::size_t c = b.idx(i, j, k);
            m[d] += s.rho_face[d][c] * s.alpha_face[d][c] * s.u[d][c] * b.cell_volume();
          }
  MPI_Allreduce(m, mom, 3, MPI_DOUBLE, MPI_SUM, world);
}

// Plane average of a cell field at a height along the vertical axis (y in 2-D, z in 3-D),
// interpolated linearly between cell layers; also the mean gas fraction there.
double FixFVMGas::plane_average(const std::vector<double> &fld, double height,
                                double &alpha_mean) const
{
  const Block &b = solver->block;
  const int a = b.dim - 1;
  double xi = (height - b.origin[a]) / b.h[a] - 0.5;
  xi = std::max(0.0, std::min(xi, b.nglobal[a] - 1.0));
  const int j0 = std::min(static_cast<int>(std::floor(xi)), b.nglobal[a] - 1);
  const int j1 = std::min(j0 + 1, b.nglobal[a] - 1);
  const double t = xi - j0;
  double sums[5] = {0, 0, 0, 0, 0};    // f(j0), f(j1), count, alpha(j0), alpha(j1)
  for (int k = 0; k < b.n[2]; k++)
    for (int j = 0; j < b.n[1]; j++)
      for (int i = 0; i < b.n[0]; i++) {
        const int ijk[3] = {i, j, k};
        const int gl = b.lo[a] + ijk[a];
        const std::size_t c = b.idx(i, j, k);
        if (gl == j0) {
          sums[0] += fld[c];
          sums[2] += 1.0;
          sums[3] += solver->alpha[c];
        }
        if (gl == j1) {
          sums[1] += fld[c];
          sums[4] += solver->alpha[c];
        }
      }
  double tot[5];
  MPI_Allreduce(sums, tot, 5, MPI_DOUBLE, MPI_SUM, world);
  alpha_mean = ((1 - t) * tot[3] + t * tot[4]) / tot[2];
  return ((1 - t) * tot[0] + t * tot[1]) / tot[2];
}

double FixFVMGas::pressure_drop(double *alpha_mean) const
{
  if (!dp_set) {
    if (alpha_mean) *alpha_mean = 0.0;
    return 0.0;
  }
  double a0, a1;
  const double dp = plane_average(solver->p, dp_lo, a0) - plane_average(solver->p, dp_hi, a1);
  if (alpha_mean) {
    // mean gas fraction of the cells with centres between the two heights
    const Block &b = solver->block;
    const int a = b.dim - 1;
    double s[2] = {0, 0};
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const int ijk[3] = {i, j, k};
          const double z = b.origin[a] + (b.lo[a] + ijk[a] + 0.5) * b.h[a];
          if (z >= dp_lo && z <= dp_hi) {
            s[0] += solver->alpha[b.idx(i, j, k)];
            s[1] += 1.0;
          }
        }
    double t[2];
    MPI_Allreduce(s, t, 2, MPI_DOUBLE, MPI_SUM, world);
    *alpha_mean = t[1] > 0 ? t[0] / t[1] : 0.0;
  }
  return dp;
}

double FixFVMGas::compute_scalar()
{
  return pressure_drop(nullptr);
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
      return pressure_drop(nullptr);
    case 1:
      return mass_in_total;
    case 2:
      return mass_out_total;
    case 3:
      return last_imbalance;
    case 4:
      return last_iterations;
    case 5:
      return last_res_u;
    case 6:
      return last_res_c;
    case 7:
      return solver->gas_mass();
    case 8:
      return last_pressure_iterations;
    case 9:
    case 10:
    case 11: {
      double m[3];
      gas_momentum(m);
      return m[n - 9];
    }
    case 12:
    case 13:
    case 14:
      return coupling_totals()[n - 12];
    case 15: {
      double am = 0.0;
      pressure_drop(&am);
      return am;
    }
    case 16:
      return coupling_totals()[3];
    default:
      return n >= kVectorSize ? energy_vector(n - kVectorSize) : 0.0;
  }
}

/* ----------------------------------------------------------------------
   restart: the owned values of every field are gathered on rank 0 into global arrays of
   (N0+1) x (N1+1) x (N2+1) slots (cells use [0,N), faces [0,N] along their axis), as fix
   ttm/grid does; on reading each rank takes its own block back.
------------------------------------------------------------------------- */

namespace {
struct FieldRef {
  std::vector<double> *f;
  int axis;    // -1: cell field, d: face field of axis d
};
std::vector<FieldRef> restart_fields(sdph::fvm::GasSolver &s, sdph::fvm::GasEnergy *e, bool ideal)
{
  std::vector<FieldRef> r = {{&s.alpha_old, -1}, {&s.p, -1}};
  for (int d = 0; d < s.block.dim; d++) {
    r.push_back({&s.u[d], d});
    r.push_back({&s.u_old[d], d});
    r.push_back({&s.alpha_face_old[d], d});
  }
  if (e) {
    r.push_back({&e->T, -1});
    r.push_back({&e->alpha_prev, -1});
    r.push_back({&e->pending, -1});
  }
  if (e && ideal) {
    r.push_back({&s.rho_old, -1});
    r.push_back({&e->rho_prev, -1});
  }
  return r;
}
constexpr int kEnergyScalars = 2;    // after the fields: heat to the solids, boundary heat
constexpr int kHeader = 14;
}    // namespace

// The gas state as one list: a header, every field over the global slots, the energy
// scalars.  On rank 0 only (restart files) or on every rank (a new decomposition).
std::vector<double> FixFVMGas::global_state(bool on_every_rank)
{
  sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  const int G[3] = {b.nglobal[0] + 1, b.nglobal[1] + 1, b.dim == 3 ? b.nglobal[2] + 1 : 1};
  const std::size_t gsize = static_cast<std::size_t>(G[0]) * G[1] * G[2];
  const auto fields = restart_fields(s, energy_eq.get(), ideal_gas);
  std::vector<double> mine;
  for (std::size_t q = 0; q < fields.size(); q++) {
    const int ax = fields[q].axis;
    int hi[3] = {b.n[0], b.n[1], b.n[2]};
    if (ax >= 0) hi[ax] = b.face_end(ax);
    for (int k = 0; k < hi[2]; k++)
      for (int j = 0; j < hi[1]; j++)
        for (int i = 0; i < hi[0]; i++) {
          const std::size_t gi = (b.lo[0] + i) + G[0] * ((b.lo[1] + j) + G[1] * (b.lo[2] + k));
          mine.push_back(static_cast<double>(q * gsize + gi));
          mine.push_back((*fields[q].f)[b.idx(i, j, k)]);
        }
  }
  int nmine = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  const bool here = on_every_rank || comm->me == 0;
  if (on_every_rank)
    MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  else
    MPI_Gather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (here) {
    for (int r = 1; r < comm->nprocs; r++) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(displs.back() + counts.back());
  }
  if (on_every_rank)
    MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, world);
  else
    MPI_Gatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                MPI_DOUBLE, 0, world);
  double heat_total = 0.0;
  MPI_Allreduce(&heat_to_solids, &heat_total, 1, MPI_DOUBLE, MPI_SUM, world);
  std::vector<double> list;
  if (here) {
    list.assign(kHeader + fields.size() * gsize + (energy_eq ? kEnergyScalars : 0), 0.0);
    if (energy_eq) {
      list[kHeader + fields.size() * gsize] = heat_total;
      list[kHeader + fields.size() * gsize + 1] = heat_boundary;
    }
    list[0] = b.nglobal[0];
    list[1] = b.nglobal[1];
    list[2] = b.nglobal[2];
    list[3] = b.dim;
    list[4] = have_state ? 1.0 : 0.0;
    list[5] = static_cast<double>(last_gas_step);
    list[6] = mass_in_total;
    list[7] = mass_out_total;
    list[8] = static_cast<double>(fields.size());
    list[9] = last_imbalance;
    list[10] = last_res_u;
    list[11] = last_res_c;
    list[12] = static_cast<double>(last_force_step);
    list[13] = static_cast<double>(natoms_at_force);
    for (std::size_t m = 0; m + 1 < all.size(); m += 2)
      list[kHeader + static_cast<std::size_t>(all[m])] = all[m + 1];
  }
  return list;
}

void FixFVMGas::write_restart(FILE *fp)
{
  const std::vector<double> list = global_state(false);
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

// Each rank takes its own block of a global_state list (the fields' ghosts refilled).
void FixFVMGas::load_state(const double *list)
{
  sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  const auto fields = restart_fields(s, energy_eq.get(), ideal_gas);
  if (static_cast<int>(list[0]) != b.nglobal[0] || static_cast<int>(list[1]) != b.nglobal[1] ||
      static_cast<int>(list[2]) != b.nglobal[2] || static_cast<int>(list[3]) != b.dim ||
      static_cast<std::size_t>(list[8]) != fields.size())
    error->all(FLERR,
               "fix fvm/gas: restart file has a different grid (or other energy / rho_g ideal "
               "settings)");
  have_state = list[4] != 0.0;
  last_gas_step = static_cast<bigint>(list[5]);
  mass_in_total = list[6];
  mass_out_total = list[7];
  last_imbalance = list[9];
  last_res_u = list[10];
  last_res_c = list[11];
  last_force_step = static_cast<bigint>(list[12]);
  natoms_at_force = static_cast<bigint>(list[13]);
  const int G[3] = {b.nglobal[0] + 1, b.nglobal[1] + 1, b.dim == 3 ? b.nglobal[2] + 1 : 1};
  const std::size_t gsize = static_cast<std::size_t>(G[0]) * G[1] * G[2];
  for (std::size_t q = 0; q < fields.size(); q++) {
    const int ax = fields[q].axis;
    int hi[3] = {b.n[0], b.n[1], b.n[2]};
    if (ax >= 0) hi[ax] = b.face_end(ax);
    for (int k = 0; k < hi[2]; k++)
      for (int j = 0; j < hi[1]; j++)
        for (int i = 0; i < hi[0]; i++) {
          const std::size_t gi = (b.lo[0] + i) + G[0] * ((b.lo[1] + j) + G[1] * (b.lo[2] + k));
          (*fields[q].f)[b.idx(i, j, k)] = list[kHeader + q * gsize + gi];
        }
  }
  if (energy_eq) {
    heat_to_solids = comm->me == 0 ? list[kHeader + fields.size() * gsize] : 0.0;
    heat_boundary = list[kHeader + fields.size() * gsize + 1];
    for (auto *f : {&energy_eq->T, &energy_eq->alpha_prev}) exchange->fill_halo(b, f->data());
  }
  s.alpha = s.alpha_old;
  for (int d = 0; d < b.dim; d++) s.alpha_face[d] = s.alpha_face_old[d];
  if (energy_eq && ideal_gas) {
    // between gas steps rho = rho_old (the density of the last step's flow)
    exchange->fill_halo(b, energy_eq->rho_prev.data());
    s.rho = s.rho_old;
    s.update_density();
    s.rho_old = s.rho;
    for (int d = 0; d < b.dim; d++) s.rho_face_old[d] = s.rho_face[d];
  }
  s.update_ghosts();
  for (int d = 0; d < b.dim; d++) exchange->fill_halo(b, s.u_old[d].data());
}

/* ----------------------------------------------------------------------
   VTK output: every rank writes its owned cells as one .vti piece; rank 0 writes the
   .pvti that assembles them and the .pvd time series.
------------------------------------------------------------------------- */

void FixFVMGas::write_vtk()
{
  const sdph::fvm::GasSolver &s = *solver;
  const Block &b = s.block;
  const bigint step = update->ntimestep;
  const double h2 = b.dim == 3 ? b.h[2] : 1.0;
  auto piece_name = [&](int rank) {
    return fmt::format("{}_{}_{}.vti", vtk_prefix, step, rank);
  };
  int ext[6] = {b.lo[0], b.lo[0] + b.n[0], b.lo[1], b.lo[1] + b.n[1], b.lo[2], b.lo[2] + b.n[2]};
  const std::string whole = fmt::format("0 {} 0 {} 0 {}", b.nglobal[0], b.nglobal[1], b.nglobal[2]);
  const std::string origin = fmt::format("{} {} {}", b.origin[0], b.origin[1], b.origin[2]);
  const std::string spacing = fmt::format("{} {} {}", b.h[0], b.h[1], h2);
  {
    FILE *fp = fopen(piece_name(comm->me).c_str(), "w");
    if (!fp) error->one(FLERR, "fix fvm/gas: cannot open VTK file {}", piece_name(comm->me));
    const std::string e =
        fmt::format("{} {} {} {} {} {}", ext[0], ext[1], ext[2], ext[3], ext[4], ext[5]);
    fmt::print(fp,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"{}\" Origin=\"{}\" "
               "Spacing=\"{}\">\n<Piece Extent=\"{}\">\n<CellData Scalars=\"alpha_g\" "
               "Vectors=\"velocity\">\n",
               whole, origin, spacing, e);
    auto scalar = [&](const char *name, const std::vector<double> &fld) {
      fmt::print(fp, "<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", name);
      for (int k = 0; k < b.n[2]; k++)
        for (int j = 0; j < b.n[1]; j++)
          for (int i = 0; i < b.n[0]; i++) fmt::print(fp, "{:.10g}\n", fld[b.idx(i, j, k)]);
      fmt::print(fp, "</DataArray>\n");
    };
    scalar("alpha_g", s.alpha);
    scalar("pressure", s.p);
    if (energy_eq) scalar("temperature", energy_eq->T);
    fmt::print(fp,
               "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
               "format=\"ascii\">\n");
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          double uc[3] = {0, 0, 0};
          for (int d = 0; d < b.dim; d++) uc[d] = 0.5 * (s.u[d][c] + s.u[d][c + b.stride[d]]);
          fmt::print(fp, "{:.10g} {:.10g} {:.10g}\n", uc[0], uc[1], uc[2]);
        }
    fmt::print(fp, "</DataArray>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
    fclose(fp);
  }
  std::vector<int> all(6 * comm->nprocs);
  MPI_Gather(ext, 6, MPI_INT, all.data(), 6, MPI_INT, 0, world);
  if (comm->me != 0) return;
  const std::string pvti = fmt::format("{}_{}.pvti", vtk_prefix, step);
  FILE *fp = fopen(pvti.c_str(), "w");
  if (!fp) error->one(FLERR, "fix fvm/gas: cannot open VTK file {}", pvti);
  fmt::print(fp,
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<PImageData WholeExtent=\"{}\" GhostLevel=\"0\" "
             "Origin=\"{}\" Spacing=\"{}\">\n<PCellData Scalars=\"alpha_g\" "
             "Vectors=\"velocity\">\n<PDataArray type=\"Float64\" Name=\"alpha_g\"/>\n"
             "<PDataArray type=\"Float64\" Name=\"pressure\"/>\n{}<PDataArray type=\"Float64\" "
             "Name=\"velocity\" NumberOfComponents=\"3\"/>\n</PCellData>\n",
             whole, origin, spacing,
             energy_eq ? "<PDataArray type=\"Float64\" Name=\"temperature\"/>\n" : "");
  for (int r = 0; r < comm->nprocs; r++) {
    std::string piece = piece_name(r);
    const auto slash = piece.find_last_of('/');
    if (slash != std::string::npos) piece = piece.substr(slash + 1);
    fmt::print(fp, "<Piece Extent=\"{} {} {} {} {} {}\" Source=\"{}\"/>\n", all[6 * r],
               all[6 * r + 1], all[6 * r + 2], all[6 * r + 3], all[6 * r + 4], all[6 * r + 5],
               piece);
  }
  fmt::print(fp, "</PImageData>\n</VTKFile>\n");
  fclose(fp);
  std::string pvti_base = pvti;
  const auto slash = pvti_base.find_last_of('/');
  if (slash != std::string::npos) pvti_base = pvti_base.substr(slash + 1);
  vtk_series.emplace_back(update->atime + (step - update->atimestep) * update->dt, pvti_base);
  const std::string pvd = vtk_prefix + ".pvd";
  fp = fopen(pvd.c_str(), "w");
  if (!fp) error->one(FLERR, "fix fvm/gas: cannot open VTK file {}", pvd);
  fmt::print(fp,
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
             "<Collection>\n");
  for (const auto &[t, name] : vtk_series)
    fmt::print(fp, "<DataSet timestep=\"{:.10g}\" part=\"0\" file=\"{}\"/>\n", t, name);
  fmt::print(fp, "</Collection>\n</VTKFile>\n");
  fclose(fp);
}

double FixFVMGas::memory_usage()
{
  return static_cast<double>(solver->block.size) * sizeof(double) * 40 +
      static_cast<double>(pcs.capacity()) *
      (sizeof(ParticleCoupling) + sizeof(sdph::fvm::GenericStencils));
}

/* ----------------------------------------------------------------------
   heat transfer (energy yes): keywords, the gas energy equation, thermo output
------------------------------------------------------------------------- */

// Parse one heat-transfer keyword at arg[iarg]; returns the number of words used (0: not a
// heat-transfer keyword).
int FixFVMGas::energy_keyword(int narg, char **arg, int iarg)
{
  const std::string cmd = "fix fvm/gas";
  const std::string kw = arg[iarg];
  auto need = [&](int count) {
    if (iarg + count >= narg) error->all(FLERR, cmd + ": keyword {} needs {} value(s)", kw, count);
  };
  auto positive = [&](const char *s) {
    const double v = utils::numeric(FLERR, s, false, lmp);
    if (!(v > 0.0)) error->all(FLERR, cmd + ": {} must be > 0", kw);
    return v;
  };
  if (kw == "energy") {
    need(1);
    const std::string v = arg[iarg + 1];
    if (v == "yes")
      energy = true;
    else if (v == "no")
      energy = false;
    else
      error->all(FLERR, cmd + ": energy must be yes or no, not {}", v);
    return 2;
  }
  if (kw == "rho_g") {    // rho_g ideal p_ref M (the constructor sends only this form here)
    if (first_energy_keyword.empty()) first_energy_keyword = "rho_g ideal";
    if (iarg + 3 >= narg)
      error->all(FLERR, cmd + ": keyword rho_g ideal needs 2 values (p_ref molar_mass)");
    p_ref = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    molar_mass = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
    if (!(p_ref > 0.0)) error->all(FLERR, cmd + ": rho_g ideal: p_ref must be > 0");
    if (!(molar_mass > 0.0))
      error->all(FLERR, cmd + ": rho_g ideal: the molar mass must be > 0 (kg/mol)");
    ideal_gas = true;
    return 4;
  }
  if (kw != "cp_g" && kw != "k_g" && kw != "temp_g" && kw != "c_s" && kw != "temp_bc" &&
      kw != "temp_patch" && kw != "heat_group")
    return 0;
  if (first_energy_keyword.empty()) first_energy_keyword = kw;
  const std::pair<const char *, double *> positive_values[] = {
      {"cp_g", &cp_g}, {"k_g", &k_g}, {"temp_g", &temp_g0}, {"c_s", &c_s_keyword}};
  for (const auto &[name, target] : positive_values)
    if (kw == name) {
      need(1);
      *target = positive(arg[iarg + 1]);
      return 2;
    }
  if (kw == "heat_group") {
    need(1);
    const int ig = group->find(arg[iarg + 1]);
    if (ig < 0) error->all(FLERR, cmd + ": heat_group {} does not exist", arg[iarg + 1]);
    heat_groupbit = group->bitmask[ig];
    return 2;
  }
  if (kw == "temp_bc") {
    need(2);
    int f = -1;
    for (int q = 0; q < 6; q++)
      if (strcmp(arg[iarg + 1], face_names[q]) == 0) f = q;
    if (f < 0 || f / 2 >= domain->dimension)
      error->all(FLERR, cmd + ": temp_bc: unknown face {}", arg[iarg + 1]);
    if (strcmp(arg[iarg + 2], "adiabatic") == 0) {
      temp_bc[f].kind = 1;
    } else if (utils::strmatch(arg[iarg + 2], "^v_")) {
      temp_bc[f].kind = 2;
      temp_bc[f].variable = arg[iarg + 2] + 2;
    } else {
      temp_bc[f].kind = 2;
      temp_bc[f].temp = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(temp_bc[f].temp > 0.0)) error->all(FLERR, cmd + ": temp_bc temperature must be > 0");
    }
    return 3;
  }
  // temp_patch
  need(2);
  const int index = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
  if (index < 1) error->all(FLERR, cmd + ": temp_patch index must be >= 1");
  ThermalSpec spec;
  spec.kind = 2;
  if (utils::strmatch(arg[iarg + 2], "^v_")) {
    spec.variable = arg[iarg + 2] + 2;
  } else {
    spec.temp = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    if (!(spec.temp > 0.0)) error->all(FLERR, cmd + ": temp_patch temperature must be > 0");
  }
  temp_patches.emplace_back(index - 1, spec);
  return 3;
}

void FixFVMGas::create_energy()
{
  const std::string cmd = "fix fvm/gas";
  if (!energy) {
    if (!first_energy_keyword.empty())
      error->all(FLERR, cmd + ": keyword {} needs energy yes", first_energy_keyword);
    return;
  }
  if (mode == Mode::dem) {
    particle_temp();    // d_temp of fix property/atom must exist
    if (c_s_keyword <= 0.0)
      error->all(FLERR, cmd + ": energy yes with atom_style sphere needs the keyword c_s");
  }
  if (ideal_gas) {
    bool outlet = false;
    for (int f = 0; f < 6; f++)
      if (bc_type[f] == static_cast<int>(Bc::outlet)) outlet = true;
    if (!outlet)
      error->all(FLERR,
                 cmd +
                     ": rho_g ideal needs an outlet (the thermodynamic pressure p_ref is held "
                     "constant; a closed box would need it to vary)");
  }
  std::array<sdph::fvm::ThermalBc, 6> tbc;
  for (int f = 0; f < 6; f++) {
    const Bc type = static_cast<Bc>(bc_type[f]);
    tbc[f].temp = temp_g0;
    if (temp_bc[f].kind == 0) continue;
    if (type == Bc::outlet || type == Bc::periodic)
      error->all(FLERR, cmd + ": temp_bc on {}: only wall and inlet faces take a temperature",
                 face_names[f]);
    if (temp_bc[f].kind == 1 && type != Bc::wall)
      error->all(FLERR, cmd + ": temp_bc {} adiabatic: the face is not a wall", face_names[f]);
    if (!temp_bc[f].variable.empty() && type != Bc::inlet)
      error->all(FLERR, cmd + ": temp_bc {}: a variable temperature needs an inlet face",
                 face_names[f]);
    tbc[f].fixed = temp_bc[f].kind == 2 && type == Bc::wall;
    if (temp_bc[f].kind == 2) tbc[f].temp = temp_bc[f].temp;
  }
  std::vector<int> count(6, 0);
  patch_where.clear();
  for (const auto &p : patches) patch_where.emplace_back(p.face, count[p.face]++);
  for (int f = 0; f < 6; f++) tbc[f].patch_temp.assign(count[f], tbc[f].temp);
  for (const auto &tp : temp_patches)
    if (tp.first >= static_cast<int>(patches.size()))
      error->all(FLERR, cmd + ": temp_patch {}: there are only {} patches", tp.first + 1,
                 patches.size());
  energy_eq = std::make_unique<sdph::fvm::GasEnergy>(*solver, cp_g, k_g, temp_g0, tbc);
  update_inlet_temperatures(true);
  if (ideal_gas) {
    energy_eq->set_ideal_density(*solver, p_ref, molar_mass);
    solver->rho_old = solver->rho;
    for (int d = 0; d < 3; d++) solver->rho_face_old[d] = solver->rho_face[d];
    energy_eq->rho_prev = solver->rho;
  }
  size_vector = kVectorSize + 6;
}

// Inlet and patch temperatures from their constants, or (on gas steps) their equal-style
// variables.
void FixFVMGas::update_inlet_temperatures(bool constants_only)
{
  auto value = [&](const ThermalSpec &t, const std::string &where) {
    if (t.variable.empty()) return t.temp;
    if (constants_only) return temp_g0;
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
    if (temp_bc[f].kind == 2)
      energy_eq->bc[f].temp = value(temp_bc[f], std::string("temp_bc ") + face_names[f]);
  for (int f = 0; f < 6; f++)    // patches without their own temperature follow the face
    std::fill(energy_eq->bc[f].patch_temp.begin(), energy_eq->bc[f].patch_temp.end(),
              energy_eq->bc[f].temp);
  for (const auto &[index, spec] : temp_patches)
    energy_eq->bc[patch_where[index].first].patch_temp[patch_where[index].second] =
        value(spec, "temp_patch " + std::to_string(index + 1));
}

const double *FixFVMGas::pair_c_s() const
{
  if (c_s_keyword > 0.0) return nullptr;
  Pair *pair = force->pair_match("sdph/ktgf", 1);
  int dm = 0;
  const double *c = pair ? static_cast<double *>(pair->extract("c_s", dm)) : nullptr;
  if (!c) error->all(FLERR, "fix fvm/gas: energy yes needs c_s (keyword, or pair sdph/ktgf)");
  return c;
}

double FixFVMGas::particle_c_s(int i, const double *c_s_type) const
{
  return c_s_type ? c_s_type[atom->type[i]] : c_s_keyword;
}

// Thermo outputs of energy yes (vector elements 18-23, doc/fix_fvm_gas.rst).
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
      MPI_Allreduce(&heat_to_solids, &t, 1, MPI_DOUBLE, MPI_SUM, world);
      return t;
    }
    case 3: {    // gas enthalpy (plus the heat deposited for the next gas step)
      const double e = energy_eq->local_enthalpy();
      double t = 0.0;
      MPI_Allreduce(&e, &t, 1, MPI_DOUBLE, MPI_SUM, world);
      return t;
    }
    case 5:
      return heat_boundary;
    default:
      return 0.0;
  }
}
