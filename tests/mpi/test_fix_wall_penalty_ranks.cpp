// fix wall/penalty on 2 ranks: spheres thrown at the six faces of a box and at a spherical
// obstacle (region side out) migrate between ranks; 1 rank and 2 ranks agree (per-atom
// wall forces bit for bit, the summed wall forces and dissipated energy to round-off).
#include "lammps_fixture.h"

#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

// fix sdph/dt following the repulsive walls' limit (issue 20) on 2 ranks: a column of five SDPH
// particles, in rows beyond the kernel's reach of each other so that only the walls act, thrown
// along x at 8-12 m/s between the soft repulsive side walls (K = 0.5 m2/s2) of a 2-D box whose
// ranks meet at x = 0.1 m.  The walls' limit (spring and approach) is reduced over the ranks,
// so both runs take the same timesteps: every step's timestep and limits the same, positions
// and velocities bit for bit, the same clock; and the timestep followed the walls down (below
// 0.6 of the smallest wall limit, itself below half the pair's).  Measured: 2001 of 2001 step
// records identical; smallest dt 3.5e-6 s, wall limit 7.1e-6 s, pair limit 1.6e-4 s.  With the
// walls not followed the walls' dt/check error stops the run.
namespace {

const char *sdph_build = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
region box block 0 0.2 0 0.1 -0.5 0.5 units box
create_box 1 box
lattice sq 0.02 origin 0.5 0.5 0
region fill block 0.04 0.06 0.005 0.095 -0.001 0.001 units box
create_atoms 1 region fill
set_sdph all mass $(0.55*3060*0.0057^2) rho $(0.55*3060) dmean 285e-6 theta 0 temp 300
variable vx atom 13-id
velocity all set v_vx 0 0 units box
)";

// every step's timestep, the walls' and the pair's limits and the smallest x, to `file`
std::string adaptive_run(const std::string &file)
{
  return "pair_style sdph/ktgf 0.00855 kernel wendland\npair_coeff * * 3060 0.9 30 0.63 840 1.0\n"
         "fix int all sdph\nfix 2d all enforce2d\n"
         "fix w all wall/penalty xlo EDGE xhi EDGE normal repulsive stiffness 0.5\n"
         "variable dtnow equal dt\nvariable wall equal f_w[8]\n"
         "variable pair equal f_int[3]\nvariable xmin equal bound(all,xmin)\n"
         "timestep 1e-4\nfix adapt all sdph/dt 1 0.5 1e-4\n"
         "fix p all print 1 \"${dtnow} ${wall} ${pair} ${xmin}\" file " +
      file + " screen no\n";
}

std::vector<std::array<double, 4>> read_steps(const std::string &file)
{
  std::vector<std::array<double, 4>> rows;
  std::FILE *in = std::fopen(file.c_str(), "r");
  if (!in) return rows;
  char line[256];
  std::array<double, 4> r{};
  while (std::fgets(line, sizeof line, in))
    if (std::sscanf(line, "%lf %lf %lf %lf", &r[0], &r[1], &r[2], &r[3]) == 4) rows.push_back(r);
  std::fclose(in);
  return rows;
}

}    // namespace

TEST(FixWallPenaltyRanks, AdaptiveTimestepFollowsTheWallsOnBothRanks)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("wall_sdph_dt_ranks", sdph_build, "sdph.data");
  const std::string dir = scratch_dir("wall_sdph_dt_ranks_steps");
  const std::string read = "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
                           "boundary f f p\nread_data " +
      data + "\n";
  const std::string serial_file = dir + "/serial_rank" + std::to_string(world_rank()) + ".txt";
  const std::string parallel_file = dir + "/parallel.txt";
  auto [serial, parallel] =
      serial_and_parallel(read + adaptive_run(serial_file), read + adaptive_run(parallel_file));
  const auto start = gather_atoms(parallel.get(), {"x"});
  commands(serial.get(), "run 2000");
  commands(parallel.get(), "run 2000");

  const std::vector<std::string> fields = {"x", "y", "vx", "vy"};
  const auto one = gather_atoms(serial.get(), fields);
  const auto two = gather_atoms(parallel.get(), fields);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), 5u);
  for (const auto &[id, values] : one) {
    EXPECT_LT(start.at(id)[0], 0.1) << "atom " << id << " starts in the left rank's half";
    for (size_t k = 0; k < values.size(); k++)
      EXPECT_EQ(values[k], two.at(id)[k]) << "atom " << id << " " << fields[k];
  }
  const auto *u1 = serial->update, *u2 = parallel->update;
  const double t1 = u1->atime + (u1->ntimestep - u1->atimestep) * u1->dt;
  const double t2 = u2->atime + (u2->ntimestep - u2->atimestep) * u2->dt;
  EXPECT_EQ(t1, t2);
  EXPECT_EQ(u1->dt, u2->dt);
  serial.reset();    // closes the print files
  parallel.reset();
  MPI_Barrier(MPI_COMM_WORLD);

  const auto a = read_steps(serial_file), b = read_steps(parallel_file);
  ASSERT_EQ(a.size(), 2001u);    // the setup and 2000 steps
  ASSERT_EQ(b.size(), a.size());
  double smallest_dt = INFINITY, smallest_wall = INFINITY, smallest_pair = INFINITY;
  double all_right = 0.0;    // the largest xmin: all five in the right rank's half at once
  int same = 0;
  for (size_t k = 0; k < a.size(); k++) {
    same += a[k] == b[k] ? 1 : 0;
    smallest_dt = std::fmin(smallest_dt, a[k][0]);
    if (a[k][1] > 0) smallest_wall = std::fmin(smallest_wall, a[k][1]);    // 0: none in reach
    smallest_pair = std::fmin(smallest_pair, a[k][2]);
    all_right = std::fmax(all_right, a[k][3]);
  }
  if (world_rank() == 0)
    std::printf("[ measured ] sdph/dt with walls on 1 and 2 ranks: largest xmin %.4g m; time "
                "%.9g s on both; %d of %d steps' records identical; smallest dt %.3g s, wall "
                "limit %.3g s, pair limit %.3g s\n",
                all_right, t1, same, static_cast<int>(a.size()), smallest_dt, smallest_wall,
                smallest_pair);
  EXPECT_GT(all_right, 0.1) << "all five must cross into the right rank's half";
  EXPECT_EQ(same, static_cast<int>(a.size()));
  EXPECT_LT(smallest_wall, 0.5 * smallest_pair) << "the walls must bind, not the pair";
  EXPECT_LT(smallest_dt, 0.6 * smallest_wall) << "the timestep did not follow the walls";
}

