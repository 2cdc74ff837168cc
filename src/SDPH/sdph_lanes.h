// Two pairs of a pair loop side by side in the lanes of one vector register, LAMMPS-free.
// GCC's and Clang's vector extension (SSE2 on x86-64, NEON on aarch64; no compiler flag
// needed).  Each lane does the operations of the scalar code in the same order, so the
// results are the same bits; the pair passes then sum them pair by pair as before.
// Without the extension SDPH_LANES is undefined and the loops run pair by pair.
#pragma once

#include <algorithm>
#include <cmath>

namespace sdph {

// the scalar forms, so that one template serves a double and Lanes
inline double lane_sqrt(double a)
{
  return std::sqrt(a);
}
inline double lane_min(double a, double b)
{
  return std::min(a, b);
}

#if defined(__GNUC__)
#define SDPH_LANES 1
using Lanes = double __attribute__((vector_size(2 * sizeof(double))));

inline Lanes lane_sqrt(Lanes a)
{
  return Lanes{std::sqrt(a[0]), std::sqrt(a[1])};
}
// std::min(a, b) in each lane: (b < a) ? b : a
inline Lanes lane_min(Lanes a, Lanes b)
{
  return b < a ? b : a;
}
#endif

}    // namespace sdph
