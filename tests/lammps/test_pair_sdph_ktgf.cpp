// pair_style sdph/ktgf and fix sdph: momentum and energy bookkeeping, newton on/off,
// Haff's homogeneous cooling, a static bed on a floor, energy conservation, heat
// conduction, the extract() interface, the time-step limit, restarts and bad input.
#include "lammps_fixture.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "sdph_ktgf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace sdph_test;
using LAMMPS_NS::AtomVecSDPH;

namespace {

constexpr double dx = 0.0057;    // particle spacing (paper)

// A disordered periodic bed of two materials; densities straddle the packing onset
// alpha_min = 0.5, velocities, Theta and T vary from atom to atom.
std::string mixed_bed(int dimension, bool newton)
{
  std::string s = "units si\natom_style sdph\natom_modify map array\nboundary p p p\n";
  s += std::string("newton ") + (newton ? "on" : "off") + "\n";
  if (dimension == 2) {
    s += "dimension 2\nlattice sq 0.0057 origin 0.5 0.5 0\n"
         "region box block 0 8 0 8 -0.5 0.5\n";
  } else {
    s += "lattice sc 0.0057 origin 0.5 0.5 0.5\nregion box block 0 5 0 5 0 5\n";
  }
  s += R"(
create_box 2 box
create_atoms 1 box
set type 1 type/fraction 2 0.3 1234
displace_atoms all random 0.0006 0.0006 ZRAND 8812 units box
variable rs atom 3060*(type==1)+2500*(type==2)
variable r atom v_rs*(0.5+0.05*sin(id))
variable m atom v_r*VOLUME
variable th atom 1e-3*(1+0.5*sin(5*id))
variable t atom 300+20*sin(2*id)
set_sdph all mass v_m rho v_r dmean 285e-6 theta v_th temp v_t
variable vx atom 0.05*sin(7*id)
variable vy atom 0.05*cos(3*id)
variable vz atom VZ
velocity all set v_vx v_vy VELZ
pair_style sdph/ktgf 0.00684
pair_coeff 1 1 3060 0.9 30 0.63 840 1.0
pair_coeff 2 2 2500 0.8 25 0.60 700 2.0
neighbor 0.001 bin
neigh_modify every 1 delay 0 check yes
fix int all sdph
timestep 2e-5
)";
  auto replace = [&](const std::string &key, const std::string &value) {
    s.replace(s.find(key), key.size(), value);
  };
  replace("ZRAND", dimension == 2 ? "0" : "0.0006");
  replace("VOLUME", dimension == 2 ? "0.0057^2" : "0.0057^3");
  replace("VZ", dimension == 2 ? "0" : "0.04*sin(11*id)");
  replace("VELZ", dimension == 2 ? "NULL" : "v_vz");
  if (dimension == 2) s += "fix 2d all enforce2d\n";
  return s;
}

sdph::SolidsMaterial material_of(int type)
{
  sdph::SolidsMaterial m;
  m.rho_s = type == 1 ? 3060 : 2500;
  m.restitution = type == 1 ? 0.9 : 0.8;
  m.friction_angle = (type == 1 ? 30 : 25) * M_PI / 180.0;
  m.alpha_max = type == 1 ? 0.63 : 0.60;
  m.heat_capacity = type == 1 ? 840 : 700;
  m.conductivity = type == 1 ? 1.0 : 2.0;
  return m;
}

LAMMPS_NS::Fix *find_fix(LAMMPS_NS::LAMMPS *lmp, const char *id)
{
  return lmp->modify->fix[lmp->modify->find_fix(id)];
}

// |a - b| within rel of the larger magnitude, with `scale` as the magnitude of the field
void expect_close(double a, double b, double rel, double scale, const std::string &what)
{
  EXPECT_LE(std::fabs(a - b), rel * (std::max(std::fabs(a), std::fabs(b)) + scale)) << what;
}

std::string fmt_double(double value)
{
  char buffer[64];
  snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

}    // namespace

