// fix fvm/gas with wet groups (issue 17, PHYSICS.md section 7): the evaporating group
// (atom_style sdph fvol0 > 0) with species, its physics (d^2-law, wet bulb), the conservation
// of water and enthalpy, the dry core, restarts, and bad input.
#include "lammps_fixture.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "sdph_evaporation.h"
#include "sdph_grains.h"
#include "sdph_heat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace sdph_test;

namespace {

// indices of the outputs of fix fvm/gas (doc/fix_fvm_gas.rst, doc/fix_fvm_gas_energy.rst)
constexpr int kGasH = 20, kSolidsH = 21, kBoundaryHeat = 22, kVapourBox = 28, kVapourOut = 29,
              kVapourIn = 30, kLiquidLeft = 32, kLatentHeld = 33, kClips = 34, kBoiling = 35;

double fix_vector(LAMMPS_NS::LAMMPS *lmp, int i)
{
  return lmp->modify->fix[lmp->modify->find_fix("gas")]->compute_vector(i);
}

std::string water_file()
{
  return source_path("potentials/sdph_liquids.sdph");
}

// A liquids file in a scratch folder with one line `line`; returns its path.
std::string liquid_file(const std::string &name, const std::string &line)
{
  const std::string path = scratch_dir("evaporation_" + name) + "/liquids.sdph";
  std::ofstream(path) << "# test liquid\n" << line << "\n";
  return path;
}

// water of potentials/sdph_liquids.sdph with the latent heat h_fg replaced
std::string water_with_latent_heat(const std::string &name, double latent_heat)
{
  return liquid_file(name,
                     "water 0.018015 998 " + std::to_string(latent_heat) +
                         " 10.196 1730.63 -39.724 273.15 373.15 2.6e-5 1996");
}

std::string error_of(const std::string &script)
{
  auto lmp = make_lammps();
  return error_message([&] {
    commands(lmp.get(), script);
  });
}

// One wet group (20 % water) in a 2-D box of still gas with an outlet.
std::string wet_box(const std::string &fix_keywords)
{
  return R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.02 0 0.02 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.01 0.01 0
set_sdph all ngrain 10 dmean 1e-3 dvar 0 rho 500 temp 330 fvol0 0.2 mass/wet 2500 998
pair_style zero 0.01
pair_coeff * *
timestep 1e-4
fix gas all fvm/gas cells 4 4 rho/s 2500 bc yhi outlet 0 energy yes c/s 840 )" +
      fix_keywords + R"(
fix int all sdph move no
)";
}

}    // namespace

// Wet atoms need the liquid: without species (or energy) the run stops naming the atom.
TEST(FixFvmGasEvaporation, WetAtomWithoutLiquidDataIsAnError)
{
  const std::string message = error_of(wet_box("temp/g 400") + "run 1");
  EXPECT_NE(message.find("fix fvm/gas: atom 1 is wet (fvol0 0.2) but there is no liquid data for "
                         "its evaporation"),
            std::string::npos)
      << message;
}

