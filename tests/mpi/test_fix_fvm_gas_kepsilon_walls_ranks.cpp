// fix fvm/gas turbulence kepsilon with the wall functions active, on 1 and 2 ranks: a short
// 2-D duct (inlet at the floor, outlet at the top, no-slip side walls at x = 0 and 0.12 m)
// with a bed of SDPH groups, the gas flowing up along both walls with the first cell centre
// in the log layer.  The split cuts the flow next to the walls (along the height: the cut
// crosses the wall cells of both walls) or along the wall-normal axis with rank 0 owning
// only the 3 columns at the left wall (the ghost width: the wall cells' viscosity, eps and
// production reach the other rank through the halo).  Each tolerance is 5-10 times the
// measured difference (in the comments).
#include "lammps_fixture.h"

#include "fix.h"
#include "fix_fvm_gas.h"
#include "lammps.h"
#include "modify.h"
#include "sdph_fvm_solver.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sdph_test;

namespace {

const char *wall_scene = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
region box block 0 0.12 0 0.24 -0.001 0.001
create_box 1 box
lattice sq 0.01
region bed block 0.01 0.11 0.01 0.06 -0.001 0.001 units box
create_atoms 1 region bed
variable vx atom 0.05*sin(5*id)
set_sdph all dmean 285e-6 dvar 1e-10 rho 1500 mass 0.08 theta 1e-4
velocity all set v_vx 0.0 0
)";

// 40 steps in two runs, `before` each run's commands of the parallel side (balance)
std::string wall_run(const std::string &before)
{
  return R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix g all gravity 9.81 vector 0 -1 0
fix gas all fvm/gas cells 12 24 rho/s 3060 tol 1e-10 iterations 1000 gravity 0 -9.81 0 bc xlo wall bc xhi wall bc ylo inlet 2.0 bc yhi outlet 0 patch ylo 0.05 0.07 4.0 dp 0.02 0.09 turbulence kepsilon turbulence/inlet 0.1 0.02
fix nve all nve
fix 2d all enforce2d
)" + before +
      "run 10\nrun 30\n";
}

double fix_vector(LAMMPS_NS::LAMMPS *lmp, int i)
{
  return lmp->modify->fix[lmp->modify->find_fix("gas")]->compute_vector(i);
}

const LAMMPS_NS::FixFVMGas *gas_fix(LAMMPS_NS::LAMMPS *lmp)
{
  return dynamic_cast<LAMMPS_NS::FixFVMGas *>(lmp->modify->fix[lmp->modify->find_fix("gas")]);
}

// Owned cells (all ranks) whose wall viscosity of the x walls is in the log-law branch: the
// wall shear tau_w = mu_w U / y with mu_w / mu_g = y+ / u+ > 1 for y+ > 11.2
int log_layer_wall_cells(LAMMPS_NS::LAMMPS *lmp, MPI_Comm comm)
{
  const sdph::fvm::GasSolver *s = gas_fix(lmp)->gas_solver();
  const sdph::fvm::Block &b = s->block;
  int local = 0, total = 0;
  for (int j = 0; j < b.n[1]; j++)
    for (int i = 0; i < b.n[0]; i++)
      if (s->wall_viscosity[0][b.idx(i, j, 0)] > 1.5 * s->gas.mu) local++;
  MPI_Allreduce(&local, &total, 1, MPI_INT, MPI_SUM, comm);
  return total;
}

void compare_walls(const std::string &name, const std::string &procs, const std::string &before,
                   double tol_v, double tol_f)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("fvm_kepsilon_walls_" + name, wall_scene);
  auto read = [&](const std::string &p) {
    return "units si\ndimension 2\natom_style sdph\natom_modify map array\nboundary f f p\n" + p +
        "read_data " + data + "\n";
  };
  const auto [serial, parallel] =
      serial_and_parallel(read("") + wall_run(""), read(procs) + wall_run(before));

  // the wall functions act: both walls' cells over the whole height are in the log layer
  const int serial_cells = log_layer_wall_cells(serial.get(), MPI_COMM_SELF);
  const int parallel_cells = log_layer_wall_cells(parallel.get(), MPI_COMM_WORLD);
  EXPECT_EQ(serial_cells, 2 * 24);
  EXPECT_EQ(parallel_cells, serial_cells);

  const std::vector<std::string> f = {"x", "y", "vx", "vy"};
  const auto one = gather_atoms(serial.get(), f);
  const auto two = gather_atoms(parallel.get(), f);
  ASSERT_EQ(one.size(), 66u);
  ASSERT_EQ(two.size(), one.size());
  const AtomDifferences diff = planar_atom_differences(one, two);
  const double worst = diff.velocity, worst_x = diff.position;
  double worst_vector = 0.0;
  EXPECT_GT(diff.max_speed, 0.1);
  EXPECT_LT(worst, tol_v) << "largest velocity difference relative to the largest velocity";
  EXPECT_LT(worst_x, tol_v * 0.24) << "largest position difference (m, the box height 0.24 m)";
  // dp, gas momentum x and y, the kinetic energies, TKE, max mu_t/mu_g (collective)
  int compared = 0;
  for (int i : {0, 1, 2, 7, 9, 10, 26, 27}) {
    const double a = fix_vector(serial.get(), i), b = fix_vector(parallel.get(), i);
    worst_vector = std::max(worst_vector, std::fabs(b - a) / std::max(std::fabs(a), 1e-9));
    EXPECT_NEAR(b, a, tol_f * std::max(std::fabs(a), 1e-9)) << "fix vector " << i;
    compared++;
  }
  EXPECT_EQ(compared, 8);
  const double tke = fix_vector(serial.get(), 26), mu_ratio = fix_vector(serial.get(), 27);
  EXPECT_GT(tke, 0.0);
  EXPECT_GT(mu_ratio, 1.0);
  if (world_rank() == 0)
    std::printf("[ kepsilon walls %s ] log-layer wall cells %d and %d, max velocity difference / "
                "max velocity %.3e, position %.3e m, fix outputs (relative) %.3e, TKE %.6e J, "
                "max mu_t/mu_g %.3f\n",
                name.c_str(), serial_cells, parallel_cells, worst, worst_x, worst_vector, tke,
                mu_ratio);
}

}    // namespace

// The cut at mid-height crosses the flow and both walls' cells.
TEST(FixFvmGasKEpsilonWallsRanks, SplitAcrossTheFlowNextToTheWallsMatchesOneRank)
{
  // measured: velocities 3.1e-16, positions 0, fix outputs 1.2e-12
  compare_walls("y", "processors 1 2 1\n", "", 3e-15, 1e-11);
}

// The cut along the wall-normal axis 3 columns from the left wall (rank 0 owns the wall cell
// and the next two: the ghost width), moved there by `balance` before the first run.  This
// found that a fresh grid's first wall viscosity saw no inlet velocity in the cells at the
// inlet corners, a grid moved (or restarted) before any step did: 8.7e-8 in the velocities
// and 6.9e-9 in the outputs until FixFVMGas::create_turbulence filled the solver's ghosts.
TEST(FixFvmGasKEpsilonWallsRanks, SplitAlongTheWallNormalMatchesOneRank)
{
  // measured: velocities 4.9e-13, positions 9.7e-17 m, fix outputs 7.6e-12 (the move: a laminar
  // run moved the same way differs by 3.0e-12, tolerance-level)
  compare_walls("x", "processors 2 1 1\n", "balance 1.0 x 0.25\n", 5e-12, 5e-11);
}
