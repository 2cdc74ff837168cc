#include "sdph_fvm_grid.h"

namespace sdph {
namespace fvm {

  namespace {
    // Visit every stored (i,j,k) whose index along d lies in [start, start+width); f(idx, t)
    // gets the storage index and a running counter.
    template <typename F> void for_slab(const Block &b, int d, int start, int width, F f)
    {
      int lo[3], hi[3];
      for (int a = 0; a < 3; a++) {
        lo[a] = -b.g[a];
        hi[a] = b.n[a] + b.g[a];
      }
      lo[d] = start;
      hi[d] = start + width;
      std::size_t t = 0;
      for (int k = lo[2]; k < hi[2]; k++)
        for (int j = lo[1]; j < hi[1]; j++)
          for (int i = lo[0]; i < hi[0]; i++) f(b.idx(i, j, k), t++);
    }
  }    // namespace

  std::size_t slab_size(const Block &b, int d, int width)
  {
    std::size_t s = width;
    for (int a = 0; a < 3; a++)
      if (a != d) s *= b.n[a] + 2 * b.g[a];
    return s;
  }

  void pack_slab(const Block &b, const double *f, int d, int start, int width, double *buf)
  {
    for_slab(b, d, start, width, [&](std::size_t i, std::size_t t) {
      buf[t] = f[i];
    });
  }

  void unpack_slab(const Block &b, double *f, int d, int start, int width, const double *buf,
                   bool add)
  {
    if (add)
      for_slab(b, d, start, width, [&](std::size_t i, std::size_t t) {
        f[i] += buf[t];
      });
    else
      for_slab(b, d, start, width, [&](std::size_t i, std::size_t t) {
        f[i] = buf[t];
      });
  }

  void copy_slab(const Block &b, double *f, int d, int from, int to, int width, bool add)
  {
    std::vector<double> buf(slab_size(b, d, width));
    pack_slab(b, f, d, from, width, buf.data());
    unpack_slab(b, f, d, to, width, buf.data(), add);
  }

  void SerialExchange::fill_halo(const Block &b, double *f)
  {
    for (int d = 0; d < b.dim; d++) {
      if (!b.periodic[d]) continue;
      const int n = b.n[d], g = b.g[d];
      copy_slab(b, f, d, n - g, -g, g, false);
      copy_slab(b, f, d, 0, n, g, false);
    }
  }

  void SerialExchange::add_halo(const Block &b, double *f)
  {
    std::vector<double> zero;
    for (int d = b.dim - 1; d >= 0; d--) {
      const int n = b.n[d], g = b.g[d];
      zero.assign(slab_size(b, d, g), 0.0);
      if (b.periodic[d]) {
        copy_slab(b, f, d, -g, n - g, g, true);
        copy_slab(b, f, d, n, 0, g, true);
        unpack_slab(b, f, d, -g, g, zero.data(), false);
        unpack_slab(b, f, d, n, g, zero.data(), false);
      }
    }
  }

}    // namespace fvm
}    // namespace sdph
