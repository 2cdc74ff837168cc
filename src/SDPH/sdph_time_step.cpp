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
  if (limit < smallest) {
    smallest = limit;
    smallest_step = step;
  }
  return true;
}

std::string TimeStepTally::summary(double dt) const
{
  char text[256];
  std::snprintf(text, sizeof text,
                "the timestep %.6g s exceeded the time-step limit in %lld of the %lld force "
                "computations of this run (smallest limit %.6g s, on step %lld)",
                dt, over, checked, smallest, smallest_step);
  return text;
}

void TimeStepTally::clear()
{
  over = checked = 0;
  smallest_step = -1;
  smallest = std::numeric_limits<double>::infinity();
}

double adaptive_time_step(double smallest_limit, double fraction, double dt_max)
{
  return std::min(dt_max, fraction * smallest_limit);
}

}    // namespace sdph
