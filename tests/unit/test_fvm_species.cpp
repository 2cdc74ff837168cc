// The LAMMPS-free vapour transport (sdph_fvm_species) and the gas continuity with the
// particles' mass source (DragSources::mass): PHYSICS.md section 7, eq. 10 and T1-1.
#include "sdph_evaporation.h"
#include "sdph_fvm_energy.h"
#include "sdph_fvm_species.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sdph::fvm;

namespace {

// A 2-D column of 3 x ny cells, periodic along x, height 1 m; inlet at the bottom (velocity
// u_in, 0: a wall), outlet at the top.
struct Column {
  Block b;
  std::array<FaceBc, 6> bc;
  GasProperties gas;
  SolverSettings set;
  SerialExchange ex;
  Column(int ny, double u_in)
  {
    b.dim = 2;
    b.nglobal[0] = b.n[0] = 3;
    b.nglobal[1] = b.n[1] = ny;
    b.h[0] = 0.05;
    b.h[1] = 1.0 / ny;
    b.periodic[0] = true;
    if (u_in > 0.0) {
      bc[face_id(1, 0)].type = Bc::inlet;
      bc[face_id(1, 0)].velocity = u_in;
    }
    bc[face_id(1, 1)].type = Bc::outlet;
    set.tolerance = 1e-10;
  }
};

constexpr double kWaterMolarMass = 0.018015;

}    // namespace

// A step of Y = 0.5 enters a column of dry gas: every step the vapour in the box changes by
// exactly (in through the inlet) - (out through the outlet) (measured: 1.6e-16 kg per step
// with 0.28 kg passing, round-off), Y stays in [0, 0.5], the front (Y = 0.25) travels with the
// gas (0.5 m after 0.5 s at 1 m/s, measured 0.4992 m: first-order upwind smears it over a few
// cells but keeps its centre), and the column ends at the inlet's Y.
TEST(FvmSpecies, StepAdvectedThroughColumnConservesVapour)
{
  const double dt = 0.01;
  const int ny = 40;
  Column c(ny, 1.0);
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  s.step(dt);
  std::array<SpeciesBc, 6> sbc;
  sbc[face_id(1, 0)].y = 0.5;
  GasSpecies sp(s, 1e-7, 0.0, sbc);
  double worst = 0.0, in_total = 0.0;
  int checked = 0;
  for (int n = 1; n <= 300; n++) {
    const double m0 = sp.local_vapour_mass();
    const SpeciesReport r = sp.step(dt);
    const double change = sp.local_vapour_mass() - m0;
    worst = std::max(worst, std::fabs(change - (r.inflow - r.outflow)));
    in_total += r.inflow;
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < 3; i++) {
        const double y = sp.Y[s.block.idx(i, j, 0)];
        EXPECT_GE(y, -1e-15);
        EXPECT_LE(y, 0.5 + 1e-15);
        checked++;
      }
    if (n == 50) {    // t = 0.5 s: the front at 0.5 m
      double front = -1.0;
      for (int j = 0; j + 1 < ny; j++) {
        const double y0 = sp.Y[s.block.idx(1, j, 0)], y1 = sp.Y[s.block.idx(1, j + 1, 0)];
        if (y0 >= 0.25 && y1 < 0.25) front = (j + 0.5 + (y0 - 0.25) / (y0 - y1)) * s.block.h[1];
      }
      std::printf("[ species step ] front at t = 0.5 s: %.4f m (expected 0.5)\n", front);
      EXPECT_NEAR(front, 0.5, 0.05);
    }
  }
  std::printf("[ species step ] vapour in %.6e kg, worst balance error per step %.2e kg\n",
              in_total, worst);
  EXPECT_EQ(checked, 300 * ny * 3);
  EXPECT_GT(in_total, 1e-2);
  EXPECT_LT(worst, 1e-15);
  for (int j = 0; j < ny; j++) EXPECT_NEAR(sp.Y[s.block.idx(0, j, 0)], 0.5, 1e-9);
}

