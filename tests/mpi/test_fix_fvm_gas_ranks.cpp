// fix fvm/gas on 1 and 2 ranks: the grid is split like the atoms and the results agree
// (residuals 1e-10).  The measured differences are round-off; each tolerance is 5-10 times
// its measured value, at least 1e-14.
#include "lammps_fixture.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "fix_fvm_gas.h"
#include "lammps.h"
#include "modify.h"
#include "sdph_fvm_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace sdph_test;

namespace {

const char *build_scene = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.12 0 0.24 -0.001 0.001
create_box 1 box
lattice sq 0.01
region bed block 0.01 0.11 0.01 0.1 -0.001 0.001 units box
create_atoms 1 region bed
variable vx atom 0.05*sin(5*id)
set_sdph all dmean 285e-6 dvar 1e-10 rho 1500 mass 0.08 theta 1e-4
velocity all set v_vx 0.0 0
)";

// 40 steps, in two runs; `before` and `between` are commands before each (the parallel side of
// a comparison with load balancing)
std::string run_script(const std::string &before = "", const std::string &between = "",
                       const std::string &gas_extra = "")
{
  return R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix g all gravity 9.81 vector 0 -1 0
variable vin equal 0.3+(step>10)*2.0
fix gas all fvm/gas cells 12 24 rho/s 3060 tol 1e-10 iterations 1000 gravity 0 -9.81 0 bc ylo inlet 0.3 bc yhi outlet 0 patch ylo 0.05 0.07 v_vin dp 0.02 0.09 )" +
      gas_extra + R"(
fix nve all nve
fix 2d all enforce2d
)" + before +
      "run 10\n" + between + "run 30\n";
}

double fix_vector(LAMMPS_NS::LAMMPS *lmp, int i)
{
  return lmp->modify->fix[lmp->modify->find_fix("gas")]->compute_vector(i);
}

// `tol_v`: bound on the velocity differences relative to the largest velocity (and on the
// position differences relative to the box height), `tol_f` on the fix outputs' (relative)
void compare(const std::string &name, const std::string &procs, double tol_v, double tol_f,
             const std::string &before = "", const std::string &between = "",
             const std::string &gas_extra = "")
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("fvm_ranks_" + name, build_scene);
  auto read = [&](const std::string &p) {
    return "units si\ndimension 2\natom_style sdph\natom_modify map array\nboundary p f p\n" + p +
        "read_data " + data + "\n";
  };
  const auto [serial, parallel] =
      serial_and_parallel(read("") + run_script("", "", gas_extra),
                          read(procs) + run_script(before, between, gas_extra));

  const std::vector<std::string> f = {"x", "y", "vx", "vy", "theta"};
  const auto one = gather_atoms(serial.get(), f);
  const auto two = gather_atoms(parallel.get(), f);
  ASSERT_EQ(one.size(), 110u);
  ASSERT_EQ(two.size(), one.size());
  const AtomDifferences diff = planar_atom_differences(one, two);
  const double worst = diff.velocity, worst_x = diff.position;
  double worst_vector = 0.0;
  EXPECT_LT(worst, tol_v) << "largest velocity difference relative to the largest velocity";
  EXPECT_LT(worst_x, tol_v * 0.24) << "largest position difference (m, the box height 0.24 m)";
  // compute_vector is collective: every rank asks
  std::vector<int> elements = {0, 1, 2, 7, 9, 10};
  if (gas_extra.find("turbulence") != std::string::npos)
    elements.insert(elements.end(), {26, 27});    // TKE, max mu_t/mu_g
  for (int i : elements) {
    const double a = fix_vector(serial.get(), i), b = fix_vector(parallel.get(), i);
    worst_vector = std::max(worst_vector, std::fabs(b - a) / std::max(std::fabs(a), 1e-9));
    EXPECT_NEAR(b, a, tol_f * std::max(std::fabs(a), 1e-9)) << "fix vector " << i;
  }
  const double dp1 = fix_vector(serial.get(), 0), dp2 = fix_vector(parallel.get(), 0);
  if (world_rank() == 0)
    std::printf("[ ranks %s ] max velocity difference / max velocity %.3e, position %.3e m, fix "
                "outputs (relative) %.3e, dp %.6f vs %.6f Pa\n",
                name.c_str(), worst, worst_x, worst_vector, dp1, dp2);
  EXPECT_GT(std::fabs(dp1), 1.0);
  if (!between.empty()) {
    // rank 0 stores the columns of the last cut: 8 of 12 (the weights of the test below)
    auto *gas = dynamic_cast<LAMMPS_NS::FixFVMGas *>(
        parallel->modify->fix[parallel->modify->find_fix("gas")]);
    ASSERT_NE(gas, nullptr);
    const int n0 = gas->gas_solver()->block.n[0];
    int columns = 0;
    MPI_Allreduce(&n0, &columns, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(columns, 12);
    if (world_rank() == 0) { EXPECT_EQ(n0, 8); }
  }
}

}    // namespace

