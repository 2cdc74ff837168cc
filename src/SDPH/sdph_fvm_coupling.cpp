#include "sdph_fvm_coupling.h"

#include <algorithm>
#include <cmath>

namespace sdph {
namespace fvm {

  namespace {
    // 1-D cubic B-spline of q = |x|/h (unnormalised; renormalised by the caller)
    double bspline(double q)
    {
      if (q < 1.0) return 2.0 / 3.0 - q * q + 0.5 * q * q * q;
      if (q < 2.0) return (2.0 - q) * (2.0 - q) * (2.0 - q) / 6.0;
      return 0.0;
    }
  }    // namespace

  bool axis_weights(const GasSolver &s, int a, int face_axis, double x, double kernel,
                    AxisWeights &out, int lowest)
  {
    const Block &b = s.block;
    out.count = 0;
    if (a >= b.dim) {    // the single layer of a 2-D slice
      out.first = 0;
      out.count = 1;
      out.w[0] = 1.0;
      return true;
    }
    const bool faces = face_axis == a;
    const double h = b.h[a], inv_kernel = 1.0 / kernel;
    const double shift = faces ? 0.0 : 0.5;
    // global node index range within 2 hk of x
    const double xi = (x - b.origin[a]) / h - shift;
    const int g0 = static_cast<int>(std::ceil(xi - 2.0 * kernel - 1e-12));
    const int g1 = static_cast<int>(std::floor(xi + 2.0 * kernel + 1e-12));
    if (g1 - g0 + 1 > 6) return false;
    const int N = b.nglobal[a];
    const int low = std::max(lowest, 0);    // first cell layer that takes solids
    auto exists = [&](int gi) {
      if (faces) return s.face_active(a, gi) && (low == 0 || gi > low);
      return b.periodic[a] || (gi >= low && gi < N);
    };
    // away from the global edges every node exists (the common case: no per-node tests)
    const bool interior = b.periodic[a] || (faces ? (g0 > low && g1 < N) : (g0 >= low && g1 < N));
    if (interior && kernel == 1.0) {
      // the four cubic B-spline weights in closed form (they sum to one): no branches
      const double fl = std::floor(xi), t = xi - fl, u = 1.0 - t;
      const int first = static_cast<int>(fl) - 1 - b.lo[a];
      if (first >= -b.g[a] && first + 4 <= b.n[a] + b.g[a]) {
        out.first = first;
        out.count = 4;
        out.w[0] = u * u * u / 6.0;
        out.w[1] = 2.0 / 3.0 - t * t + 0.5 * t * t * t;
        out.w[2] = 2.0 / 3.0 - u * u + 0.5 * u * u * u;
        out.w[3] = t * t * t / 6.0;
        if (out.w[3] == 0.0) out.count = 3;    // x on a node
        return true;
      }
    }
    double sum = 0.0;
    out.first = g0 - b.lo[a];
    for (int gi = g0; gi <= g1; gi++) {
      double w = bspline(std::fabs(xi - gi) * inv_kernel);
      if (!interior && !exists(gi)) w = 0.0;
      const int local = gi - b.lo[a];
      if (w > 0.0 && (local < -b.g[a] || local >= b.n[a] + b.g[a])) return false;
      out.w[out.count++] = w;
      sum += w;
    }
    if (sum <= 0.0) {
      // a narrow kernel at a wall or inlet face reaches no node that moves with the gas: take
      // the nearest one that does
      for (int k = 0; k < out.count; k++) {
        const int gi = g0 + k;
        const int local = gi - b.lo[a];
        if (exists(gi) && std::fabs(xi - gi) <= 1.0 + 1e-12 && local >= -b.g[a] &&
            local < b.n[a] + b.g[a]) {
          out.w[k] = 1.0;
          sum = 1.0;
          break;
        }
      }
      if (sum <= 0.0) return false;
    }
    const double inv_sum = 1.0 / sum;
    for (int k = 0; k < out.count; k++) out.w[k] *= inv_sum;
    // drop zero-weight nodes at the ends (they may lie outside the stored block)
    while (out.count > 0 && out.w[0] == 0.0) {
      for (int k = 1; k < out.count; k++) out.w[k - 1] = out.w[k];
      out.count--;
      out.first++;
    }
    while (out.count > 0 && out.w[out.count - 1] == 0.0) out.count--;
    return true;
  }

  bool make_stencil(const GasSolver &s, int grid, const double x[3], double kernel, Stencil3 &st,
                    int floor_layer)
  {
    const int up = s.block.dim - 1;
    for (int a = 0; a < 3; a++)
      if (!axis_weights(s, a, grid, x[a], kernel, st.ax[a], a == up ? floor_layer : 0))
        return false;
    return true;
  }

  bool make_stencils(const GasSolver &s, const double x[3], double kernel, Stencil3 &cell,
                     Stencil3 face[3], int floor_layer)
  {
    const int dim = s.block.dim, up = dim - 1;
    for (int a = 0; a < 3; a++)
      if (!axis_weights(s, a, -1, x[a], kernel, cell.ax[a], a == up ? floor_layer : 0))
        return false;
    // along the other axes a face grid has the nodes and weights of the cell centres
    for (int d = 0; d < dim; d++) {
      face[d] = cell;
      if (!axis_weights(s, d, d, x[d], kernel, face[d].ax[d], d == up ? floor_layer : 0))
        return false;
    }
    return true;
  }

  double interpolate(const Block &b, const AxisWeights &ax, const AxisWeights &ay,
                     const AxisWeights &az, const std::vector<double> &f)
  {
    double v = 0.0;
    for (int k = 0; k < az.count; k++)
      for (int j = 0; j < ay.count; j++) {
        const double wjk = az.w[k] * ay.w[j];
        const std::size_t base = b.idx(ax.first, ay.first + j, az.first + k);
        for (int i = 0; i < ax.count; i++) v += wjk * ax.w[i] * f[base + i];
      }
    return v;
  }

  double interpolate(const Block &b, const Stencil3 &st, const std::vector<double> &f)
  {
    return interpolate(b, st.ax[0], st.ax[1], st.ax[2], f);
  }

  void deposit(const Block &b, const Stencil3 &st, double value, std::vector<double> &f)
  {
    for (int k = 0; k < st.ax[2].count; k++)
      for (int j = 0; j < st.ax[1].count; j++) {
        const double wjk = value * st.ax[2].w[k] * st.ax[1].w[j];
        const std::size_t base = b.idx(st.ax[0].first, st.ax[1].first + j, st.ax[2].first + k);
        for (int i = 0; i < st.ax[0].count; i++) f[base + i] += wjk * st.ax[0].w[i];
      }
  }

}    // namespace fvm
}    // namespace sdph
