// fix fvm/gas species (issue 17, grid side; PHYSICS.md section 7): the vapour mass fraction
// transported on the grid, driven through LAMMPS.  The vapour balance of a humid inlet, the
// per-face and per-patch inlet values, the mixture molar mass in the ideal-gas density, the
// VTK fields (Y and relative humidity), restart, the output vector and bad input.
#include "lammps_fixture.h"

#include "fix.h"
#include "fix_fvm_gas.h"
#include "lammps.h"
#include "modify.h"

#include "sdph_evaporation.h"
#include "sdph_fvm_energy.h"
#include "sdph_fvm_solver.h"
#include "sdph_fvm_species.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace sdph_test;

namespace {

double fix_vector(LAMMPS_NS::LAMMPS *lmp, const std::string &id, int i)
{
  const int ifix = lmp->modify->find_fix(id);
  EXPECT_GE(ifix, 0);
  return lmp->modify->fix[ifix]->compute_vector(i);
}

LAMMPS_NS::FixFVMGas *gas_fix(LAMMPS_NS::LAMMPS *lmp, const std::string &id)
{
  auto *f = dynamic_cast<LAMMPS_NS::FixFVMGas *>(lmp->modify->fix[lmp->modify->find_fix(id)]);
  EXPECT_NE(f, nullptr);
  return f;
}

// indices of the outputs of fix fvm/gas (doc/fix_fvm_gas.rst, doc/fix_fvm_gas_energy.rst)
constexpr int kMassIn = 1, kMassOut = 2, kInventory = 7, kGasT = 17;
constexpr int kVapourBox = 28, kVapourOut = 29, kVapourIn = 30, kVapourDeposited = 31;

std::string liquids()
{
  return source_path("potentials/sdph_liquids.sdph");
}

// A column with a blob of moving particles, an inlet with an orifice patch and an outlet.
const char *blob_scene = R"(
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

// the settings a restart file does not keep
const char *blob_setup = R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix int all sdph
fix 2d all enforce2d
)";

// the scene, its settings and fix fvm/gas with species plus `extra` keywords
std::string gas_fix_line(const std::string &extra)
{
  return std::string(blob_setup) +
      "fix gas all fvm/gas cells 10 15 every 2 rho/s 3060 bc ylo inlet 0.3 bc yhi outlet 0 "
      "patch ylo 0.04 0.06 1.5 energy yes c/s 800 temp/g 300 temp/bc ylo 320 species H2O " +
      liquids() + " water " + extra + "\n";
}

}    // namespace

// Humid gas (Y = 0.01) enters a column of dry gas: every output the vapour in the box equals
// (in through the inlet) - (out through the outlet) to round-off (measured 1.3e-19 kg of
// 7.3e-5 kg), the vapour in equals Y_in times the gas mass in (1.1e-15 relative: the inlet
// brings its Y and nothing else), none is deposited without evaporating particles, and the
// outputs 25-28 (another model's) read 0.
TEST(FixFvmGasSpecies, HumidInletVapourBalance)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           blob_scene + gas_fix_line("species/init 0.004 species/inlet ylo 0.01") + "run 0");
  EXPECT_EQ(gas_fix(lmp.get(), "gas")->size_vector, 36);    // 33-36: evaporation (h-evap)
  const double box0 = fix_vector(lmp.get(), "gas", kVapourBox);
  EXPECT_GT(box0, 0.0);
  double worst = 0.0, worst_in = 0.0;
  int checked = 0;
  for (int k = 0; k < 6; k++) {
    commands(lmp.get(), "run 20");
    const double box = fix_vector(lmp.get(), "gas", kVapourBox);
    const double in = fix_vector(lmp.get(), "gas", kVapourIn);
    const double out = fix_vector(lmp.get(), "gas", kVapourOut);
    worst = std::max(worst, std::fabs(box - box0 - (in - out)));
    worst_in =
        std::max(worst_in, std::fabs(in - 0.01 * fix_vector(lmp.get(), "gas", kMassIn)) / in);
    EXPECT_EQ(fix_vector(lmp.get(), "gas", kVapourDeposited), 0.0);
    for (int e = 24; e < 28; e++) EXPECT_EQ(fix_vector(lmp.get(), "gas", e), 0.0);
    checked++;
  }
  const double box = fix_vector(lmp.get(), "gas", kVapourBox);
  std::printf("[ species humid inlet ] vapour in box %.10e kg, in %.10e, out %.10e, worst "
              "balance %.2e kg, vapour in / (Y_in gas in) - 1 %.2e\n",
              box, fix_vector(lmp.get(), "gas", kVapourIn),
              fix_vector(lmp.get(), "gas", kVapourOut), worst, worst_in);
  EXPECT_EQ(checked, 6);
  EXPECT_GT(box, box0 * 1.001) << "humid gas replaces drier gas";
  EXPECT_LT(worst, 1e-12 * box);
  EXPECT_LT(worst_in, 1e-14);
  EXPECT_GT(fix_vector(lmp.get(), "gas", kVapourOut),
            1e-2 * fix_vector(lmp.get(), "gas", kVapourIn));
}

