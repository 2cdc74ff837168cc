// Particle <-> grid transfer of fix fvm/gas (PHYSICS.md section 8); LAMMPS-free.
//
// Each particle spreads onto the nodes of a grid (cell centres, or the faces of one axis)
// with a tensor product of 1-D cubic B-spline weights of smoothing length h = kernel x cell
// size, renormalised over the nodes that exist (Shepard / Randles-Libersky normalisation,
// paper eq. 24).  The weights of one particle sum to one, so deposition is conservative, and
// the same weights interpolate the grid back to the particle: a force computed with the
// interpolated gas velocity is exactly the opposite of what the gas received.
#pragma once

#include "sdph_fvm_solver.h"

namespace sdph {
namespace fvm {

  struct AxisWeights {
    int first = 0;    // local slot of the first node
    int count = 0;
    double w[6] = {0, 0, 0, 0, 0, 0};
  };

  struct Stencil3 {
    AxisWeights ax[3];
  };

  // Weights along axis a of the cell-centre grid (face_axis = -1 or != a) or the face grid
  // (face_axis == a: only faces whose velocity moves with the gas, see GasSolver::face_active).
  // Returns false if a node falls outside the stored block (particle too far outside its
  // rank's sub-domain) or if no node has weight.  lowest > 0 (a non-periodic axis): the nodes
  // below the grid plane with global index `lowest` take no weight (the cells below it and
  // the faces at and below it), as if that plane were an inlet face: a floor that the solids
  // stand on.
  bool axis_weights(const GasSolver &s, int a, int face_axis, double x, double kernel,
                    AxisWeights &out, int lowest = 0);
  // All axes; grid = -1 for cells, d for the faces of axis d; floor_layer is `lowest` of the
  // vertical axis (y in 2-D, z in 3-D).
  bool make_stencil(const GasSolver &s, int grid, const double x[3], double kernel, Stencil3 &st,
                    int floor_layer = 0);
  // The cell stencil and the face stencils of the first dim axes at once (the same as
  // make_stencil for each grid; the axes shared by the grids are computed once).
  bool make_stencils(const GasSolver &s, const double x[3], double kernel, Stencil3 &cell,
                     Stencil3 face[3], int floor_layer = 0);
  double interpolate(const Block &b, const Stencil3 &st, const std::vector<double> &field);
  // The same with the three axes given one by one (one of them may be a modified copy).
  double interpolate(const Block &b, const AxisWeights &ax, const AxisWeights &ay,
                     const AxisWeights &az, const std::vector<double> &field);
  void deposit(const Block &b, const Stencil3 &st, double value, std::vector<double> &field);

}    // namespace fvm
}    // namespace sdph
