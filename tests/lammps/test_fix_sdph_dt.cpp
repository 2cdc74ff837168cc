// fix sdph/dt (issue 15): the timestep follows a fraction of pair sdph/ktgf's time-step limit,
// changes only at the ends of intervals of N steps (so that fix fvm/gas's gas steps of every x dt
// cover particle steps of one timestep), the gas's clock stays the particles' (the injected gas
// equals the inlet flux times the elapsed time), and bad input stops with named errors.
#include "lammps_fixture.h"

#include "fix.h"
#include "fix_fvm_gas.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace sdph_test;

namespace {

// the case-A column (test_fluidisation_curve.cpp's) with the gas at 0.12 m/s every 2 steps
std::string column(const std::string &adapt)
{
  return case_a_column_scene() + R"(
neighbor 0.001 bin
fix int grains sdph
fix base floor sdph move no
fix g grains gravity 9.81 vector 0 -1 0
fix gas grains fvm/gas size 0.0114 0.0114 every 2 rho/s 3060 gravity 0 -9.81 0 bc ylo inlet 0.12 bc yhi outlet 0 floor 0
fix 2d all enforce2d
thermo 0
timestep 5e-5
)" + adapt;
}

double fix_value(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int n)
{
  auto *fix = lmp->modify->fix[lmp->modify->find_fix(id)];
  return n < 0 ? fix->compute_scalar() : fix->compute_vector(n);
}

}    // namespace

// Over 40 intervals of 4 steps (one run) the timestep is, interval by interval, 0.8 of the
// smallest limit of the interval before (capped at 1.2e-4 s), set only on multiples of 4, and
// the simulated time is the sum of the steps.  The gas injected through the inlet (0.12 m/s over
// the 0.057 m width, rho_g 1.225) equals the flux times the gas steps' time, which is that sum
// shifted by one step: each gas step of 2 dt covers two particle steps of one timestep.  A fix print defined before fix sdph/dt records each step's
// timestep and the pair's limit of its force computation before the reset.  Measured: the
// timestep went from 5e-5 to 1.2e-4 s (the cap) after the first interval and stayed there (the
// column's limit 1.55e-4 s); the injected gas matched to 1.6e-15.
namespace {

struct StepRecord {
  long step;
  double dt, limit;    // the step's timestep, the smallest limit of its force computation
};

// Runs 160 steps of `scene` with fix sdph/dt 4 0.8 1.2e-4 and checks, interval by interval,
// the timestep against 0.8 x the pair's smallest limit of the interval before, the clock against
// the sum of the steps and the injected gas against the gas steps' time.  Returns the records.
std::vector<StepRecord> check_adaptive_run(const std::string &scene, const std::string &name)
{
  const std::string file = scratch_dir(name) + "/steps.txt";
  auto lmp = make_lammps();
  commands(lmp.get(),
           scene +
               "variable dtnow equal dt\nvariable limit equal f_int[3]\n"
               "fix p all print 1 \"$(step) ${dtnow} ${limit}\" file " +
               file + " screen no\nfix adapt all sdph/dt 4 0.8 1.2e-4\nrun 160");
  std::FILE *in = std::fopen(file.c_str(), "r");
  EXPECT_NE(in, nullptr);
  if (!in) return {};
  char line[256];
  std::vector<StepRecord> rows;
  while (std::fgets(line, sizeof line, in)) {
    double r[3];
    // the setup's line (step 0) is not a step
    if (std::sscanf(line, "%lf %lf %lf", &r[0], &r[1], &r[2]) == 3 && r[0] > 0)
      rows.push_back({std::lround(r[0]), r[1], r[2]});
  }
  std::fclose(in);
  EXPECT_EQ(rows.size(), 160u);
  double time = 0.0, smallest = INFINITY, expected = rows.empty() ? 0.0 : rows[0].dt;
  int checked = 0;
  for (const auto &r : rows) {
    EXPECT_NEAR(r.dt, expected, 1e-15) << "step " << r.step;
    time += r.dt;
    smallest = std::fmin(smallest, r.limit);
    if (r.step % 4 == 3) {    // the end of an interval: the next one's timestep
      expected = std::fmin(1.2e-4, 0.8 * smallest);
      smallest = INFINITY;
      checked++;
    }
  }
  EXPECT_EQ(checked, 40);
  const auto *u = lmp->update;
  const double elapsed = u->atime + (u->ntimestep - u->atimestep) * u->dt;
  // the gas steps (steps 2, 4, ..., 160) each cover their own step and the next: from step 2
  // to step 161, the particles' steps 1 to 160 shifted by one
  const double gas_time = time - (rows.empty() ? 0.0 : rows[0].dt) + u->dt;
  const double injected = fix_value(lmp.get(), "gas", 1);
  const double flux = 1.225 * 0.12 * 0.057;
  std::printf("[ sdph/dt %s ] timestep %.4g s at the start, %.4g s now, %g changes; time %.6g s "
              "(clock %.6g s); injected gas %.10g kg vs flux x gas time %.10g kg (rel %.1e)\n",
              name.c_str(), rows.empty() ? 0.0 : rows[0].dt, u->dt,
              fix_value(lmp.get(), "adapt", 1), time, elapsed, injected, flux * gas_time,
              std::fabs(injected / (flux * gas_time) - 1.0));
  EXPECT_NEAR(elapsed, time, 1e-12 * time);
  EXPECT_NEAR(injected, flux * gas_time, 1e-9 * flux * gas_time);
  EXPECT_GE(fix_value(lmp.get(), "adapt", 1), 1.0);    // changes of this run
  return rows;
}

}    // namespace

