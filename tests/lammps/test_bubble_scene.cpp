// The paper's bubble scene (examples/bubble-orifice/bed.in) reduced: SDPH spacing and grid
// twice the paper's (11.4 mm particles, 22.8 mm cells, 2200 grains), short runs.  Checks
// that a bubble forms at the orifice and grows, that the solids mass is conserved exactly and
// nothing is non-finite, the hard cases, compute fvm/bubble against sdph::find_bubble on the
// same grid, the compute's bad-input errors, and a res-2 regression guard of D_e and the
// detachment (ctest label regression).
#include "lammps_fixture.h"

#include "compute.h"
#include "fix_fvm_gas.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "sdph_bubble.h"
#include "sdph_fvm_solver.h"
#include "variable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace sdph_test;

namespace {

constexpr double kCell = 0.0228;    // gas cell of the reduced scene (res 2)

// Run bed.in with the given variables (index variables defined first win).
void run_bed(LAMMPS_NS::LAMMPS *lmp, const std::map<std::string, std::string> &vars)
{
  std::string script = "variable pot index " + source_path("potentials") + "\n";
  for (const auto &[name, value] : vars) script += "variable " + name + " index " + value + "\n";
  commands(lmp, script);
  lmp->input->file(source_path("examples/bubble-orifice/bed.in").c_str());
}

double equal(LAMMPS_NS::LAMMPS *lmp, const std::string &formula)
{
  return lmp->input->variable->compute_equal(formula);
}

// Rows of the bubble series file (fix print of bed.in): t De xc yc height detached ...
std::vector<std::vector<double>> read_series(const std::string &path)
{
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> row;
    double v;
    while (s >> v) row.push_back(v);
    if (row.size() >= 6) rows.push_back(row);
  }
  return rows;
}

void expect_finite_and_inside(LAMMPS_NS::LAMMPS *lmp)
{
  const auto atoms = gather_atoms(lmp, {"x", "y", "vx", "vy", "rho", "theta"});
  ASSERT_GT(atoms.size(), 2000u);
  for (const auto &[id, v] : atoms) {
    for (double value : v) ASSERT_TRUE(std::isfinite(value)) << "atom " << id;
    ASSERT_GE(v[0], 0.0);
    ASSERT_LE(v[0], 0.57);
    ASSERT_GT(v[4], 0.0) << "atom " << id << " density";
    ASSERT_GE(v[5], 0.0) << "atom " << id << " theta";
  }
}

}    // namespace