// The vapour deposited into the cells (what the evaporating particles do; here put into the
// pending field directly) enters the gas continuity as its mass source and the vapour
// balance: over a gas step the gas inventory changes by (in - out + deposited) (output 4,
// measured 1.6e-16; 8.5e-16 with rho/g ideal; at constant density all the deposited mass
// leaves, in - out + deposited = 8e-19 kg of 1e-5), and the vapour in the box by (in - out +
// deposited) to round-off (1e-21 kg); output 32 counts the deposit.
TEST(FixFvmGasSpecies, DepositedVapourIsContinuityMassSource)
{
  for (const std::string ideal : {"", "rho/g ideal 101325 0.0289647"}) {
    auto lmp = make_lammps();
    commands(lmp.get(), blob_scene + gas_fix_line("species/inlet ylo 0.01 " + ideal) + "run 4");
    auto *sp = const_cast<sdph::fvm::GasSpecies *>(gas_fix(lmp.get(), "gas")->gas_species());
    const auto &b = gas_fix(lmp.get(), "gas")->gas_solver()->block;
    const double m0 = fix_vector(lmp.get(), "gas", kInventory);
    const double net0 =
        fix_vector(lmp.get(), "gas", kMassIn) - fix_vector(lmp.get(), "gas", kMassOut);
    const double v0 = fix_vector(lmp.get(), "gas", kVapourBox);
    const double vnet0 =
        fix_vector(lmp.get(), "gas", kVapourIn) - fix_vector(lmp.get(), "gas", kVapourOut);
    const double dm = 2.5e-6;    // kg per cell, in 4 cells (a strong source: 1 % of the gas)
    for (int i = 4; i < 6; i++)
      for (int j = 4; j < 6; j++) sp->pending[b.idx(i, j, 0)] += dm;
    EXPECT_NEAR(fix_vector(lmp.get(), "gas", kVapourBox), v0 + 4 * dm, 1e-18)
        << "the waiting vapour counts in the box";
    commands(lmp.get(), "run 2");    // one gas step
    const double m1 = fix_vector(lmp.get(), "gas", kInventory);
    const double net =
        fix_vector(lmp.get(), "gas", kMassIn) - fix_vector(lmp.get(), "gas", kMassOut) - net0;
    const double v1 = fix_vector(lmp.get(), "gas", kVapourBox);
    const double vnet =
        fix_vector(lmp.get(), "gas", kVapourIn) - fix_vector(lmp.get(), "gas", kVapourOut) - vnet0;
    const double imbalance = fix_vector(lmp.get(), "gas", 3);
    std::printf("[ species mass source%s ] gas inventory change %.10e kg, in - out + deposited "
                "%.10e, imbalance (output 4) %.2e; vapour change %.10e kg, in - out + deposited "
                "%.10e\n",
                ideal.empty() ? "" : " (ideal gas)", m1 - m0, net + 4 * dm, imbalance, v1 - v0,
                vnet + 4 * dm);
    EXPECT_DOUBLE_EQ(fix_vector(lmp.get(), "gas", kVapourDeposited), 4 * dm);
    EXPECT_LT(std::fabs(imbalance), 1e-14);
    EXPECT_NEAR(m1 - m0, net + 4 * dm, 1e-14 * m1);
    EXPECT_NEAR(v1 - v0, vnet + 4 * dm, 1e-18);
    EXPECT_GT(sp->Y[b.idx(4, 4, 0)], 0.01) << "the vapour is in its cells";
  }
}