// Pair forces are equal and opposite; the work of the pair on the mean flow reappears as
// granular heat except what collisions dissipate and what the packing pressure stores
// elastically; heat conduction conserves sum m c_s T.  Exact identities of the scheme,
// checked to round-off at the first force computation, in 2-D and 3-D, newton on and off.
TEST(PairSDPHKTGF, MomentumAndEnergyRatesBalanceToRoundOff)
{
  for (int dimension : {2, 3})
    for (bool newton : {true, false}) {
      SCOPED_TRACE("dimension " + std::to_string(dimension) + (newton ? " newton on" : " off"));
      auto lmp = make_lammps();
      commands(lmp.get(), mixed_bed(dimension, newton));
      commands(lmp.get(), "run 0");
      auto *atom = lmp->atom;
      auto *avec = dynamic_cast<AtomVecSDPH *>(atom->avec);
      double fsum[3] = {0, 0, 0}, fabs_sum = 0.0;
      double work = 0.0, theta_gain = 0.0, dissipated = 0.0, stored = 0.0, scale = 0.0;
      double heat = 0.0, heat_scale = 0.0;
      for (int i = 0; i < atom->nlocal; i++) {
        const double m = atom->rmass[i];
        for (int k = 0; k < 3; k++) {
          fsum[k] += atom->f[i][k];
          fabs_sum += std::fabs(atom->f[i][k]);
          work += atom->f[i][k] * atom->v[i][k];
          scale += std::fabs(atom->f[i][k] * atom->v[i][k]);
        }
        const sdph::SolidsState s =
            sdph::evaluate_solids_state(material_of(atom->type[i]), sdph::ClosureSettings(),
                                        atom->rho[i], avec->theta[i], avec->dmean[i]);
        theta_gain += 1.5 * m * avec->dtheta[i];
        dissipated += m * s.dissipation / atom->rho[i];
        stored += m * s.packing_pressure / (atom->rho[i] * atom->rho[i]) * atom->drho[i];
        scale += std::fabs(1.5 * m * avec->dtheta[i]);
        const double cs = material_of(atom->type[i]).heat_capacity;
        heat += m * cs * avec->dtemp[i];
        heat_scale += std::fabs(m * cs * avec->dtemp[i]);
      }
      ASSERT_GT(fabs_sum, 0.0);
      for (double component : fsum) EXPECT_LT(std::fabs(component), 1e-13 * fabs_sum);
      EXPECT_GT(dissipated, 0.0);
      EXPECT_GT(std::fabs(stored), 0.0) << "the bed must reach the packing regime";
      EXPECT_LT(std::fabs(work + theta_gain + dissipated + stored), 1e-12 * scale)
          << "work " << work << " theta " << theta_gain << " dissipated " << dissipated
          << " stored " << stored;
      ASSERT_GT(heat_scale, 0.0);
      EXPECT_LT(std::fabs(heat), 1e-12 * heat_scale);
    }
}

// newton_pair on and off give the same trajectories (1e-10 relative over 100 steps).
TEST(PairSDPHKTGF, NewtonOnAndOffGiveTheSameTrajectories)
{
  const std::vector<std::string> fields = {"x", "y", "vx", "vy", "rho", "theta", "temp"};
  std::map<long, std::vector<double>> result[2];
  for (int n = 0; n < 2; n++) {
    auto lmp = make_lammps();
    commands(lmp.get(), mixed_bed(2, n == 0));
    commands(lmp.get(), "run 100");
    result[n] = gather_atoms(lmp.get(), fields);
  }
  ASSERT_EQ(result[0].size(), 64u);
  const double scales[] = {0.05, 0.05, 0.05, 0.05, 1500, 1e-3, 300};
  double worst = 0.0;
  for (const auto &[id, a] : result[0])
    for (size_t k = 0; k < a.size(); k++) {
      const double b = result[1].at(id)[k];
      expect_close(a[k], b, 1e-10, scales[k], "atom " + std::to_string(id) + " " + fields[k]);
      worst = std::max(worst, std::fabs(a[k] - b) / (std::fabs(a[k]) + scales[k]));
    }
  // the run must have changed the state, or the comparison means nothing
  auto lmp = make_lammps();
  commands(lmp.get(), mixed_bed(2, true));
  const auto start = gather_atoms(lmp.get(), fields);
  EXPECT_GT(std::fabs(start.at(7)[4] - result[0].at(7)[4]), 1e-3);
  std::cout << "[ measured ] newton on/off worst relative difference after 100 steps: " << worst
            << "\n";
}