// Reduced scene, case A, v_inj = 10 m/s, 0.02 s of settling at U_mf, then 0.1 s of
// injection.  Asserted: (1) a bubble (alpha_g > 0.85) is at the orifice from t = 0.05 s on,
// its centroid within one cell of the orifice axis x = 0.285 m and in the lower third of the
// bed, not detached; (2) from its first appearance to t = 0.1 s D_e never falls between
// samples (every 5 ms) by more than one cell of area, and D_e(0.1 s) > 1.5 D_e(first);
// (3) its area S(t) <= (v_inj*0.015 - U_mf*W) t / 0.40, the gas balance: the bubble's cells
// (alpha_g > 0.85, from 0.45 at most before) cannot hold more than the excess gas injected
// through the orifice window W; (4) the grains' mass and count are exactly those at the start;
// (5) all positions, velocities, densities and theta are finite (and x inside the box).
TEST(BubbleScene, ReducedSceneFormsAGrowingBubbleAtTheOrifice)
{
  const std::string series = scratch_dir("bubble_scene") + "/bubble.txt";
  auto lmp = make_lammps(MPI_COMM_SELF);
  run_bed(
      lmp.get(),
      {{"res", "2"}, {"settle", "0.02"}, {"tend", "0.1"}, {"thermo", "100"}, {"series", series}});
  const double mass0 = 2200 * 0.55 * 3060 * 0.0114 * 0.0114;
  EXPECT_EQ(equal(lmp.get(), "count(grains)"), 2200.0);
  EXPECT_NEAR(equal(lmp.get(), "mass(grains)"), mass0, 1e-9 * mass0);
  // exactly: the same masses summed in the same order as at the start
  auto fresh = make_lammps(MPI_COMM_SELF);
  run_bed(fresh.get(),
          {{"res", "2"},
           {"settle", "0"},
           {"tend", "0"},
           {"series", scratch_dir("bubble_scene_aux") + "/bubble.txt"}});
  EXPECT_EQ(equal(lmp.get(), "mass(grains)"), equal(fresh.get(), "mass(grains)"));
  expect_finite_and_inside(lmp.get());

  const auto rows = read_series(series);
  ASSERT_GE(rows.size(), 20u);
  const double W = 0.0228, q_excess = 10.0 * 0.015 - 0.08 * W;
  int first = -1;
  for (std::size_t k = 0; k < rows.size(); k++) {
    const double t = rows[k][0], De = rows[k][1];
    const double S = M_PI * De * De / 4.0;
    EXPECT_LE(S, q_excess * t / 0.40 + 1e-12) << "t " << t;
    if (De > 0 && first < 0) first = static_cast<int>(k);
    if (t >= 0.05 - 1e-9) {
      ASSERT_GT(De, 0.0) << "no bubble at the orifice at t = " << t;
      EXPECT_NEAR(rows[k][2], 0.285, kCell) << "t " << t;
      EXPECT_LT(rows[k][3], 0.5 / 3) << "t " << t;
      EXPECT_EQ(rows[k][5], 0.0) << "detached at t = " << t;
    }
  }
  ASSERT_GE(first, 0);
  for (std::size_t k = first + 1; k < rows.size(); k++) {
    const double s0 = M_PI * rows[k - 1][1] * rows[k - 1][1] / 4;
    const double s1 = M_PI * rows[k][1] * rows[k][1] / 4;
    EXPECT_GE(s1, s0 - kCell * kCell - 1e-12) << "D_e falls at t = " << rows[k][0];
  }
  std::printf("[ bubble ] reduced scene: D_e %.4f m at t = %.3f s (first), %.4f m at t = %.3f s\n",
              rows[first][1], rows[first][0], rows.back()[1], rows.back()[0]);
  EXPECT_GT(rows.back()[1], 1.5 * rows[first][1]);

  // compute fvm/bubble against sdph::find_bubble on the same grid (serial: the block is the
  // whole grid), with the distributor plate's two layers left out as bottom 0 does
  auto *gas = dynamic_cast<LAMMPS_NS::FixFVMGas *>(lmp->modify->fix[lmp->modify->find_fix("gas")]);
  ASSERT_NE(gas, nullptr);
  const auto &b = gas->gas_solver()->block;
  sdph::BubbleGrid grid;
  grid.n[0] = b.nglobal[0];
  grid.n[1] = b.nglobal[1] - 2;
  grid.origin[0] = b.origin[0];
  grid.origin[1] = b.origin[1] + 2 * b.h[1];
  grid.spacing[0] = b.h[0];
  grid.spacing[1] = b.h[1];
  std::vector<double> alpha;
  for (int j = 2; j < b.nglobal[1]; j++)
    for (int i = 0; i < b.nglobal[0]; i++)
      alpha.push_back(gas->gas_solver()->alpha[b.idx(i, j, 0)]);
  sdph::BubbleSettings set;
  set.orifice_lo[0] = 0.2736 - 0.5 * kCell * (1 - 1e-9);
  set.orifice_hi[0] = 0.2964 + 0.5 * kCell * (1 - 1e-9);
  set.min_size = 2 * kCell * kCell;
  const auto report = sdph::find_bubble(grid, alpha, set);
  auto *bub = lmp->modify->compute[lmp->modify->find_compute("bub")];
  bub->compute_vector();
  ASSERT_TRUE(report.at_orifice.found);
  EXPECT_DOUBLE_EQ(bub->vector[0], report.bubble().equivalent_diameter);
  EXPECT_DOUBLE_EQ(bub->vector[3], report.bubble().centroid[1]);
  EXPECT_DOUBLE_EQ(bub->vector[10], report.surface);
}

