// The wet state of atom_style sdph (issue 17, PHYSICS.md section 7): the per-atom initial
// grain mass mgrain0 and volatile fraction fvol0, set_sdph (with validation and mass/wet),
// compute property/atom (mliquid), restart files; data files keep their Atoms line.
#include "lammps_fixture.h"

#include "atom.h"
#include "force.h"
#include "lammps.h"
#include "pair.h"

#include "sdph_evaporation.h"
#include "sdph_grains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace sdph_test;

namespace {

// A small periodic 3-D box of 48 SDPH atoms, wet with a volatile fraction that differs
// from atom to atom (0 for every fourth: dry groups beside wet ones).
const char *wet_bed = R"(
units si
atom_style sdph
atom_modify map array
boundary p p p
lattice sc 0.01
region box block 0 4 0 4 0 3
create_box 1 box
create_atoms 1 box
variable f atom 0.1*(1+sin(id))*(id%4>0)
variable d atom 1e-3*(1+0.1*cos(id))
set_sdph all rho 1200 ngrain 100 dmean v_d dvar 1e-8 temp 300 fvol0 v_f mass/wet 2500 998
)";

std::string error_of(const std::string &script)
{
  auto lmp = make_lammps();
  return error_message([&] {
    commands(lmp.get(), script);
  });
}

}    // namespace

// mass/wet gives m_0 = V_g / ((1 - f)/rho_core + f/rho_l) and mass = n m_0; the liquid of a
// particle (compute property/atom mliquid) is n f_v0 m_0, 0 for the dry ones.
TEST(WetGrains, SetSDPHMakesWetGrainsAndReportsTheirLiquid)
{
  auto lmp = make_lammps();
  commands(lmp.get(), wet_bed);
  const auto atoms =
      gather_atoms(lmp.get(), {"mass", "ngrain", "dmean", "dvar", "mgrain0", "fvol0", "mliquid"});
  ASSERT_EQ(atoms.size(), 48u);
  int wet = 0;
  for (const auto &[id, a] : atoms) {
    const double f = 0.1 * (1 + std::sin(id)) * (id % 4 > 0);
    EXPECT_DOUBLE_EQ(a[5], f);
    const double volume = M_PI / 6.0 * (a[2] * a[2] * a[2] + 3.0 * a[2] * a[3]);
    const double m0 = volume / ((1 - f) / 2500.0 + f / 998.0);
    EXPECT_NEAR(a[4], m0, 1e-14 * m0) << "atom " << id;
    EXPECT_NEAR(a[0], 100 * m0, 1e-14 * a[0]);
    EXPECT_NEAR(a[6], 100 * f * m0, 1e-12 * a[0]) << "liquid of atom " << id;
    // the core volume the evaporation unit derives is the grain's minus its liquid
    const sdph::WetGrain g = sdph::wet_grain_of_particle(a[0], a[1], a[4], f, 2500.0);
    EXPECT_NEAR(sdph::wet_grain_volume(g, 998.0), volume, 1e-12 * volume);
    if (f > 0) wet++;
  }
  EXPECT_EQ(wet, 36);
  // plain mgrain0 and fvol0 set the fields as they are
  commands(lmp.get(), "set_sdph all mgrain0 2e-6 fvol0 0.25");
  const auto after = gather_atoms(lmp.get(), {"mgrain0", "fvol0"});
  EXPECT_EQ(after.at(7)[0], 2e-6);
  EXPECT_EQ(after.at(7)[1], 0.25);
}

// The wet state survives write_restart / read_restart bit for bit; write_data / read_data
// keep the old Atoms line, so the wet state is not in data files (set it again).
TEST(WetGrains, RestartKeepsTheWetStateDataFilesDoNot)
{
  const std::string dir = scratch_dir("wet_grains_restart");
  auto writer = make_lammps();
  commands(writer.get(), wet_bed);
  commands(writer.get(), "write_restart " + dir + "/wet.restart\nwrite_data " + dir + "/wet.data");
  auto reader = make_lammps();
  commands(reader.get(), "read_restart " + dir + "/wet.restart");
  expect_same_atoms(writer.get(), reader.get(), {"mass", "mgrain0", "fvol0", "mliquid", "dmean"},
                    0.0, 0.0);
  auto from_data = make_lammps();
  commands(from_data.get(),
           "units si\natom_style sdph\natom_modify map array\nread_data " + dir + "/wet.data");
  const auto atoms = gather_atoms(from_data.get(), {"mass", "mgrain0", "fvol0", "mliquid"});
  ASSERT_EQ(atoms.size(), 48u);
  for (const auto &[id, a] : atoms) {
    EXPECT_GT(a[0], 0.0);
    EXPECT_EQ(a[1], 0.0) << "atom " << id;
    EXPECT_EQ(a[2], 0.0);
    EXPECT_EQ(a[3], 0.0);
  }
}

