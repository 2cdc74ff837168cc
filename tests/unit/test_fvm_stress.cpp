// The full gas stress of T1-5 in the momentum operator of the gas solver (PHYSICS.md 4, 7b):
// a manufactured solution with variable alpha_g, mu_eff and k and a divergent velocity
// (observed order), and the exact momentum conservation of the flux form in a periodic box.
#include "sdph_fvm_solver.h"
#include "sdph_fvm_turbulence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sdph::fvm;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// The manufactured fields on the unit periodic square (all smooth and periodic).
double alpha_mms(double x, double y)
{
  return 0.7 + 0.2 * std::sin(kTwoPi * x) * std::cos(kTwoPi * y);
}
double mu_mms(double x, double y)
{
  return 0.05 * (1.0 + 0.5 * std::cos(kTwoPi * (x + 2 * y)));
}
double k_mms(double x, double y)
{
  return 0.3 + 0.1 * std::sin(kTwoPi * (2 * x - y));
}
// u = (sin X cos Y + 0.3 cos X, cos X sin Y + 0.2 sin Y), X = 2 pi x, Y = 2 pi y: div u != 0
double velocity_mms(int d, double x, double y)
{
  const double X = kTwoPi * x, Y = kTwoPi * y;
  if (d == 0) return std::sin(X) * std::cos(Y) + 0.3 * std::cos(X);
  return std::cos(X) * std::sin(Y) + 0.2 * std::sin(Y);
}
sdph::Tensor3 gradient_mms(double x, double y)
{
  const double X = kTwoPi * x, Y = kTwoPi * y, w = kTwoPi;
  sdph::Tensor3 g{};
  g[0][0] = w * (std::cos(X) * std::cos(Y) - 0.3 * std::sin(X));
  g[0][1] = -w * std::sin(X) * std::sin(Y);
  g[1][0] = -w * std::sin(X) * std::sin(Y);
  g[1][1] = w * (std::cos(X) * std::cos(Y) + 0.2 * std::cos(Y));
  return g;
}
constexpr double kRho = 1.3;

// tau_ij of T1-5 from the analytic fields (sdph::gas_stress: alpha mu_eff (g + g^T)
// - (2/3) alpha (rho k + mu_eff div v) I, with mu_g + mu_t = mu_mms)
double stress_mms(int i, int j, double x, double y)
{
  return sdph::gas_stress(alpha_mms(x, y), mu_mms(x, y), 0.0, kRho, k_mms(x, y),
                          gradient_mms(x, y))[i][j];
}
// (div tau)_d by fourth-order central differences of the analytic tau (error ~1e-12)
double divergence_mms(int d, double x, double y)
{
  const double h = 1e-3;
  auto diff = [&](int j) {
    auto at = [&](double s) {
      return j == 0 ? stress_mms(d, 0, x + s, y) : stress_mms(d, 1, x, y + s);
    };
    return (8 * (at(h) - at(-h)) - (at(2 * h) - at(-2 * h))) / (12 * h);
  };
  return diff(0) + diff(1);
}

struct PeriodicBox {
  Block b;
  std::array<FaceBc, 6> bc;
  GasProperties gas;
  SolverSettings set;
  SerialExchange ex;
  PeriodicBox(int dim, const int n[3])
  {
    b.dim = dim;
    for (int d = 0; d < 3; d++) {
      b.nglobal[d] = b.n[d] = n[d];
      b.h[d] = d < dim ? 1.0 / n[d] : 1.0;
      b.periodic[d] = d < dim;
    }
    gas.rho = kRho;
  }
};

