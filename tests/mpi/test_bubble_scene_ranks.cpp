// The reduced bubble scene (examples/bubble-orifice/bed.in at twice the paper's spacing) on
// 1 and 2 ranks, split across the jet (the orifice cell is at the rank boundary): the bubble diagnostic and the
// global state agree within the solver tolerance.  create_atoms numbers atoms by rank, so
// atoms are not compared by ID; the compared quantities are global: every output of compute
// fvm/bubble, the bed pressure drop, the solids centre of mass and kinetic energy, the
// largest speed.  SIMPLEC tolerance 1e-8 (bed.in's gastol): agreement to 1e-6 relative.
// bed.in's fix balance is off (balance 0): it moves the cut by measured times, which would
// make the split differ from run to run (a moving cut is tested in test_fix_fvm_gas_ranks).
#include "lammps_fixture.h"

#include "compute.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace sdph_test;

namespace {

void run_bed(LAMMPS_NS::LAMMPS *lmp, const std::string &procs, const std::string &series,
             const std::string &vars)
{
  commands(
      lmp,
      procs + vars + "variable pot index " + source_path("potentials") +
          "\nvariable res index 2\nvariable settle index 0.005\nvariable tend index "
          "0.045\nvariable gastol index 1e-8\nvariable balance index 0\nvariable series index " +
          series + "\n");
  lmp->input->file(source_path("examples/bubble-orifice/bed.in").c_str());
}

std::map<std::string, double> observe(LAMMPS_NS::LAMMPS *lmp)
{
  std::map<std::string, double> out;
  auto *bub = lmp->modify->compute[lmp->modify->find_compute("bub")];
  bub->compute_vector();
  for (int k = 0; k < 13; k++) out["c_bub[" + std::to_string(k + 1) + "]"] = bub->vector[k];
  for (const char *f : {"f_gas[1]", "xcm(grains,x)", "xcm(grains,y)", "vcm(grains,x)",
                        "vcm(grains,y)", "mass(grains)"})
    out[f] = lmp->input->variable->compute_equal(f);
  double vmax = 0.0;
  for (const auto &[id, v] : gather_atoms(lmp, {"vx", "vy"}))
    vmax = std::fmax(vmax, std::hypot(v[0], v[1]));
  out["max speed"] = vmax;
  return out;
}

// `vars`: further variables of bed.in (variable NAME index VALUE lines)
void compare(const std::string &name, const std::string &procs, const std::string &vars = "")
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  const std::string dir = scratch_dir("bubble_ranks_" + name);
  auto serial = make_lammps(MPI_COMM_SELF);
  run_bed(serial.get(), "", dir + "/serial_rank" + std::to_string(world_rank()) + ".txt", vars);
  auto parallel = make_lammps(MPI_COMM_WORLD);
  run_bed(parallel.get(), procs, dir + "/parallel.txt", vars);
  const auto one = observe(serial.get());
  const auto two = observe(parallel.get());
  for (const auto &[key, a] : one) {
    const double b = two.at(key);
    EXPECT_NEAR(b, a, 1e-6 * std::fmax(std::fabs(a), 1e-6)) << key;
  }
  EXPECT_GT(one.at("c_bub[1]"), 0.0) << "a bubble must be at the orifice";
  if (world_rank() == 0)
    std::printf(
        "[ bubble ranks %s ] D_e %.6g vs %.6g m, dp %.8g vs %.8g Pa, vcm_y %.8g vs %.8g m/s\n",
        name.c_str(), one.at("c_bub[1]"), two.at("c_bub[1]"), one.at("f_gas[1]"),
        two.at("f_gas[1]"), one.at("vcm(grains,y)"), two.at("vcm(grains,y)"));
}

}    // namespace

TEST(BubbleSceneRanks, SplitAcrossTheJetMatchesOneRank)
{
  compare("x", "processors 2 1 1\n");
}

// fix sdph/dt (the timestep 0.8 of the pair's limit, reset every 2 steps with the gas every 2):
// the limit is reduced over the ranks, so both runs take the same steps and end at the same time
TEST(BubbleSceneRanks, AdaptiveTimestepSplitAcrossTheJetMatchesOneRank)
{
  compare("adaptive", "processors 2 1 1\n",
          "variable dtadapt index 0.8\nvariable gasevery index 2\n");
}
