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
   SDPH package for LAMMPS: fix wall/penalty (PHYSICS.md section 9, paper
   eqs. 25-28).  The physics (wall kernel, one-sided normal and two-sided
   tangential penalty, the repulsion of normal repulsive and its time-step
   limit) is in sdph_wall_penalty.*; this file finds the walls near each
   atom and applies the force.
------------------------------------------------------------------------- */

#include "fix_wall_penalty.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "lammps_compat.h"
#include "modify.h"
#include "pair.h"
#include "pair_sdph_ktgf.h"
#include "region.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace wp = sdph::wall_penalty;

namespace {

const char *const face_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

int face_index(const char *word)
{
  for (int k = 0; k < 6; k++)
    if (strcmp(word, face_names[k]) == 0) return k;
  return -1;
}

}    // namespace

/* ---------------------------------------------------------------------- */

FixWallPenalty::FixWallPenalty(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), h_keyword(0.0), noslip(true), eps_t_given(false), stiffness_given(false),
    local_stiffness(false), up{0.0, 0.0, 0.0}, gravity(0.0), top(0.0), dt_check(DtCheck::ERROR),
    dt_limit(0.0), dt_reported(false), dt_warned(false), clock_time(0.0), clock_step(0),
    beyond_local(0.0), beyond_all(0.0), reduced(false), dissipated_local(0.0), kick_fraction(1.0)
{
  const std::string cmd = "fix wall/penalty";
  wall_velocity[0] = wall_velocity[1] = wall_velocity[2] = 0.0;
  params.dimension = domain->dimension;

  auto need = [&](int iarg, int count) {
    if (iarg + count >= narg)
      error->all(FLERR, "{}: missing value for {}", cmd, std::string(arg[iarg]));
  };
  // the index of keyword arg[iarg]'s value among `options`, else an error listing them
  auto choice = [&](int iarg, const std::vector<std::string> &options) {
    need(iarg, 1);
    const std::string value = arg[iarg + 1];
    std::string list;
    for (size_t k = 0; k < options.size(); k++) {
      if (value == options[k]) return static_cast<int>(k);
      list += (k == 0 ? "" : k + 1 == options.size() ? " or " : ", ") + options[k];
    }
    error->all(FLERR, "{}: {} must be {}, not {}", cmd, std::string(arg[iarg]), list, value);
    return -1;
  };
  // value k of keyword arg[iarg]; a word there (a value left out) names the keyword
  auto number = [&](int iarg, int k) {
    if (!utils::is_double(arg[iarg + k]))
      error->all(FLERR, "{}: {} needs a number, not {}", cmd, std::string(arg[iarg]),
                 std::string(arg[iarg + k]));
    return utils::numeric(FLERR, arg[iarg + k], false, lmp);
  };

  int iarg = 3;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    const int face = face_index(arg[iarg]);
    if (face >= 0) {
      need(iarg, 1);
      add_face_wall(face, arg[iarg + 1]);
      iarg += 2;
    } else if (word == "region") {
      need(iarg, 1);
      Wall wall;
      wall.is_region = true;
      wall.name = wall.region_id = arg[iarg + 1];
      if (!compat::find_region(domain, wall.region_id))
        error->all(FLERR, "{}: region {} does not exist", cmd, wall.region_id);
      walls.push_back(wall);
      iarg += 2;
    } else if (word == "eps") {
      need(iarg, 1);
      params.eps = number(iarg, 1);
      if (!(params.eps > 0.0)) error->all(FLERR, "{}: eps must be > 0", cmd);
      iarg += 2;
    } else if (word == "eps/t") {
      need(iarg, 1);
      params.eps_tangential = number(iarg, 1);
      if (!(params.eps_tangential > 0.0)) error->all(FLERR, "{}: eps/t must be > 0", cmd);
      eps_t_given = true;
      iarg += 2;
    } else if (word == "eps_t") {
      error->all(FLERR, "{}: keyword eps_t is now spelled eps/t", cmd);
    } else if (word == "normal") {
      // normal mirror: the paper's damper here, and the images of the bed across the
      // plane in pair sdph/ktgf (sdph_mirror.h), which carry the load
      const int mode = choice(iarg, {"damper", "repulsive", "mirror"});
      params.normal = mode == 1 ? wp::Normal::repulsive : wp::Normal::damper;
      mirror = mode == 2;
      iarg += 2;
    } else if (word == "stiffness") {
      need(iarg, 1);
      local_stiffness = strcmp(arg[iarg + 1], "local") == 0;
      if (!local_stiffness) {
        if (!utils::is_double(arg[iarg + 1]))
          error->all(FLERR, "{}: stiffness needs a number or local, not {}", cmd,
                     std::string(arg[iarg + 1]));
        params.stiffness = number(iarg, 1);
        if (!(params.stiffness > 0.0)) error->all(FLERR, "{}: stiffness must be > 0 or local", cmd);
      }
      stiffness_given = true;
      iarg += 2;
    } else if (word == "dt/check") {
      const DtCheck modes[3] = {DtCheck::WARN, DtCheck::ERROR, DtCheck::NONE};
      dt_check = modes[choice(iarg, {"warn", "error", "no"})];
      iarg += 2;
    } else if (word == "h") {
      need(iarg, 1);
      h_keyword = number(iarg, 1);
      if (!(h_keyword > 0.0)) error->all(FLERR, "{}: h must be > 0", cmd);
      iarg += 2;
    } else if (word == "tangential") {
      noslip = choice(iarg, {"noslip", "freeslip"}) == 0;
      iarg += 2;
    } else if (word == "stepping") {
      const wp::Stepping modes[2] = {wp::Stepping::exponential, wp::Stepping::explicit_euler};
      params.stepping = modes[choice(iarg, {"exponential", "explicit"})];
      iarg += 2;
    } else if (word == "vwall") {
      need(iarg, 3);
      for (int k = 0; k < 3; k++) wall_velocity[k] = number(iarg, 1 + k);
      if (domain->dimension == 2 && wall_velocity[2] != 0.0)
        error->all(FLERR, "{}: vwall must have a zero z component in 2-D", cmd);
      iarg += 4;
    } else {
      error->all(FLERR, "{}: unknown wall or keyword {}", cmd, word);
    }
  }
  if (walls.empty()) error->all(FLERR, "{}: no wall given", cmd);
  if (eps_t_given && !noslip)
    error->all(FLERR, "{}: eps/t is meaningless with tangential freeslip", cmd);
  if (mirror) {
    for (const auto &wall : walls)
      if (wall.is_region)
        error->all(FLERR, "{}: normal mirror needs plane walls (xlo ... zhi), not region {}", cmd,
                   wall.name);
    if (wall_velocity[0] != 0.0 || wall_velocity[1] != 0.0 || wall_velocity[2] != 0.0)
      error->all(FLERR, "{}: normal mirror needs walls at rest (vwall 0 0 0)", cmd);
  }
  if (stiffness_given && params.normal != wp::Normal::repulsive)
    error->all(FLERR, "{}: stiffness needs normal repulsive (the damper has no stiffness)", cmd);

  // Force on each wall (3 components per wall), the count of atoms beyond a wall, the
  // time-step limit of the repulsion.
  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = 3 * static_cast<int>(walls.size()) + 2;
  global_freq = 1;
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector - 2; k++) extlist[k] = 1;
  extlist[size_vector - 2] = extlist[size_vector - 1] = 0;
  // The penalty only dissipates: no potential energy (fix_modify energy is refused), but
  // the energy it removes is a coupling energy (thermo keywords ecouple, econserve).
  ecouple_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  dynamic_group_allow = 1;
  restart_global = 1;

  force_on_walls.assign(3 * walls.size(), 0.0);
  force_on_walls_all.assign(3 * walls.size(), 0.0);
  clock_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   face wall `face` (index in face_names) at coord (EDGE or a number)
