// fix wall/penalty on 2 ranks: spheres thrown at the six faces of a box and at a spherical
// obstacle (region side out) migrate between ranks; 1 rank and 2 ranks agree (per-atom
// wall forces bit for bit, the summed wall forces and dissipated energy to round-off).
#include "lammps_fixture.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace sdph_test;

namespace {

const char *build_script = R"(
units si
atom_style sphere
atom_modify map array
boundary f f f
region box block 0 0.2 0 0.1 0 0.1 units box
create_box 1 box
lattice sc 0.02
region fill block 0.015 0.185 0.015 0.085 0.015 0.085 units box
create_atoms 1 region fill
region hole sphere 0.1 0.05 0.05 0.03 units box
delete_atoms region hole
set type 1 diameter 0.0057 density 3060
variable vx atom 3*sin(1.3*id)
variable vy atom cos(2*id)
variable vz atom 0.7*sin(3*id)
velocity all set v_vx v_vy v_vz units box
)";

// normal: "" (the default damper) or " normal repulsive" (K = g (H + 2h) found from the
// atoms on both ranks) for the box faces, with `faces` appended there (" stiffness local":
// K per atom from its depth below the top, found over both ranks every step); the ball's
// wall then has a given stiffness.
std::string run_script(const std::string &normal, const std::string &faces = "")
{
  const std::string ball = normal.empty() ? "" : normal + " stiffness 2";
  return "region ball sphere 0.1 0.05 0.05 0.02 side out units box\n"
         "neighbor 0.002 bin\nneigh_modify every 1 delay 0 check yes\n"
         "fix n all nve\nfix g all gravity 9.81 vector 0 0 -1\n"
         "fix w all wall/penalty xlo EDGE xhi EDGE ylo EDGE yhi EDGE zlo EDGE zhi EDGE h 0.00855" +
      normal + faces + "\nfix b all wall/penalty region ball h 0.00855 eps 500 eps/t 100" + ball +
      "\ntimestep 1e-5\nrun 6000\n";
}

void one_and_two_ranks_agree(const std::string &script)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("wall_ranks", build_script, "spheres.data");
  const std::string read =
      "units si\natom_style sphere\natom_modify map array\nboundary f f f\nread_data " + data;
  const auto [serial, parallel] = serial_and_parallel(read, read);
  const auto start = gather_atoms(parallel.get(), {"x"});
  commands(serial.get(), script);
  commands(parallel.get(), script);

  const std::vector<std::string> fields = {"x", "y", "z", "vx", "vy", "vz"};
  const auto one = gather_atoms(serial.get(), fields);
  const auto two = gather_atoms(parallel.get(), fields);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_GT(one.size(), 100u);
  int crossed_middle = 0;
  for (const auto &[id, values] : one) {
    if ((start.at(id)[0] - 0.1) * (values[0] - 0.1) < 0) crossed_middle++;
    for (size_t k = 0; k < values.size(); k++)
      EXPECT_EQ(values[k], two.at(id)[k]) << "atom " << id << " " << fields[k];
  }
  std::printf("[ measured ] %d of %d atoms crossed between the ranks\n", crossed_middle,
              static_cast<int>(one.size()));
  EXPECT_GT(crossed_middle, 5) << "atoms must cross between the ranks' halves";

  for (const char *id : {"w", "b"}) {
    auto *fix1 = serial->modify->fix[serial->modify->find_fix(id)];
    auto *fix2 = parallel->modify->fix[parallel->modify->find_fix(id)];
    const double e1 = fix1->compute_scalar(), e2 = fix2->compute_scalar();
    EXPECT_GT(e1, 0.0) << id;
    EXPECT_NEAR(e2, e1, 1e-10 * e1) << id;    // summed over 6000 steps
    double largest = 0.0;
    for (int k = 0; k < fix1->size_vector - 2; k++)
      largest = std::max(largest, std::fabs(fix1->compute_vector(k)));
    EXPECT_GT(largest, 0.0) << id;
    for (int k = 0; k < fix1->size_vector; k++)
      EXPECT_NEAR(fix2->compute_vector(k), fix1->compute_vector(k), 1e-12 * largest)
          << id << " element " << k;
  }
}

}    // namespace

TEST(FixWallPenaltyRanks, OneAndTwoRanksAgree)
{
  one_and_two_ranks_agree(run_script(""));
}

// normal repulsive: the same agreement, and the repulsion's time-step limit (last element of
// the vector) is the same on both.
TEST(FixWallPenaltyRanks, OneAndTwoRanksAgreeWithRepulsiveWalls)
{
  one_and_two_ranks_agree(run_script(" normal repulsive"));
}

// stiffness local: the same agreement (the group's top is reduced over the ranks each step).
TEST(FixWallPenaltyRanks, OneAndTwoRanksAgreeWithLocalStiffness)
{
  one_and_two_ranks_agree(run_script(" normal repulsive", " stiffness local"));
}
