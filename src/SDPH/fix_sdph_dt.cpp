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
   SDPH package for LAMMPS: fix sdph/dt (doc/fix_sdph_dt.rst).  The pair's limit (sound and
   diffusion, PHYSICS.md section 2) and the repulsive walls' (section 9) are already reduced
   over the ranks; this fix keeps their smallest value over each interval of N steps and, at
   the end of the interval, sets the timestep of the next one.  The timestep changes only
   between intervals, so that with N a multiple of fix fvm/gas's every a gas step of `every`
   x dt covers particle steps of one timestep.
------------------------------------------------------------------------- */

#include "fix_sdph_dt.h"

#include "fix_fvm_gas.h"
#include "fix_wall_penalty.h"
#include "lammps_compat.h"
#include "sdph_time_step.h"

#include "error.h"
#include "force.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
const double kInfinity = std::numeric_limits<double>::infinity();
}

FixSDPHDt::FixSDPHDt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), every(1), fraction(0.0), dt_max(0.0), dt_min(0.0),
    smallest_limit(kInfinity), last_reset_limit(kInfinity), resets(0), limit(nullptr)
{
  if (narg < 6)
    error->all(FLERR,
               "fix sdph/dt: needs N fraction dtmax (fix ID group sdph/dt N fraction dtmax)");
  every = utils::inumeric(FLERR, arg[3], false, lmp);
  if (every < 1) error->all(FLERR, "fix sdph/dt: N must be >= 1");
  fraction = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(fraction > 0.0 && fraction <= 1.0))
    error->all(FLERR, "fix sdph/dt: fraction must be in (0,1], not {}", arg[4]);
  dt_max = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(dt_max > 0.0)) error->all(FLERR, "fix sdph/dt: dtmax must be > 0");
  // a limit a hundred times below the largest step is a collapse (a bed crushed against a
  // wall, a blow-up on its way): stop with the limit named rather than follow it to 1e-20 s
  dt_min = 0.01 * dt_max;
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "dt/min") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "fix sdph/dt: keyword dt/min needs a number");
      dt_min = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(dt_min >= 0.0 && dt_min < dt_max))
        error->all(FLERR, "fix sdph/dt: dt/min must be in [0,dtmax)");
      iarg += 2;
    } else {
      error->all(FLERR, "fix sdph/dt: unknown keyword {}", arg[iarg]);
    }
  }
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  global_freq = 1;
}

int FixSDPHDt::setmask()
{
  return END_OF_STEP;
}

const double *FixSDPHDt::pair_limit() const
{
  int dim = -1;
  auto *pair = force->pair_match("sdph/ktgf", 1);
  auto *limit = pair ? static_cast<const double *>(pair->extract("dt_limit", dim)) : nullptr;
  return dim == 0 ? limit : nullptr;
}

// N a multiple of every fix fvm/gas's every: a gas step is `every` particle steps of one dt
void FixSDPHDt::init()
{
  limit = pair_limit();    // once per run: the pair may be redefined between runs
  if (!limit) error->all(FLERR, "fix sdph/dt: needs pair_style sdph/ktgf");
  walls.clear();
  for (int i = 0; i < modify->nfix; i++) {
    // a particle thrown against a repulsive wall meets a stiffer limit than the pair's (the
    // jet bed's lid): followed too, so that the run slows down instead of blowing up
    if (auto *wall = dynamic_cast<FixWallPenalty *>(modify->fix[i])) walls.push_back(wall);
    auto *gas = dynamic_cast<FixFVMGas *>(modify->fix[i]);
    if (gas && every % gas->gas_every() != 0)
      error->all(FLERR,
                 "fix sdph/dt: N {} must be a multiple of fix fvm/gas {}'s every {} (the timestep "
                 "changes only between gas steps)",
                 every, modify->fix[i]->id, gas->gas_every());
  }
}

// the limit of the setup's force computation starts the first interval
void FixSDPHDt::setup(int)
{
  smallest_limit = kInfinity;
  follow_limits();
  resets = 0;
}

// the smallest of this step's limits joins the interval's (walls defined after this fix
// have theirs of the setup only from the first step on)
void FixSDPHDt::follow_limits()
{
  if (*limit < smallest_limit) {
    smallest_limit = *limit;
    smallest_source = "pair sdph/ktgf";
  }
  for (auto *wall : walls) {
    const double wall_limit = wall->time_step_limit();
    if (wall_limit < smallest_limit) {
      smallest_limit = wall_limit;
      smallest_source = std::string("fix wall/penalty ") + wall->id;
    }
  }
}

// every step: the smallest limit; at the end of an interval (the next step a multiple of N,
// where the gas steps also fall), the timestep of the next interval
void FixSDPHDt::end_of_step()
{
  follow_limits();
  if ((update->ntimestep + 1) % every != 0) return;
  const double dt = sdph::adaptive_time_step(smallest_limit, fraction, dt_max);
  if (dt < dt_min)
    error->all(FLERR,
               "fix sdph/dt: the time-step limit of {} fell to {:.4g} s on the steps up to {}, "
               "so the timestep would be {:.4g} s, below dt/min {:.4g} s (a bed compressed far "
               "beyond its packing: see that style's time-step limit)",
               smallest_source, smallest_limit, update->ntimestep, dt, dt_min);
  last_reset_limit = smallest_limit;
  smallest_limit = kInfinity;
  if (dt != update->dt) reset_timestep(dt);
}

// as fix dt/reset: the time so far at the old timestep, then the new one to every style
void FixSDPHDt::reset_timestep(double dt)
{
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (int i = 0; i < modify->nfix; i++) modify->fix[i]->reset_dt();
  compat::reset_output_dt(output);
  resets++;
}

double FixSDPHDt::compute_scalar()
{
  return update->dt;
}

// 1: the smallest limit of the last interval, 2: the timestep changes of this run
double FixSDPHDt::compute_vector(int n)
{
  return n == 0 ? last_reset_limit : static_cast<double>(resets);
}
