// Structured Cartesian grid block of the gas solver (one rank's share plus ghost layers);
// LAMMPS-free.  PHYSICS.md section 4.
//
// Layout (a MAC / staggered grid): pressure and volume fraction live at cell centres, the
// velocity component u_d at the faces normal to axis d.  Face fields are stored in the same
// index space as the cells: u_d(i,j,k) is the velocity on the *low* d-face of cell (i,j,k),
// so a rank's owned cells [0,n) own their low faces, and the high face of the last cell is
// a ghost slot (filled by the neighbour, or the boundary face when the block touches the
// global high edge).  The same halo exchange therefore serves cell and face fields.
#pragma once

#include <cstddef>
#include <type_traits>
#include <vector>

namespace sdph {
namespace fvm {

  // Ghost layers: two for the second-order convection stencil, one more so that a particle
  // slightly outside its rank's sub-domain still deposits on cells this rank stores.
  constexpr int kGhost = 3;

  enum class Bc { wall, inlet, outlet, periodic };

  // Inlet patch on a box face: a rectangle in the face's tangential coordinates (the two other
  // axes in increasing order; in 2-D only the first) with its own normal inflow velocity.
  struct InletPatch {
    double lo[2] = {0.0, 0.0};
    double hi[2] = {0.0, 0.0};
    double velocity = 0.0;    // superficial velocity into the domain [m/s]
    double density = 0.0;     // density of the gas entering (variable density only) [kg/m3]
  };

  struct FaceBc {
    Bc type = Bc::wall;
    double velocity = 0.0;    // inlet: superficial velocity into the domain [m/s]
    double pressure = 0.0;    // outlet: static pressure [Pa]
    double density = 0.0;     // inlet: density of the gas entering (variable density only)
    std::vector<InletPatch> patches;
  };

  // The first patch of f that holds the point with tangential coordinates t (ntan of them),
  // or -1: a face centre takes at most one patch, the first listed.
  inline int first_patch_holding(const FaceBc &f, const double t[2], int ntan)
  {
    for (std::size_t p = 0; p < f.patches.size(); p++) {
      bool inside = true;
      for (int a = 0; a < ntan; a++)
        if (t[a] < f.patches[p].lo[a] || t[a] >= f.patches[p].hi[a]) inside = false;
      if (inside) return static_cast<int>(p);
    }
    return -1;
  }

  // The value of patch p of a per-patch setting (temperature, mass fraction) where the face
  // has one for it, the face's own value otherwise (p = -1: no patch).
  inline double patch_or_face_value(const std::vector<double> &per_patch, int p, double face)
  {
    return p >= 0 && static_cast<std::size_t>(p) < per_patch.size() ? per_patch[p] : face;
  }

  // Face index: 2*axis + side (0 = low, 1 = high): xlo xhi ylo yhi zlo zhi.
  inline int face_id(int axis, int side)
  {
    return 2 * axis + side;
  }

  struct Block {
    int dim = 3;                     // 2: x-y slice of unit depth (one cell in z, no ghosts)
    int nglobal[3] = {1, 1, 1};      // cells of the whole grid
    double origin[3] = {0, 0, 0};    // low corner of the whole grid
    double h[3] = {1, 1, 1};         // cell size (h[2] = 1 m depth in 2-D)
    int lo[3] = {0, 0, 0};           // global index of the first owned cell
    int n[3] = {1, 1, 1};            // owned cells
    bool periodic[3] = {false, false, false};

    int g[3] = {0, 0, 0};
    int stride[3] = {1, 1, 1};
    std::size_t size = 0;