// Over 40 intervals of 4 steps (one run) the timestep is, interval by interval, 0.8 of the
// smallest limit of the interval before (capped at 1.2e-4 s), set only on multiples of 4, and
// the simulated time is the sum of the steps.  The gas injected through the inlet (0.12 m/s over
// the 0.057 m width, rho_g 1.225) equals the flux times the gas steps' time, which is that sum
// shifted by one step: each gas step of 2 dt covers two particle steps of one timestep.  A fix
// print defined before fix sdph/dt records each step's timestep and the limits of its force
// computation before the reset.  Measured: the timestep went from 5e-5 to 1.2e-4 s (the cap)
// after the first interval and stayed there (the column's limit 1.55e-4 s); the injected gas
// matched to 1.6e-15.
TEST(FixSDPHDt, TimestepFollowsTheLimitBetweenGasSteps)
{
  const auto rows = check_adaptive_run(column(""), "sdph_dt");
  ASSERT_FALSE(rows.empty());
  EXPECT_GT(rows.back().dt, 1.1e-4) << "the timestep never grew from its start 5e-5 s";
}

// The column thrown up at 2 m/s against a stiff repulsive lid one spacing above its top row is
// crushed: the pair's limit collapses (measured without dt/min: to 1.9e-23 s by step 154, then
// a non-finite density).  The default dt/min, dtmax/100, stops the run first with the limit named.
TEST(FixSDPHDt, CollapsingLimitStopsAtTheDefaultDtMin)
{
  auto lmp = make_lammps();
  const std::string message = error_message([&] {
    commands(lmp.get(),
             column("fix lid grains wall/penalty yhi $(35.5*0.0057) h 0.00855 normal repulsive "
                    "stiffness 2000 dt/check warn\nvelocity grains set 0 2 0\n"
                    "pair_style sdph/ktgf $(1.5*0.0057) kernel wendland dt/check warn\n"
                    "fix adapt all sdph/dt 4 0.8 1.2e-4\nrun 160"));
  });
  std::printf("[ sdph/dt collapse ] %s\n", message.c_str());
  EXPECT_NE(message.find("fix sdph/dt: the time-step limit of pair sdph/ktgf fell to"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("below dt/min 1.2e-06 s"), std::string::npos) << message;
}

// One SDPH particle thrown at 12 m/s onto a soft repulsive floor (K = 1 m2/s2, the K = g (H +
// 2h) of a 0.1 m bed): it comes within about 0.01 h of the floor, where the wall's limit (the
// spring's, and the time d / u_a to reach the wall) is 5e-5 s against the pair's 1.6e-4 s.  With
// the fixed step 1e-4 s, inside the pair's limit, the floor stops the run (its dt/check error,
// the default, names fix sdph/dt as a remedy).  With fix sdph/dt 1 0.5 1e-4 the timestep follows
// the wall's limit down (measured to 2.5e-5 s), no step exceeds it (the wall counts none), and
// the particle turns back short of the floor (closest 7.7e-5 m; 7.1e-5 m with a fixed 1e-5 s).
TEST(FixSDPHDt, TimestepFollowsARepulsiveWallsLimit)
{
  auto scene = [](const std::string &extra) {
    return std::string(R"(units si
dimension 2
atom_style sdph
boundary p f p
atom_modify map array
region box block 0 0.0171 0 0.1 -0.5 0.5 units box
create_box 1 box
create_atoms 1 single 0.00855 0.03 0 units box
set_sdph all mass $(0.55*3060*0.0057^2) rho $(0.55*3060) dmean 285e-6 theta 0 temp 300
pair_style sdph/ktgf 0.00855 kernel wendland
pair_coeff * * 3060 0.9 30 0.63 840 1.0
fix int all sdph
fix g all gravity 9.81 vector 0 -1 0
fix floor all wall/penalty ylo EDGE normal repulsive stiffness 1
fix 2d all enforce2d
velocity all set 0 -12 0 units box
timestep 1e-4
variable dtnow equal dt
variable wall equal f_floor[5]
variable pair equal f_int[3]
variable low equal bound(all,ymin)
thermo 0
)") + extra;
  };
  {
    auto lmp = make_lammps();
    const std::string message = error_message([&] {
      commands(lmp.get(), scene("run 600"));
    });
    EXPECT_NE(message.find("fix wall/penalty: timestep 0.0001 exceeds the time-step limit"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("or fix sdph/dt to follow the limit"), std::string::npos) << message;
  }
  const std::string dir = scratch_dir("sdph_dt_wall");
  auto lmp = make_lammps(MPI_COMM_WORLD, {"-log", dir + "/log.lammps"});
  commands(lmp.get(),
           scene("fix p all print 1 \"$(step) ${dtnow} ${wall} ${pair} ${low}\" file " + dir +
                 "/steps.txt screen no\nfix adapt all sdph/dt 1 0.5 1e-4\n"
                 "run 600"));
  std::FILE *in = std::fopen((dir + "/steps.txt").c_str(), "r");
  ASSERT_NE(in, nullptr);
  char line[256];
  double smallest_dt = INFINITY, smallest_wall = INFINITY, smallest_pair = INFINITY,
         lowest = INFINITY;
  int rows = 0, in_reach = 0;
  while (std::fgets(line, sizeof line, in)) {
    double r[5];
    if (std::sscanf(line, "%lf %lf %lf %lf %lf", &r[0], &r[1], &r[2], &r[3], &r[4]) != 5 ||
        r[0] <= 0)
      continue;
    rows++;
    smallest_dt = std::fmin(smallest_dt, r[1]);
    if (r[2] > 0) {    // 0: no atom within 2h of the floor
      in_reach++;
      smallest_wall = std::fmin(smallest_wall, r[2]);
    }
    smallest_pair = std::fmin(smallest_pair, r[3]);
    lowest = std::fmin(lowest, r[4]);
  }
  std::fclose(in);
  std::printf("[ sdph/dt wall ] %d steps (%d within reach of the floor): smallest timestep %.3g "
              "s, smallest limits: wall %.3g s, pair %.3g s; closest approach %.3g m\n",
              rows, in_reach, smallest_dt, smallest_wall, smallest_pair, lowest);
  EXPECT_EQ(rows, 600);
  EXPECT_GT(in_reach, 10);
  EXPECT_LT(smallest_wall, 0.5 * smallest_pair) << "the scene does not make the wall bind";
  EXPECT_LT(smallest_dt, 0.6 * smallest_wall) << "the timestep did not follow the wall";
  EXPECT_GT(lowest, 0.0) << "through the floor";
  EXPECT_LT(lowest, 0.02 * 0.00855) << "a close approach";
  EXPECT_EQ(fix_value(lmp.get(), "floor", 3), 0.0) << "atoms beyond the floor";
  lmp.reset();    // closes the log
  std::ifstream log(dir + "/log.lammps");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("fix wall/penalty: the timestep"), std::string::npos)
      << "steps over the wall's limit";
  EXPECT_NE(text.find("pair sdph/ktgf: time-step limit"), std::string::npos) << "not the log";
}

TEST(FixSDPHDt, BadInputGivesNamedErrors)
{
  auto error_of = [](const std::string &adapt) {
    auto lmp = make_lammps();
    return error_message([&] {
      commands(lmp.get(), column(adapt));
    });
  };
  auto has = [](const std::string &msg, const std::string &what) {
    EXPECT_NE(msg.find(what), std::string::npos) << "expected: " << what << "\nmessage: " << msg;
  };
  has(error_of("fix adapt all sdph/dt 4 0.8"), "fix sdph/dt: needs N fraction dtmax");
  has(error_of("fix adapt all sdph/dt 0 0.8 1e-4"), "fix sdph/dt: N must be >= 1");
  has(error_of("fix adapt all sdph/dt 4 1.5 1e-4"), "fix sdph/dt: fraction must be in (0,1]");
  has(error_of("fix adapt all sdph/dt 4 0.8 -1"), "fix sdph/dt: dtmax must be > 0");
  has(error_of("fix adapt all sdph/dt 4 0.8 1e-4 dt/min 2e-4"),
      "fix sdph/dt: dt/min must be in [0,dtmax)");
  has(error_of("fix adapt all sdph/dt 4 0.8 1e-4 every 2"), "fix sdph/dt: unknown keyword every");
  has(error_of("fix adapt all sdph/dt 3 0.8 1e-4\nrun 1"),
      "fix sdph/dt: N 3 must be a multiple of fix fvm/gas gas's every 2");
  // a limit below dt/min: the column's 1.55e-4 s limit against dt/min 0.9e-4 at fraction 0.5
  has(error_of("fix adapt all sdph/dt 4 0.5 1e-4 dt/min 0.9e-4\nrun 8"),
      "fix sdph/dt: the time-step limit of pair sdph/ktgf fell to");
  has(error_of("pair_style zero 0.01\npair_coeff * *\nfix adapt all sdph/dt 4 0.8 1e-4\nrun 1"),
      "fix sdph/dt: needs pair_style sdph/ktgf");
}
