// Fluidisation curve of paper case A (issue 5): SDPH bed (pair sdph/ktgf, fix sdph) on fixed
// floor particles, gas by fix fvm/gas, the superficial velocity raised in steps.  Asserted:
// (1) below minimum fluidisation the pressure drop between taps inside the bed follows Ergun
// at the mean gas fraction between the taps, (2) above it the pressure drop across the whole
// bed (inlet to freeboard) levels off at the bed weight per area, (3) the break of the curve
// (least-squares line through the rising points meets the plateau) gives U_mf of Ergun at the
// bed's own voidage.  The paper's U_mf = 0.080 m/s is Wen-Yu's (PHYSICS.md section 11).
#include "lammps_fixture.h"

#include "atom.h"
#include "fix_fvm_gas.h"
#include "group.h"
#include "lammps.h"
#include "modify.h"
#include "sdph_fvm_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sdph_test;
using LAMMPS_NS::FixFVMGas;

namespace {

constexpr double kD = 285e-6, kRhoS = 3060.0, kMu = 1.7895e-5, kRhoG = 1.225, kG = 9.81;
constexpr double kWidth = 0.057;                  // periodic column, 10 particles, 5 cells
constexpr double kTapLo = 0.04, kTapHi = 0.14;    // taps inside the bed (0 - 0.19 m)
constexpr double kFreeboard = 0.30;               // above the bed surface at every level

// Ergun pressure gradient (Pa/m) at voidage eps and superficial velocity U: the drag law of
// PHYSICS.md section 5 in a packed bed (alpha_s > 0.2).
double ergun(double eps, double U)
{
  const double as = 1.0 - eps, e3 = eps * eps * eps;
  return 150.0 * as * as * kMu * U / (e3 * kD * kD) + 1.75 * as * kRhoG * U * U / (e3 * kD);
}

// Ergun's minimum fluidisation velocity at voidage eps: ergun(eps, U) = (1-eps)(rho_s-rho_g) g.
double ergun_umf(double eps)
{
  const double as = 1.0 - eps, e3 = eps * eps * eps;
  const double a = 1.75 * as * kRhoG / (e3 * kD), b = 150.0 * as * as * kMu / (e3 * kD * kD);
  const double c = as * (kRhoS - kRhoG) * kG;
  return (-b + std::sqrt(b * b + 4.0 * a * c)) / (2.0 * a);
}

// Plane average of the gas pressure over the cell layer whose centre is nearest to y.
double layer_pressure(const sdph::fvm::GasSolver &s, double y, double &yc)
{
  const auto &b = s.block;
  const int j = static_cast<int>(std::floor((y - b.origin[1]) / b.h[1]));
  yc = b.origin[1] + (j + 0.5) * b.h[1];
  double sum[2] = {0.0, 0.0};
  const int jl = j - b.lo[1];
  if (jl >= 0 && jl < b.n[1])
    for (int i = 0; i < b.n[0]; i++) {
      sum[0] += s.p[b.idx(i, jl, 0)];
      sum[1] += 1.0;
    }
  double tot[2];
  MPI_Allreduce(sum, tot, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return tot[0] / tot[1];
}

struct Level {
  double U = 0.0;
  double bed = 0.0;            // whole-bed pressure drop / (buoyant weight / area)
  double taps = 0.0;           // pressure drop between the taps, Pa (gas hydrostatics removed)
  double voidage = 0.0;        // mean alpha_g of the cells between the taps
  double bed_voidage = 0.0;    // of the whole bed: 1 - mean grain density / rho_s
  double coupling = 0.0;       // gas force on the grains / buoyant weight
  double floor = 0.0;          // load on the floor particles / buoyant weight
};

class Column {
 public:
  Column() : lmp(make_lammps())
  {
    commands(lmp.get(), case_a_column_scene());
    commands(lmp.get(), R"(
neighbor 0.001 bin
fix int grains sdph
fix base floor sdph move no
fix g grains gravity 9.81 vector 0 -1 0
variable U equal 0.0
fix gas grains fvm/gas size 0.0114 0.0114 rho/s 3060 gravity 0 -9.81 0 bc ylo inlet v_U bc yhi outlet 0 dp 0.04 0.14 floor 0
fix 2d all enforce2d
thermo 0
timestep 5e-5
)");
    gas = dynamic_cast<FixFVMGas *>(lmp->modify->fix[lmp->modify->find_fix("gas")]);
    const int floor_group = lmp->group->find("floor");
    const int grains_group = lmp->group->find("grains");
    floor_bit = lmp->group->bitmask[floor_group];
    weight = lmp->group->mass(grains_group) * kG * (1.0 - kRhoG / kRhoS);
  }

  // Run `settle` steps at superficial velocity U, then average `samples` samples 200 steps
  // apart.
  Level level(double U, int settle, int samples)
  {
    commands(lmp.get(), "variable U equal " + std::to_string(U));
    if (settle > 0) commands(lmp.get(), "run " + std::to_string(settle));
    Level l;
    l.U = U;
    const auto &s = *gas->gas_solver();
    for (int k = 0; k < samples; k++) {
      commands(lmp.get(), "run 200");
      double y0, y1;
      const double p0 = layer_pressure(s, s.block.origin[1], y0);
      const double p1 = layer_pressure(s, kFreeboard, y1);
      l.bed += (p0 - p1 - kRhoG * kG * (y1 - y0)) * kWidth / weight;
      l.taps += gas->compute_vector(0) - kRhoG * kG * (kTapHi - kTapLo);
      l.voidage += gas->compute_vector(15);
      l.coupling += gas->compute_vector(13) / weight;
      l.floor += -floor_force() / weight;
      l.bed_voidage += 1.0 - mean_grain_density() / kRhoS;
    }
    l.bed /= samples;
    l.taps /= samples;
    l.voidage /= samples;
    l.coupling /= samples;
    l.floor /= samples;
    l.bed_voidage /= samples;
    return l;
  }

 private:
  double floor_force() const
  {
    double f = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++)
      if (lmp->atom->mask[i] & floor_bit) f += lmp->atom->f[i][1];
    double tot = 0.0;
    MPI_Allreduce(&f, &tot, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return tot;
  }

  double mean_grain_density() const
  {
    double sum = 0.0, count = 0.0;
    for (const auto &[id, v] : gather_atoms(lmp.get(), {"type", "rho"}))
      if (v[0] == 1.0) {
        sum += v[1];
        count += 1.0;
      }
    return sum / count;
  }

  Lammps lmp;
  FixFVMGas *gas = nullptr;
  int floor_bit = 0;
  double weight = 0.0;
};

}    // namespace

// 350 SDPH particles of case A (285 um, 3060 kg/m3, 5.7 mm spacing, packed at alpha_s = 0.55
// to 0.2 m) in a periodic column 0.057 m wide on four rows of fixed floor particles outside
// the gas group (fix fvm/gas floor 0: the solids deposit stops at the floor plane), 11.4 mm
// gas cells.  After 0.4 s of settling: U = 0.03, 0.06, 0.09 m/s (packed: 0.1 s to adjust,
// 0.1 s averaged) and 0.12 m/s (the voidage near U_mf), then 0.20 and 0.25 m/s (fluidised:
// 0.4 s and 0.3 s to expand, 0.4 s and 0.3 s averaged).  About 52000 steps.  Without
// *floor* the floor particles carry 2.9-3.5 % of the fluidised bed (plateau 0.965: fails).
TEST(FluidisationCurve, CaseAErgunRisePlateauAndBreak)
{
  Column column;
  column.level(0.0, 8000, 0);
  std::vector<Level> rise, plateau;
  for (double U : {0.03, 0.06, 0.09}) rise.push_back(column.level(U, 2000, 10));
  const Level onset = column.level(0.12, 2000, 10);
  plateau.push_back(column.level(0.20, 8000, 40));
  plateau.push_back(column.level(0.25, 6000, 30));

  // (1) the rise against Ergun at the voidage between the taps
  for (const Level &l : rise) {
    const double e = ergun(l.voidage, l.U) * (kTapHi - kTapLo);
    // the whole bed against Ergun at its own voidage over the height of its solids
    const double whole =
        l.bed * (1.0 - l.bed_voidage) * (kRhoS - kRhoG) * kG / ergun(l.bed_voidage, l.U);
    std::printf("[ fluidisation ] rise U %.3f m/s: taps %.2f-%.2f m dp %.1f Pa, voidage %.4f, "
                "Ergun %.1f Pa, ratio %.4f; whole bed dp / (weight/area) %.4f (gas force %.4f, "
                "floor %.4f), voidage %.4f, / Ergun %.4f\n",
                l.U, kTapLo, kTapHi, l.taps, l.voidage, e, l.taps / e, l.bed, l.coupling, l.floor,
                l.bed_voidage, whole);
    EXPECT_NEAR(l.taps / e, 1.0, 0.02) << "U " << l.U;
  }
  std::printf("[ fluidisation ] onset U %.3f m/s: whole bed dp / (weight/area) %.4f (gas force "
              "%.4f, floor %.4f), voidage %.4f\n",
              onset.U, onset.bed, onset.coupling, onset.floor, onset.bed_voidage);
  // (2) the plateau: the whole bed's pressure drop carries its weight
  double level_sum = 0.0;
  for (const Level &l : plateau) {
    std::printf("[ fluidisation ] plateau U %.3f m/s: whole bed dp / (weight/area) %.4f (gas "
                "force %.4f, floor %.4f), voidage %.4f\n",
                l.U, l.bed, l.coupling, l.floor, l.bed_voidage);
    EXPECT_NEAR(l.bed, 1.0, 0.03) << "U " << l.U;
    level_sum += l.bed;
  }
  const double level = level_sum / plateau.size();
  // (3) the break: the least-squares line bed = a U + b through the rising points meets the
  // plateau at U_mf; Ergun's U_mf at the bed's voidage there (the bed dilates as the gas
  // takes its weight off the packing: interpolated between the levels around U_mf)
  double su = 0, sy = 0, suu = 0, suy = 0;
  for (const Level &l : rise) {
    su += l.U;
    sy += l.bed;
    suu += l.U * l.U;
    suy += l.U * l.bed;
  }
  const double n = rise.size();
  const double a = (n * suy - su * sy) / (n * suu - su * su), b = (sy - a * su) / n;
  const double umf = (level - b) / a;
  std::vector<Level> levels = rise;
  levels.push_back(onset);
  levels.insert(levels.end(), plateau.begin(), plateau.end());
  std::size_t k = 1;
  while (k + 1 < levels.size() && levels[k].U < umf) k++;
  const Level &l0 = levels[k - 1], &l1 = levels[k];
  const double eps =
      l0.bed_voidage + (umf - l0.U) / (l1.U - l0.U) * (l1.bed_voidage - l0.bed_voidage);
  const double umf_ergun = ergun_umf(eps);
  std::printf("[ fluidisation ] break: line %.3f U %+.4f through U 0.03-0.09 m/s meets the "
              "plateau %.4f at U_mf %.4f m/s; Ergun at the bed's voidage there %.4f: U_mf %.4f "
              "m/s, ratio %.4f; paper (Wen-Yu) U_mf 0.080 m/s\n",
              a, b, level, umf, eps, umf_ergun, umf / umf_ergun);
  EXPECT_NEAR(umf / umf_ergun, 1.0, 0.05);
}
