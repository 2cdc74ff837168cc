// fix fvm/gas turbulence kepsilon driven through LAMMPS (PHYSICS.md 7b): bad input, the
// output vector (elements 25-28), k, epsilon and mu_t in the VTK files, and a run split by a
// restart that continues like the unbroken one.
#include "lammps_fixture.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace sdph_test;

namespace {

double fix_vector(LAMMPS_NS::LAMMPS *lmp, int i)
{
  const int ifix = lmp->modify->find_fix("gas");
  EXPECT_GE(ifix, 0);
  return lmp->modify->fix[ifix]->compute_vector(i);
}

// a 2-D bed of SDPH particles under a jet (the scene of the laminar restart test)
const char *scene = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.1 0 0.15 -0.001 0.001
create_box 1 box
lattice sq 0.01
region blob block 0.02 0.08 0.02 0.07 -0.001 0.001 units box
create_atoms 1 region blob
variable vx atom 0.1*sin(5*id)
set_sdph all dmean 285e-6 dvar 1e-10 rho 1500 mass 0.08 theta 1e-4
velocity all set v_vx 0.1 0
)";
std::string run_setup(const std::string &gas_extra = "")
{
  return R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix g all gravity 9.81 vector 0 -1 0
variable vin equal 0.3+(step>20)*3.0
fix gas all fvm/gas cells 10 15 every 2 rho/s 3060 gravity 0 -9.81 0 bc ylo inlet 0.3 bc yhi outlet 0 patch ylo 0.04 0.06 v_vin turbulence kepsilon turbulence/inlet 0.1 0.02 )" +
      gas_extra + R"(
fix nve all nve
fix 2d all enforce2d
)";
}

}    // namespace

// The output vector: no clips, a turbulent kinetic energy that the inlet feeds (more than
// the initial 1e-6 m2/s2 times the gas mass), mu_t of the jet above mu_g.
TEST(FixFvmGasTurbulence, OutputVectorAndVtkFields)
{
  const std::string dir = scratch_dir("fvm_turbulence_vtk");
  auto lmp = make_lammps();
  commands(lmp.get(), std::string(scene) + run_setup("vtk 30 " + dir + "/gas") + "run 60");
  const double k_clips = fix_vector(lmp.get(), 24), eps_clips = fix_vector(lmp.get(), 25);
  const double energy = fix_vector(lmp.get(), 26), ratio = fix_vector(lmp.get(), 27);
  const double gas_mass = fix_vector(lmp.get(), 7);
  std::printf("[ turbulence ] clips %g %g, turbulent kinetic energy %.4e J, max mu_t/mu_g %.3f\n",
              k_clips, eps_clips, energy, ratio);
  EXPECT_EQ(k_clips, 0.0);
  EXPECT_EQ(eps_clips, 0.0);
  EXPECT_GT(energy, 10 * 1e-6 * gas_mass);
  EXPECT_GT(ratio, 1.0);
  EXPECT_TRUE(std::isfinite(ratio));
  // k, epsilon and mu_t of every cell in the piece, positive; the assembly names them
  std::ifstream piece(dir + "/gas_60_0.vti");
  std::string line, current;
  int values[3] = {0, 0, 0};
  const char *names[3] = {"Name=\"k\"", "Name=\"epsilon\"", "Name=\"mu_t\""};
  int field = -1;
  while (std::getline(piece, line)) {
    for (int f = 0; f < 3; f++)
      if (line.find(names[f]) != std::string::npos) {
        field = f;
        line.clear();
      }
    if (line.find("<") != std::string::npos) {
      if (line.find("</DataArray>") != std::string::npos) field = -1;
      continue;
    }
    if (field >= 0 && !line.empty()) {
      const double v = std::stod(line);
      EXPECT_GT(v, 0.0) << names[field];
      EXPECT_TRUE(std::isfinite(v));
      values[field]++;
    }
  }
  for (int f = 0; f < 3; f++) EXPECT_EQ(values[f], 150) << names[f];
  std::ifstream pvti(dir + "/gas_60.pvti");
  std::stringstream ss;
  ss << pvti.rdbuf();
  for (const char *n : names) EXPECT_NE(ss.str().find(n), std::string::npos) << n;
}

// A run split by write_restart / read_restart continues exactly like the unbroken one: k and
// eps (and their cell masses) are in the restart file, mu_t and the wall viscosity follow.
TEST(FixFvmGasTurbulence, RestartSplitRunMatchesUnbrokenRun)
{
  const auto [whole, second] = unbroken_and_restarted(
      scene, run_setup(), 60, 30, scratch_dir("fvm_turbulence_restart") + "/gas.restart");
  expect_same_atoms(whole.get(), second.get(), {"x", "y", "vx", "vy", "theta"}, 1e-12, 1e-3);
  for (int i : {1, 2, 7, 9, 10, 26, 27}) {
    const double va = fix_vector(whole.get(), i), vb = fix_vector(second.get(), i);
    EXPECT_NEAR(vb, va, 1e-12 * std::max(std::fabs(va), 1e-12)) << "vector " << i;
  }
  EXPECT_GT(fix_vector(whole.get(), 26), 0.0);
}