namespace {

// d^2-law scene: one group of pure-liquid grains (fvol0 1, d_0 100 um) at 330 K held still in
// still dry gas at 330 K, an outlet on yhi for the vapour's volume.  The test liquid has h_fg =
// 1 J/kg and c_s = c_p,g, so the latent heat L = h_fg takes 1e-3 K over the run: the grains
// stay at 330 K with no heat from the gas (PHYSICS.md 7: "held at fixed temperature").  Large
// cells and 0.01 grains keep the vapour near the grains dilute and the gas still: the flow that
// carries the vapour's volume to the outlet enters Sh through Re^(1/2), with 1 grain in 2-D it
// gave Sh 0.3 % above 2.
std::string d2_scene(int dim, const std::string &liquids)
{
  const std::string box = dim == 3 ? "region box block 0 0.04 0 0.04 0 0.04\n"
                                   : "dimension 2\nregion box block 0 0.2 0 0.2 -0.001 0.001\n";
  const std::string centre = dim == 3 ? "0.02 0.02 0.02" : "0.1 0.1 0";
  const std::string cells = dim == 3 ? "4 4 4" : "4 4";
  return "units si\n" + box.substr(0, box.find("region")) +
      "atom_style sdph\natom_modify map array\nboundary p f p\n" + box.substr(box.find("region")) +
      "create_box 1 box\ncreate_atoms 1 single " + centre + "\n" +
      "set_sdph all ngrain 0.01 dmean 1e-4 dvar 0 rho 1 temp 330 fvol0 1 mass/wet 2500 998\n"
      "pair_style zero 0.01\npair_coeff * *\ntimestep 1e-4\n"
      "fix gas all fvm/gas cells " +
      cells +
      " every 10 rho/s 2500 bc yhi outlet 0 energy yes c/s 1006.43 temp/g 330 species H2O " +
      liquids + " water\nfix int all sdph move no\n" + (dim == 2 ? "fix 2d all enforce2d\n" : "");
}

// d^2(t) against d_0^2 - 8 D_v M_w p_sat(T_s) t / (rho_l R T_s) until 90 % of the mass is
// gone, every 200 steps (at least 15 checks), within `tolerance` relative.
void expect_d2_law(int dim, double tolerance)
{
  const std::string liquids = water_with_latent_heat("d2_" + std::to_string(dim), 1.0);
  auto lmp = make_lammps();
  commands(lmp.get(), d2_scene(dim, liquids) + "run 0");
  sdph::LiquidProperties w{"water", 0.018015, 998,    1.0,    10.196, 1730.63,
                           -39.724, 273.15,   373.15, 2.6e-5, 1996};
  const double m0 = gather_atoms(lmp.get(), {"mass"}).at(1)[0];
  double worst = 0.0, mass_left = 1.0, temp = 0.0;
  int checks = 0, steps = 0;
  while (mass_left > 0.1 && checks < 100) {
    commands(lmp.get(), "run 200");
    steps += 200;
    const auto a = gather_atoms(lmp.get(), {"mass", "dmean", "temp"}).at(1);
    const double law = sdph::d2_law_diameter_squared(w, 1e-4, 330.0, steps * 1e-4);
    mass_left = a[0] / m0;
    temp = a[2];
    if (mass_left < 0.1) break;
    worst = std::max(worst, std::fabs(a[1] * a[1] / law - 1.0));
    EXPECT_NEAR(a[1] * a[1] / law, 1.0, tolerance)
        << "at " << steps << " steps, mass left " << mass_left;
    checks++;
  }
  std::printf("[ d2-law %d-D ] %d checks over %d steps (mass left %.3f), worst |d^2/law - 1| "
              "%.3e, T_s %.6f K, vapour in box %.4e kg + out %.4e kg\n",
              dim, checks, steps, mass_left, worst, temp, fix_vector(lmp.get(), kVapourBox),
              fix_vector(lmp.get(), kVapourOut));
  EXPECT_GE(checks, 15);
  EXPECT_LT(mass_left, 0.11) << "the run must reach 90 % of the mass gone";
  EXPECT_NEAR(temp, 330.0, 0.01);
}

}    // namespace

// measured worst 4.1e-4 (3-D), 2.5e-3 (2-D, at 89 % of the mass gone)
TEST(FixFvmGasEvaporation, PureLiquidGrainFollowsTheD2Law3D)
{
  expect_d2_law(3, 2e-3);
}

TEST(FixFvmGasEvaporation, PureLiquidGrainFollowsTheD2Law2D)
{
  expect_d2_law(2, 0.01);
}