------------------------------------------------------------------------- */

void FixWallPenalty::add_face_wall(int face, const char *coord)
{
  Wall wall;
  wall.name = face_names[face];
  wall.dim = face / 2;
  wall.side = (face % 2 == 0) ? 1 : -1;
  if (wall.dim == 2 && domain->dimension == 2)
    error->all(FLERR, "fix wall/penalty: wall {} needs a 3-D simulation", wall.name);
  if (domain->periodicity[wall.dim])
    error->all(FLERR, "fix wall/penalty: wall {} is in a periodic dimension", wall.name);
  if (strcmp(coord, "EDGE") == 0)
    wall.position0 = wall.side > 0 ? domain->boxlo[wall.dim] : domain->boxhi[wall.dim];
  else if (!utils::is_double(coord))
    error->all(FLERR, "fix wall/penalty: {} needs a number, not {}", wall.name, coord);
  else
    wall.position0 = utils::numeric(FLERR, coord, false, lmp);
  for (const auto &other : walls)
    if (!other.is_region && other.name == wall.name)
      error->all(FLERR, "fix wall/penalty: wall {} given twice", wall.name);
  walls.push_back(wall);
}

/* ---------------------------------------------------------------------- */

FixWallPenalty::~FixWallPenalty()
{
  delete[] extlist;
}

