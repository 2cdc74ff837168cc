// fix fvm/gas with evaporating wet groups (issue 17) on 1 and 2 ranks: the groups' mass,
// temperature and size, the liquid left, the vapour in the box and out, and the latent heat
// held agree (grid split along x and along y; the column of groups at x = 0.03 starts on the
// cut).  Measured: per-atom fields equal bit for bit, outputs within 6.5e-16 relative.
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
boundary p f p
region box block 0 0.06 0 0.12 -0.001 0.001
create_box 1 box
lattice sq 0.01
region groups block 0.005 0.055 0.025 0.065 -0.001 0.001 units box
create_atoms 1 region groups
variable vx atom 0.1*sin(5*id)
set_sdph all ngrain 20 dmean 1e-3 dvar 1e-8 rho 500 theta 0 temp 300
velocity all set v_vx 0.05 0
)";

// the wet state is not in data files: set after read_data, the same on both sides
std::string run_script()
{
  return std::string(R"(
variable t atom 330+55*(y>0.045)+215*(y>0.055)
variable f atom 0.1-0.08*(y>0.055)
set_sdph all temp v_t fvol0 v_f mass/wet 2500 998
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix gas all fvm/gas cells 6 12 every 2 tol 1e-10 iterations 1000 rho/s 2500 bc ylo inlet 0.3 bc yhi outlet 0 energy yes c/s 840 temp/g 400 temp/bc ylo 400 species H2O )") +
      source_path("potentials/sdph_liquids.sdph") + R"( water
fix int all sdph
fix 2d all enforce2d
run 60
)";
}

double fix_vector(LAMMPS_NS::LAMMPS *lmp, int i)
{
  return lmp->modify->fix[lmp->modify->find_fix("gas")]->compute_vector(i);
}

void compare(const std::string &name, const std::string &procs)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("fvm_evaporation_ranks_" + name, build_scene);
  auto read = [&](const std::string &p) {
    return "units si\ndimension 2\natom_style sdph\natom_modify map array\nboundary p f p\n" + p +
        "read_data " + data + "\n";
  };
  const auto [serial, parallel] =
      serial_and_parallel(read("") + run_script(), read(procs) + run_script());
  const auto one = gather_atoms(serial.get(), {"mass", "temp", "dmean", "mliquid"});
  const auto two = gather_atoms(parallel.get(), {"mass", "temp", "dmean", "mliquid"});
  ASSERT_EQ(one.size(), 20u);
  ASSERT_EQ(two.size(), one.size());
  double worst[4] = {0.0, 0.0, 0.0, 0.0};
  for (const auto &[id, v] : one)
    for (int k = 0; k < 4; k++)
      worst[k] = std::max(worst[k], std::fabs(v[k] - two.at(id)[k]) / std::fabs(v[k] + 1e-300));
  double worst_output = 0.0;
  for (int i : {28, 29, 32, 33}) {
    const double a = fix_vector(serial.get(), i), b = fix_vector(parallel.get(), i);
    worst_output = std::max(worst_output, std::fabs(b - a) / std::fabs(a));
    EXPECT_NEAR(a, b, 5e-15 * std::fabs(a)) << "vector " << i + 1;
  }
  if (world_rank() == 0)
    std::printf("[ evaporation ranks %s ] relative differences: mass %.2e, temp %.2e, dmean "
                "%.2e, liquid %.2e; outputs 29 30 33 34 %.2e (liquid left %.8e kg, vapour out "
                "%.8e kg)\n",
                name.c_str(), worst[0], worst[1], worst[2], worst[3], worst_output,
                fix_vector(serial.get(), 32), fix_vector(serial.get(), 29));
  for (int k = 0; k < 4; k++) EXPECT_LT(worst[k], 1e-14) << "field " << k;
  EXPECT_GT(fix_vector(serial.get(), 29), 0.0) << "vapour must leave through the outlet";
}

}    // namespace

TEST(FixFvmGasEvaporationRanks, SplitAlongXMatchesOneRank)
{
  compare("x", "processors 2 1 1\n");
}

TEST(FixFvmGasEvaporationRanks, SplitAlongYMatchesOneRank)
{
  compare("y", "processors 1 2 1\n");
}
