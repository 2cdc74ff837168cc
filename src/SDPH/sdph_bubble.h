// Bubble diagnostic on a gas-fraction grid (PHYSICS.md section 10); LAMMPS-free.
//
// A bubble is a face-connected set of cells with alpha_g above a threshold (the paper's
// contour alpha_g = 0.85), below the bed surface (the freeboard above the surface is gas
// too and must not count).  The region that touches the orifice cells of the bottom layer
// is the forming bubble.  The jet keeps feeding a new region at the orifice after the first
// bubble pinches off, so detachment is when a region away from the orifice is larger than
// the one at the orifice; from then on that region is the bubble.
#pragma once

#include <vector>

namespace sdph {

struct BubbleGrid {
  int dimension = 2;       // 2 or 3
  int n[3] = {1, 1, 1};    // cells per axis (n[2] = 1 in 2-D)
  double origin[3] = {0, 0, 0};
  double spacing[3] = {1, 1, 1};
  int vertical = 1;    // axis along which the bed stands (opposite to gravity)
};

struct BubbleSettings {
  double threshold = 0.85;    // alpha_g above which a cell belongs to a bubble
  // Bed surface height along the vertical axis: cells whose centre lies above it are
  // freeboard.  When surface_auto is set it is estimated from the grid (surface_height()).
  double surface = 0.0;
  bool surface_auto = true;
  // Orifice: bottom-layer cells whose centres lie in [lo, hi] along each horizontal axis.
  double orifice_lo[3] = {0, 0, 0};
  double orifice_hi[3] = {0, 0, 0};
  double min_size = 0.0;    // regions smaller than this (area or volume) are ignored
};

struct BubbleRegion {
  bool found = false;
  double size = 0.0;    // area per unit depth (2-D) or volume (3-D)
  double equivalent_diameter = 0.0;
  double centroid[3] = {0, 0, 0};
  double bottom = 0.0, top = 0.0;    // extent along the vertical axis (cell faces)
};

struct BubbleReport {
  BubbleRegion at_orifice;      // the region touching the orifice
  BubbleRegion largest_away;    // the largest region not touching it
  bool detached = false;        // largest_away is larger than at_orifice
  double surface = 0.0;         // bed surface used
  int regions = 0;              // gas regions at least min_size found below the surface
  // The bubble: the detached region once detached, else the one at the orifice.
  const BubbleRegion &bubble() const { return detached ? largest_away : at_orifice; }
};

// Equivalent diameter of a region: sqrt(4 S / pi) in 2-D (paper eq. 29), (6 V / pi)^(1/3) in 3-D.
double bubble_equivalent_diameter(double size, int dimension);

// Bed surface height: the bottom of the uppermost run of layers whose mean alpha_g exceeds
// the threshold (the freeboard), i.e. the top face of the highest layer that is still bed.
double bubble_surface_height(const BubbleGrid &grid, const std::vector<double> &alpha_g,
                             double threshold);

// alpha_g is the whole grid, index i + n[0] * (j + n[1] * k).
BubbleReport find_bubble(const BubbleGrid &grid, const std::vector<double> &alpha_g,
                         const BubbleSettings &settings);

}    // namespace sdph
