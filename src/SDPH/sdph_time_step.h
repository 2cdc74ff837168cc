// Book-keeping of a stability limit of the time step over a run: how many force
// computations had a timestep above the limit and the smallest limit seen, for the
// end-of-run report (PHYSICS.md section 2: the pair's sound and diffusion limits; section 9:
// the repulsive wall's).  LAMMPS-free: the styles reduce the limit over the ranks, decide
// between warning and error, and print.
#pragma once

#include <limits>
#include <string>

namespace sdph {

class TimeStepTally {
 public:
  // One force computation of step `step` with the (global) limit; true when dt exceeds it.
  bool record(double dt, double limit, long long step);
  long long steps_over() const { return over; }
  // "the timestep 5e-05 s exceeded the time-step limit in 3 of the 100 force computations
  // of this run (smallest limit 3.3e-05 s, on step 12)"; with a timestep that changed during
  // the run (fix sdph/dt) the range of the timesteps of those computations: "the timestep
  // (4e-05 to 6e-05 s) exceeded ..."
  std::string summary() const;
  void clear();

 private:
  long long over = 0, checked = 0, smallest_step = -1;
  double smallest = std::numeric_limits<double>::infinity();
  double dt_lo = std::numeric_limits<double>::infinity(), dt_hi = 0.0;    // of the excesses
};

// The timestep of an adaptive run (fix sdph/dt): `fraction` of the smallest stability limit
// seen since the last reset, capped at dt_max (an infinite limit, no SDPH atom, gives dt_max).
double adaptive_time_step(double smallest_limit, double fraction, double dt_max);

}    // namespace sdph