// species/inlet FACE patch P Y: the orifice's gas has its own Y; above it the column is more
// humid than beside it.  species/init sets the initial Y and the inlets' default.
TEST(FixFvmGasSpecies, InletPatchAndInitialMassFraction)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           blob_scene +
               gas_fix_line("species/init 0.002 species/inlet ylo 0.01 species/inlet ylo patch 1 "
                            "0.05") +
               "run 0");
  const auto *sp = gas_fix(lmp.get(), "gas")->gas_species();
  ASSERT_NE(sp, nullptr);
  const auto &b = gas_fix(lmp.get(), "gas")->gas_solver()->block;
  EXPECT_DOUBLE_EQ(sp->bc[sdph::fvm::face_id(1, 0)].y, 0.01);
  ASSERT_EQ(sp->bc[sdph::fvm::face_id(1, 0)].patch_y.size(), 1u);
  EXPECT_DOUBLE_EQ(sp->bc[sdph::fvm::face_id(1, 0)].patch_y[0], 0.05);
  EXPECT_DOUBLE_EQ(sp->Y[b.idx(3, 10, 0)], 0.002);
  EXPECT_DOUBLE_EQ(sp->diffusivity, 2.6e-5);
  commands(lmp.get(), "run 100");
  const double above = sp->Y[b.idx(4, 0, 0)] + sp->Y[b.idx(5, 0, 0)];
  const double beside = sp->Y[b.idx(0, 0, 0)] + sp->Y[b.idx(9, 0, 0)];
  std::printf("[ species patch ] Y above the orifice %.5f, beside it %.5f\n", above / 2,
              beside / 2);
  EXPECT_GT(above, 2.0 * beside);
  EXPECT_GT(beside / 2, 0.002);
}

// rho/g ideal with species: the density of every cell is p_ref M_mix / (R T) with the
// mixture molar mass of its Y (here the uniform initial state, to round-off), and a run keeps
// the gas mass balance with the variable mixture density.
TEST(FixFvmGasSpecies, IdealGasDensityUsesMixtureMolarMass)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           blob_scene +
               gas_fix_line("species/init 0.1 species/inlet ylo 0.0 rho/g ideal 101325 "
                            "0.0289647") +
               "run 0");
  const auto &s = *gas_fix(lmp.get(), "gas")->gas_solver();
  const double m_mix = 1.0 / (0.1 / 0.018015 + 0.9 / 0.0289647);
  const double expect = 101325.0 * m_mix / (8.314462618 * 300.0);
  double worst = 0.0;
  int checked = 0;
  for (int j = 0; j < 15; j++)
    for (int i = 0; i < 10; i++) {
      worst = std::max(worst, std::fabs(s.rho[s.block.idx(i, j, 0)] / expect - 1.0));
      checked++;
    }
  EXPECT_EQ(checked, 150);
  EXPECT_LT(worst, 1e-14);
  // dry gas (Y = 0) enters at 320 K
  const double dry = 101325.0 * 0.0289647 / (8.314462618 * 320.0);
  EXPECT_NEAR(s.bc[sdph::fvm::face_id(1, 0)].density, dry, 1e-12);
  const double m0 = fix_vector(lmp.get(), "gas", kInventory);
  const double net0 =
      fix_vector(lmp.get(), "gas", kMassIn) - fix_vector(lmp.get(), "gas", kMassOut);
  commands(lmp.get(), "run 40");
  const double m1 = fix_vector(lmp.get(), "gas", kInventory);
  const double net =
      fix_vector(lmp.get(), "gas", kMassIn) - fix_vector(lmp.get(), "gas", kMassOut) - net0;
  std::printf("[ species ideal gas ] rho %.8f kg/m3 (M_mix %.7f), inventory change %.6e kg, in - "
              "out %.6e kg\n",
              expect, m_mix, m1 - m0, net);
  EXPECT_NEAR(m1 - m0, net, 1e-8 * m1);
}