// normal mirror on 2 ranks: a 2-D SDPH bed stirred by a velocity field between no-slip mirror
// side walls on a repulsive floor, the ranks meeting at mid-height (processors 1 2), so that
// image pairs of a particle and a ghost run along both walls.  1 and 2 ranks agree to
// round-off (the sums' order differs): positions and velocities within 1e-10, the mirror
// walls' loads within 1e-9 of the largest.
namespace {

const std::string mirror_build = stirred_bed_scene(12, 12);

const char *mirror_run = R"(
pair_style sdph/ktgf 0.00855 kernel wendland
pair_coeff * * 3060 0.9 30 0.63 840 1.0
fix int all sdph
fix 2d all enforce2d
fix g all gravity 9.81 vector 0 -1 0
fix floor all wall/penalty ylo EDGE normal repulsive
fix m all wall/penalty xlo EDGE xhi EDGE normal mirror
timestep 5e-5
run 600
)";

}    // namespace

TEST(FixWallPenaltyRanks, OneAndTwoRanksAgreeWithMirrorWalls)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string data = scene_data_file("wall_mirror_ranks", mirror_build, "mirror.data");
  const std::string read = "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
                           "boundary f f p\n";
  auto [serial, parallel] = serial_and_parallel(
      read + "read_data " + data + "\n", read + "processors 1 2 1\nread_data " + data + "\n");
  const auto start = gather_atoms(parallel.get(), {"y"});
  commands(serial.get(), mirror_run);
  commands(parallel.get(), mirror_run);
  const std::vector<std::string> fields = {"x", "y", "vx", "vy"};
  const auto one = gather_atoms(serial.get(), fields);
  const auto two = gather_atoms(parallel.get(), fields);
  ASSERT_EQ(one.size(), 144u);
  ASSERT_EQ(two.size(), one.size());
  double largest = 0.0, speed = 0.0;
  int crossed = 0;    // between the ranks' halves, y = 0.0456 m
  for (const auto &[id, a] : one) {
    const auto &b = two.at(id);
    if ((start.at(id)[0] - 0.0456) * (a[1] - 0.0456) < 0.0) crossed++;
    speed = std::max(speed, std::hypot(a[2], a[3]));
    largest = std::max({largest, std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1])});
    largest = std::max({largest, std::fabs(a[2] - b[2]), std::fabs(a[3] - b[3])});
  }
  auto *m1 = serial->modify->fix[serial->modify->find_fix("m")];
  auto *m2 = parallel->modify->fix[parallel->modify->find_fix("m")];
  double load = 0.0, load_diff = 0.0;
  for (int k = 0; k < 6; k++) {
    load = std::max(load, std::fabs(m1->compute_vector(k)));
    load_diff = std::max(load_diff, std::fabs(m1->compute_vector(k) - m2->compute_vector(k)));
  }
  if (world_rank() == 0)
    std::printf("[ measured ] mirror walls on 1 and 2 ranks: largest difference of x, v %.3g "
                "(largest speed %.3g m/s, %d atoms crossed between the ranks); wall loads %.6g "
                "N/m, difference %.3g\n",
                largest, speed, crossed, load, load_diff);
  EXPECT_GT(speed, 0.01) << "the bed must move";
  EXPECT_GT(crossed, 0) << "atoms must change ranks";
  EXPECT_GT(load, 1.0) << "the bed presses on its mirror walls";
  EXPECT_LT(largest, 1e-10);
  EXPECT_LT(load_diff, 1e-9 * load);
}