// Hard cases, each 0.01 s settling + 0.02 s of injection on the reduced scene: they run
// without error, finite, mass conserved, particles inside.
TEST(BubbleScene, HardCasesRunWithoutBlowUp)
{
  const std::vector<std::map<std::string, std::string>> cases = {
      {{"vinj", "20"}}, {{"case", "C"}}, {{"alpha0", "0.5775"}}};    // 0.5775 = 1.05 x 0.55
  for (auto vars : cases) {
    vars["res"] = "2";
    vars["settle"] = "0.01";
    vars["tend"] = "0.02";
    vars["series"] = scratch_dir("bubble_scene_hard") + "/bubble.txt";
    auto lmp = make_lammps(MPI_COMM_SELF);
    const std::string message = error_message([&] {
      run_bed(lmp.get(), vars);
    });
    EXPECT_EQ(message, "") << vars.begin()->first << " " << vars.begin()->second;
    if (!message.empty()) continue;
    expect_finite_and_inside(lmp.get());
    EXPECT_EQ(equal(lmp.get(), "count(grains)"), 2200.0);
  }
}

// A time step twice the limit that pair sdph/ktgf reports for the scene stops the run with
// an error naming the limit (dtcheck error).
TEST(BubbleScene, TimeStepTwiceTheLimitStopsWithAnError)
{
  auto probe = make_lammps(MPI_COMM_SELF);
  run_bed(probe.get(),
          {{"res", "2"},
           {"settle", "0"},
           {"tend", "0"},
           {"series", scratch_dir("bubble_scene_aux") + "/bubble.txt"}});
  const double limit = equal(probe.get(), "v_limit");
  ASSERT_GT(limit, 0.0);
  auto lmp = make_lammps(MPI_COMM_SELF);
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.6g", 2 * limit);
  const std::string message = error_message([&] {
    run_bed(lmp.get(),
            {{"res", "2"},
             {"settle", "0.01"},
             {"tend", "0.01"},
             {"dt", dt},
             {"dtcheck", "error"},
             {"series", scratch_dir("bubble_scene_aux") + "/bubble.txt"}});
  });
  EXPECT_NE(message.find("exceeds the time-step limit"), std::string::npos) << message;
}

TEST(BubbleScene, ComputeBadInput)
{
  const std::string scene = R"(
units si
dimension 2
atom_style sdph
boundary f f p
region box block 0 0.1 0 0.2 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.05 0.05 0
set_sdph all mass 0.01 rho 1500 dmean 285e-6
fix gas all fvm/gas cells 10 20 rho/s 3060
fix nve all nve
)";
  auto error_of = [&](const std::string &line) {
    auto lmp = make_lammps(MPI_COMM_SELF);
    return error_message([&] {
      commands(lmp.get(), scene + line);
    });
  };
  auto has = [](const std::string &message, const std::string &part) {
    EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
  };
  has(error_of("compute b all fvm/bubble"), "compute fvm/bubble: expected a fix fvm/gas ID");
  has(error_of("compute b all fvm/bubble gas"), "compute fvm/bubble: keyword orifice is required");
  has(error_of("compute b all fvm/bubble gas orifice 0.05"),
      "compute fvm/bubble: keyword orifice needs 2 value(s)");
  has(error_of("compute b all fvm/bubble gas orifice 0.06 0.04"),
      "compute fvm/bubble: orifice hi must be > lo");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 threshold 1.5"),
      "compute fvm/bubble: threshold must be in (0,1)");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 min/size -1"),
      "compute fvm/bubble: min/size must be >= 0");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 colour red"),
      "compute fvm/bubble: unknown keyword colour");
  has(error_of("compute b all fvm/bubble nogas orifice 0.04 0.06\nrun 0"),
      "compute fvm/bubble: fix ID nogas does not exist");
  has(error_of("compute b all fvm/bubble nve orifice 0.04 0.06\nrun 0"),
      "compute fvm/bubble: fix nve is not a fix fvm/gas");
  has(error_of("compute b all fvm/bubble gas orifice 0.3 0.4\nrun 0"),
      "compute fvm/bubble: orifice lies outside the grid");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 bottom 0.5\n"
               "thermo_style custom step c_b[1]\nrun 0"),
      "compute fvm/bubble: bottom lies above the grid");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 start -0.1"),
      "compute fvm/bubble: start must be >= 0");
  // a value left out: the next keyword is not read as the number
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 start min/size 0.001"),
      "compute fvm/bubble: keyword start needs a number, not min/size");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 0.06 bottom threshold 0.8"),
      "compute fvm/bubble: keyword bottom needs a number, not threshold");
  has(error_of("compute b all fvm/bubble gas orifice 0.04 start 0.06"),
      "compute fvm/bubble: keyword orifice needs 2 numbers in 2-D, not start");
  // a grid periodic along the vertical axis (y in 2-D) has no bottom for an orifice
  auto periodic = make_lammps(MPI_COMM_SELF);
  const std::string periodic_scene =
      std::string(scene).replace(scene.find("boundary f f p"), 14, "boundary f p p");
  has(error_message([&] {
        commands(periodic.get(),
                 periodic_scene + "compute b all fvm/bubble gas orifice 0.04 0.06\nrun 0");
      }),
      "compute fvm/bubble: the grid must not be periodic along the vertical axis");
  // 3-D: the orifice is a rectangle, xlo xhi ylo yhi
  auto three_d = make_lammps(MPI_COMM_SELF);
  has(error_message([&] {
        commands(three_d.get(), R"(
units si
atom_style sdph
boundary p p f
region box block 0 0.1 0 0.1 0 0.2
create_box 1 box
create_atoms 1 single 0.05 0.05 0.05
set_sdph all mass 0.01 rho 1500 dmean 285e-6
fix gas all fvm/gas cells 5 5 10 rho/s 3060
compute b all fvm/bubble gas orifice 0.04 0.06 start 0
)");
      }),
      "compute fvm/bubble: keyword orifice needs 4 numbers in 3-D, not start");
  has(error_message([&] {
        commands(make_lammps(MPI_COMM_SELF).get(),
                 "units si\natom_style sdph\nboundary p p f\nregion box block 0 0.1 0 0.1 0 0.2\n"
                 "create_box 1 box\ncreate_atoms 1 single 0.05 0.05 0.05\n"
                 "fix gas all fvm/gas cells 5 5 10 rho/s 3060\n"
                 "compute b all fvm/bubble gas orifice 0.04 0.06");
      }),
      "compute fvm/bubble: keyword orifice needs 4 value(s)");
  // a valid definition runs and reports no bubble in a box of pure gas below the surface
  EXPECT_EQ(error_of("compute b all fvm/bubble gas orifice 0.04 0.06\n"
                     "thermo_style custom step c_b[1] c_b[8]\nrun 0"),
            "");
}