// 1-D diffusion of a step (Y = 1 below 0.1 m along the axis, 0 beyond) in gas at rest: Y
// against 0.5 erfc((x - 0.1) / (2 sqrt(D t))) at t = 1 s, D = 1e-4 m2/s, 200 cells of 1 mm,
// the walls 5 diffusion lengths away; along x in 2-D and along z in 3-D.  Measured largest
// error 3.5e-5 (2-D) and 6.6e-5 (3-D, smaller sub-steps: the explicit scheme's time and space
// errors cancel less) of the step; 1 % asked, the tolerance 2e-4 is 3 times the measured.
TEST(FvmSpecies, DiffusionOfStepMatchesErfSolution)
{
  for (int dim : {2, 3}) {
    const int axis = dim == 2 ? 0 : 2;
    Block b;
    b.dim = dim;
    for (int d = 0; d < dim; d++) {
      b.nglobal[d] = b.n[d] = d == axis ? 200 : 3;
      b.h[d] = 1e-3;
    }
    std::array<FaceBc, 6> bc;    // walls all round, the gas at rest
    GasProperties gas;
    SolverSettings set;
    SerialExchange ex;
    GasSolver s(b, bc, gas, set, ex);
    const double D = 1e-4, t_end = 1.0, dt = 0.01;
    GasSpecies sp(s, D, 0.0, {});
    auto coordinate = [&](int i, int j, int k) {
      const int ijk[3] = {i, j, k};
      return (ijk[axis] + 0.5) * 1e-3;
    };
    const Block &g = s.block;
    for (int k = 0; k < g.n[2]; k++)
      for (int j = 0; j < g.n[1]; j++)
        for (int i = 0; i < g.n[0]; i++)
          if (coordinate(i, j, k) < 0.1) sp.Y[g.idx(i, j, k)] = 1.0;
    sp.update_ghosts();
    const double m0 = sp.local_vapour_mass();
    int substeps = 0;
    for (int n = 0; n < 100; n++) substeps = std::max(substeps, sp.step(dt).substeps);
    double worst = 0.0;
    int checked = 0;
    for (int k = 0; k < g.n[2]; k++)
      for (int j = 0; j < g.n[1]; j++)
        for (int i = 0; i < g.n[0]; i++) {
          const double x = coordinate(i, j, k);
          const double exact = 0.5 * std::erfc((x - 0.1) / (2.0 * std::sqrt(D * t_end)));
          worst = std::max(worst, std::fabs(sp.Y[g.idx(i, j, k)] - exact));
          checked++;
        }
    std::printf("[ species diffusion %d-D ] largest |Y - erf solution| %.3e, sub-steps %d, "
                "vapour change %.2e of %.4e kg\n",
                dim, worst, substeps, sp.local_vapour_mass() - m0, m0);
    EXPECT_EQ(checked, dim == 2 ? 600 : 1800);
    EXPECT_LT(worst, 2e-4);
    EXPECT_GE(substeps, 2);    // D dt / h^2 = 1: the explicit limit needs sub-steps
    EXPECT_NEAR(sp.local_vapour_mass(), m0, 1e-14 * m0);
  }
}

// The particles' vapour as the continuity's mass source (T1-1 with S_g): a column closed at
// the bottom, outlet at the top, vapour released into four cells.  Constant density: the gas
// mass in the box changes by exactly (deposited - out) every step (measured 3e-20 of the
// inventory, 7e-16 with rho/g ideal), and with constant density all of it leaves: out =
// deposited.  The vapour (Y) balance closes to round-off (8e-19 kg).  With an energy equation at
// a uniform 300 K and the vapour's enthalpy c_p T dm deposited with it, T stays uniform
// (measured 9e-11 K, 2.4e-10 K ideal), as the energy's cell mass is that of the continuity.
TEST(FvmSpecies, MassSourceEntersContinuityEnergyAndSpecies)
{
  for (bool ideal : {false, true}) {
    const double dt = 0.01, cp = 1006.0, t0 = 300.0, rate = 1e-3;    // kg/s in all
    const int ny = 10;
    Column c(ny, 0.0);
    GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
    GasEnergy e(s, cp, 0.02, t0, {});
    GasSpecies sp(s, 2.6e-5, 0.0, {});
    if (ideal) {
      sp.set_ideal_density(s, e, 101325.0, sdph::kMolarMassDryAir, kWaterMolarMass);
      s.rho_old = s.rho;
      for (int d = 0; d < 3; d++) s.rho_face_old[d] = s.rho_face[d];
      e.rho_prev = sp.rho_prev = s.rho;
    }
    DragSources src;
    src.clear(s.block);
    double worst_mass = 0.0, worst_vapour = 0.0, worst_t = 0.0, out_total = 0.0, dep_total = 0.0;
    for (int n = 0; n < 100; n++) {
      for (int i = 0; i < 2; i++)
        for (int j = 2; j < 4; j++) {
          const std::size_t q = s.block.idx(i, j, 0);
          sp.pending[q] = rate * dt / 4.0;
          e.pending[q] = cp * t0 * rate * dt / 4.0;
        }
      if (ideal) sp.set_ideal_density(s, e, 101325.0, sdph::kMolarMassDryAir, kWaterMolarMass);
      sp.mass_source(dt, src.mass);
      const double vapour0 = sp.local_vapour_mass();
      const StepReport r = s.step(dt, src);
      EXPECT_TRUE(r.converged);
      EXPECT_NEAR(r.mass_source, rate * dt, 1e-15);
      const double balance =
          (r.inventory_after - r.inventory_before) - (r.mass_in - r.mass_out + r.mass_source);
      worst_mass = std::max(worst_mass, std::fabs(balance) / r.inventory_after);
      e.step(dt);
      const SpeciesReport sr = sp.step(dt);
      worst_vapour = std::max(
          worst_vapour, std::fabs(sp.local_vapour_mass() - vapour0 - (sr.inflow - sr.outflow)));
      EXPECT_NEAR(sr.deposited, rate * dt, 1e-15);
      out_total += r.mass_out;
      dep_total += r.mass_source;
      for (int j = 0; j < ny; j++)
        for (int i = 0; i < 3; i++)
          worst_t = std::max(worst_t, std::fabs(e.T[s.block.idx(i, j, 0)] - t0));
    }
    std::printf("[ species mass source%s ] worst gas mass balance %.2e of the inventory, "
                "vapour balance %.2e kg, |T - T0| %.2e K, out %.6e kg of %.6e deposited\n",
                ideal ? " (ideal gas)" : "", worst_mass, worst_vapour, worst_t, out_total,
                dep_total);
    EXPECT_LT(worst_mass, 1e-13);
    EXPECT_LT(worst_vapour, 1e-17);
    EXPECT_LT(worst_t, 2e-9);
    // the vapour stays in the lower cells' columns and above them only
    EXPECT_GT(sp.Y[s.block.idx(0, 3, 0)], 1e-4);
    EXPECT_EQ(sp.Y[s.block.idx(0, 0, 0)] > 0.0, true);    // diffusion reaches below
    if (!ideal) { EXPECT_NEAR(out_total, dep_total, 1e-10 * dep_total); }
  }
}