// atom_style sdph wet: the Atoms section carries mgrain0 fvol0 (after temp), so write_data /
// read_data keep the wet state bit for bit; a bad value in the file, a dry data file read
// with wet, and an unknown atom_style argument are errors.
TEST(WetGrains, AtomStyleWetKeepsTheWetStateInDataFiles)
{
  const std::string dir = scratch_dir("wet_grains_data");
  std::string script = wet_bed;
  const std::string plain = "atom_style sdph\n";
  script.replace(script.find(plain), plain.size(), "atom_style sdph wet\n");
  auto writer = make_lammps();
  commands(writer.get(), script);
  commands(writer.get(), "write_data " + dir + "/wet.data");
  auto reader = make_lammps();
  commands(reader.get(),
           "units si\natom_style sdph wet\natom_modify map array\nread_data " + dir + "/wet.data");
  const auto atoms = gather_atoms(reader.get(), {"mgrain0", "fvol0"});
  ASSERT_EQ(atoms.size(), 48u);
  int wet = 0;
  for (const auto &[id, a] : atoms) wet += a[1] > 0.0;
  EXPECT_EQ(wet, 36);    // every fourth atom is dry
  expect_same_atoms(writer.get(), reader.get(),
                    {"mass", "dmean", "dvar", "temp", "mgrain0", "fvol0", "mliquid"}, 0.0, 0.0);
  // a data file of the dry style has two columns fewer
  auto dry = make_lammps();
  commands(dry.get(), wet_bed);
  commands(dry.get(), "write_data " + dir + "/dry.data");
  // LAMMPS 29Sep2021: "Incorrect atom format in data file"; 4Feb2025 names the Atoms section
  EXPECT_NE(
      error_of("units si\natom_style sdph wet\nread_data " + dir + "/dry.data").find("format"),
      std::string::npos);
  // fvol0 1.5 in the file (the column before x)
  {
    std::ifstream in(dir + "/wet.data");
    std::ofstream out(dir + "/bad.data");
    std::string line;
    bool atoms_section = false, changed = false;
    while (std::getline(in, line)) {
      if (line.rfind("Atoms", 0) == 0) atoms_section = true;
      if (line.rfind("Velocities", 0) == 0) atoms_section = false;
      std::istringstream words(line);
      std::vector<std::string> w;
      for (std::string s; words >> s;) w.push_back(s);
      if (atoms_section && !changed && w.size() == 17 && w[0] == "5") {
        w[10] = "1.5";
        line.clear();
        for (const auto &s : w) line += s + " ";
        changed = true;
      }
      out << line << "\n";
    }
    ASSERT_TRUE(changed);
  }
  EXPECT_NE(error_of("units si\natom_style sdph wet\nread_data " + dir + "/bad.data")
                .find("Invalid wet state mgrain0"),
            std::string::npos);
  EXPECT_NE(error_of("units si\natom_style sdph damp\n")
                .find("atom_style sdph: unknown argument damp (the only one is wet)"),
            std::string::npos);
}