// 3-D: a packed block (alpha_s = 0.55) with a cubic cavity at the centre of the bottom.  The
// compute finds the cavity as the bubble at the orifice, centred on the orifice axis, with
// (6 V / pi)^(1/3) between the cavity's inner cells and the whole cavity, and its outputs
// equal sdph::find_bubble on the grid of the fix.
TEST(BubbleScene, ThreeDimensionalCavityIsTheBubble)
{
  auto lmp = make_lammps(MPI_COMM_SELF);
  commands(lmp.get(), R"(
units si
atom_style sdph
atom_modify map array
boundary f f f
region box block 0 0.1 0 0.1 0 0.12 units box
create_box 1 box
lattice sc 0.005 origin 0.5 0.5 0.5
region bed block 0 0.1 0 0.1 0 0.07 units box
region cavity block 0.03 0.07 0.03 0.07 0 0.04 units box side out
region solid intersect 2 bed cavity
create_atoms 1 region solid
set_sdph all mass $(0.55*3060*0.005^3) rho $(0.55*3060) dmean 285e-6
pair_style zero 0.01
pair_coeff * *
fix gas all fvm/gas cells 10 10 12 rho/s 3060 bc zlo inlet 0.05 bc zhi outlet 0
fix nve all nve
compute bub all fvm/bubble gas orifice 0.04 0.06 0.04 0.06
thermo_style custom step c_bub[1] c_bub[3] c_bub[4] c_bub[5] c_bub[11]
run 0
)");
  auto *bub = lmp->modify->compute[lmp->modify->find_compute("bub")];
  bub->compute_vector();
  const double De = bub->vector[0];
  const double inner = std::cbrt(6 * (2 * 2 * 3 * 1e-6) / M_PI);
  const double whole = std::cbrt(6 * (4 * 4 * 4 * 1e-6) / M_PI);
  std::printf("[ bubble 3-D ] D_e %.4f m (inner cells %.4f, whole cavity %.4f), surface %.4f m\n",
              De, inner, whole, bub->vector[10]);
  EXPECT_GE(De, inner);
  EXPECT_LE(De, whole + 1e-12);
  EXPECT_NEAR(bub->vector[2], 0.05, 1e-9);
  EXPECT_NEAR(bub->vector[3], 0.05, 1e-9);
  EXPECT_NEAR(bub->vector[10], 0.07, 0.0101);    // the bed surface, within a cell

  auto *gas = dynamic_cast<LAMMPS_NS::FixFVMGas *>(lmp->modify->fix[lmp->modify->find_fix("gas")]);
  const auto &b = gas->gas_solver()->block;
  sdph::BubbleGrid grid;
  grid.dimension = 3;
  grid.vertical = 2;
  std::vector<double> alpha;
  for (int d = 0; d < 3; d++) {
    grid.n[d] = b.nglobal[d];
    grid.origin[d] = b.origin[d];
    grid.spacing[d] = b.h[d];
  }
  for (int k = 0; k < b.n[2]; k++)
    for (int j = 0; j < b.n[1]; j++)
      for (int i = 0; i < b.n[0]; i++) alpha.push_back(gas->gas_solver()->alpha[b.idx(i, j, k)]);
  sdph::BubbleSettings set;
  for (int d = 0; d < 2; d++) {
    set.orifice_lo[d] = 0.04 - 0.005 * (1 - 1e-9);
    set.orifice_hi[d] = 0.06 + 0.005 * (1 - 1e-9);
  }
  const auto report = sdph::find_bubble(grid, alpha, set);
  ASSERT_TRUE(report.at_orifice.found);
  EXPECT_DOUBLE_EQ(De, report.at_orifice.equivalent_diameter);
  EXPECT_DOUBLE_EQ(bub->vector[4], report.at_orifice.centroid[2]);
}

