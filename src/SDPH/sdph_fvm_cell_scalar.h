// The loops shared by the explicit, conservative transport of a cell-centred scalar on the gas
// solver's grid (the gas energy of sdph_fvm_energy.h and the vapour of sdph_fvm_species.h);
// LAMMPS-free.
#pragma once

#include "sdph_fvm_grid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sdph {
namespace fvm {

  // fn(d, ijk, f) over the face slots f of each axis d that bound the owned cells: the low face
  // of every owned cell and the high face of the last one along d (ijk: the slot's local
  // indices).  A face shared with the next rank is visited by both ranks.
  template <class F> void for_each_owned_cell_face(const Block &b, F &&fn)
  {
    for (int d = 0; d < b.dim; d++) {
      int hi[3] = {b.n[0], b.n[1], b.n[2]};
      hi[d] = b.n[d] + 1;
      for (int k = 0; k < hi[2]; k++)
        for (int j = 0; j < hi[1]; j++)
          for (int i = 0; i < hi[0]; i++) {
            const int ijk[3] = {i, j, k};
            fn(d, ijk, b.idx(i, j, k));
          }
    }
  }

  // The rates [capacity units per second] at which the face fluxes draw on each cell's own
  // value, summed into draw (zeroed first): draws(d, ijk, alpha_low, alpha_high, draw_low,
  // draw_high) gives a face's two coefficients with the smaller of each cell's gas fractions
  // at the start and the end of the step (the worst case over the step).
  template <class D>
  void sum_face_draws(const Block &b, const std::vector<double> &alpha_start,
                      const std::vector<double> &alpha_end, std::vector<double> &draw, D &&draws)
  {
    std::fill(draw.begin(), draw.end(), 0.0);
    for_each_owned_cell_face(b, [&](int d, const int ijk[3], std::size_t f) {
      const std::size_t low = f - b.stride[d];
      double dl, dh;
      draws(d, ijk, std::min(alpha_start[low], alpha_end[low]),
            std::min(alpha_start[f], alpha_end[f]), dl, dh);
      draw[low] += dl;
      draw[f] += dh;
    });
  }

  // The net flux into each owned cell, summed into flux_sum (zeroed first): flux(d, ijk,
  // alpha_low, alpha_high) is the flux along +d through a face with the two cells' gas
  // fractions at the fraction w of the step (linear from alpha_start to alpha_end).  A face
  // shared with the next rank is evaluated by both with the same data; each adds it to its own
  // cell only, so every flux leaves one cell and enters the other (conservative).
  template <class Fn>
  void sum_face_fluxes(const Block &b, const std::vector<double> &alpha_start,
                       const std::vector<double> &alpha_end, double w,
                       std::vector<double> &flux_sum, Fn &&flux)
  {
    std::fill(flux_sum.begin(), flux_sum.end(), 0.0);
    auto alpha_at = [&](std::size_t q) {
      return alpha_start[q] + w * (alpha_end[q] - alpha_start[q]);
    };
    for_each_owned_cell_face(b, [&](int d, const int ijk[3], std::size_t f) {
      const std::size_t low = f - b.stride[d];
      const double F = flux(d, ijk, alpha_at(low), alpha_at(f));
      if (ijk[d] > 0) flux_sum[low] -= F;
      if (ijk[d] < b.n[d]) flux_sum[f] += F;
    });
  }

  // Sub-steps of an explicit step dt so that every cell keeps at least 10 % weight on its own
  // old value: draw[q] is the rate at which the outgoing fluxes draw on cell q's value, in the
  // units of capacity(q) per second (the same on every rank: a maximum over the ranks).
  template <class C>
  int explicit_substep_count(const Block &b, Exchange &ex, const std::vector<double> &draw,
                             double dt, C &&capacity)
  {
    double worst = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      worst = std::max(worst, dt * draw[q] / capacity(q));
    });
    worst = ex.max(worst);
    return std::max(1, static_cast<int>(std::ceil(worst / 0.9)));
  }

}    // namespace fvm
}    // namespace sdph
