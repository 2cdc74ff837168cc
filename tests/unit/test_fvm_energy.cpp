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

// Ideal gas (low-Mach): gas entering a column at 300 K is heated by a steady source in the
// lower half.  Every step the gas mass balance holds (in - out = change of inventory
// sum alpha rho V, to 1e-10 of the inventory); at steady state the outlet temperature is
// T_in + Q / (m_dot c_p), the mass flux rho u is the same at inlet and outlet and the gas
// leaves faster in the ratio of the temperatures, u_out / u_in = T_out / T_in.
TEST(FvmEnergy, IdealGasColumnExpandsWithTemperature)
{
  const double p_ref = 101325.0, M = 0.0289647, cp = 1000.0, t_in = 300.0, U = 1.0, dt = 0.01;
  Column c(20);
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  std::array<ThermalBc, 6> tbc;
  tbc[face_id(1, 0)].temp = t_in;
  GasEnergy e(s, cp, 1e-6, t_in, tbc);
  e.set_ideal_density(s, p_ref, M);
  s.rho_old = s.rho;
  for (int d = 0; d < 3; d++) s.rho_face_old[d] = s.rho_face[d];
  e.rho_prev = s.rho;
  const double rho_in = ideal_gas_density(p_ref, M, t_in);
  EXPECT_NEAR(rho_in, 1.17660, 1e-5);
  const double area = 3 * 0.05, mdot = rho_in * U * area, q = mdot * cp * 150.0;    // W
  const double inventory0 = s.gas_mass();
  double worst = 0.0;
  for (int n = 0; n < 800; n++) {
    e.set_ideal_density(s, p_ref, M);
    const StepReport r = s.step(dt);
    EXPECT_TRUE(r.converged);
    const double imbalance =
        ((r.mass_in - r.mass_out) - (r.inventory_after - r.inventory_before)) / r.inventory_after;
    worst = std::max(worst, std::fabs(imbalance));
    for (int j = 2; j < 8; j++)
      for (int i = 0; i < 3; i++) e.pending[s.block.idx(i, j, 0)] = q * dt / 18.0;
    e.step(dt);
  }
  const double t_out = e.T[s.block.idx(1, 19, 0)];
  const double u_in = s.u[1][s.block.idx(1, 0, 0)], u_out = s.u[1][s.block.idx(1, 20, 0)];
  const double flux_in = s.mass_flux(1, s.block.idx(1, 0, 0));
  const double flux_out = s.mass_flux(1, s.block.idx(1, 20, 0));
  std::printf("[ ideal gas column ] T_out %.4f K (expected %.4f), u_out/u_in %.6f, T_out/T_in "
              "%.6f, mass flux out/in %.9f, inventory %.6f -> %.6f kg, worst mass imbalance "
              "%.2e\n",
              t_out, t_in + q / (mdot * cp), u_out / u_in, t_out / t_in, flux_out / flux_in,
              inventory0, s.gas_mass(), worst);
  EXPECT_NEAR(t_out, t_in + q / (mdot * cp), 1e-3);
  EXPECT_NEAR(u_in, U, 1e-12);
  EXPECT_NEAR(u_out / u_in, t_out / t_in, 1e-6);
  EXPECT_NEAR(flux_out / flux_in, 1.0, 1e-8);
  EXPECT_LT(worst, 1e-10);
  // the heated upper part holds less gas than at 300 K
  EXPECT_LT(s.gas_mass(), 0.8 * inventory0);
}