/* ---------------------------------------------------------------------- */

int FixWallPenalty::setmask()
{
  return POST_FORCE | POST_RUN;
}

/* ---------------------------------------------------------------------- */

void FixWallPenalty::init()
{
  for (auto &wall : walls) {
    if (!wall.is_region) continue;
    wall.region = compat::find_region(domain, wall.region_id);
    if (!wall.region)
      error->all(FLERR, "fix wall/penalty: region {} does not exist", wall.region_id);
  }
  find_smoothing_length();
  mirror_pair = nullptr;
  if (mirror) {
    mirror_pair = dynamic_cast<PairSDPHKTGF *>(force->pair_match("sdph/ktgf", 0));
    if (!mirror_pair)
      error->all(FLERR,
                 "fix wall/penalty: normal mirror needs pair_style sdph/ktgf (the images "
                 "are its neighbours)");
  }
  // Without eps/t the tangential penalty of a no-slip wall equals the normal one.
  if (!noslip)
    params.eps_tangential = 0.0;
  else if (!eps_t_given)
    params.eps_tangential = params.eps;
}

/* ----------------------------------------------------------------------
   h from keyword h, else from pair_style sdph/ktgf (Pair::extract("h"),
   a scalar: dim 0), else an error.
------------------------------------------------------------------------- */

void FixWallPenalty::find_smoothing_length()
{
  if (h_keyword > 0.0) {
    params.h = h_keyword;
    return;
  }
  Pair *pair = force->pair_match("sdph/ktgf", 1);
  if (pair) {
    int dim = -1;
    auto *h = static_cast<double *>(pair->extract("h", dim));
    if (h && dim == 0 && *h > 0.0) {
      params.h = *h;
      return;
    }
  }
  error->all(FLERR,
             "fix wall/penalty: keyword h is required unless pair_style sdph/ktgf provides it");
}

/* ----------------------------------------------------------------------
   the fix gravity acting on this fix's group (or on all): g and the unit
   vector against it, for K of normal repulsive unless a number is given
------------------------------------------------------------------------- */

void FixWallPenalty::find_gravity()
{
  double gvec_sum[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < modify->nfix; k++) {
    Fix *fix = modify->fix[k];
    if (!utils::strmatch(fix->style, "^gravity") || (fix->igroup != igroup && fix->igroup != 0))
      continue;
    int dim = -1;
    auto *gvec = static_cast<double *>(fix->extract("gvec", dim));
    if (gvec && dim == 1)
      for (int a = 0; a < 3; a++) gvec_sum[a] += gvec[a];
  }
  gravity =
      std::sqrt(gvec_sum[0] * gvec_sum[0] + gvec_sum[1] * gvec_sum[1] + gvec_sum[2] * gvec_sum[2]);
  if (!(gravity > 0.0))
    error->all(FLERR,
               "fix wall/penalty: normal repulsive needs keyword stiffness with a number, or a "
               "fix gravity on group {} (or all) to derive it from",
               group->names[igroup]);
  for (int a = 0; a < 3; a++) up[a] = -gvec_sum[a] / gravity;
}

/* ----------------------------------------------------------------------
   highest position of the group along `up` (and the lowest, if asked):
   one reduction of (-highest, lowest)
------------------------------------------------------------------------- */

double FixWallPenalty::group_height(bool lowest_too, double *lowest)
{
  double local[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double *x = atom->x[i];
    const double height = x[0] * up[0] + x[1] * up[1] + x[2] * up[2];
    local[0] = std::min(local[0], -height);
    local[1] = std::min(local[1], height);
  }
  double global[2];
  MPI_Allreduce(local, global, lowest_too ? 2 : 1, MPI_DOUBLE, MPI_MIN, world);
  if (lowest_too) *lowest = global[1];
  return -global[0];
}