TEST(FixFvmGasRanks, SplitAlongTheHeightMatchesOneRank)
{
  // measured: velocities 3.0e-16, positions 0, fix outputs 3.6e-14 (the x momentum, -3.3e-6
  // kg m/s, a sum that nearly cancels: 1.2e-19 absolute; 3.3e-15 before the full T1-5 stress)
  compare("y", "processors 1 2 1\n", 1e-14, 3e-13);
}

TEST(FixFvmGasRanks, SplitAcrossTheJetMatchesOneRank)
{
  // measured: velocities 1.3e-15, positions 3.5e-18 m, fix outputs 1.7e-13
  compare("x", "processors 2 1 1\n", 1e-14, 1e-12);
}

// The grid follows the subdomains.  `balance` puts the cut at 0.3 of the width before the
// first run (4 columns on rank 0).  In the second, fix balance moves it: at its setup back to
// the middle (6 columns; the atoms are spread evenly in x), after step 25 to about 0.66 of
// the width (8 columns), when the atoms right of x = 0.06 m weigh 4 times more.  Each time the
// gas state moves to the new split, and the run still matches one unsplit rank.
TEST(FixFvmGasRanks, GridFollowsBalanceAndFixBalance)
{
  // measured: velocities 2.3e-13, positions 8.3e-17 m, fix outputs 8.4e-11
  compare("balance", "processors 2 1 1\n", 2e-12, 5e-10, "balance 1.0 x 0.3\n",
          "variable w atom 1+3*(step>25)*(x>0.06)\n"
          "fix bal all balance 10 1.0 shift x 10 1.0 weight var w\n");
}

// turbulence kepsilon: k and eps (Jacobi solves, rank-independent arithmetic) split across
// the jet, and moved with the grid by balance and fix balance.
TEST(FixFvmGasRanks, KEpsilonSplitAndBalancedMatchesOneRank)
{
  // measured: velocities 2.7e-13, positions 6.9e-17 m, fix outputs 2.1e-10 (with the turbulent
  // kinetic energy and max mu_t/mu_g)
  compare("kepsilon", "processors 2 1 1\n", 2e-12, 1e-9, "balance 1.0 x 0.3\n",
          "variable w atom 1+3*(step>25)*(x>0.06)\n"
          "fix bal all balance 10 1.0 shift x 10 1.0 weight var w\n",
          "turbulence kepsilon turbulence/inlet 0.1 0.02");
}

// every 4: between gas steps each atom's force comes from the coupling state it stores (the
// gas velocity, grad P, K and beta of the last gas step), which moves with the atom when it
// changes rank (fix balance moves the cut between gas steps: steps 10 and 30 are not gas
// steps) and is kept across the split run (the second run starts at step 10, mid-interval).
TEST(FixFvmGasRanks, EveryFourStoredCouplingSplitAndBalancedMatchesOneRank)
{
  // measured: velocities 7.6e-14, positions 4.2e-17 m, fix outputs 6.1e-11
  compare("every4", "processors 2 1 1\n", 2e-12, 1e-9, "balance 1.0 x 0.3\n",
          "variable w atom 1+3*(step>25)*(x>0.06)\n"
          "fix bal all balance 10 1.0 shift x 10 1.0 weight var w\n",
          "every 4");
}

// A cut that would leave a rank fewer cells than the ghost width stops the run with an error
// that names the balancing, instead of a grid that cannot exchange its halos.
TEST(FixFvmGasRanks, BalanceToTooFewCellsGivesANamedError)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("fvm_ranks_thin", build_scene);
  auto lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp.get(),
           "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
           "boundary p f p\nprocessors 2 1 1\nread_data " +
               data + "\n");
  std::string script = run_script();
  script.erase(script.find("run 10"));
  commands(lmp.get(), script + "balance 1.0 x 0.1\n");
  const std::string message = error_message([&] {
    commands(lmp.get(), "run 1");
  });
  EXPECT_NE(message.find("fix fvm/gas: after balance / fix balance rank 0 along x would own 1 "
                         "cells of the grid, fewer than the 3 it needs"),
            std::string::npos)
      << message;
}