namespace {
// Runs the mixed bed (newton on) twice, `variant(k, input)` editing the input of run k = 0, 1
// and adding its run commands, and expects x, v, rho and Theta of every atom to be the same
// bits in the two; returns the number of values compared.
int expect_same_bits(int dimension, const std::function<void(int, std::string &)> &variant)
{
  const std::vector<std::string> fields = {"x", "y", "z", "vx", "vy", "vz", "rho", "theta"};
  std::map<long, std::vector<double>> result[2];
  for (int k = 0; k < 2; k++) {
    auto lmp = make_lammps();
    std::string input = mixed_bed(dimension, true);
    variant(k, input);
    commands(lmp.get(), input);
    result[k] = gather_atoms(lmp.get(), fields);
  }
  EXPECT_EQ(result[0].size(), dimension == 2 ? 64u : 125u);
  int compared = 0;
  for (const auto &[id, a] : result[0])
    for (size_t f = 0; f < a.size(); f++, compared++)
      EXPECT_EQ(a[f], result[1].at(id)[f])
          << "dimension " << dimension << ", atom " << id << " " << fields[f];
  return compared;
}

void replace_in(std::string &input, const std::string &key, const std::string &value)
{
  ASSERT_NE(input.find(key), std::string::npos) << key;
  input.replace(input.find(key), key.size(), value);
}
}    // namespace

// The force pass takes two pairs at a time (sdph_lanes.h) except on the steps that tally
// energy and virial, which go pair by pair: the same bed run with pe and press at every
// step and at none gives the same bits, in 2-D and 3-D (heat no: the heat fluxes also go
// pair by pair).
TEST(PairSDPHKTGF, TwoPairsAtATimeGiveThePairByPairBits)
{
  int compared = 0;
  for (int dimension : {2, 3})
    compared += expect_same_bits(dimension, [](int tally, std::string &input) {
      replace_in(input, "pair_style sdph/ktgf 0.00684\n", "pair_style sdph/ktgf 0.00684 heat no\n");
      input += tally ? "thermo_style custom step pe press\nthermo 1\nrun 60\n"
                     : "thermo_style custom step\nthermo 60\nrun 60\n";
    });
  EXPECT_EQ(compared, 8 * (64 + 125));
}

// The stress pass takes two particles at a time where neighbours in memory are of one type
// (sdph_lanes.h), else one by one: the mixed bed in one material, as one type and as two
// types in alternation (every particle alone), gives the same bits in 2-D and 3-D.  Theta
// is zero at some particles, and the densities span alpha_min.
TEST(PairSDPHKTGF, TwoParticlesAtATimeGiveTheOneByOneBits)
{
  int compared = 0;
  for (int dimension : {2, 3})
    compared += expect_same_bits(dimension, [](int alternate, std::string &input) {
      replace_in(input, "set type 1 type/fraction 2 0.3 1234\n",
                 alternate
                     ? "variable odd atom id%2\ngroup odd variable odd\nset group odd type 2\n"
                     : "");
      replace_in(input, "variable rs atom 3060*(type==1)+2500*(type==2)", "variable rs atom 3060");
      replace_in(input, "variable th atom 1e-3*(1+0.5*sin(5*id))",
                 "variable th atom 1e-3*(sin(5*id)>0)*sin(5*id)");
      replace_in(input, "pair_coeff 2 2 2500 0.8 25 0.60 700 2.0",
                 "pair_coeff 2 2 3060 0.9 30 0.63 840 1.0");
      input += "atom_modify sort 0 0.0\nthermo 60\nrun 60\n";
    });
  EXPECT_EQ(compared, 8 * (64 + 125));
}

