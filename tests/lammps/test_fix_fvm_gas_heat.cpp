// fix fvm/gas energy yes (issue 7, PHYSICS.md section 6): the gas energy equation and the
// gas-solids heat exchange, driven through LAMMPS.  Conservation in closed adiabatic boxes,
// a single particle against the lumped law with Gunn's Nusselt number, a fixed packed bed
// against Schumann's solution, conduction through a solids slab, and bad input.
#include "lammps_fixture.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "sdph_heat.h"
#include "sdph_schumann.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace sdph_test;

namespace {

double fix_vector(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int i)
{
  const int ifix = lmp->modify->find_fix(id);
  EXPECT_GE(ifix, 0);
  return lmp->modify->fix[ifix]->compute_vector(i);
}

// indices of the energy outputs of fix fvm/gas (doc/fix_fvm_gas.rst)
constexpr int kGasT = 17, kSolidsT = 18, kHeatToSolids = 19, kGasH = 20, kSolidsH = 21,
              kBoundaryHeat = 22;

// The "temperature" cell array of a serial VTK piece, in file order (x fastest).
std::vector<double> vtk_temperature(const std::string &file)
{
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::string line;
  std::vector<double> t;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("Name=\"temperature\"") != std::string::npos) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.find("</DataArray>") != std::string::npos) break;
    t.push_back(std::stod(line));
  }
  return t;
}

const double kMuG = 1.7895e-5, kRhoG = 1.225;

}    // namespace

// A closed periodic box with moving parcels hotter than the gas: the total enthalpy of gas
// and solids stays constant to round-off while heat flows from the solids to the gas
// (exchange on every step, gas solved every second step).
TEST(FixFvmGasHeat, ClosedPeriodicBoxConservesTotalEnthalpy)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p p p
region box block 0 0.1 0 0.1 -0.001 0.001
create_box 1 box
lattice sq 0.02
create_atoms 1 box
variable vx atom 0.3+0.2*sin(7*id)
variable vy atom 0.1*cos(3*id)
variable t atom 350+30*sin(5*id)
set_sdph all dmean 1e-3 dvar 0 rho 750 temp v_t
set_sdph all mass 0.3
velocity all set v_vx v_vy 0
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix gas all fvm/gas cells 10 10 every 2 tol 1e-8 rho_s 2500 energy yes c_s 800 temp_g 300
fix int all sdph
fix 2d all enforce2d
run 0
)");
  const double e0 = fix_vector(lmp.get(), "gas", kGasH) + fix_vector(lmp.get(), "gas", kSolidsH);
  const double s0 = fix_vector(lmp.get(), "gas", kSolidsH);
  const double g0 = fix_vector(lmp.get(), "gas", kGasT);
  for (int k = 0; k < 4; k++) {
    commands(lmp.get(), "run 51");    // odd: ends between gas steps (heat waiting in cells)
    const double e = fix_vector(lmp.get(), "gas", kGasH) + fix_vector(lmp.get(), "gas", kSolidsH);
    EXPECT_NEAR(e, e0, 1e-10 * e0) << "after " << 51 * (k + 1) << " steps";
  }
  const double e = fix_vector(lmp.get(), "gas", kGasH) + fix_vector(lmp.get(), "gas", kSolidsH);
  const double ds = fix_vector(lmp.get(), "gas", kSolidsH) - s0;
  const double q = fix_vector(lmp.get(), "gas", kHeatToSolids);
  std::printf("[ enthalpy ] periodic box: total %.10e J, drift %.3e (relative %.2e), heat to "
              "solids %.6e J, solids enthalpy change %.6e J, gas %.3f K -> %.3f K\n",
              e0, e - e0, (e - e0) / e0, q, ds, g0, fix_vector(lmp.get(), "gas", kGasT));
  EXPECT_LT(q, -100.0) << "the hot solids must heat the gas";
  EXPECT_NEAR(ds, q, 1e-9 * std::fabs(q)) << "bookkeeping of the exchanged heat";
  EXPECT_GT(fix_vector(lmp.get(), "gas", kGasT), g0 + 1.0);
  EXPECT_EQ(fix_vector(lmp.get(), "gas", kBoundaryHeat), 0.0);
}

