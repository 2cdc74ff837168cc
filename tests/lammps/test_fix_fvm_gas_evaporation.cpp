// fix fvm/gas with wet groups (issue 17, PHYSICS.md section 7): the evaporating group
// (atom_style sdph fvol0 > 0) with species, its physics (d^2-law, wet bulb), the conservation
// of water and enthalpy, the dry core, restarts, and bad input.
#include "lammps_fixture.h"

#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include "sdph_evaporation.h"
#include "sdph_grains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace sdph_test;

namespace {

std::string error_of(const std::string &script)
{
  auto lmp = make_lammps();
  return error_message([&] {
    commands(lmp.get(), script);
  });
}

// One wet group (20 % water) in a closed 2-D box of still gas.
std::string wet_box(const std::string &fix_keywords)
{
  return R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p p p
region box block 0 0.02 0 0.02 -0.001 0.001
create_box 1 box
create_atoms 1 single 0.01 0.01 0
set_sdph all ngrain 10 dmean 1e-3 dvar 0 rho 500 temp 330 fvol0 0.2 mass/wet 2500 998
pair_style zero 0.01
pair_coeff * *
timestep 1e-4
fix gas all fvm/gas cells 4 4 rho/s 2500 energy yes c/s 840 )" +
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