// Haff's law: a uniform bed at rest with Theta0 cools as Theta0 / (1 + t/tau)^2,
// tau = d sqrt(pi) / (4 (1 - e^2) g0 alpha sqrt(Theta0)); within 2e-4 over 5 tau, for both
// radial distribution functions (fix sdph integrates the rates to second order: measured
// 4.4e-5 at dt = tau/200 for both).
TEST(PairSDPHKTGF, HomogeneousCoolingFollowsHaffsLaw)
{
  const double alpha = 0.4, e = 0.9, d = 285e-6, theta0 = 0.01;
  for (const std::string model : {"lun", "carnahan-starling"}) {
    SCOPED_TRACE(model);
    const auto *rdf = sdph::radial_distributions().find(model);
    ASSERT_NE(rdf, nullptr);
    const double g0 = rdf->closure.value(alpha, 0.63);
    const double tau = sdph::haff_cooling_time(alpha, d, g0, e, theta0);
    const double dt = tau / 200.0;
    auto lmp = make_lammps();
    commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
boundary p p p
atom_modify map array
lattice sq 0.0057
region box block 0 8 0 8 -0.5 0.5
create_box 1 box
create_atoms 1 box
variable rho equal 0.4*3060
set_sdph all mass $(v_rho*0.0057^2) rho ${rho} dmean 285e-6 theta 0.01 temp 300
fix int all sdph
fix 2d all enforce2d
)");
    commands(lmp.get(),
             "pair_style sdph/ktgf 0.00684 g0 " + model +
                 "\npair_coeff * * 3060 0.9 30 0.63 840 1.0\ntimestep " + fmt_double(dt));
    double worst = 0.0;
    for (int block = 1; block <= 10; block++) {
      commands(lmp.get(), "run 100");
      const double t = block * 100 * dt;
      const double expected = theta0 / ((1 + t / tau) * (1 + t / tau));
      const auto atoms = gather_atoms(lmp.get(), {"theta"});
      ASSERT_EQ(atoms.size(), 64u);
      for (const auto &[id, f] : atoms) worst = std::max(worst, std::fabs(f[0] / expected - 1.0));
    }
    EXPECT_LT(worst, 2e-4) << "relative deviation from Haff's law over 5 tau";
    EXPECT_EQ(find_fix(lmp.get(), "int")->compute_scalar(), 0.0);
    std::cout << "[ measured ] Haff's law (" << model << ", tau = " << tau
              << " s, dt = tau/200): max relative error over 5 tau " << worst << "\n";
  }
}

// Energy: elastic grains (e = 1), no artificial viscosity, no gravity: kinetic energy
// of the mean flow plus (3/2) m Theta is conserved (the scene stays below alpha_min, so
// nothing is stored by the packing pressure); heat sum m c_s T is conserved exactly.
TEST(PairSDPHKTGF, KineticPlusGranularEnergyIsConservedWithoutDissipation)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p p p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 box
displace_atoms all random 0.0005 0.0005 0 512 units box
variable r atom 3060*(0.42+0.03*sin(id))
set_sdph all mass $(0.42*3060*0.0057^2) rho v_r dmean 285e-6 theta 0.02 temp v_r
variable vx atom 0.3*sin(2*PI*y/0.057)
variable vy atom 0.3*cos(2*PI*x/0.057)
velocity all set v_vx v_vy 0
pair_style sdph/ktgf 0.00684 alpha 0 beta 0
pair_coeff * * 3060 1.0 30 0.63 840 1.0
fix int all sdph
fix 2d all enforce2d
timestep 2e-5
)");
  auto energy = [&](double &heat) {
    auto atoms = gather_atoms(lmp.get(), {"mass", "vx", "vy", "theta", "temp"});
    double e = 0.0;
    heat = 0.0;
    for (const auto &[id, f] : atoms) {
      e += 0.5 * f[0] * (f[1] * f[1] + f[2] * f[2]) + 1.5 * f[0] * f[3];
      heat += f[0] * 840 * f[4];
    }
    return e;
  };
  double heat0 = 0.0, heat1 = 0.0;
  commands(lmp.get(), "run 0");
  const double e0 = energy(heat0);
  double kinetic0 = 0.0;
  for (const auto &[id, f] : gather_atoms(lmp.get(), {"mass", "vx", "vy"}))
    kinetic0 += 0.5 * f[0] * (f[1] * f[1] + f[2] * f[2]);
  commands(lmp.get(), "run 1000");
  const double e1 = energy(heat1);
  double kinetic1 = 0.0, theta_max = 0.0;
  for (const auto &[id, f] : gather_atoms(lmp.get(), {"mass", "vx", "vy", "theta"})) {
    kinetic1 += 0.5 * f[0] * (f[1] * f[1] + f[2] * f[2]);
    theta_max = std::max(theta_max, f[3]);
  }
  EXPECT_EQ(find_fix(lmp.get(), "int")->compute_scalar(), 0.0) << "no theta floor hits";
  // the flow must exchange energy with Theta for this to test anything
  EXPECT_GT(std::fabs(kinetic1 - kinetic0), 0.05 * kinetic0);
  EXPECT_LT(std::fabs(e1 / e0 - 1.0), 1e-6);
  EXPECT_LT(std::fabs(heat1 / heat0 - 1.0), 1e-13);
  std::cout << "[ measured ] energy over 1000 steps: kinetic " << kinetic0 << " -> " << kinetic1
            << ", kinetic + granular relative change " << e1 / e0 - 1.0 << "\n";
}