// Max over the faces of |stress_force / V - div tau| relative to max |div tau|, on n x n.
double manufactured_error(int n, bool full_stress = true)
{
  const int cells[3] = {n, n, 1};
  PeriodicBox box(2, cells);
  box.set.full_stress = full_stress;
  GasSolver s(box.b, box.bc, box.gas, box.set, box.ex);
  const Block &b = s.block;
  std::vector<double> alpha(b.size, 1.0), mu(b.size, 0.0), k(b.size, 0.0);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      const std::size_t c = b.idx(i, j, 0);
      const double x = (i + 0.5) * b.h[0], y = (j + 0.5) * b.h[1];
      alpha[c] = alpha_mms(x, y);
      mu[c] = mu_mms(x, y);
      k[c] = k_mms(x, y);
      s.u[0][c] = velocity_mms(0, i * b.h[0], y);
      s.u[1][c] = velocity_mms(1, x, j * b.h[1]);
    }
  s.set_gas_fraction(alpha);
  s.set_turbulence(mu, k);
  s.update_ghosts();
  double err = 0.0, scale = 0.0;
  int faces = 0;
  for (int d = 0; d < 2; d++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) {
        const double x = (i + (d == 0 ? 0.0 : 0.5)) * b.h[0];
        const double y = (j + (d == 1 ? 0.0 : 0.5)) * b.h[1];
        const double exact = divergence_mms(d, x, y);
        const double numeric = s.stress_force(d, i, j, 0) / b.cell_volume();
        err = std::max(err, std::fabs(numeric - exact));
        scale = std::max(scale, std::fabs(exact));
        faces++;
      }
  EXPECT_EQ(faces, 2 * n * n);
  return err / scale;
}

}    // namespace

// Measured: relative max error 6.5e-2, 1.65e-2, 4.2e-3 on 16, 32, 64 (orders 1.98, 1.97);
// the Laplacian-only operator (full_stress off) misses the transpose, div and k terms: its
// error stays O(1) (measured below).
TEST(FvmStress, ManufacturedSolutionSecondOrderWithVariableFractionAndDivergentVelocity)
{
  const double e16 = manufactured_error(16), e32 = manufactured_error(32),
               e64 = manufactured_error(64);
  std::printf("T1-5 stress MMS: relative max error %.3e %.3e %.3e, orders %.3f %.3f\n", e16, e32,
              e64, std::log2(e16 / e32), std::log2(e32 / e64));
  EXPECT_GE(std::log2(e16 / e32), 1.8);
  EXPECT_GE(std::log2(e32 / e64), 1.8);
  EXPECT_LT(e64, 1e-2);
  const double laplacian_only = manufactured_error(32, false);
  std::printf("Laplacian part only on 32: relative max error %.3f\n", laplacian_only);
  EXPECT_GT(laplacian_only, 0.1);
}

// Every normal stress is a difference of cell values and every shear one of edge values, each
// shared by the two faces it separates: the total viscous force on the gas of a periodic box
// vanishes to round-off, for random fields in 3-D.  Measured |sum| / sum |F| ~ 1e-17.
TEST(FvmStress, StressConservesMomentumInAPeriodicBox)
{
  const int cells[3] = {6, 5, 4};
  PeriodicBox box(3, cells);
  GasSolver s(box.b, box.bc, box.gas, box.set, box.ex);
  const Block &b = s.block;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> alpha(b.size, 1.0), mu(b.size, 0.0), k(b.size, 0.0);
  for (int kk = 0; kk < b.n[2]; kk++)
    for (int j = 0; j < b.n[1]; j++)
      for (int i = 0; i < b.n[0]; i++) {
        const std::size_t c = b.idx(i, j, kk);
        alpha[c] = 0.4 + 0.6 * uni(rng);
        mu[c] = 1e-3 * (1.0 + 10.0 * uni(rng));
        k[c] = uni(rng);
        for (int d = 0; d < 3; d++) s.u[d][c] = 2.0 * uni(rng) - 1.0;
      }
  s.set_gas_fraction(alpha);
  s.set_turbulence(mu, k);
  s.update_ghosts();
  for (int d = 0; d < 3; d++) {
    double sum = 0.0, magnitude = 0.0;
    int faces = 0;
    for (int kk = 0; kk < b.n[2]; kk++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const double f = s.stress_force(d, i, j, kk);
          sum += f;
          magnitude += std::fabs(f);
          faces++;
        }
    EXPECT_EQ(faces, 120);
    EXPECT_GT(magnitude, 1e-3);
    std::printf("axis %d: sum of the viscous forces %.2e of sum |F| %.3e\n", d, sum, magnitude);
    EXPECT_LT(std::fabs(sum), 1e-14 * magnitude) << "axis " << d;
  }
}