/* ----------------------------------------------------------------------
   K of normal repulsive, unless given: g (H + 2h) (sdph_wall_penalty.h,
   hydrostatic_stiffness) from the fix gravity and the extent H of the group
   along gravity, found once at the first run's setup (kept over runs and in
   restart files); with stiffness local, g (H_i + 2h) per atom and step
   (post_force), H_i the atom's depth below the group's top
------------------------------------------------------------------------- */

void FixWallPenalty::find_stiffness()
{
  if (params.normal != wp::Normal::repulsive) return;
  if (local_stiffness) {
    if (gravity > 0.0) return;    // found at the first run
    find_gravity();
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix wall/penalty: repulsion stiffness local: K = g (H_i + 2h) per atom, "
                     "g = {:.6g} m/s2, 2h = {:.6g} m, H_i the depth of the atom below the top of "
                     "group {}\n",
                     gravity, 2.0 * params.h, group->names[igroup]);
    return;
  }
  if (params.stiffness > 0.0) return;
  find_gravity();
  double lowest = 0.0;
  const double highest = group_height(true, &lowest);
  const double height = std::max(highest - lowest, 0.0);
  params.stiffness = wp::hydrostatic_stiffness(gravity, height, params.h);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "fix wall/penalty: repulsion stiffness K = g (H + 2h) = {:.6g} m/s2 x ({:.6g} "
                   "+ {:.6g}) m = {:.6g} m2/s2 (H: extent of group {} along gravity)\n",
                   gravity, height, 2.0 * params.h, params.stiffness, group->names[igroup]);
}

/* ---------------------------------------------------------------------- */

void FixWallPenalty::setup(int vflag)
{
  find_stiffness();
  dt_reported = dt_warned = false;
  // The setup force gives the atoms only the half kick of the first initial_integrate.
  kick_fraction = 0.5;
  post_force(vflag);
  kick_fraction = 1.0;
}

/* ----------------------------------------------------------------------
   Time elapsed since the fix was defined, summed step by step (so that it
   follows changes of the time step and survives restarts: LAMMPS 29Sep2021
   does not keep the simulation time in restart files).
------------------------------------------------------------------------- */

double FixWallPenalty::elapsed_time()
{
  if (update->ntimestep != clock_step) {
    clock_time += (update->ntimestep - clock_step) * update->dt;
    clock_step = update->ntimestep;
  }
  return clock_time;
}

double FixWallPenalty::face_position(const Wall &wall, double time) const
{
  return wall.position0 + wall_velocity[wall.dim] * time;
}

/* ---------------------------------------------------------------------- */

