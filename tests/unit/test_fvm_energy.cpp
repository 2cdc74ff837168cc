// The LAMMPS-free gas energy equation (sdph_fvm_energy): conservation, boundedness,
// sub-cycling and the inlet condition on a column with a uniform through-flow.
#include "sdph_fvm_energy.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace sdph::fvm;

namespace {

struct Column {
  Block b;
  std::array<FaceBc, 6> bc;
  GasProperties gas;
  SolverSettings set;
  SerialExchange ex;
  explicit Column(int ny)
  {
    b.dim = 2;
    b.nglobal[0] = b.n[0] = 3;
    b.nglobal[1] = b.n[1] = ny;
    b.h[0] = 0.05;
    b.h[1] = 1.0 / ny;
    b.periodic[0] = true;
    bc[face_id(1, 0)].type = Bc::inlet;
    bc[face_id(1, 0)].velocity = 1.0;
    bc[face_id(1, 1)].type = Bc::outlet;
    set.tolerance = 1e-10;
  }
};

double enthalpy(const GasEnergy &e)
{
  return e.local_enthalpy();
}

}    // namespace

// Hot gas enters a column of cold gas: T stays within [T0, T_in] (upwind, sub-cycled when
// the step exceeds the convective limit), the enthalpy changes by exactly the heat through
// the boundary plus the deposited heat, and the column ends at the inlet temperature.
TEST(FvmEnergy, ColumnIsBoundedConservativeAndReachesInletTemperature)
{
  for (double dt : {0.01, 0.2}) {
    Column c(20);
    GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
    s.step(dt);
    std::array<ThermalBc, 6> tbc;
    tbc[face_id(1, 0)].temp = 400.0;
    GasEnergy e(s, 1000.0, 0.01, 300.0, tbc);
    int substeps = 0;
    for (int n = 0; n < 400; n++) {
      const double h0 = enthalpy(e);
      const EnergyReport r = e.step(dt);
      substeps = std::max(substeps, r.substeps);
      EXPECT_NEAR(enthalpy(e) - h0, r.boundary_heat, 1e-12 * h0) << "dt " << dt;
      for (int j = 0; j < 20; j++)
        for (int i = 0; i < 3; i++) {
          const double t = e.T[s.block.idx(i, j, 0)];
          EXPECT_GE(t, 300.0 - 1e-9);
          EXPECT_LE(t, 400.0 + 1e-9);
        }
    }
    for (int j = 0; j < 20; j++) EXPECT_NEAR(e.T[s.block.idx(0, j, 0)], 400.0, 1e-6);
    if (dt > 0.1)
      EXPECT_GE(substeps, 5) << "CFL 4 needs sub-steps";
    else
      EXPECT_EQ(substeps, 1);
    // heat deposited by particles enters as it is
    const double h0 = enthalpy(e);
    e.pending[s.block.idx(1, 10, 0)] = 50.0;
    const EnergyReport r = e.step(dt);
    EXPECT_DOUBLE_EQ(r.deposited_heat, 50.0);
    EXPECT_NEAR(enthalpy(e) - h0, r.boundary_heat + 50.0, 1e-12 * h0);
    EXPECT_GT(e.T[s.block.idx(1, 10, 0)] + e.T[s.block.idx(1, 11, 0)], 800.0);
  }
}

// An adiabatic closed box (walls all round, gas at rest) keeps a temperature step's
// enthalpy exactly while conduction smooths it towards the mean.
TEST(FvmEnergy, ClosedBoxConductionConservesEnthalpy)
{
  Block b;
  b.dim = 2;
  b.nglobal[0] = b.n[0] = 8;
  b.nglobal[1] = b.n[1] = 8;
  b.h[0] = b.h[1] = 0.01;
  std::array<FaceBc, 6> bc;
  GasProperties gas;
  SolverSettings set;
  SerialExchange ex;
  GasSolver s(b, bc, gas, set, ex);
  s.step(0.1);
  std::array<ThermalBc, 6> tbc;
  GasEnergy e(s, 1000.0, 0.5, 300.0, tbc);
  for (int j = 0; j < 8; j++)
    for (int i = 0; i < 4; i++) e.T[s.block.idx(i, j, 0)] = 400.0;
  const double h0 = enthalpy(e);
  for (int n = 0; n < 200; n++) e.step(0.05);
  EXPECT_NEAR(enthalpy(e), h0, 1e-12 * h0);
  double lo = 1e9, hi = 0;
  for (int j = 0; j < 8; j++)
    for (int i = 0; i < 8; i++) {
      lo = std::min(lo, e.T[s.block.idx(i, j, 0)]);
      hi = std::max(hi, e.T[s.block.idx(i, j, 0)]);
    }
  EXPECT_NEAR(lo, 350.0, 1.0);
  EXPECT_NEAR(hi, 350.0, 1.0);
}