TEST(FixFvmGasTurbulence, BadInputGivesNamedErrors)
{
  auto error_of = [](const std::string &script) {
    auto lmp = make_lammps();
    return error_message([&] {
      commands(lmp.get(), script);
    });
  };
  const std::string box = R"(
units si
dimension 2
atom_style sdph
boundary p f p
region box block 0 0.1 0 0.2 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.05 0.05 0
)";
  auto has = [](const std::string &msg, const std::string &what) {
    EXPECT_NE(msg.find(what), std::string::npos) << "expected: " << what << "\nmessage: " << msg;
  };
  const std::string fix = "fix gas all fvm/gas cells 10 20 ";
  has(error_of(box + fix + "turbulence komega"),
      "fix fvm/gas: turbulence must be laminar or kepsilon, not komega");
  has(error_of(box + fix + "turbulence kepsilon turbulence/inlet -0.1 0.01"),
      "fix fvm/gas: turbulence/inlet: intensity = -0.1 must be finite and non-negative");
  has(error_of(box + fix + "turbulence kepsilon turbulence/inlet 0.05 -1"),
      "fix fvm/gas: turbulence/inlet: length scale = -1 must be finite and positive");
  has(error_of(box + fix + "turbulence/inlet 0.05 0.01"),
      "fix fvm/gas: keyword turbulence/inlet needs turbulence kepsilon");
  has(error_of(box + fix + "turbulence kepsilon turbulence/constants 0.09 1.44 0.9 1 1.3 1.2"),
      "fix fvm/gas: turbulence/constants or turbulence/wall: C_2 = 0.9 must be finite and above 1");
  has(error_of(box + fix + "turbulence kepsilon turbulence/wall 0.41"),
      "fix fvm/gas: keyword turbulence/wall needs 2 value(s)");
  has(error_of(box + fix + "turbulence kepsilon turbulence/initial 0 1"),
      "fix fvm/gas: turbulence/initial k must be > 0");
  has(error_of(box + "fix gas all fvm/gas cells 1 20 turbulence kepsilon"),
      "fix fvm/gas: turbulence kepsilon needs at least 2 cells along x");
}

// A restart file of a kepsilon run read with a laminar fix (and the reverse): named errors.
TEST(FixFvmGasTurbulence, RestartOfAnotherTurbulenceModelGivesNamedErrors)
{
  const std::string file = scratch_dir("fvm_turbulence_mismatch") + "/gas.restart";
  {
    auto lmp = make_lammps();
    commands(lmp.get(), std::string(scene) + run_setup() + "run 4\nwrite_restart " + file);
  }
  std::string laminar = run_setup();
  laminar.replace(laminar.find(" turbulence kepsilon"), std::string::npos,
                  "\nfix nve all nve\nfix 2d all enforce2d\n");
  auto read_with = [&](const std::string &setup) {
    auto lmp = make_lammps();
    return error_message([&] {
      commands(lmp.get(), "read_restart " + file + "\n" + setup + "run 0");
    });
  };
  const std::string message = read_with(laminar);
  EXPECT_NE(message.find("fix fvm/gas: the restart file holds a turbulence kepsilon state, but "
                         "this fix is laminar"),
            std::string::npos)
      << message;
  // the reverse: a laminar restart read by a kepsilon fix
  {
    auto lmp = make_lammps();
    commands(lmp.get(), std::string(scene) + laminar + "run 4\nwrite_restart " + file);
  }
  const std::string reverse = read_with(run_setup());
  EXPECT_NE(reverse.find("fix fvm/gas: turbulence kepsilon, but the restart file holds a laminar "
                         "gas state"),
            std::string::npos)
      << reverse;
}

// Pi_k of DEM spheres (atom_style sphere): a periodic box of gas at rest with a lattice of
// spheres at rest, decaying turbulence from turbulence/initial.  With coupling two the
// spheres' drag coefficient damps k (Simonin's Pi_k, deposited per cell); with coupling one
// they do not act on the gas and k decays as without particles.  Measured after 0.01 s:
// coupling one 9.900951e-03 m2/s2, the power law 9.900951e-03 (to the printed digits; the
// first step once raised k by 1/alpha_g when the turbulence's cell masses were not those of
// the first deposit); coupling two 9.481912e-03, 4.2 % below.
TEST(FixFvmGasTurbulence, DemSpheresDampTheGasTurbulence)
{
  auto energy_after = [](const std::string &coupling) {
    auto lmp = make_lammps();
    commands(lmp.get(),
             R"(
units si
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 0.04 0 0.04 0 0.04
create_box 1 box
lattice sc 0.004
create_atoms 1 box
set type 1 diameter 1e-3 density 2500
pair_style zero 0.001
pair_coeff * *
neighbor 0.001 bin
timestep 1e-4
fix gas all fvm/gas cells 4 4 4 coupling )" +
                 coupling +
                 R"( turbulence kepsilon turbulence/initial 0.01 0.01
fix nve all nve/sphere
run 100
)");
    return fix_vector(lmp.get(), 26) / fix_vector(lmp.get(), 7);    // k per kg of gas
  };
  const double laden = energy_after("two"), free = energy_after("one");
  // no particles: k = k0 (1 + t/t0)^(-1/(C_2 - 1)), t0 = k0 / ((C_2 - 1) eps0) = 1.09 s
  const double decay = 0.01 * std::pow(1 + 0.01 / (0.01 / (0.92 * 0.01)), -1 / 0.92);
  std::printf("[ turbulence DEM ] k after 0.01 s: %.6e (coupling two), %.6e (one), free decay "
              "%.6e m2/s2\n",
              laden, free, decay);
  EXPECT_NEAR(free / decay, 1.0, 2e-6);
  EXPECT_LT(laden, 0.99 * free);
  EXPECT_GT(laden, 0.0);
}