void FixWallPenalty::post_force(int vflag)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double time = elapsed_time();
  const double range = 2.0 * params.h;

  v_init(vflag);

  // Regions: update moving/variable shapes once per step and their velocity (shared with
  // other fixes on the same region; Region::set_velocity() runs once per step).
  for (auto &wall : walls)
    if (wall.is_region) {
      wall.region->prematch();
      if (wall.region->dynamic_check()) wall.region->set_velocity();
    }

  std::vector<double> positions(walls.size(), 0.0);
  for (size_t w = 0; w < walls.size(); w++)
    if (!walls[w].is_region) positions[w] = face_position(walls[w], time);

  std::fill(force_on_walls.begin(), force_on_walls.end(), 0.0);
  beyond_local = 0.0;
  reduced = false;
  const bool repulsive = params.normal == wp::Normal::repulsive;
  stiffest_local = Contact();
  if (repulsive && local_stiffness) top = group_height(false, nullptr);
  wp::Parameters atom_params = params;    // K of this atom with stiffness local

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(x[i][0] + x[i][1] + x[i][2] + v[i][0] + v[i][1] + v[i][2]))
      error->one(FLERR, "fix wall/penalty: non-finite position or velocity of atom {} at step {}",
                 atom->tag[i], update->ntimestep);
    const double m = rmass ? rmass[i] : mass[type[i]];
    if (repulsive && local_stiffness) {
      const double depth = top - (x[i][0] * up[0] + x[i][1] * up[1] + x[i][2] * up[2]);
      atom_params.stiffness = wp::hydrostatic_stiffness(gravity, std::max(depth, 0.0), params.h);
    }
    double total[3] = {0.0, 0.0, 0.0};
    bool beyond = false;

    // Adds the penalty of one wall (unit normal n into the atoms' side, distance d, wall
    // velocity vb at the contact, del = vector from the wall point to the atom).
    auto apply = [&](size_t w, const double n[3], double d, const double vb[3],
                     const double del[3]) {
      const double vrel[3] = {v[i][0] - vb[0], v[i][1] - vb[1], v[i][2] - vb[2]};
      if (repulsive) {
        const double approach = -(vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2]);
        const double rate = wp::repulsion_limit_rate(d, params.h, atom_params.stiffness, approach);
        if (rate > stiffest_local.rate) stiffest_local = {rate, d, atom_params.stiffness};
      }
      double a[3];
      if (!wp::wall_acceleration(vrel, n, d, dt, atom_params, a)) return;
      const double fw[3] = {m * a[0], m * a[1], m * a[2]};
      for (int k = 0; k < 3; k++) {
        total[k] += fw[k];
        force_on_walls[3 * w + k] -= fw[k];
      }
      if (evflag) {
        double virial[6] = {fw[0] * del[0], fw[1] * del[1], fw[2] * del[2],
                            fw[0] * del[1], fw[0] * del[2], fw[1] * del[2]};
        v_tally(i, virial);
      }
    };

    for (size_t w = 0; w < walls.size(); w++) {
      const Wall &wall = walls[w];
      if (!wall.is_region) {
        const double d = wall.side * (x[i][wall.dim] - positions[w]);
        if (d < 0.0) beyond = true;
        if (std::fabs(d) >= range) continue;
        double n[3] = {0.0, 0.0, 0.0};
        n[wall.dim] = wall.side;
        const double del[3] = {d * n[0], d * n[1], d * n[2]};
        apply(w, n, d, wall_velocity, del);
      } else {
        Region *region = wall.region;
        if (!region->match(x[i][0], x[i][1], x[i][2])) {
          beyond = true;
          continue;
        }
        const int ncontact = region->surface(x[i][0], x[i][1], x[i][2], range);
        for (int c = 0; c < ncontact; c++) {
          const auto &contact = region->contact[c];
          if (contact.r <= 0.0) {
            beyond = true;    // exactly on the surface: no normal defined
            continue;
          }
          const double del[3] = {contact.delx, contact.dely, contact.delz};
          const double n[3] = {del[0] / contact.r, del[1] / contact.r, del[2] / contact.r};
          double vb[3] = {0.0, 0.0, 0.0};
          if (region->dynamic_check()) region->velocity_contact(vb, x[i], c);
          for (int k = 0; k < 3; k++) vb[k] += wall_velocity[k];
          apply(w, n, contact.r, vb, del);
        }
      }
    }
    if (beyond) beyond_local += 1.0;

    if (!std::isfinite(total[0]) || !std::isfinite(total[1]) || !std::isfinite(total[2]))
      error->one(FLERR, "fix wall/penalty: non-finite wall force on atom {} at step {}",
                 atom->tag[i], update->ntimestep);

    for (int k = 0; k < 3; k++) f[i][k] += total[k];

    // Energy the wall removes: the change of (1/2) m v^2 of the half-step velocity by the
    // wall's kick dt f/m (the velocity the force was evaluated with); never negative.
    const double kick = kick_fraction * dt;
    double kick_work = 0.0;
    for (int k = 0; k < 3; k++)
      kick_work += kick * total[k] * v[i][k] + 0.5 * kick * kick * total[k] * total[k] / m;
    dissipated_local -= kick_work;
  }
  if (mirror_pair) mirror_pair->add_mirror_loads(this, force_on_walls);
  if (repulsive) check_time_step();
}

/* ----------------------------------------------------------------------
   normal mirror: the planes whose images pair sdph/ktgf adds (empty otherwise)
------------------------------------------------------------------------- */

std::vector<sdph::MirrorPlane> FixWallPenalty::mirror_planes() const
{
  std::vector<sdph::MirrorPlane> planes;
  if (!mirror) return planes;
  for (const auto &wall : walls) {
    sdph::MirrorPlane plane;
    plane.axis = wall.dim;
    plane.position = wall.position0;
    plane.side = wall.side;
    plane.noslip = noslip;
    planes.push_back(plane);
  }
  return planes;
}

/* ----------------------------------------------------------------------
   time-step limit of the repulsion (from the stiffest contact: the closest
   atom, or with stiffness local the one with the largest k(d) of its own K);
   report it once per run, warn or stop when dt exceeds it (as pair
   sdph/ktgf does with its limit), count the steps over it for post_run
------------------------------------------------------------------------- */

