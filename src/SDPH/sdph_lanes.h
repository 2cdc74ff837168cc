// Two pairs of a pair loop, or two particles of the stress pass, side by side in the lanes of
// one vector register, LAMMPS-free: GCC's and Clang's vector extension (SSE2 on x86-64, NEON
// on aarch64; no compiler flag needed).  Each lane does the operations of the scalar code in
// the same order, so the results are the same bits; the pair passes then sum them pair by
// pair as before.
// Without the extension (or with -DSDPH_NO_LANES) SDPH_LANES is undefined and the loops run
// pair by pair, particle by particle.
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
inline double lane_max(double a, double b)
{
  return std::max(a, b);
}
// the branch of a scalar closure as a choice made in each lane: both sides are evaluated
inline double lane_select(bool mask, double a, double b)
{
  return mask ? a : b;
}
inline bool lane_any(bool mask)
{
  return mask;
}
inline bool lane_all(bool mask)
{
  return mask;
}
// a constant in every lane
template <class V> inline V lanes_of(double a)
{
  return a;
}
// lane l of a value: a double is its own only lane
inline double lane(double a, int)
{
  return a;
}

#if defined(__GNUC__) && !defined(SDPH_NO_LANES)
#define SDPH_LANES 1
// inlined whatever the compiler's estimate: for the pair loops' per-particle bodies
#define SDPH_ALWAYS_INLINE __attribute__((always_inline)) inline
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
// std::max(a, b) in each lane: (a < b) ? b : a
inline Lanes lane_max(Lanes a, Lanes b)
{
  return a < b ? b : a;
}
using LaneMask = decltype(Lanes{} < Lanes{});
inline Lanes lane_select(LaneMask mask, Lanes a, Lanes b)
{
  return mask ? a : b;
}
inline bool lane_any(LaneMask mask)
{
  return (mask[0] | mask[1]) != 0;
}
inline bool lane_all(LaneMask mask)
{
  return (mask[0] & mask[1]) != 0;
}
template <> inline Lanes lanes_of<Lanes>(double a)
{
  return Lanes{a, a};
}
inline double lane(Lanes a, int l)
{
  return a[l];
}
#else
#define SDPH_ALWAYS_INLINE inline
#endif

// std::clamp(v, lo, hi) in each lane: (v < lo) ? lo : (hi < v) ? hi : v
template <class V> inline V lane_clamp(V v, double lo, double hi)
{
  return lane_select(v < lo, lanes_of<V>(lo), lane_select(hi < v, lanes_of<V>(hi), v));
}

}    // namespace sdph