// The detachment latch survives a restart: a cavity at the orifice is seen, then replaced by
// one higher up (detached), the run is written to a restart file, and a new LAMMPS that
// reads it and defines the same compute reports the same detachment time and diameter.  A
// compute starting afresh would not latch (it has never seen the bubble at the orifice).
TEST(BubbleScene, DetachmentLatchSurvivesRestart)
{
  const std::string dir = scratch_dir("bubble_latch");
  const std::string restart = dir + "/latch.restart";
  const std::string gas_and_compute = R"(
pair_style zero 0.01
pair_coeff * *
fix gas all fvm/gas cells 10 20 rho/s 3060 bc ylo inlet 0.05 bc yhi outlet 0
compute bub all fvm/bubble gas orifice 0.04 0.06 start 0
thermo_style custom step c_bub[1] c_bub[8] c_bub[9] c_bub[10]
timestep 1e-4
)";
  double before[3];
  {
    auto lmp = make_lammps(MPI_COMM_SELF);
    commands(lmp.get(),
             R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
region box block 0 0.1 0 0.2 -0.0025 0.0025 units box
create_box 1 box
lattice sq 0.005 origin 0.5 0.5 0
region bed block 0 0.1 0 0.16 INF INF units box
region low block 0.02 0.08 0 0.05 INF INF units box
region lowout block 0.02 0.08 0 0.05 INF INF units box side out
region solid intersect 2 bed lowout
create_atoms 1 region solid
set_sdph all mass $(0.55*3060*0.005^2) rho $(0.55*3060) dmean 285e-6
)" + gas_and_compute +
                 R"(
run 10
region high block 0.02 0.08 0.07 0.12 INF INF units box
delete_atoms region high
create_atoms 1 region low
group fill region low
set_sdph fill mass $(0.55*3060*0.005^2) rho $(0.55*3060) dmean 285e-6
run 10
)");
    auto *bub = lmp->modify->compute[lmp->modify->find_compute("bub")];
    for (int k = 0; k < 3; k++) before[k] = bub->vector[7 + k];
    commands(lmp.get(), "write_restart " + restart);
  }
  std::printf("[ bubble latch ] before the restart: detached %.0f at t = %.6g s, D_e %.4f m\n",
              before[0], before[1], before[2]);
  ASSERT_EQ(before[0], 1.0);
  EXPECT_NEAR(before[1], 10 * 1e-4, 1e-12);
  EXPECT_GT(before[2], 0.0);

  auto lmp = make_lammps(MPI_COMM_SELF);
  commands(lmp.get(), "read_restart " + restart + "\n" + gas_and_compute + "run 0\n");
  auto *bub = lmp->modify->compute[lmp->modify->find_compute("bub")];
  std::printf("[ bubble latch ] after the restart: detached %.0f at t = %.6g s, D_e %.4f m\n",
              bub->vector[7], bub->vector[8], bub->vector[9]);
  EXPECT_EQ(bub->vector[7], 1.0);
  EXPECT_EQ(bub->vector[8], before[1]);
  EXPECT_EQ(bub->vector[9], before[2]);
}