// Heat flows from hot to cold (Cleary-Monaghan conduction, PHYSICS.md 2).
TEST(PairSDPHKTGF, HeatFlowsFromHotToCold)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p p p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 12 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
region hot block 0 6 INF INF INF INF
group hot region hot
group cold subtract all hot
set_sdph all mass $(0.45*3060*0.0057^2) rho $(0.45*3060) dmean 285e-6 theta 0 temp 300
set_sdph hot temp 400
pair_style sdph/ktgf 0.00684
pair_coeff * * 3060 0.9 30 0.63 840 1000.0
fix int all sdph
fix 2d all enforce2d
timestep 1e-4
compute t all property/atom temp dtemp
compute thot hot reduce ave c_t[1]
compute tcold cold reduce ave c_t[1]
compute dhot hot reduce ave c_t[2]
thermo_style custom step c_thot c_tcold c_dhot
run 0
)");
  auto *atom = lmp->atom;
  auto *avec = dynamic_cast<AtomVecSDPH *>(atom->avec);
  // at the interfaces (x = 0 and x = 6 dx, periodic) the hot side cools, the cold side warms
  int hot_interface = 0, cold_interface = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double x = atom->x[i][0];
    const bool hot = avec->temp[i] > 350;
    const bool interface = std::fabs(x - 0.0342) < 0.006 || x < 0.006 || x > 0.0624;
    if (interface) {
      if (hot) {
        EXPECT_LT(avec->dtemp[i], 0.0) << "x " << x;
        hot_interface++;
      } else {
        EXPECT_GT(avec->dtemp[i], 0.0) << "x " << x;
        cold_interface++;
      }
    }
  }
  // the columns at 0.5 and 5.5 dx (hot), 6.5 and 11.5 dx (cold), 4 rows each
  EXPECT_EQ(hot_interface, 8);
  EXPECT_EQ(cold_interface, 8);
  commands(lmp.get(), "run 500");
  double hot = 0, cold = 0, nh = 0, nc = 0;
  for (const auto &[id, f] : gather_atoms(lmp.get(), {"x", "temp"})) {
    if (f[0] < 0.0342)
      hot += f[1], nh++;
    else
      cold += f[1], nc++;
  }
  hot /= nh;
  cold /= nc;
  EXPECT_LT(hot, 399.0);
  EXPECT_GT(cold, 301.0);
  EXPECT_NEAR(hot + cold, 700.0, 1e-9);    // equal masses and c_s: the mean is kept
}

