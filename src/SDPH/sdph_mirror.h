/* ----------------------------------------------------------------------
   SDPH package for LAMMPS: mirror images of particles across a plane wall (the ghost-
   particle boundary of Libersky et al. 1993 and Takeda et al. 1994; fix wall/penalty normal
   mirror, beside the penalty walls of PHYSICS.md 9): a particle within 2h of the wall sees,
   besides its neighbours, their images across it, with the same mass, density, pressure and
   granular temperature, the position and stress reflected and the velocity reflected (free
   slip) or reversed (no slip).  The wall's kernel deficit is then filled with the bed's own
   state: a bed against a free-slip mirror is half of a bed symmetric about the plane.
   LAMMPS-free.
------------------------------------------------------------------------- */

#ifndef SDPH_MIRROR_H
#define SDPH_MIRROR_H

#include <cmath>

namespace sdph {

// The plane x[axis] = position; the bed on the side `side` (+1: x[axis] > position, a low
// wall; -1: a high wall).
struct MirrorPlane {
  int axis = 0;
  double position = 0.0;
  int side = 1;
  bool noslip = true;
  // distance of x from the plane on the bed's side (negative beyond it)
  double distance(const double *x) const { return side * (x[axis] - position); }
};

// x' = x reflected across the plane
template <int DIM> inline void mirror_position(const MirrorPlane &p, const double *x, double *image)
{
  for (int a = 0; a < DIM; a++) image[a] = x[a];
  image[p.axis] = 2.0 * p.position - x[p.axis];
}

// v' of the image of a particle with velocity v at a wall at rest: reflected (free slip: the
// tangential velocity is continuous across the wall, the normal one reverses) or reversed
// (no slip: the velocity is zero on the wall)
template <int DIM> inline void mirror_velocity(const MirrorPlane &p, const double *v, double *image)
{
  for (int a = 0; a < DIM; a++) image[a] = p.noslip ? -v[a] : v[a];
  if (!p.noslip) image[p.axis] = -v[p.axis];
}

// sigma' = R sigma R with R the reflection: the shear components with one index along the
// wall's normal change sign.  Packed order: 2-D xx yy xy; 3-D xx yy zz xy xz yz.
template <int DIM> inline void mirror_stress(const MirrorPlane &p, const double *s, double *image)
{
  constexpr int n = DIM == 2 ? 3 : 6;
  for (int k = 0; k < n; k++) image[k] = s[k];
  if constexpr (DIM == 2) {
    image[2] = -s[2];    // xy: one index is the normal, whichever axis (x or y) it is
  } else {
    // xy (3) has x and y, xz (4) x and z, yz (5) y and z
    if (p.axis != 2) image[3] = -s[3];
    if (p.axis != 1) image[4] = -s[4];
    if (p.axis != 0) image[5] = -s[5];
  }
}

}    // namespace sdph

#endif
