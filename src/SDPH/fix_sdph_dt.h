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
   SDPH package for LAMMPS: fix sdph/dt, the timestep reset every N steps to a fraction of
   the smallest time-step limit of pair sdph/ktgf and of the repulsive fix wall/penalty walls
   (doc/fix_sdph_dt.rst), as fix dt/reset does for MD.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sdph/dt,FixSDPHDt);
// clang-format on
#else

#ifndef LMP_FIX_SDPH_DT_H
#define LMP_FIX_SDPH_DT_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWallPenalty;

class FixSDPHDt : public Fix {
 public:
  FixSDPHDt(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;

 private:
  int every;                              // reset the timestep on steps that are multiples of it
  double fraction, dt_max;                // dt = min(dt_max, fraction x limit)
  double dt_min;                          // below: the run stops (a collapse of the limit)
  double smallest_limit;                  // the smallest limit since the last reset
  std::string smallest_source;            // whose: "pair sdph/ktgf" or "fix wall/penalty ID"
  double last_reset_limit;                // the smallest limit of the last reset's interval
  bigint resets;                          // timestep changes in this run
  const double *limit;                    // the pair's time-step limit (global), found in init
  std::vector<FixWallPenalty *> walls;    // every fix wall/penalty (a limit when repulsive)
  const double *pair_limit() const;
  void follow_limits();
  void reset_timestep(double dt);
};

}    // namespace LAMMPS_NS

#endif
#endif
