// Time-step limit book-keeping; see sdph_time_step.h.
#include "sdph_time_step.h"

#include <algorithm>
#include <cstdio>

namespace sdph {

bool TimeStepTally::record(double dt, double limit, long long step)
{
  checked++;
  if (!(dt > limit)) return false;
  over++;
  dt_lo = std::min(dt_lo, dt);
  dt_hi = std::max(dt_hi, dt);
  if (limit < smallest) {
    smallest = limit;
    smallest_step = step;
  }
  return true;
}

std::string TimeStepTally::summary() const
{
  char timestep[80], text[320];
  if (dt_lo == dt_hi)
    std::snprintf(timestep, sizeof timestep, "%.6g s", dt_hi);
  else
    std::snprintf(timestep, sizeof timestep, "(%.6g to %.6g s)", dt_lo, dt_hi);
  std::snprintf(text, sizeof text,
                "the timestep %s exceeded the time-step limit in %lld of the %lld force "
                "computations of this run (smallest limit %.6g s, on step %lld)",
                timestep, over, checked, smallest, smallest_step);
  return text;
}

void TimeStepTally::clear()
{
  over = checked = 0;
  smallest_step = -1;
  smallest = std::numeric_limits<double>::infinity();
  dt_lo = std::numeric_limits<double>::infinity();
  dt_hi = 0.0;
}

double adaptive_time_step(double smallest_limit, double fraction, double dt_max)
{
  return std::min(dt_max, fraction * smallest_limit);
}

}    // namespace sdph