// A wet group (20 % water, d 0.3 mm, c_s 84 J/kg/K so that it settles in ~0.02 s) held in a
// steady stream of dry gas at 400 K, 1 m/s reaches the wet-bulb temperature of its own heat
// and mass transfer: h (T_g - T_wb) = k_c M_w C_s(T_wb) L(T_wb), with h = G / A (G the gas-solids
// conductance with Gunn's Nu at alpha_g = 1, A the grains' exchange area pi d per unit depth),
// k_c of Ranz-Marshall and L the latent heat of the model (Kirchhoff, sdph_evaporation.h).
// 0.01 grains per metre of depth keep the gas's cooling and humidity at the grain negligible.
TEST(FixFvmGasEvaporation, WetGroupReachesTheWetBulbTemperature)
{
  const double d = 3e-4, U = 1.0, c_s = 84.0, k_g = 0.0242, cp_g = 1006.43, mu = 1.7895e-5,
               rho_g = 1.225, tg = 400.0;
  auto lmp = make_lammps();
  commands(lmp.get(),
           R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.04 0 0.08 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.02 0.04 0
set_sdph all ngrain 0.01 dmean 3e-4 dvar 0 rho 1 temp 330 fvol0 0.2 mass/wet 2500 998
pair_style zero 0.01
pair_coeff * *
timestep 1e-4
fix gas all fvm/gas cells 4 8 rho/s 2500 bc ylo inlet 1.0 bc yhi outlet 0 energy yes c/s 84 temp/g 400 temp/bc ylo 400 species H2O )" +
               water_file() + R"( water
fix int all sdph move no
fix 2d all enforce2d
)");
  const sdph::LiquidProperties w{"water", 0.018015, 998,    2.257e6, 10.196, 1730.63,
                                 -39.724, 273.15,   373.15, 2.6e-5,  1996};
  const double re = rho_g * d * U / mu;
  const double nu = sdph::gunn_nusselt(1.0, re, sdph::prandtl_number(cp_g, mu, k_g));
  const double vs = M_PI * d * d / 4.0;
  const double h = sdph::particle_heat_conductance(k_g, 1.0, nu, vs, d) / (M_PI * d);
  const double kc = sdph::mass_transfer_coefficient(
      sdph::ranz_marshall_sherwood(re, sdph::schmidt_number(mu, rho_g, w.vapour_diffusivity)),
      w.vapour_diffusivity, d);
  // the balance with the latent heat at T_wb: a fixed point, 5 passes (converged to 1e-9 K)
  sdph::LiquidProperties at_wb = w;
  double twb = 0.0;
  for (int k = 0; k < 5; k++) {
    const sdph::WetBulb wb = sdph::wet_bulb_temperature(at_wb, h, kc, tg, 0.0);
    ASSERT_EQ(wb.error, "");
    twb = wb.temperature;
    at_wb.latent_heat = sdph::kirchhoff_latent_heat(w.latent_heat, cp_g, c_s, twb, w.boiling_temp);
  }
  commands(lmp.get(), "run 2500");
  const auto a = gather_atoms(lmp.get(), {"temp", "mliquid", "mass"}).at(1);
  std::printf("[ wet bulb ] T_s %.4f K after 0.25 s, wet-bulb %.4f K (Nu %.4f, Sh %.4f, h %.3f "
              "W/m2/K, k_c %.5f m/s), liquid left %.3f of the start\n",
              a[0], twb, nu, kc * d / w.vapour_diffusivity, h, kc,
              a[1] / (0.2 * 0.01 * sdph::wet_grain_density(2500, 998, 0.2) * vs));
  EXPECT_NEAR(a[0], twb, 0.1);    // measured 0.031 K (the issue asks 0.2 K)
  EXPECT_GT(a[1], 0.0) << "the grain must still be wet";
}