void FixWallPenalty::check_time_step()
{
  // the largest rate over the ranks, and the distance and K of that contact from its rank
  struct {
    double rate;
    int rank;
  } mine{stiffest_local.rate, comm->me}, stiffest{0.0, 0};
  MPI_Allreduce(&mine, &stiffest, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  const bool any = stiffest.rate > 0.0;
  double contact[2] = {stiffest_local.distance, stiffest_local.stiffness};
  auto fetch_contact = [&] {
    MPI_Bcast(contact, 2, MPI_DOUBLE, stiffest.rank, world);
  };
  const double limit = any ? 1.0 / std::sqrt(stiffest.rate)
                           : std::numeric_limits<double>::infinity();
  dt_limit = any ? limit : 0.0;
  if (!dt_reported) {
    dt_reported = true;
    if (any) fetch_contact();
    if (comm->me == 0) {
      if (any)
        utils::logmesg(lmp,
                       "fix wall/penalty: time-step limit {:.6g} s (repulsion K = {:.6g} m2/s2, "
                       "stiffest contact at {:.6g} h); timestep {:.6g} s\n",
                       limit, contact[1], contact[0] / params.h, update->dt);
      else
        utils::logmesg(lmp, "fix wall/penalty: no atom within 2h of a wall; timestep {:.6g} s\n",
                       update->dt);
    }
  }
  if (dt_check == DtCheck::NONE || !dt_tally.record(update->dt, limit, update->ntimestep)) return;
  if (dt_check == DtCheck::WARN && dt_warned) return;
  fetch_contact();
  const std::string excess = fmt::format(
      "fix wall/penalty: timestep {} exceeds the time-step limit {} of the repulsion (K = {} "
      "m2/s2, stiffest contact at {} h) on step {}",
      update->dt, limit, contact[1], contact[0] / params.h, update->ntimestep);
  if (dt_check == DtCheck::ERROR)
    error->all(FLERR, excess + "; use a smaller timestep, or fix sdph/dt to follow the limit");
  dt_warned = true;
  if (comm->me == 0)
    error->warning(FLERR, excess + "; the steps over the limit are counted at the end of the run");
}

double FixWallPenalty::time_step_limit() const
{
  return dt_limit > 0.0 ? dt_limit : std::numeric_limits<double>::infinity();
}

// the count of steps over the repulsion's time-step limit, once per run
void FixWallPenalty::post_run()
{
  if (dt_tally.steps_over() > 0 && comm->me == 0)
    utils::logmesg(lmp, "fix wall/penalty: {}\n", dt_tally.summary());
  dt_tally.clear();
}

/* ---------------------------------------------------------------------- */

void FixWallPenalty::reduce()
{
  if (reduced) return;
  MPI_Allreduce(force_on_walls.data(), force_on_walls_all.data(),
                static_cast<int>(force_on_walls.size()), MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&beyond_local, &beyond_all, 1, MPI_DOUBLE, MPI_SUM, world);
  reduced = true;
}

/* ----------------------------------------------------------------------
   cumulative energy removed from the atoms by the walls
------------------------------------------------------------------------- */

double FixWallPenalty::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&dissipated_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   3 w + k (k = 0..2): component k of the force the atoms exert on wall w;
   then the number of group atoms beyond a wall; last: the time-step limit
   of the repulsion (normal repulsive; 0 without a limit)
------------------------------------------------------------------------- */

double FixWallPenalty::compute_vector(int n)
{
  if (n == size_vector - 1) return dt_limit;
  reduce();
  if (n < static_cast<int>(force_on_walls_all.size())) return force_on_walls_all[n];
  return beyond_all;
}

/* ----------------------------------------------------------------------
   restart: the dissipated energy, the clock of moving faces and the
   repulsion's stiffness found at the first run (0 if none)
------------------------------------------------------------------------- */

void FixWallPenalty::write_restart(FILE *fp)
{
  double dissipated = compute_scalar();
  if (comm->me == 0) {
    const double found_stiffness = stiffness_given ? 0.0 : params.stiffness;
    double list[4] = {dissipated, clock_time, static_cast<double>(clock_step), found_stiffness};
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4, fp);
  }
}

void FixWallPenalty::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  dissipated_local = comm->me == 0 ? list[0] : 0.0;
  clock_time = list[1];
  clock_step = static_cast<bigint>(list[2]);
  if (!stiffness_given && params.normal == wp::Normal::repulsive) params.stiffness = list[3];
}