// Regression guard (ctest label regression, not a physics check): the reduced scene (res 2,
// case A, v_inj 10 m/s, 0.02 s of settling) against its values from the run of 17 Dec 2026
// (main 5db4c4f, reviewed with bench/README.md: D_e grows to 0.165 m and the bubble detaches
// later than at res 1, 0.215 s, as on a coarser grid).  compute fvm/bubble counts whole
// cells, so the bubble's area is pinned in cells (0.0228^2 m^2) at five times and at the
// detachment, which the fix print samples every 5 ms.  A run with alpha0 0.5505 (0.1 % more
// solids) and one with gastol 1e-6 (10x tighter SIMPLEC) gave the same series to the last
// digit at every sample, so the tolerance, one cell and one sample, is far above what
// round-off or solver convergence changes; a change beyond it is a change of the model.
// The full T1-5 gas stress (issue 16: transpose and -(2/3) div v terms, on by default) left
// this series unchanged: D_e 0.0727671, 0.102908, 0.131183, 0.145534, 0.158592 m at 0.05 ..
// 0.25 s and the detachment at 0.26 s with D_e 0.164733 m, the same digits as with the
// Laplacian part only (main ddf3d9d); the thermo columns differ only in the SIMPLEC
// residuals (1.29954e-08 -> 1.29972e-08 at 0.05 s).  The viscous stress of the gas, mu U / h^2
// ~ 0.3 N/m^3, is some 1e-5 of the drag and pressure forces of the bed, so the pins stay.
TEST(BubbleSceneRegression, Res2DiameterAndDetachmentAsReviewed)
{
  const std::string series = scratch_dir("bubble_regression") + "/bubble.txt";
  auto lmp = make_lammps(MPI_COMM_SELF);
  // up to one sample after the reviewed detachment (0.26 s): 5700 steps
  run_bed(
      lmp.get(),
      {{"res", "2"}, {"settle", "0.02"}, {"tend", "0.265"}, {"thermo", "100"}, {"series", series}});
  const auto rows = read_series(series);
  ASSERT_EQ(rows.size(), 54u) << "samples every 5 ms from 0 to 0.265 s";
  const double cell_area = kCell * kCell;
  auto cells = [&](double diameter) {
    return M_PI * diameter * diameter / 4.0 / cell_area;
  };
  // t (s) and the bubble's area (cells) of the reviewed run: D_e 0.0728, 0.1029, 0.1312,
  // 0.1455, 0.1586 m
  const std::vector<std::pair<double, double>> reviewed = {
      {0.05, 8}, {0.10, 16}, {0.15, 26}, {0.20, 32}, {0.25, 38}};
  int checked = 0;
  for (const auto &row : rows)
    for (const auto &[t, area] : reviewed)
      if (std::fabs(row[0] - t) < 1e-6) {
        EXPECT_NEAR(cells(row[1]), area, 1.01) << "D_e " << row[1] << " m at t = " << t;
        checked++;
      }
  EXPECT_EQ(checked, 5);
  // detachment (columns: detached, tdetach, De_detach): 0.26 s, D_e 0.1647 m (41 cells)
  const auto &last = rows.back();
  std::printf("[ bubble regression ] res 2: D_e %.4f %.4f %.4f %.4f %.4f m at 0.05 .. 0.25 s; "
              "detached %g at t = %.3f s with D_e %.4f m (%.2f cells)\n",
              rows[10][1], rows[20][1], rows[30][1], rows[40][1], rows[50][1], last[5], last[6],
              last[7], cells(last[7]));
  ASSERT_EQ(last[5], 1.0) << "no detachment by t = 0.265 s (reviewed: 0.26 s)";
  EXPECT_NEAR(last[6], 0.26, 0.005 + 1e-9);
  EXPECT_NEAR(cells(last[7]), 41, 1.01);
}