// The VTK piece holds Y_H2O and RH_H2O = X_v p_abs / p_sat(T_g) of every cell.
TEST(FixFvmGasSpecies, VtkWritesMassFractionAndHumidity)
{
  const std::string dir = scratch_dir("fvm_species_vtk");
  auto lmp = make_lammps();
  commands(lmp.get(),
           blob_scene + gas_fix_line("species/init 0.01 vtk 10 " + dir + "/gas") + "run 10");
  const auto *sp = gas_fix(lmp.get(), "gas")->gas_species();
  const auto *e = gas_fix(lmp.get(), "gas")->gas_energy();
  const auto &b = gas_fix(lmp.get(), "gas")->gas_solver()->block;
  auto read = [&](const std::string &name) {
    std::ifstream in(dir + "/gas_10_0.vti");
    EXPECT_TRUE(in.good());
    std::string line;
    std::vector<double> v;
    bool inside = false;
    while (std::getline(in, line)) {
      if (line.find("Name=\"" + name + "\"") != std::string::npos) {
        inside = true;
        continue;
      }
      if (!inside) continue;
      if (line.find("</DataArray>") != std::string::npos) break;
      v.push_back(std::stod(line));
    }
    return v;
  };
  const auto y = read("Y_H2O"), rh = read("RH_H2O");
  ASSERT_EQ(y.size(), 150u);
  ASSERT_EQ(rh.size(), 150u);
  sdph::LiquidProperties water;
  water.molar_mass = 0.018015;
  water.antoine_a = 10.196;
  water.antoine_b = 1730.63;
  water.antoine_c = -39.724;
  std::size_t n = 0;
  for (int j = 0; j < 15; j++)
    for (int i = 0; i < 10; i++, n++) {
      const std::size_t c = b.idx(i, j, 0);
      EXPECT_NEAR(y[n], sp->Y[c], 1e-9 * sp->Y[c]);
      const double x = (sp->Y[c] / 0.018015) / (sp->Y[c] / 0.018015 + (1 - sp->Y[c]) / 0.0289647);
      const double psat = std::pow(10.0, 10.196 - 1730.63 / (-39.724 + e->T[c]));
      EXPECT_NEAR(rh[n], x * 101325.0 / psat, 1e-8 * rh[n]);
    }
  // 1 % by mass at ~300 K is about 46 % relative humidity
  EXPECT_NEAR(rh[70], 0.46, 0.05);
  std::ifstream pvti(dir + "/gas_10.pvti");
  const std::string text((std::istreambuf_iterator<char>(pvti)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Name=\"RH_H2O\"/>\n<PDataArray type=\"Float64\" Name=\"velocity\""),
            std::string::npos);
}

// A run split by write_restart / read_restart (between gas steps) continues exactly like the
// unbroken run: Y, its totals and the ideal-gas mixture density are in the restart file
// (measured: Y identical, the totals to 1e-16).
TEST(FixFvmGasSpecies, RestartSplitRunMatchesUnbrokenRun)
{
  const std::string setup = gas_fix_line("species/init 0.003 species/inlet ylo 0.01 species/inlet "
                                         "ylo patch 1 0.04 rho/g ideal 101325 0.0289647");
  std::string scene = blob_scene;
  const auto [whole, second] = unbroken_and_restarted(
      scene, setup, 61, 31, scratch_dir("fvm_species_restart") + "/species.restart");
  expect_same_atoms(whole.get(), second.get(), {"temp", "x", "vx", "vy"}, 1e-12, 1e-3);
  for (int i : {kMassIn, kMassOut, kInventory, kGasT, kVapourBox, kVapourIn, kVapourOut}) {
    const double va = fix_vector(whole.get(), "gas", i), vb = fix_vector(second.get(), "gas", i);
    EXPECT_NEAR(vb, va, 1e-12 * std::max(std::fabs(va), 1e-9)) << "vector " << i;
  }
  const auto *ya = gas_fix(whole.get(), "gas")->gas_species();
  const auto *yb = gas_fix(second.get(), "gas")->gas_species();
  const auto &b = gas_fix(whole.get(), "gas")->gas_solver()->block;
  double worst = 0.0;
  for (int j = 0; j < 15; j++)
    for (int i = 0; i < 10; i++) {
      const std::size_t c = b.idx(i, j, 0);
      worst = std::max(worst, std::fabs(ya->Y[c] - yb->Y[c]));
    }
  std::printf("[ species restart ] largest Y difference %.2e, vapour in box %.10e kg\n", worst,
              fix_vector(whole.get(), "gas", kVapourBox));
  EXPECT_LT(worst, 1e-14);
  EXPECT_GT(fix_vector(whole.get(), "gas", kVapourIn), 0.0);
}

