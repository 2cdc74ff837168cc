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
   SDPH package for LAMMPS: fix wall/penalty, the penalty boundary of the
   SDPH solids on box faces and region surfaces (PHYSICS.md section 9,
   doc/fix_wall_penalty.rst).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/penalty,FixWallPenalty);
// clang-format on
#else

#ifndef LMP_FIX_WALL_PENALTY_H
#define LMP_FIX_WALL_PENALTY_H

#include "fix.h"
#include "sdph_mirror.h"
#include "sdph_time_step.h"
#include "sdph_wall_penalty.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWallPenalty : public Fix {
 public:
  FixWallPenalty(class LAMMPS *, int, char **);
  ~FixWallPenalty() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_run() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  // the repulsion's time-step limit of the last force computation (the same on all ranks);
  // infinite without a repulsive contact (fix sdph/dt follows it)
  double time_step_limit() const;
  // normal mirror: the walls as mirror planes for pair sdph/ktgf, in the order of the walls
  // (empty for the other normal modes)
  std::vector<sdph::MirrorPlane> mirror_planes() const;

 private:
  struct Wall {
    std::string name;    // "xlo" ... "zhi", or the region ID
    bool is_region = false;
    int dim = 0;               // face walls: axis 0..2
    int side = 1;              // face walls: +1 for a lo face (normal +axis), -1 for hi
    double position0 = 0.0;    // face walls: position when the fix was defined
    std::string region_id;     // region walls
    class Region *region = nullptr;
  };

  std::vector<Wall> walls;
  sdph::wall_penalty::Parameters params;
  double h_keyword;    // smoothing length given with keyword h (0 = from the pair)
  bool noslip;         // tangential noslip (default) or freeslip
  bool eps_t_given;
  bool mirror = false;    // normal mirror: the pair's images carry the load
  class PairSDPHKTGF *mirror_pair = nullptr;
  bool stiffness_given;    // K of normal repulsive given (else g (H + 2h) at the first run)
  bool local_stiffness;    // stiffness local: K = g (H_i + 2h) per atom, H_i its depth
  double up[3];            // unit vector against gravity, and g (stiffness from gravity)
  double gravity;
  double top;    // stiffness local: highest position of the group along up, this step
  enum class DtCheck { NONE, WARN, ERROR };
  DtCheck dt_check;       // what a timestep above the repulsion's limit does
  double dt_limit;        // time-step limit of the repulsion, last step (0: none)
  struct Contact {        // the stiffest contact of the repulsion, this rank and step
    double rate = 0.0;    // 1 / dt_wall^2: the spring rate k(d), or (u_a / d)^2 [1/s^2]
    double distance = 0.0;
    double stiffness = 0.0;    // its K
  };
  Contact stiffest_local;
  bool dt_reported, dt_warned;    // this run
  sdph::TimeStepTally dt_tally;
  double wall_velocity[3];    // keyword vwall: velocity of every wall of this fix
  double clock_time;          // time elapsed since the fix was defined, at step clock_step
  bigint clock_step;

  // Per-step results on this rank, summed over ranks on demand.
  std::vector<double> force_on_walls;    // 3 per wall: force exerted on the wall
  std::vector<double> force_on_walls_all;
  double beyond_local, beyond_all;    // group atoms on the wrong side of a wall
  bool reduced;
  double dissipated_local;    // cumulative, this rank (restart: rank 0)
  double kick_fraction;       // of dt the current force is applied for

  void add_face_wall(int face, const char *coord);
  double elapsed_time();
  double face_position(const Wall &wall, double time) const;
  void find_smoothing_length();
  void find_gravity();
  void find_stiffness();
  double group_height(bool lowest_too, double *lowest);
  void check_time_step();
  void reduce();
};

}    // namespace LAMMPS_NS

#endif
#endif