// A closed box with adiabatic walls, a bed of fixed parcels with conduction between them
// (pair sdph/ktgf) and gas hotter than the bed: total enthalpy constant to round-off.
TEST(FixFvmGasHeat, AdiabaticWalledBoxConservesTotalEnthalpy)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 12 0 12 -0.5 0.5
create_box 1 box
region bed block 0 12 0 6 -0.5 0.5
create_atoms 1 region bed
variable t atom 300+20*sin(3*id)
set_sdph all mass $(0.45*3060*0.0057^2) rho $(0.45*3060) dmean 1e-3 theta 0 temp v_t
pair_style sdph/ktgf 0.00684
pair_coeff * * 3060 0.9 30 0.63 840 50.0
timestep 1e-4
fix gas all fvm/gas cells 6 6 tol 1e-8 energy yes temp_g 400 temp_bc ylo adiabatic
fix int all sdph move no
run 0
)");
  const double e0 = fix_vector(lmp.get(), "gas", kGasH) + fix_vector(lmp.get(), "gas", kSolidsH);
  commands(lmp.get(), "run 200");
  const double e = fix_vector(lmp.get(), "gas", kGasH) + fix_vector(lmp.get(), "gas", kSolidsH);
  const double q = fix_vector(lmp.get(), "gas", kHeatToSolids);
  std::printf("[ enthalpy ] walled box: total %.10e J, drift %.3e (relative %.2e), heat to "
              "solids %.6e J, gas %.3f K, solids %.3f K\n",
              e0, e - e0, (e - e0) / e0, q, fix_vector(lmp.get(), "gas", kGasT),
              fix_vector(lmp.get(), "gas", kSolidsT));
  EXPECT_GT(q, 10.0);
  EXPECT_NEAR(e, e0, 1e-10 * e0);
}

// One small parcel held still in a uniform stream of hot gas (gas fraction -> 1) heats as
// the lumped law T_g - T_s = (T_g - T_0) exp(-t / tau), tau = m c_s / (h A), with the Gunn
// Nusselt number at alpha_g = 1: h_gs V_s / alpha_s = 6 k_g Nu V_s / d^2.
TEST(FixFvmGasHeat, SingleParticleHeatsAsLumpedLawWithGunnCoefficient)
{
  const double d = 1e-3, U = 1.0, rho_s = 2500, m = 2.5e-6, c_s = 8.0, k_g = 0.0242, cp_g = 1006.43,
               tg = 400, t0 = 300;
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.04 0 0.08 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.02 0.04 0
set_sdph all dmean 1e-3 dvar 0 rho 1 temp 300 mass 2.5e-6
pair_style zero 0.01
pair_coeff * *
timestep 1e-4
fix gas all fvm/gas cells 4 8 rho_s 2500 bc ylo inlet 1.0 bc yhi outlet 0 coupling one energy yes c_s 8 temp_g 400 temp_bc ylo 400
run 20
fix int all sdph move no
)");
  const double pr = sdph::prandtl_number(cp_g, kMuG, k_g);
  const double re = kRhoG * d * U / kMuG;
  const double nu = sdph::gunn_nusselt(1.0, re, pr);
  const double vs = m / rho_s;
  const double tau = m * c_s / (6.0 * k_g * nu * vs / (d * d));
  const int steps = static_cast<int>(std::lround(tau / 1e-4));
  for (int k = 1; k <= 3; k++) {
    commands(lmp.get(), "run " + std::to_string(steps));
    const double ts = gather_atoms(lmp.get(), {"temp"}).at(1)[0];
    const double t = k * steps * 1e-4;
    const double expect = tg - (tg - t0) * std::exp(-t / tau);
    std::printf("[ lumped ] t %.5f s (%.2f tau, tau %.5f s, Nu %.4f, Re %.2f): T_s %.4f K, "
                "lumped law %.4f K, excess ratio %.5f\n",
                t, t / tau, tau, nu, re, ts, expect, (tg - ts) / (tg - expect));
    EXPECT_NEAR((tg - ts) / (tg - expect), 1.0, 0.01) << "at " << k << " tau";
  }
}

