// fix fvm/gas species on 1 and 2 ranks (grid split along x and along y, ideal gas with the
// mixture molar mass): the vapour in the box, through the inlet and the outlet, the gas mass
// and the particle temperatures agree to round-off, and the vapour balance holds on 2 ranks.
#include "lammps_fixture.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sdph_test;

namespace {

const char *build_scene = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
region box block 0 0.12 0 0.24 -0.001 0.001
create_box 1 box
lattice sq 0.01
region bed block 0.01 0.11 0.01 0.1 -0.001 0.001 units box
create_atoms 1 region bed
variable vx atom 0.05*sin(5*id)
variable t atom 290+5*cos(3*id)
set_sdph all dmean 1e-3 dvar 0 rho 1500 mass 0.08 theta 1e-4 temp v_t
velocity all set v_vx 0.0 0
)";

std::string run_script()
{
  return std::string(R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix g all gravity 9.81 vector 0 -1 0
fix gas all fvm/gas cells 12 24 rho/s 3060 tol 1e-10 iterations 1000 gravity 0 -9.81 0 bc ylo inlet 0.3 bc yhi outlet 0 patch ylo 0.05 0.07 2.0 energy yes c/s 800 temp/g 290 temp/bc ylo 300 temp/patch 1 400 every 2 rho/g ideal 101325 0.0289647 species H2O )") +
      source_path("potentials/sdph_liquids.sdph") +
      R"( water species/init 0.002 species/inlet ylo 0.01 species/inlet ylo patch 1 0.05
fix nve all sdph
fix 2d all enforce2d
run 40
)";
}

double fix_vector(LAMMPS_NS::LAMMPS *lmp, int i)
{
  return lmp->modify->fix[lmp->modify->find_fix("gas")]->compute_vector(i);
}

// The differences are round-off (the sums of the CG and of the totals change order with the
// split): tolerances 5-10 times the largest measured over the three comparisons (particle T
// 5.7e-14 K; gas and vapour totals 3.8e-15 relative with fixed cuts, 2.1e-13 with the moving
// cut).
void compare(const std::string &name, const std::string &procs,
             const std::string &parallel_script = run_script())
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("fvm_species_ranks_" + name, build_scene);
  auto read = [&](const std::string &p) {
    return "units si\ndimension 2\natom_style sdph\natom_modify map array\nboundary f f p\n" + p +
        "read_data " + data + "\n";
  };
  const auto [serial, parallel] =
      serial_and_parallel(read("") + run_script(), read(procs) + parallel_script);
  const auto one = gather_atoms(serial.get(), {"temp"});
  const auto two = gather_atoms(parallel.get(), {"temp"});
  ASSERT_EQ(one.size(), 110u);
  ASSERT_EQ(two.size(), one.size());
  double worst_t = 0.0;
  for (const auto &[id, v] : one) worst_t = std::max(worst_t, std::fabs(v[0] - two.at(id)[0]));
  double worst = 0.0;
  int checked = 0;
  for (int i : {1, 2, 7, 28, 29, 30}) {    // gas in, out, inventory; vapour box, out, in
    const double a = fix_vector(serial.get(), i), b = fix_vector(parallel.get(), i);
    EXPECT_GT(std::fabs(a), 0.0) << "vector " << i;
    worst = std::max(worst, std::fabs(b - a) / std::fabs(a));
    EXPECT_NEAR(a, b, 1e-12 * std::fabs(a)) << "vector " << i;
    checked++;
  }
  EXPECT_EQ(checked, 6);
  const double box = fix_vector(parallel.get(), 28), in = fix_vector(parallel.get(), 30),
               out = fix_vector(parallel.get(), 29);
  if (world_rank() == 0)
    std::printf("[ species ranks %s ] particle T max diff %.3e K, largest relative difference "
                "of gas and vapour totals %.2e; 2 ranks: vapour in box %.10e kg, in %.10e, out "
                "%.10e\n",
                name.c_str(), worst_t, worst, box, in, out);
  EXPECT_LT(worst_t, 5e-13);
}

}    // namespace

TEST(FixFvmGasSpeciesRanks, SplitAlongXMatchesOneRank)
{
  compare("x", "processors 2 1 1\n");
}

TEST(FixFvmGasSpeciesRanks, SplitAlongYMatchesOneRank)
{
  compare("y", "processors 1 2 1\n");
}

// The vapour field moves with the cut (balance before the run, fix balance during it), and
// the run still matches one rank.
TEST(FixFvmGasSpeciesRanks, MovingCutMatchesOneRank)
{
  std::string s = run_script();
  s.replace(s.find("run 40"), 6,
            "balance 1.0 x 0.3\nvariable w atom 1+3*(step>15)*(x>0.06)\n"
            "fix bal all balance 10 1.0 shift x 10 1.0 weight var w\nrun 40");
  compare("balance", "processors 2 1 1\n", s);
}

// On 2 ranks the vapour in the box changes by exactly (in - out) (round-off of the sums:
// measured 7e-21 kg of 7e-5 kg).
TEST(FixFvmGasSpeciesRanks, VapourBalanceOnTwoRanks)
{
  auto lmp = make_lammps(MPI_COMM_WORLD);
  commands(lmp.get(), std::string("processors 1 2 1\n") + build_scene);
  std::string script = run_script();
  commands(lmp.get(), script.replace(script.find("run 40"), 6, "run 0"));
  const double box0 = fix_vector(lmp.get(), 28);
  commands(lmp.get(), "run 41");
  const double box = fix_vector(lmp.get(), 28), in = fix_vector(lmp.get(), 30),
               out = fix_vector(lmp.get(), 29);
  if (world_rank() == 0)
    std::printf("[ species ranks balance ] vapour %.10e -> %.10e kg, in - out %.10e, mismatch "
                "%.2e kg\n",
                box0, box, in - out, box - box0 - (in - out));
  EXPECT_NEAR(box - box0, in - out, 1e-12 * box);
  EXPECT_GT(in, 0.0);
  EXPECT_GT(out, 0.0);
}