// Out-of-range wet state: errors naming the keyword, the value and the atom; a rejected
// command leaves the atoms unchanged.
TEST(WetGrains, BadWetStateGivesNamedErrors)
{
  const std::string box = "units si\natom_style sdph\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
                          "create_atoms 1 single 0.5 0.5 0.5\n";
  auto expect_error = [&](const std::string &lines, const std::string &part) {
    const std::string message = error_of(box + lines);
    EXPECT_NE(message.find(part), std::string::npos) << lines << "\ngave: " << message;
  };
  expect_error("set_sdph all fvol0 1.5", "set_sdph fvol0: value 1.5 for atom 1 must be in [0,1]");
  expect_error("set_sdph all fvol0 -0.1", "set_sdph fvol0: value -0.1 for atom 1 must be in [0,1]");
  expect_error("set_sdph all mgrain0 -1e-6",
               "set_sdph mgrain0: value -1e-06 for atom 1 must be finite and >= 0");
  expect_error("set_sdph all fvol0 0.1 mass/wet 2500",
               "Illegal set_sdph command: keyword mass/wet expects 2 values");
  expect_error("set_sdph all dmean 1e-3 mass/wet 0 998",
               "set_sdph mass/wet: core density must be > 0 (got 0)");
  expect_error("set_sdph all dmean 1e-3 mass/wet 2500 -1",
               "set_sdph mass/wet: liquid density must be > 0 (got -1)");
  expect_error("set_sdph all fvol0 0.1 mass/wet 2500 998",
               "set_sdph mass/wet needs dmean set before it: dmean: value 0 for atom 1");

  auto lmp = make_lammps();
  commands(lmp.get(), box + "set_sdph all fvol0 0.3");
  const std::string message = error_message([&] {
    commands(lmp.get(), "set_sdph all fvol0 2");
  });
  EXPECT_NE(message.find("must be in [0,1]"), std::string::npos) << message;
  EXPECT_EQ(gather_atoms(lmp.get(), {"fvol0"}).at(1)[0], 0.3);
}

// pair sdph/ktgf takes a wet group's grain density m / (n V_g) for rho_s (alpha_s = rho /
// rho_s): a bed of wet groups on a core of 2500 kg/m3 has the solids pressure and time-step
// limit of the same bed of dry groups whose type has the wet grains' density (1921.6 kg/m3).
TEST(WetGrains, PairUsesTheGrainDensityOfWetGroups)
{
  const double rho_wet = sdph::wet_grain_density(2500.0, 998.0, 0.2);
  auto exact = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return std::string(text);
  };
  auto bed = [&](const std::string &wet_state, double type_rho_s) {
    auto lmp = make_lammps();
    commands(lmp.get(),
             "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
             "boundary p p p\nlattice sq 0.0057\nregion box block 0 6 0 6 -0.5 0.5\n"
             "create_box 1 box\ncreate_atoms 1 box\n"
             "variable th atom 1e-3*(1+0.3*sin(id))\n"
             "set_sdph all ngrain 3000 dmean 1e-4 dvar 1e-10 theta v_th temp 300 " +
                 wet_state + " rho " + exact(0.55 * rho_wet) +
                 "\npair_style sdph/ktgf 0.00684\npair_coeff * * " + exact(type_rho_s) +
                 " 0.9 30 0.63 840 50.0\ntimestep 1e-6\nfix int all sdph\nrun 0\n");
    return lmp;
  };
  auto wet = bed("fvol0 0.2 mass/wet 2500 998", 2500.0);
  auto dry = bed("mass/grains " + exact(rho_wet), rho_wet);
  int dim = 0;
  auto *pw = static_cast<double *>(wet->force->pair->extract("pressure", dim));
  auto *pd = static_cast<double *>(dry->force->pair->extract("pressure", dim));
  ASSERT_NE(pw, nullptr);
  ASSERT_EQ(wet->atom->nlocal, 36);
  double worst = 0.0;
  for (int i = 0; i < wet->atom->nlocal; i++) {
    EXPECT_GT(pd[i], 0.0);
    worst = std::max(worst, std::fabs(pw[i] / pd[i] - 1.0));
  }
  const double dt_wet = *static_cast<double *>(wet->force->pair->extract("dt_limit", dim));
  const double dt_dry = *static_cast<double *>(dry->force->pair->extract("dt_limit", dim));
  std::printf("[ wet pair ] solids pressure worst relative difference %.2e, dt limit %.6e / "
              "%.6e s\n",
              worst, dt_wet, dt_dry);
  EXPECT_LT(worst, 2e-15);    // measured 2.2e-16
  EXPECT_NEAR(dt_wet, dt_dry, 2e-15 * dt_dry);
}