namespace {

// A column of hot dry gas (inlet 400 K, 0.3 m/s; outlet) through 20 moving wet groups: two rows
// at 330 K (diffusion), one at 385 K (boiling: held at T_bp while the gas heats them) and 600 K with
// little water (they boil dry in their first step).
const char *column_scene = R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p f p
region box block 0 0.06 0 0.12 -0.001 0.001
create_box 1 box
lattice sq 0.01
region groups block 0.005 0.055 0.03 0.06 -0.001 0.001 units box
create_atoms 1 region groups
variable t atom 330+55*(y>0.045)+215*(y>0.055)
variable f atom 0.1-0.08*(y>0.055)
variable vx atom 0.05*sin(5*id)
set_sdph all ngrain 20 dmean 1e-3 dvar 1e-8 rho 500 theta 0 temp v_t fvol0 v_f mass/wet 2500 998
velocity all set v_vx 0.02 0
)";

std::string column_setup()
{
  return std::string(R"(
pair_style zero 0.01
pair_coeff * *
neighbor 0.002 bin
timestep 1e-4
fix gas all fvm/gas cells 6 12 every 2 tol 1e-10 rho/s 2500 bc ylo inlet 0.3 bc yhi outlet 0 energy yes c/s 840 temp/g 400 temp/bc ylo 400 species H2O )") +
      water_file() + R"( water
fix int all sdph
fix 2d all enforce2d
)";
}

double water_total(LAMMPS_NS::LAMMPS *lmp)
{
  return fix_vector(lmp, kLiquidLeft) + fix_vector(lmp, kVapourBox) + fix_vector(lmp, kVapourOut) -
      fix_vector(lmp, kVapourIn);
}

double enthalpy_total(LAMMPS_NS::LAMMPS *lmp)
{
  return fix_vector(lmp, kGasH) + fix_vector(lmp, kSolidsH) + fix_vector(lmp, kLatentHeld) -
      fix_vector(lmp, kBoundaryHeat);
}

double solids_mass(LAMMPS_NS::LAMMPS *lmp)
{
  double m = 0.0;
  for (const auto &[id, a] : gather_atoms(lmp, {"mass"})) m += a[0];
  return m;
}

}    // namespace

