// The jet-bubbling bed of examples/jet-bed reduced (a 30 mm wide bed filled to 15 mm, the
// same 5 mm gas cells, 10 mm orifice, Wen-Yu drag and distributor), by both models: CFD-DEM
// of every grain (in.dem, 1350 GRANULAR spheres in a 3 mm periodic slab) and SDPH (in.sdph,
// one particle per cell).  Checks what must agree between the two without a long run
// (issue 18): before the jump the bed's weight is carried by the gas and the floor, and
// both models inject exactly the gas that the distributor and the orifice let in; and the
// DEM pour (in.dem start pour) keeps the inventory and settles into a bed that is carried.
#include "lammps_fixture.h"

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

using namespace sdph_test;

namespace {

constexpr double kWidth = 0.03, kOrifice = 0.01;    // m
constexpr double kUmf = 0.54, kVinj = 10.0;         // m/s, jet_bed.in and the inputs' default
constexpr double kRhoGas = 1.225;                   // fix fvm/gas default rho/g

double equal(LAMMPS_NS::LAMMPS *lmp, const std::string &formula)
{
  return lmp->input->variable->compute_equal(formula);
}

// Run examples/jet-bed/in.<model> on the reduced bed up to the jump (tend 0); vars override
// the reduced bed's sizes too.
Lammps run_to_jump(const std::string &model, const std::map<std::string, std::string> &vars)
{
  auto lmp = make_lammps(MPI_COMM_SELF);
  std::map<std::string, std::string> all = {
      {"width", "0.03"}, {"boxh", "0.06"}, {"hfill", "0.015"}, {"tend", "0"}, {"thermo", "125"}};
  for (const auto &[name, value] : vars) all[name] = value;
  std::string script = "variable pot index " + source_path("potentials") + "\n" +
      "variable scene index " + source_path("examples/jet-bed/jet_bed.in") + "\n" +
      "variable series index " + scratch_dir("jet_bed_" + model) + "/bubble.txt\n";
  for (const auto &[name, value] : all) script += "variable " + name + " index " + value + "\n";
  commands(lmp.get(), script);
  lmp->input->file(source_path("examples/jet-bed/in." + model).c_str());
  return lmp;
}

// Gas mass per metre of depth in through the bottom face: the distributor at U_mf over the
// width for t0, then the orifice at v_inj and the rest at U_mf for t1.
double injected(double t0, double t1)
{
  return kRhoGas * (kUmf * kWidth * t0 + (kUmf * (kWidth - kOrifice) + kVinj * kOrifice) * t1);
}

void expect_weight_carried_and_gas_injected(LAMMPS_NS::LAMMPS *lmp, double settle,
                                            const std::string &steps_after)
{
  // f_carried: (gas + floor) / weight averaged over the last 5 ms of settling
  EXPECT_NEAR(equal(lmp, "f_carried"), 1.0, 0.02);
  const double before = equal(lmp, "v_injected");
  EXPECT_NEAR(before, injected(settle, 0.0), 1e-9 * before);
  commands(lmp, "run " + steps_after);
  const double t1 = equal(lmp, "v_t");
  ASSERT_NEAR(t1, 0.002, 1e-12);
  const double after = equal(lmp, "v_injected");
  EXPECT_NEAR(after, injected(settle, t1), 1e-9 * after);
}

}    // namespace

// DEM: 0.015 s of settling at U_mf (1875 steps of 8e-6 s), then 250 steps of the jet.  The
// 5 ms mean of (gas + floor) / weight was measured 1.0100 (the floor's vibrating contacts
// keep it off 1 by about 1 %; a single step's value swings from 0.60 to 1.41).  The injected
// gas matches the inlet flux to round-off (measured relative error < 1e-12).
TEST(JetBed, DemBedWeightIsCarriedAndTheInjectedGasIsTheInletFlux)
{
  auto lmp = run_to_jump("dem", {{"settle", "0.015"}});
  EXPECT_EQ(equal(lmp.get(), "count(all)"), 1350.0);
  // per metre of depth, as SDPH's 2-D run: the solids of the simple cubic start
  const double weight = equal(lmp.get(), "v_weight");
  EXPECT_NEAR(weight, M_PI / 6 * 2500 * kWidth * 0.015 * 9.81, 1e-9 * weight);
  expect_weight_carried_and_gas_injected(lmp.get(), 0.015, "250");
}

// SDPH, one particle per cell (18 particles): the pseudo-fluid bed rings at its sound speed
// and needs 0.1 s to come to rest (at 0.015 s (gas + floor) / weight is 0.83, the bed still
// falling at 3 cm/s); at 0.1 s it was measured 1.0069.  Then 50 steps of 4e-5 s of the jet.
TEST(JetBed, SdphBedWeightIsCarriedAndTheInjectedGasIsTheInletFlux)
{
  auto lmp = run_to_jump("sdph", {{"settle", "0.1"}, {"ppc", "1"}});
  EXPECT_EQ(equal(lmp.get(), "count(grains)"), 18.0);
  const double weight = equal(lmp.get(), "v_weight");
  EXPECT_NEAR(weight, M_PI / 6 * 2500 * kWidth * 0.015 * 9.81, 1e-9 * weight);
  expect_weight_carried_and_gas_injected(lmp.get(), 0.1, "50");
}

// DEM from a poured bed (in.dem start pour, then start poured), on a bed of 4 mm of the
// lattice's inventory (30 x 3 x 4 = 360 grains: the pour's lattice of spacing 1.5 d holds
// the same count, 20 x 2 x 9).  The pour must settle (r.m.s. speed under 1 mm/s) before its
// 0.6 s limit and keep every grain through write_data and read_data; the poured bed's weight
// is then carried by the gas and the floor, as the lattice's.  Measured: settled at the
// first check after the pour's 0.2 s minimum, t = 0.204 s (r.m.s. speed 2.8e-5 m/s); 5 ms
// mean of (gas + floor) / weight 1.0002 (the gas's share only 0.095: the bed fills less than
// one 5 mm cell).  The full bed's pour (10 800 grains, 0.48 s) is too long for a test.
TEST(JetBed, DemPouredBedKeepsTheInventoryAndIsCarried)
{
  const std::string bed = scratch_dir("jet_bed_pour") + "/bed.data";
  const std::map<std::string, std::string> tiny = {{"hfill", "0.004"}, {"bed", bed}};
  {
    auto vars = tiny;
    vars["start"] = "pour";
    auto lmp = run_to_jump("dem", vars);
    EXPECT_EQ(equal(lmp.get(), "count(all)"), 360.0);
    EXPECT_LT(equal(lmp.get(), "v_vrms"), 1e-3);
    EXPECT_LT(equal(lmp.get(), "time"), 0.6 - 1e-9);
    EXPECT_NEAR(equal(lmp.get(), "zhi"), 0.06, 1e-12);    // the box cut to boxh
  }
  auto vars = tiny;
  vars["start"] = "poured";
  vars["settle"] = "0.015";
  auto lmp = run_to_jump("dem", vars);
  EXPECT_EQ(equal(lmp.get(), "count(all)"), 360.0);
  const double weight = equal(lmp.get(), "v_weight");
  EXPECT_NEAR(weight, M_PI / 6 * 2500 * kWidth * 0.004 * 9.81, 1e-9 * weight);
  expect_weight_carried_and_gas_injected(lmp.get(), 0.015, "250");
}