// Schumann (1929): hot gas enters a fixed packed bed at constant velocity; gas and solids
// temperature profiles against the Anzelius-Schumann solution at two times, within 3 % of
// the temperature jump.  Large Prandtl number (k_g keyword) so that a transfer unit spans
// many cells; no conduction between the parcels.
TEST(FixFvmGasHeat, FixedPackedBedMatchesSchumann)
{
  const double d = 1e-3, U = 0.5, eps = 0.5, rho_s = 2500, c_s = 5.0, cp = 1006.43, k_g = 1.8e-4,
               t0 = 300, tin = 400, dy = 0.002;
  auto lmp = make_lammps();
  const std::string dir = scratch_dir("schumann");
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
lattice sq 0.002 origin 0.5 0.5 0
region box block 0 3 0 140 -0.5 0.5
create_box 1 box
create_atoms 1 box
set_sdph all dmean 1e-3 dvar 0 rho 1250 temp 300 mass $(1250*0.002^2)
pair_style zero 0.004
pair_coeff * *
neighbor 0.001 bin
timestep 1e-3
fix int all sdph move no
)");
  commands(lmp.get(),
           "fix gas all fvm/gas cells 3 140 rho_s 2500 bc ylo inlet 0.5 bc yhi outlet 0 "
           "energy yes c_s 5 k_g 1.8e-4 temp_g 300 temp_bc ylo 400 vtk 500 " +
               dir + "/gas");
  const double ui = U / eps;
  const double pr = sdph::prandtl_number(cp, kMuG, k_g);
  const double re = kRhoG * d * ui / kMuG;
  const double hv =
      sdph::interphase_heat_coefficient(1 - eps, eps, sdph::gunn_nusselt(eps, re, pr), k_g, d);
  for (int k = 1; k <= 2; k++) {
    commands(lmp.get(), "run 500");
    const double t = 0.5 * k;
    auto xi = [&](double y) {
      return hv * y / (kRhoG * cp * U);
    };
    auto eta = [&](double y) {
      return hv * (t - y / ui) / ((1 - eps) * rho_s * c_s);
    };
    double worst_s = 0.0, worst_g = 0.0;
    for (const auto &[id, f] : gather_atoms(lmp.get(), {"y", "temp"})) {
      const double th = (f[1] - t0) / (tin - t0);
      worst_s = std::max(worst_s, std::fabs(th - sdph::schumann_solid(xi(f[0]), eta(f[0]))));
    }
    const auto tg = vtk_temperature(dir + "/gas_" + std::to_string(500 * k) + "_0.vti");
    EXPECT_EQ(tg.size(), 3u * 140u);
    for (std::size_t c = 0; c < tg.size(); c++) {
      const double y = (c / 3 + 0.5) * dy;
      const double th = (tg[c] - t0) / (tin - t0);
      worst_g = std::max(worst_g, std::fabs(th - sdph::schumann_gas(xi(y), eta(y))));
    }
    std::printf("[ schumann ] t %.2f s: eta(0) %.3f, bed %.2f transfer units: max |error| / jump "
                "solids %.4f, gas %.4f\n",
                t, eta(0.0), xi(0.28), worst_s, worst_g);
    EXPECT_LT(worst_s, 0.03) << "solids at t " << t;
    EXPECT_LT(worst_g, 0.03) << "gas at t " << t;
  }
}