// A sinusoidal temperature profile in a bed at rest decays at the rate D q^2 of the heat
// equation, D = alpha_s kappa_s / (rho c_s) = kappa_s / (rho_s c_s).
TEST(PairSDPHKTGF, TemperatureWaveDecaysAtTheDiffusionRate)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary p p p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 24 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
variable t atom 300+10*sin(2*PI*x/(24*0.0057))
set_sdph all mass $(0.45*3060*0.0057^2) rho $(0.45*3060) dmean 285e-6 theta 0 temp v_t
pair_style sdph/ktgf 0.00684
pair_coeff * * 3060 0.9 30 0.63 840 1000.0
fix int all sdph
fix 2d all enforce2d
timestep 1e-3
run 0
)");
  const double length = 24 * dx, q = 2 * M_PI / length;
  auto amplitude = [&]() {
    double a = 0.0;
    const auto atoms = gather_atoms(lmp.get(), {"x", "temp"});
    for (const auto &[id, f] : atoms) a += (f[1] - 300.0) * std::sin(q * f[0]);
    return 2.0 * a / atoms.size();
  };
  const double a0 = amplitude();
  commands(lmp.get(), "run 500");
  const double a1 = amplitude();
  const double rate = -std::log(a1 / a0) / 0.5;
  const double expected = 1000.0 / (3060.0 * 840.0) * q * q;
  EXPECT_NEAR(a0, 10.0, 1e-9);
  EXPECT_NEAR(rate / expected, 1.0, 0.05);
  std::cout << "[ measured ] temperature wave: decay rate " << rate << " 1/s vs D q^2 " << expected
            << " 1/s (ratio " << rate / expected << ")\n";
}

// A packed 2-D bed (0.114 m wide and deep, alpha_s = 0.55) on a floor of fixed boundary
// particles (fix sdph move no: their density follows the continuity equation, dynamic
// boundary particles; they start at alpha_s = 0.58, about the density of the bed's bottom,
// so that the bottom row is not squeezed into them) settles under gravity and holds:
// mean alpha_s within the packing limits, no particle moves more than `max_drift` in 1 s,
// the solids pressure extrapolated to the floor equals the weight per area within 5 % and
// its slope is the hydrostatic -rho g (rho of the fitted rows) within 10 % (measured 4.9 % and
// 4.4 % low with the two kernels: a systematic error of the SPH pressure field, the same in
// every run, so twice it is margin enough).
static void static_bed(double h, const std::string &options, const std::string &label,
                       double max_drift)
{
  auto lmp = make_lammps();
  commands(lmp.get(), R"(
units si
dimension 2
atom_style sdph
boundary p f p
atom_modify map array
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 20 -3 30 -0.5 0.5
create_box 2 box
region bed block 0 20 0 20 -0.5 0.5
region base block 0 20 -3 0 -0.5 0.5
create_atoms 1 region bed
create_atoms 2 region base
group bed type 1
group base type 2
set_sdph all mass $(0.55*3060*0.0057^2) rho $(0.55*3060) dmean 285e-6 theta 0 temp 300
set_sdph base rho $(0.58*3060)
)");
  commands(lmp.get(), "pair_style sdph/ktgf " + fmt_double(h) + " " + options);
  commands(lmp.get(), R"(
pair_coeff * * 3060 0.9 30 0.63 840 1.0
fix int bed sdph
fix floor base sdph move no
fix g bed gravity 9.81 vector 0 -1 0
fix 2d all enforce2d
timestep 5e-5
run 10000
)");
  const double width = 20 * dx, g = 9.81;
  const auto settled = gather_atoms(lmp.get(), {"x", "y", "type"});
  commands(lmp.get(), "run 20000");
  const auto held = gather_atoms(lmp.get(), {"x", "y", "type", "mass", "rho"});

  double drift = 0.0, mass = 0.0, alpha_sum = 0.0;
  int n = 0;
  ASSERT_EQ(held.size(), 20u * 23u);
  for (const auto &[id, f] : held) {
    if (f[2] != 1) continue;
    const auto &s = settled.at(id);
    drift = std::max(drift, std::hypot(f[0] - s[0], f[1] - s[1]));
    mass += f[3];
    alpha_sum += f[4] / 3060.0;
    n++;
  }
  ASSERT_EQ(n, 20 * 20);
  const double alpha_mean = alpha_sum / n;
  EXPECT_GT(alpha_mean, 0.5);
  EXPECT_LT(alpha_mean, 0.63);
  EXPECT_LT(drift, max_drift);

  // solids pressure p_s(y) of the bed particles: hydrostatic fit over the interior rows
  // (excluding two rows at the floor and three at the free surface, where the kernel is
  // truncated), extrapolated to the floor y = 0, against the bed weight per area
  int dim = -1;
  auto *pressure = static_cast<double *>(lmp->force->pair->extract("pressure", dim));
  ASSERT_NE(pressure, nullptr);
  double ytop = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if (lmp->atom->type[i] == 1) ytop = std::max(ytop, lmp->atom->x[i][1]);
  double sy = 0, sp = 0, syy = 0, syp = 0, count = 0, rho_sum = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const double y = lmp->atom->x[i][1];
    if (lmp->atom->type[i] != 1 || y < 2 * dx || y > ytop - 3 * dx) continue;
    sy += y, sp += pressure[i], syy += y * y, syp += y * pressure[i], count++;
    rho_sum += lmp->atom->rho[i];
  }
  ASSERT_GE(count, 20 * 10) << "interior rows of the fit";
  const double slope = (count * syp - sy * sp) / (count * syy - sy * sy);
  const double floor_pressure = (sp - slope * sy) / count;
  const double weight_per_area = mass * g / width;
  const double hydrostatic = -rho_sum / count * g;    // rho = alpha_s rho_s of the fitted rows
  EXPECT_NEAR(floor_pressure / weight_per_area, 1.0, 0.05);
  EXPECT_NEAR(slope / hydrostatic, 1.0, 0.1);
  std::cout << "[ measured ] static bed (" << label << "): mean alpha_s " << alpha_mean
            << ", max displacement over 1 s " << drift << " m = " << drift / h
            << " h; floor pressure (fit) " << floor_pressure << " Pa vs weight/area "
            << weight_per_area << " Pa (ratio " << floor_pressure / weight_per_area
            << "), fitted dp/dy " << slope << " Pa/m vs -rho g " << hydrostatic
            << " Pa/m of the fitted rows (ratio " << slope / hydrostatic << "), "
            << -alpha_mean * 3060 * g << " Pa/m of the bed's mean\n";
}

