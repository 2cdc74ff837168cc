#include "sdph_bubble.h"

#include <cmath>
#include <stdexcept>

namespace sdph {

namespace {

  struct Region {
    double size = 0.0, moment[3] = {0, 0, 0};
    double bottom = 1e300, top = -1e300;
    bool touches_orifice = false;
  };

  double cell_centre(const BubbleGrid &grid, int axis, int index)
  {
    return grid.origin[axis] + (index + 0.5) * grid.spacing[axis];
  }

}    // namespace

double bubble_equivalent_diameter(double size, int dimension)
{
  if (dimension == 2) return std::sqrt(4.0 * size / M_PI);
  return std::cbrt(6.0 * size / M_PI);
}

double bubble_surface_height(const BubbleGrid &grid, const std::vector<double> &alpha_g,
                             double threshold)
{
  const int v = grid.vertical;
  const int a = (v + 1) % 3, b = (v + 2) % 3;
  const int na = grid.n[a], nb = grid.n[b];
  int idx[3];
  int layer = grid.n[v] - 1;
  for (; layer >= 0; layer--) {
    double sum = 0.0;
    for (int ia = 0; ia < na; ia++)
      for (int ib = 0; ib < nb; ib++) {
        idx[v] = layer;
        idx[a] = ia;
        idx[b] = ib;
        sum += alpha_g[idx[0] + grid.n[0] * (idx[1] + grid.n[1] * idx[2])];
      }
    if (sum / (na * nb) <= threshold) break;
  }
  return grid.origin[v] + (layer + 1) * grid.spacing[v];
}

BubbleReport find_bubble(const BubbleGrid &grid, const std::vector<double> &alpha_g,
                         const BubbleSettings &settings)
{
  const int nx = grid.n[0], ny = grid.n[1], nz = grid.n[2];
  const size_t ncells = static_cast<size_t>(nx) * ny * nz;
  if (alpha_g.size() != ncells) throw std::invalid_argument("find_bubble: grid size mismatch");
  const int v = grid.vertical;

  BubbleReport report;
  report.surface = settings.surface_auto ? bubble_surface_height(grid, alpha_g, settings.threshold)
                                         : settings.surface;

  double cell_size = grid.spacing[0] * grid.spacing[1];
  if (grid.dimension == 3) cell_size *= grid.spacing[2];

  // label face-connected regions by flood fill (iterative, no recursion depth limit)
  std::vector<int> label(ncells, -1);
  std::vector<Region> regions;
  std::vector<size_t> stack;
  auto in_bubble = [&](size_t c, const int idx[3]) {
    return alpha_g[c] > settings.threshold && cell_centre(grid, v, idx[v]) < report.surface;
  };
  for (size_t start = 0; start < ncells; start++) {
    int idx[3] = {static_cast<int>(start % nx), static_cast<int>((start / nx) % ny),
                  static_cast<int>(start / (static_cast<size_t>(nx) * ny))};
    if (label[start] >= 0 || !in_bubble(start, idx)) continue;
    const int id = static_cast<int>(regions.size());
    regions.emplace_back();
    Region &region = regions.back();
    label[start] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const size_t c = stack.back();
      stack.pop_back();
      int ci[3] = {static_cast<int>(c % nx), static_cast<int>((c / nx) % ny),
                   static_cast<int>(c / (static_cast<size_t>(nx) * ny))};
      region.size += cell_size;
      for (int d = 0; d < 3; d++) region.moment[d] += cell_size * cell_centre(grid, d, ci[d]);
      const double lo = grid.origin[v] + ci[v] * grid.spacing[v];
      region.bottom = std::fmin(region.bottom, lo);
      region.top = std::fmax(region.top, lo + grid.spacing[v]);
      if (ci[v] == 0) {
        bool inside = true;
        for (int d = 0; d < grid.dimension; d++) {
          if (d == v) continue;
          const double x = cell_centre(grid, d, ci[d]);
          inside = inside && x >= settings.orifice_lo[d] && x <= settings.orifice_hi[d];
        }
        region.touches_orifice = region.touches_orifice || inside;
      }
      for (int d = 0; d < grid.dimension; d++)
        for (int step : {-1, 1}) {
          int ni[3] = {ci[0], ci[1], ci[2]};
          ni[d] += step;
          if (ni[d] < 0 || ni[d] >= grid.n[d]) continue;
          const size_t nc =
              ni[0] + static_cast<size_t>(nx) * (ni[1] + static_cast<size_t>(ny) * ni[2]);
          if (label[nc] >= 0 || !in_bubble(nc, ni)) continue;
          label[nc] = id;
          stack.push_back(nc);
        }
    }
  }

  auto summarise = [&](const Region &region) {
    BubbleRegion out;
    out.found = true;
    out.size = region.size;
    out.equivalent_diameter = bubble_equivalent_diameter(region.size, grid.dimension);
    for (int d = 0; d < 3; d++) out.centroid[d] = region.moment[d] / region.size;
    out.bottom = region.bottom;
    out.top = region.top;
    return out;
  };

  // Several regions may touch the orifice layer (the jet can split): take them together.
  Region orifice;
  const Region *largest_away = nullptr;
  for (const Region &region : regions) {
    if (region.size < settings.min_size) continue;
    report.regions++;
    if (region.touches_orifice) {
      orifice.size += region.size;
      for (int d = 0; d < 3; d++) orifice.moment[d] += region.moment[d];
      orifice.bottom = std::fmin(orifice.bottom, region.bottom);
      orifice.top = std::fmax(orifice.top, region.top);
      orifice.touches_orifice = true;
    } else if (!largest_away || region.size > largest_away->size) {
      largest_away = &region;
    }
  }
  if (orifice.touches_orifice) report.at_orifice = summarise(orifice);
  if (largest_away) report.largest_away = summarise(*largest_away);
  report.detached = largest_away && largest_away->size > orifice.size;
  return report;
}

}    // namespace sdph