    // Compute ghost widths, strides and storage size; call after filling the fields above.
    void finalize()
    {
      for (int d = 0; d < 3; d++) g[d] = (d < dim) ? kGhost : 0;
      stride[0] = 1;
      stride[1] = n[0] + 2 * g[0];
      stride[2] = stride[1] * (n[1] + 2 * g[1]);
      size = static_cast<std::size_t>(stride[2]) * (n[2] + 2 * g[2]);
    }
    std::size_t idx(int i, int j, int k) const
    {
      return static_cast<std::size_t>((i + g[0]) + stride[1] * (j + g[1]) + stride[2] * (k + g[2]));
    }
    double cell_volume() const { return h[0] * h[1] * h[2]; }
    bool at_low(int d) const { return lo[d] == 0; }
    bool at_high(int d) const { return lo[d] + n[d] == nglobal[d]; }
    // Owned face slots along axis d: [0, n] when this block holds the global high boundary
    // face of a non-periodic axis, else [0, n).
    int face_end(int d) const { return n[d] + ((at_high(d) && !periodic[d]) ? 1 : 0); }
    // Index ranges [lo, hi) of the boundary face slots of axis d on `side` (0: low, 1: high)
    // over the whole stored extent (ghosts included) of the other axes.
    void boundary_face_layer(int d, int side, int lo_out[3], int hi_out[3]) const
    {
      for (int e = 0; e < 3; e++) {
        lo_out[e] = -g[e];
        hi_out[e] = n[e] + g[e];
      }
      lo_out[d] = side == 0 ? 0 : n[d];
      hi_out[d] = lo_out[d] + 1;
    }
  };

  // fn(q) or fn(q, ijk) over the owned cells q (ijk: their local indices), k slowest, i fastest
  template <class F> void for_each_owned_cell(const Block &b, F &&fn)
  {
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          if constexpr (std::is_invocable_v<F, std::size_t, const int *>) {
            const int ijk[3] = {i, j, k};
            fn(b.idx(i, j, k), ijk);
          } else {
            fn(b.idx(i, j, k));
          }
        }
  }

  // Halo exchange and global reductions; serial in unit tests, MPI in fix fvm/gas.
  class Exchange {
   public:
    virtual ~Exchange() = default;
    // Fill ghost slots from the neighbouring blocks (other ranks or the periodic image); ghosts
    // beyond a non-periodic global edge are left to the boundary conditions.
    virtual void fill_halo(const Block &b, double *field) = 0;
    // Reverse: add the ghost slots into the owners they image, then zero the ghosts (used
    // after depositing particle quantities).
    virtual void add_halo(const Block &b, double *field) = 0;
    // The same for several fields of one block at once: with MPI one message per neighbour
    // carries all of them (the gas step is bound by the latency of its halo exchanges).
    virtual void fill_halo(const Block &b, double *const *fields, int count)
    {
      for (int f = 0; f < count; f++) fill_halo(b, fields[f]);
    }
    // Only the `width` ghost layers next to the owned cells (the five-point operators of the
    // linear solvers read one): less to copy and send.  The layers beyond are left as they
    // are.  The default fills them all.
    virtual void fill_halo(const Block &b, double *const *fields, int count, int /*width*/)
    {
      fill_halo(b, fields, count);
    }
    void fill_inner_halo(const Block &b, double *field) { fill_halo(b, &field, 1, 1); }
    virtual void add_halo(const Block &b, double *const *fields, int count)
    {
      for (int f = 0; f < count; f++) add_halo(b, fields[f]);
    }
    virtual void sum(double *values, int count) = 0;
    virtual double max(double value) = 0;
    double sum(double value)
    {
      sum(&value, 1);
      return value;
    }
  };

  // Copy (add = false) or add (add = true) the slab [from, from+width) along axis d onto the
  // slab [to, to+width), over the full stored extent of the other axes.
  void copy_slab(const Block &b, double *f, int d, int from, int to, int width, bool add);
  // Pack / unpack the slab [start, start+width) along axis d (full extent of the other axes).
  std::size_t slab_size(const Block &b, int d, int width);
  void pack_slab(const Block &b, const double *f, int d, int start, int width, double *buf);
  void unpack_slab(const Block &b, double *f, int d, int start, int width, const double *buf,
                   bool add);

  // One block holding the whole grid; periodic axes wrap onto themselves.
  class SerialExchange : public Exchange {
   public:
    using Exchange::add_halo;
    using Exchange::fill_halo;
    void fill_halo(const Block &b, double *field) override;
    void add_halo(const Block &b, double *field) override;
    void sum(double *, int) override {}
    double max(double value) override { return value; }
  };

}    // namespace fvm
}    // namespace sdph