// A restart file written without species does not load into a fix with species (and the
// other way round): the error names the settings.
TEST(FixFvmGasSpecies, RestartWithOtherSpeciesSettingsIsRejected)
{
  const std::string file = scratch_dir("fvm_species_restart_mismatch") + "/plain.restart";
  {
    auto lmp = make_lammps();
    commands(lmp.get(),
             blob_scene + std::string(blob_setup) +
                 "fix gas all fvm/gas cells 10 15 rho/s 3060 bc ylo inlet 0.3 bc yhi outlet 0 "
                 "energy yes c/s 800\nrun 2\nwrite_restart " +
                 file);
  }
  auto lmp = make_lammps();
  const std::string message = error_message([&] {
    commands(lmp.get(), "read_restart " + file + "\n" + gas_fix_line("") + "run 2");
  });
  EXPECT_NE(message.find("fix fvm/gas: restart file has a different grid (or other energy / "
                         "species / rho/g ideal settings)"),
            std::string::npos)
      << message;
}

namespace {
std::string bad_species_message(const std::string &args)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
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
)");
  return error_message([&] {
    commands(lmp.get(), "fix gas all fvm/gas cells 4 8 rho/s 2500 " + args + "\nrun 0");
  });
}
}    // namespace

// Bad input gives a clear error naming the command and keyword.
TEST(FixFvmGasSpecies, BadInputIsRejected)
{
  const std::string open = "bc ylo inlet 1.0 bc yhi outlet 0 ";
  const std::string energy = open + "energy yes c/s 800 ";
  const std::string water = "species H2O " + liquids() + " water ";
  auto has = [](const std::string &message, const std::string &part) {
    EXPECT_NE(message.find(part), std::string::npos) << message;
  };
  has(bad_species_message(open + water), "fix fvm/gas: species H2O needs energy yes");
  has(bad_species_message("energy yes c/s 800 " + water),
      "fix fvm/gas: species H2O needs an outlet");
  has(bad_species_message(energy + water + "species/init 1.5"),
      "fix fvm/gas: species/init: the vapour mass fraction 1.5 must be in [0,1]");
  has(bad_species_message(energy + water + "species/inlet ylo -0.1"),
      "fix fvm/gas: species/inlet: the vapour mass fraction -0.1 must be in [0,1]");
  has(bad_species_message(energy + water + "species/inlet zlo 0.1"),
      "fix fvm/gas: species/inlet: unknown face zlo");
  has(bad_species_message(energy + water + "species/inlet yhi 0.1"),
      "fix fvm/gas: species/inlet yhi: the face is not an inlet");
  has(bad_species_message(energy + water + "species/inlet ylo patch 1 0.1"),
      "fix fvm/gas: species/inlet ylo patch 1: there are only 0 patches");
  has(bad_species_message(energy + "species/init 0.1"),
      "fix fvm/gas: keyword species/init needs the keyword species");
  has(bad_species_message(energy + "species H2O " + liquids() + " mercury"),
      "fix fvm/gas: species H2O: file " + liquids() + ": no liquid mercury in liquids file");
  has(bad_species_message(energy + "species H2O nowhere.sdph water"),
      "fix fvm/gas: species H2O: cannot open liquids file nowhere.sdph");
  has(bad_species_message(energy + "species H2O " + liquids()),
      "fix fvm/gas: keyword species needs 3 value(s)");
  // a liquid whose vapour diffusivity is negative
  const std::string dir = scratch_dir("fvm_species_bad_liquid");
  {
    std::ofstream out(dir + "/bad.sdph");
    out << "# name M rho_l h_fg A B C T_vap T_bp D_v c_pv\n"
           "water  0.018015  998  2.257e6  10.196  1730.63  -39.724  273.15  373.15  -2.6e-5  "
           "1996\n";
  }
  has(bad_species_message(energy + "species H2O " + dir + "/bad.sdph water"),
      "fix fvm/gas: species H2O: file " + dir + "/bad.sdph: liquid water:");
  EXPECT_EQ(bad_species_message(energy + water + "species/inlet ylo 0.01"), "");
}