// Conduction between parcels (pair sdph/ktgf, Cleary-Monaghan): a solids slab between two
// fixed-temperature end layers reaches the linear profile within 1 % of the jump.
TEST(FixFvmGasHeat, SolidsSlabReachesLinearConductionProfile)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f p p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 16 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
region cold block 0 2 INF INF INF INF
region hot block 14 16 INF INF INF INF
group cold region cold
group hot region hot
group ends union cold hot
group slab subtract all ends
set_sdph all mass $(0.45*3060*0.0057^2) rho $(0.45*3060) dmean 285e-6 theta 0 temp 300
set_sdph hot temp 400
pair_style sdph/ktgf 0.00684
pair_coeff * * 3060 0.9 30 0.63 0.05 1.0
fix int slab sdph move no
timestep 2e-4
run 4000
)");
  // the end layers (two columns each, full kernel support) keep their temperature (not
  // integrated); the slab particles sit at x = 2.5 .. 13.5 dx
  const double dx = 0.0057;
  double worst = 0.0;
  for (const auto &[id, f] : gather_atoms(lmp.get(), {"x", "temp"})) {
    const double x = f[0] / dx;
    if (x < 2 || x > 14) continue;
    // linear between the innermost fixed columns (1.5 dx at 300 K, 14.5 dx at 400 K)
    const double expect = 300 + 100 * (x - 1.5) / 13.0;
    worst = std::max(worst, std::fabs(f[1] - expect) / 100.0);
  }
  std::printf("[ slab ] max |T - linear| / jump %.5f\n", worst);
  EXPECT_LT(worst, 0.01);
}

// Bad input gives a clear error naming the command and keyword.
TEST(FixFvmGasHeat, BadInputIsRejected)
{
  const std::string scene = R"(
units si
dimension 2
atom_style sdph
boundary p f p
region box block 0 0.04 0 0.08 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.02 0.04 0
set_sdph all dmean 1e-3 dvar 0 rho 1 temp 300 mass 2.5e-6
pair_style zero 0.01
pair_coeff * *
)";
  const std::string base =
      "fix gas all fvm/gas cells 4 8 rho_s 2500 bc ylo inlet 1.0 bc yhi outlet 0 ";
  auto message = [&](const std::string &args) {
    auto lmp = make_lammps();
    commands(lmp.get(), scene);
    return error_message([&] {
      commands(lmp.get(), base + args + "\nrun 0");
    });
  };
  EXPECT_NE(message("energy yes c_s -800").find("fix fvm/gas: c_s must be > 0"), std::string::npos);
  EXPECT_NE(message("energy yes c_s 800 k_g -1").find("fix fvm/gas: k_g must be > 0"),
            std::string::npos);
  EXPECT_NE(message("energy yes c_s 800 cp_g 0").find("fix fvm/gas: cp_g must be > 0"),
            std::string::npos);
  EXPECT_NE(message("temp_bc ylo 400").find("fix fvm/gas: keyword temp_bc needs energy yes"),
            std::string::npos);
  EXPECT_NE(message("c_s 800").find("fix fvm/gas: keyword c_s needs energy yes"),
            std::string::npos);
  EXPECT_NE(message("energy yes c_s 800 temp_bc yhi 400").find("only wall and inlet"),
            std::string::npos);
  EXPECT_NE(message("energy yes c_s 800 temp_patch 1 400").find("temp_patch 1: there are only 0"),
            std::string::npos);
  EXPECT_NE(message("energy yes c_s 800 temp_bc ylo adiabatic").find("the face is not a wall"),
            std::string::npos);
  EXPECT_NE(message("energy maybe").find("fix fvm/gas: energy must be yes or no"),
            std::string::npos);
  EXPECT_NE(message("energy yes").find("energy yes needs c_s"), std::string::npos);
  EXPECT_NE(message("energy yes c_s 800 temp_bc ylo v_none").find("temp_bc ylo: variable none"),
            std::string::npos);
  EXPECT_NE(
      message("energy yes c_s 800 bc yhi wall temp_bc yhi v_none").find("needs an inlet face"),
      std::string::npos);
  EXPECT_EQ(message("energy yes c_s 800 temp_bc ylo 400"), "");
  // DEM spheres carry no temperature
  auto dem = make_lammps();
  commands(dem.get(), R"(
units si
dimension 2
atom_style sphere
boundary p f p
region box block 0 0.04 0 0.08 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.02 0.04 0
)");
  EXPECT_NE(error_message([&] {
              commands(dem.get(), "fix gas all fvm/gas cells 4 8 energy yes c_s 800");
            }).find("fix fvm/gas: energy yes needs atom_style sdph"),
            std::string::npos);
}

