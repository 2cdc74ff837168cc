// Particle <-> grid kernels of fix fvm/gas (PHYSICS.md section 8, paper eq. 24).
#include "sdph_fvm_coupling.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sdph::fvm;

namespace {
struct Column {
  Block b;
  std::array<FaceBc, 6> bc;
  GasProperties gas;
  SolverSettings set;
  SerialExchange ex;
  Column()
  {
    b.dim = 2;
    b.nglobal[0] = b.n[0] = 8;
    b.nglobal[1] = b.n[1] = 10;
    b.h[0] = 0.01;
    b.h[1] = 0.02;
    b.periodic[0] = true;
    bc[face_id(1, 0)].type = Bc::inlet;
    bc[face_id(1, 1)].type = Bc::outlet;
  }
};
}    // namespace

// Weights of every grid sum to one anywhere in the box, including next to the walls and
// across the periodic seam: deposition conserves what it spreads.
TEST(FvmCoupling, WeightsSumToOneEverywhere)
{
  Column c;
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  for (double kernel : {0.5, 0.75, 1.0})
    for (int grid = -1; grid < 2; grid++)
      for (double x : {0.0, 0.0031, 0.04, 0.0799})
        for (double y : {0.0, 0.001, 0.05, 0.119, 0.2}) {
          const double p[3] = {x, y, 0.0};
          Stencil3 st;
          ASSERT_TRUE(make_stencil(s, grid, p, kernel, st));
          std::vector<double> f(s.block.size, 0.0);
          deposit(s.block, st, 1.0, f);
          c.ex.add_halo(s.block, f.data());
          double sum = 0.0;
          for (double v : f) sum += v;
          EXPECT_NEAR(sum, 1.0, 1e-14) << "grid " << grid << " at " << x << " " << y;
        }
}

// make_stencils (all grids at once, shared axes computed once) gives the stencils of
// make_stencil grid by grid, node for node.
TEST(FvmCoupling, AllGridStencilsMatchSingleGridStencils)
{
  Column c;
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  for (double kernel : {0.5, 1.0})
    for (double x : {0.0, 0.0031, 0.04, 0.0799})
      for (double y : {0.0, 0.001, 0.021, 0.119, 0.2}) {
        const double p[3] = {x, y, 0.0};
        Stencil3 cell, face[3];
        ASSERT_TRUE(make_stencils(s, p, kernel, cell, face));
        for (int grid = -1; grid < 2; grid++) {
          Stencil3 one;
          ASSERT_TRUE(make_stencil(s, grid, p, kernel, one));
          const Stencil3 &all = grid < 0 ? cell : face[grid];
          for (int a = 0; a < 3; a++) {
            ASSERT_EQ(all.ax[a].first, one.ax[a].first) << grid << " " << a;
            ASSERT_EQ(all.ax[a].count, one.ax[a].count) << grid << " " << a;
            for (int k = 0; k < one.ax[a].count; k++)
              EXPECT_EQ(all.ax[a].w[k], one.ax[a].w[k]) << grid << " " << a << " " << k;
          }
        }
      }
}

// The normalised kernel interpolates a linear field exactly in the interior (B-spline
// symmetry) and reproduces constants next to walls, where the kernel is truncated.
TEST(FvmCoupling, InterpolationIsConsistent)
{
  Column c;
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  const Block &b = s.block;
  std::vector<double> lin(b.size, 0.0), one(b.size, 1.0);
  for (int j = -b.g[1]; j < b.n[1] + b.g[1]; j++)
    for (int i = -b.g[0]; i < b.n[0] + b.g[0]; i++)
      lin[b.idx(i, j, 0)] = 3.0 + 2.0 * (j + 0.5) * b.h[1] - 1.0 * (i + 0.5) * b.h[0];
  const double p[3] = {0.037, 0.093, 0.0};
  Stencil3 st;
  ASSERT_TRUE(make_stencil(s, -1, p, 1.0, st));
  EXPECT_NEAR(interpolate(b, st, lin), 3.0 + 2.0 * p[1] - p[0], 1e-13);
  const double wall[3] = {0.037, 0.004, 0.0};
  ASSERT_TRUE(make_stencil(s, 1, wall, 1.0, st));
  EXPECT_NEAR(interpolate(b, st, one), 1.0, 1e-14);
  // the inlet face (y = 0) carries a prescribed velocity and is not a coupling node
  EXPECT_GT(st.ax[1].first + b.lo[1], 0);
}