// 3-D: the grid split along z (the inlet/outlet axis) with a square orifice patch.
TEST(FixFvmGasRanks, ThreeDimensionalSplitAlongZMatchesOneRank)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("fvm_ranks_3d", R"(
units si
atom_style sdph
atom_modify map array
boundary p p f
region box block 0 0.06 0 0.06 0 0.12
create_box 1 box
lattice sc 0.01
region bed block 0.005 0.055 0.005 0.055 0.005 0.05 units box
create_atoms 1 region bed
variable vx atom 0.05*sin(5*id)
set_sdph all dmean 285e-6 dvar 1e-10 rho 1500 mass 0.0008 theta 1e-4
velocity all set v_vx 0.0 0
)");
  const std::string run = R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix g all gravity 9.81 vector 0 0 -1
variable vin equal 0.3+(step>10)*2.0
fix gas all fvm/gas cells 6 6 12 rho/s 3060 tol 1e-10 iterations 1000 gravity 0 0 -9.81 bc zlo inlet 0.3 bc zhi outlet 0 patch zlo 0.02 0.04 0.02 0.04 v_vin dp 0.01 0.05
fix nve all nve
run 30
)";
  auto read = [&](const std::string &p) {
    return "units si\natom_style sdph\natom_modify map array\nboundary p p f\n" + p + "read_data " +
        data + "\n";
  };
  const auto [serial, parallel] =
      serial_and_parallel(read("") + run, read("processors 1 1 2\n") + run);
  const std::vector<std::string> f = {"vx", "vy", "vz"};
  const auto one = gather_atoms(serial.get(), f);
  const auto two = gather_atoms(parallel.get(), f);
  ASSERT_EQ(one.size(), 125u);
  ASSERT_EQ(two.size(), one.size());
  double vmax = 0.0, worst = 0.0;
  for (const auto &[id, v] : one)
    vmax = std::max(vmax, std::fabs(v[0]) + std::fabs(v[1]) + std::fabs(v[2]));
  for (const auto &[id, v] : one)
    for (int k = 0; k < 3; k++) worst = std::max(worst, std::fabs(two.at(id)[k] - v[k]) / vmax);
  const double dp1 = fix_vector(serial.get(), 0), dp2 = fix_vector(parallel.get(), 0);
  if (world_rank() == 0)
    std::printf("[ ranks 3-D z ] max velocity difference / max velocity %.3e, dp %.6f vs %.6f Pa "
                "(relative %.3e)\n",
                worst, dp1, dp2, std::fabs(dp2 - dp1) / std::fabs(dp1));
  // measured: velocities 1.8e-16, dp 2.6e-16
  EXPECT_LT(worst, 1e-14);
  EXPECT_NEAR(dp2, dp1, 1e-14 * std::fabs(dp1));
  EXPECT_GT(std::fabs(dp1), 1.0);
}

// Between reneighbourings an atom may be up to half the skin beyond its rank's subdomain.  Here
// the cut (balance) lies 0.1 mm below the centre of a cell, and an atom of rank 0 moves across
// it into the upper half of that cell, 0.6 mm beyond its subdomain (skin 2 mm): its coupling
// stencil and the face window of the pressure gradient reach one face further than a halo of
// 3 cells holds beyond the cells whose centres lie in the subdomain.  The grid's split is
// shifted by half the skin, so the run goes on.  (Seen as the intermittent "lies outside the
// grid cells its rank stores" of examples/bubble-orifice on 2 ranks with fix balance.  Without
// the shift rank 0 stops with that error on step 11 while rank 1 waits: the test times out.)
TEST(FixFvmGasRanks, AnAtomJustBeyondItsSubdomainStaysCoupled)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  auto lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
processors 2 1 1
region box block 0 0.12 0 0.24 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.0645 0.05 0 units box
create_atoms 1 single 0.03 0.05 0 units box
create_atoms 1 single 0.09 0.05 0 units box
set_sdph all dmean 285e-6 dvar 1e-10 rho 1500 mass 0.08 theta 1e-4
velocity all set 0.5 0 0
balance 1.0 x 0.5408
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
neigh_modify every 1 delay 0 check yes
timestep 1e-4
fix gas all fvm/gas cells 12 24 rho/s 3060 tol 1e-10 iterations 1000 bc ylo inlet 0.3 bc yhi outlet 0
fix nve all nve
fix 2d all enforce2d
run 16
)");
  // atom 1 is still rank 0's, past the cut at 0.0649 m and past the cell centre at 0.065 m
  const int i = lmp->atom->map(1);
  int beyond = 0;
  if (i >= 0 && i < lmp->atom->nlocal && lmp->comm->me == 0)
    beyond = lmp->atom->x[i][0] > 0.065 && lmp->atom->x[i][0] > lmp->domain->subhi[0];
  int beyond_all = 0;
  MPI_Allreduce(&beyond, &beyond_all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(beyond_all, 1) << "atom 1 must be rank 0's and in the upper half of rank 1's cell";
  const std::string message = error_message([&] {
    commands(lmp.get(), "run 30");
  });
  EXPECT_EQ(message, "");
}