// Water (liquid in the groups + vapour in the box + vapour out - vapour in) and total enthalpy
// (gas + solids + the latent heat held by the vapour released - heat in through the
// boundaries) stay constant to 1e-10 over 4 runs of 51 steps with evaporation and boiling;
// the solids lose exactly the liquid they release; the hot groups dry to their cores (mass n
// (1 - f_v0) m_0, dmean and dvar of the core volume with sqrt(dvar)/dmean kept) and no group
// ever holds less than its core.
TEST(FixFvmGasEvaporation, WaterAndEnthalpyAreConservedAndTheCoreStays)
{
  auto lmp = make_lammps();
  // the budget starts after the first gas step (step 2): before it the cells' gas fraction is
  // not yet a state (each coupling's is taken as the previous one), so the volume the shrinking
  // grains free is counted as gas without a flux (measured +2.3 J at step 1 with hot groups)
  commands(lmp.get(), column_scene + column_setup() + "run 0");
  const auto start = gather_atoms(lmp.get(), {"mass", "ngrain", "mgrain0", "fvol0", "dmean"});
  const double liquid0 = fix_vector(lmp.get(), kLiquidLeft), solids0 = solids_mass(lmp.get());
  commands(lmp.get(), "run 2");
  const double w0 = water_total(lmp.get()), e0 = enthalpy_total(lmp.get());
  int boiling_seen = 0;
  for (int k = 0; k < 4; k++) {
    commands(lmp.get(), "run 51");
    boiling_seen = std::max(boiling_seen, static_cast<int>(fix_vector(lmp.get(), kBoiling)));
    EXPECT_NEAR(water_total(lmp.get()), w0, 1e-10 * w0) << "after " << 51 * (k + 1) << " steps";
    EXPECT_NEAR(enthalpy_total(lmp.get()), e0, 1e-10 * e0) << "after " << 51 * (k + 1);
  }
  const double released = liquid0 - fix_vector(lmp.get(), kLiquidLeft);
  const double dsolids = solids0 - solids_mass(lmp.get());
  std::printf("[ evaporation budget ] water %.10e kg, drift %.3e (relative %.2e); enthalpy "
              "%.10e J, drift %.3e (relative %.2e); released %.4e kg of %.4e, solids lost "
              "%.4e kg, vapour out %.4e kg, latent heat held %.4e J, boiling groups %d, clips "
              "%g\n",
              w0, water_total(lmp.get()) - w0, (water_total(lmp.get()) - w0) / w0, e0,
              enthalpy_total(lmp.get()) - e0, (enthalpy_total(lmp.get()) - e0) / e0, released,
              liquid0, dsolids, fix_vector(lmp.get(), kVapourOut),
              fix_vector(lmp.get(), kLatentHeld), boiling_seen, fix_vector(lmp.get(), kClips));
  EXPECT_GT(released, 0.05 * liquid0);
  EXPECT_GT(boiling_seen, 0);
  EXPECT_NEAR(dsolids, released, 1e-12 * solids0);

  const auto end = gather_atoms(lmp.get(), {"mass", "mliquid", "dmean", "dvar", "temp"});
  int dried = 0;
  for (const auto &[id, a] : end) {
    const auto &s = start.at(id);
    const double core = s[1] * (1.0 - s[3]) * s[2];
    EXPECT_GE(a[0], core * (1.0 - 1e-14)) << "atom " << id << " lost more than its liquid";
    EXPECT_NEAR(std::sqrt(a[3]) / a[2], 0.1, 1e-12);
    if (a[1] > 0.0) continue;
    dried++;
    EXPECT_NEAR(a[0], core, 1e-14 * core);
    const double core_volume = (1.0 - s[3]) * s[2] / 2500.0;
    EXPECT_NEAR(sdph::mean_grain_volume(a[2], a[3], 2), core_volume, 1e-12 * core_volume);
    EXPECT_GT(a[4], 373.15);
  }
  EXPECT_EQ(dried, 5) << "the row at 600 K dries";
}

// A run split by write_restart / read_restart continues like the unbroken one: masses,
// temperatures, sizes and the outputs of evaporation (measured: within 4e-16 relative, not bit
// for bit; tolerance 3e-15).
TEST(FixFvmGasEvaporation, RestartSplitEqualsUnbrokenRun)
{
  const auto [whole, second] =
      unbroken_and_restarted(column_scene, column_setup(), 61, 31,
                             scratch_dir("evaporation_restart") + "/evaporation.restart");
  expect_same_atoms(whole.get(), second.get(), {"mass", "temp", "dmean", "dvar", "rho", "vx"},
                    3e-15, 1e-300);
  for (int k : {kLiquidLeft, kLatentHeld, kVapourBox, kVapourOut})
    EXPECT_NEAR(fix_vector(second.get(), k), fix_vector(whole.get(), k),
                3e-15 * std::fabs(fix_vector(whole.get(), k)))
        << "output " << k + 1;
}