// A run split by write_restart / read_restart (between two gas steps, with heat waiting in
// the cells) continues exactly like the unbroken run: T_g, the waiting heat, the per-atom
// exchange of the last step and the heat totals are in the restart file.
TEST(FixFvmGasHeat, RestartSplitRunMatchesUnbrokenRun)
{
  const std::string scene = R"(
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
variable t atom 300+10*sin(3*id)
set_sdph all dmean 1e-3 dvar 0 rho 1500 mass 0.08 theta 1e-4 temp v_t
velocity all set v_vx 0.1 0
)";
  const std::string run = R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
variable tjet equal 320+80*(step>20)
fix gas all fvm/gas cells 10 15 every 2 rho_s 3060 bc ylo inlet 0.3 bc yhi outlet 0 patch ylo 0.04 0.06 1.5 energy yes c_s 800 temp_g 300 temp_bc ylo 320 temp_patch 1 v_tjet
fix int all sdph
fix 2d all enforce2d
)";
  const std::string dir = scratch_dir("fvm_heat_restart");
  auto whole = make_lammps();
  commands(whole.get(), scene + run + "run 61");
  auto first = make_lammps();
  commands(first.get(), scene + run + "run 31\nwrite_restart " + dir + "/heat.restart");
  auto second = make_lammps();
  commands(second.get(), "read_restart " + dir + "/heat.restart\n" + run + "run 30");
  const auto a = gather_atoms(whole.get(), {"temp", "x"});
  const auto b = gather_atoms(second.get(), {"temp", "x"});
  ASSERT_EQ(a.size(), b.size());
  for (const auto &[id, f] : a)
    for (size_t k = 0; k < f.size(); k++)
      EXPECT_NEAR(b.at(id)[k], f[k], 1e-12 * std::fabs(f[k])) << "atom " << id << " field " << k;
  for (int i : {kGasT, kSolidsT, kHeatToSolids, kGasH, kSolidsH, kBoundaryHeat}) {
    const double va = fix_vector(whole.get(), "gas", i), vb = fix_vector(second.get(), "gas", i);
    EXPECT_NEAR(vb, va, 1e-11 * std::max(std::fabs(va), 1e-3)) << "vector " << i;
  }
  EXPECT_GT(fix_vector(whole.get(), "gas", kGasT), 300.01);
}

// heat_group: particles outside it (a distributor plate in the gas group for its drag) do
// not exchange heat; an unknown group is an error.
TEST(FixFvmGasHeat, HeatGroupLimitsTheExchange)
{
  const std::string scene = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.04 0 0.08 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.02 0.04 0
create_atoms 1 single 0.02 0.02 0
set_sdph all dmean 1e-3 dvar 0 rho 1 temp 300 mass 2.5e-6
group first id 1
pair_style zero 0.01
pair_coeff * *
timestep 1e-4
fix int all sdph move no
)";
  auto lmp = make_lammps();
  commands(lmp.get(),
           scene +
               "fix gas all fvm/gas cells 4 8 rho_s 2500 bc ylo inlet 1.0 bc yhi outlet 0 "
               "energy yes c_s 8 temp_g 400 temp_bc ylo 400 heat_group first\nrun 50");
  const auto a = gather_atoms(lmp.get(), {"temp"});
  EXPECT_GT(a.at(1)[0], 310.0);
  EXPECT_EQ(a.at(2)[0], 300.0);
  auto other = make_lammps();
  commands(other.get(), scene);
  EXPECT_NE(error_message([&] {
              commands(other.get(),
                       "fix gas all fvm/gas cells 4 8 rho_s 2500 energy yes c_s 8 "
                       "heat_group nothere");
            }).find("fix fvm/gas: heat_group nothere does not exist"),
            std::string::npos);
}