TEST(PairSDPHKTGF, StaticBedSettlesAndHolds)
{
  // drift measured 0.0014 h
  static_bed(1.2 * dx, "", "cubic B-spline, h = 1.2 dx", 0.005 * 1.2 * dx);
}

// The paper's h = 1.5 dx needs the Wendland kernel (doc/pair_sdph_ktgf.rst, "Choice of h").
TEST(PairSDPHKTGF, StaticBedHoldsWithWendlandKernelAtPaperH)
{
  // drift measured 0.0053 h
  static_bed(1.5 * dx, "kernel wendland", "Wendland C2, h = 1.5 dx", 0.02 * 1.5 * dx);
}

// fix sdph: a keyword without its value names the keyword (not a parse error of the next word).
TEST(FixSDPH, KeywordsWithoutAValueAreRejected)
{
  auto error_of = [](const std::string &fix) {
    auto lmp = make_lammps();
    return error_message([&] {
      commands(lmp.get(),
               "units si\natom_style sdph\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n"
               "create_atoms 1 single 0.5 0.5 0.5\n" +
                   fix);
    });
  };
  for (const auto &[fix, part] : std::vector<std::pair<std::string, std::string>>{
           {"fix int all sdph theta/floor", "fix sdph: keyword theta/floor needs a number"},
           {"fix int all sdph theta/floor move no", "fix sdph: keyword theta/floor needs a number"},
           {"fix int all sdph move", "fix sdph: keyword move needs yes or no"},
           {"fix int all sdph move theta/floor 0",
            "fix sdph: move must be yes or no, not theta/floor"}}) {
    const std::string message = error_of(fix);
    EXPECT_NE(message.find(part), std::string::npos) << fix << "\ngave: " << message;
  }
}