// Bad wet state or liquid data: each a clear error naming the command and keyword or atom.
TEST(FixFvmGasEvaporation, BadInputGivesNamedErrors)
{
  const std::string run = "run 1";
  // a wet group without mgrain0 (fvol0 set, mass/wet not)
  std::string scene = wet_box("temp/g 400 species H2O " + water_file() + " water");
  scene.replace(scene.find("mass/wet 2500 998"), 17, "mass 1e-5");
  std::string message = error_of(scene + run);
  EXPECT_NE(message.find("fix fvm/gas: wet atom 1 (set_sdph fvol0, mgrain0): a wet group (fvol0 "
                         "0.2) needs mgrain0 > 0 (got 0)"),
            std::string::npos)
      << message;
  // a grain size that is not that of its core and liquid (dmean changed after mass/wet)
  message = error_of(wet_box("temp/g 400 species H2O " + water_file() + " water") +
                     "set_sdph all dmean 1.1e-3\n" + run);
  EXPECT_NE(message.find("is not that of its core and liquid"), std::string::npos) << message;
  // fix sdph before fix fvm/gas
  scene = wet_box("temp/g 400 species H2O " + water_file() + " water");
  scene.replace(scene.find("fix int all sdph move no"), 24, "");
  scene.insert(scene.find("fix gas"), "fix int all sdph move no\n");
  message = error_of(scene + run);
  EXPECT_NE(message.find("fix fvm/gas: with evaporation define fix fvm/gas before fix int (sdph)"),
            std::string::npos)
      << message;
  // liquid data: a boiling point below the vaporisation temperature, a liquid not in the file
  const std::string bad = liquid_file(
      "bad_boiling", "water 0.018015 998 2.257e6 10.196 1730.63 -39.724 273.15 260 2.6e-5 1996");
  message = error_of(wet_box("temp/g 400 species H2O " + bad + " water") + run);
  EXPECT_NE(message.find("boiling temperature T_bp 260 K must exceed the vaporisation temperature "
                         "T_vap 273.15 K"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("species"), std::string::npos) << message;
  message = error_of(wet_box("temp/g 400 species H2O " + water_file() + " ethanol") + run);
  EXPECT_NE(message.find("no liquid ethanol in liquids file"), std::string::npos) << message;
}

// A fixed bed of wet and dry groups at 380-420 K with conduction between them (pair sdph/ktgf)
// under gas at 500 K, the dry ones heating the wet ones, which boil: the temperature rates of the pair, rescaled with the mass at each evaporation, keep
// the total enthalpy with latent heat constant to 1e-10 from the first gas step on.
TEST(FixFvmGasEvaporation, EnthalpyIsConservedWithConductionBetweenWetGroups)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 12 0 24 -0.5 0.5
create_box 1 box
region bed block 0 12 0 6 -0.5 0.5
create_atoms 1 region bed
variable t atom 400+20*sin(3*id)
variable f atom 0.05*(id%2)
set_sdph all ngrain 300 dmean 1e-3 dvar 0 theta 0 temp v_t fvol0 v_f mass/wet 3060 998 rho $(0.45*3060)
pair_style sdph/ktgf 0.00684
pair_coeff * * 3060 0.9 30 0.63 840 50.0
timestep 1e-4
fix gas all fvm/gas cells 6 12 tol 1e-10 every 2 bc ylo inlet 0.05 bc yhi outlet 0 energy yes temp/g 500 temp/bc ylo 500 species H2O )" +
               water_file() + R"( water
fix int all sdph move no
run 2
)");
  const double e0 = enthalpy_total(lmp.get()), w0 = water_total(lmp.get());
  const double liquid0 = fix_vector(lmp.get(), kLiquidLeft);
  int boiling = 0;
  for (int k = 0; k < 3; k++) {
    commands(lmp.get(), "run 51");
    boiling = std::max(boiling, static_cast<int>(fix_vector(lmp.get(), kBoiling)));
    EXPECT_NEAR(enthalpy_total(lmp.get()), e0, 1e-10 * e0) << "after " << 51 * (k + 1);
    EXPECT_NEAR(water_total(lmp.get()), w0, 1e-10 * w0);
  }
  const double e = enthalpy_total(lmp.get());
  std::printf("[ evaporation with conduction ] enthalpy %.10e J, drift %.3e (relative %.2e), "
              "liquid released %.4e of %.4e kg, boiling groups %d\n",
              e0, e - e0, (e - e0) / e0, liquid0 - fix_vector(lmp.get(), kLiquidLeft), liquid0,
              boiling);
  EXPECT_GT(std::fabs(liquid0 - fix_vector(lmp.get(), kLiquidLeft)), 1e-4 * liquid0);
  EXPECT_GT(boiling, 10);
}