// A particle too far outside the stored block is refused, not silently clipped.
TEST(FvmCoupling, OutsideTheBlockIsRefused)
{
  Column c;
  c.b.n[1] = 5;    // this block owns the lower half only
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  const double far[3] = {0.04, 0.19, 0.0};
  Stencil3 st;
  EXPECT_FALSE(make_stencil(s, -1, far, 1.0, st));
}

// A floor (fix fvm/gas keyword floor) at grid plane L of the vertical axis: no node below it
// takes weight, and a particle above it gets exactly the weights it would get in a grid whose
// inlet face is that plane (the same column shifted down by L cells), for cells and faces of
// both axes, so the solids of the bottom rows stay in the cells above the floor.
TEST(FvmCoupling, FloorActsLikeAnInletFace)
{
  const int L = 3;
  Column full, cut;
  cut.b.nglobal[1] = cut.b.n[1] = full.b.nglobal[1] - L;
  GasSolver s(full.b, full.bc, full.gas, full.set, full.ex);
  GasSolver t(cut.b, cut.bc, cut.gas, cut.set, cut.ex);
  const double y0 = L * full.b.h[1];
  for (double kernel : {0.5, 1.0})
    for (int grid = -1; grid < 2; grid++)
      for (double y : {0.0, 0.003, 0.011, 0.02, 0.037, 0.05}) {
        const double p[3] = {0.023, y0 + y, 0.0}, q[3] = {0.023, y, 0.0};
        Stencil3 a, b;
        ASSERT_TRUE(make_stencil(s, grid, p, kernel, a, L));
        ASSERT_TRUE(make_stencil(t, grid, q, kernel, b));
        for (int ax = 0; ax < 2; ax++) {
          const int shift = ax == 1 ? L : 0;
          ASSERT_EQ(a.ax[ax].count, b.ax[ax].count) << "grid " << grid << " y " << y;
          EXPECT_EQ(a.ax[ax].first, b.ax[ax].first + shift) << "grid " << grid << " y " << y;
          for (int k = 0; k < a.ax[ax].count; k++)
            EXPECT_NEAR(a.ax[ax].w[k], b.ax[ax].w[k], 1e-14) << "grid " << grid << " y " << y;
        }
        // the batch version used by fix fvm/gas gives the same
        Stencil3 cell, face[3];
        ASSERT_TRUE(make_stencils(s, p, kernel, cell, face, L));
        const Stencil3 &all = grid < 0 ? cell : face[grid];
        for (int ax = 0; ax < 2; ax++) {
          ASSERT_EQ(all.ax[ax].count, a.ax[ax].count) << "grid " << grid << " y " << y;
          EXPECT_EQ(all.ax[ax].first, a.ax[ax].first) << "grid " << grid << " y " << y;
          for (int k = 0; k < a.ax[ax].count; k++)
            EXPECT_EQ(all.ax[ax].w[k], a.ax[ax].w[k]) << "grid " << grid << " y " << y;
        }
        // and without the floor the bottom rows do spread below the plane
        Stencil3 c;
        ASSERT_TRUE(make_stencil(s, -1, p, kernel, c));
        if (y < 2.0 * kernel * full.b.h[1] - 0.5 * full.b.h[1]) {
          EXPECT_LT(c.ax[1].first, L) << "y " << y;
        }
      }
}