// The mixture molar mass in the ideal-gas density (PHYSICS.md section 7):
// rho = p_ref / (R T (Y/M_v + (1-Y)/M_air)), per cell and at the inlets (their T and Y).
TEST(FvmSpecies, IdealGasDensityUsesMixtureMolarMass)
{
  Column c(4, 1.0);
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  std::array<ThermalBc, 6> tbc;
  tbc[face_id(1, 0)].temp = 400.0;
  GasEnergy e(s, 1006.0, 0.02, 350.0, tbc);
  std::array<SpeciesBc, 6> sbc;
  sbc[face_id(1, 0)].y = 0.05;
  GasSpecies sp(s, 2.6e-5, 0.2, sbc);
  sp.Y[s.block.idx(1, 2, 0)] = 1.0;    // pure vapour
  sp.set_ideal_density(s, e, 101325.0, 0.0289647, kWaterMolarMass);
  const double R = 8.314462618;
  // M_mix = 1 / (0.2 / 0.018015 + 0.8 / 0.0289647) = 0.0258253 kg/mol
  const double m_mix = 1.0 / (0.2 / 0.018015 + 0.8 / 0.0289647);
  EXPECT_NEAR(m_mix, 0.0258253, 1e-7);
  EXPECT_NEAR(s.rho[s.block.idx(0, 0, 0)], 101325.0 * m_mix / (R * 350.0), 1e-12);
  EXPECT_NEAR(s.rho[s.block.idx(1, 2, 0)], 101325.0 * 0.018015 / (R * 350.0), 1e-12);
  const double m_in = 1.0 / (0.05 / 0.018015 + 0.95 / 0.0289647);
  EXPECT_NEAR(s.bc[face_id(1, 0)].density, 101325.0 * m_in / (R * 400.0), 1e-12);
  EXPECT_TRUE(s.variable_density);
  // humid gas is lighter than dry gas at the same T
  EXPECT_LT(s.rho[s.block.idx(0, 0, 0)], 101325.0 * 0.0289647 / (R * 350.0));
}

// Inlet patches carry their own Y; the face's Y elsewhere.
TEST(FvmSpecies, InletPatchMassFraction)
{
  Column c(4, 1.0);
  InletPatch patch;
  patch.lo[0] = 0.0;
  patch.hi[0] = 0.05;    // the first of the three cells
  patch.velocity = 1.0;
  c.bc[face_id(1, 0)].patches.push_back(patch);
  GasSolver s(c.b, c.bc, c.gas, c.set, c.ex);
  std::array<SpeciesBc, 6> sbc;
  sbc[face_id(1, 0)].y = 0.1;
  sbc[face_id(1, 0)].patch_y = {0.3};
  GasSpecies sp(s, 1e-9, 0.0, sbc);
  const int first[3] = {0, 0, 0}, second[3] = {1, 0, 0};
  EXPECT_DOUBLE_EQ(sp.inlet_mass_fraction(1, 0, first), 0.3);
  EXPECT_DOUBLE_EQ(sp.inlet_mass_fraction(1, 0, second), 0.1);
  s.step(0.01);
  for (int n = 0; n < 1000; n++) sp.step(0.01);    // 10 flow-through times
  EXPECT_NEAR(sp.Y[s.block.idx(0, 3, 0)], 0.3, 1e-6);
  EXPECT_NEAR(sp.Y[s.block.idx(2, 3, 0)], 0.1, 1e-6);
}
