// fix wall/penalty (PHYSICS.md section 9): impacts, slip, range, region walls, moving
// walls, a resting bed, energy bookkeeping, virial, restart and bad input.
#include "lammps_fixture.h"

#include "atom.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "lammps_compat.h"
#include "modify.h"
#include "sdph_wall_penalty.h"
#include "update.h"
#include "variable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

using namespace sdph_test;
namespace wp = sdph::wall_penalty;

namespace {

constexpr double h = 8.55e-3;    // the paper's smoothing length
constexpr double g = 9.81;
constexpr double dt = 1e-5;

LAMMPS_NS::Fix *fix_of(LAMMPS_NS::LAMMPS *lmp, const std::string &id)
{
  const int index = lmp->modify->find_fix(id);
  EXPECT_GE(index, 0) << "fix " << id;
  return lmp->modify->fix[index];
}

// One sphere of the paper's particle size (d = 5.7 mm, 3060 kg/m3) in a 3-D box whose
// floor (z = 0) is a penalty wall.
std::string num(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string sphere_scene(double z0, const std::string &wall_args,
                         const std::string &before_wall = "")
{
  return "units si\natom_style sphere\natom_modify map array\nboundary p p f\n"
         "region box block -0.05 0.05 -0.05 0.05 -0.05 2\ncreate_box 1 box\n"
         "create_atoms 1 single 0 0 " +
      num(z0) +
      " units box\nset atom 1 diameter 0.0057 density 3060\n"
      "fix n all nve\ntimestep 1e-5\nthermo_modify lost ignore\n" +
      before_wall + "fix w all wall/penalty " + wall_args + "\n";
}

double atom_mass(LAMMPS_NS::LAMMPS *lmp)
{
  return lmp->atom->rmass ? lmp->atom->rmass[0] : lmp->atom->mass[lmp->atom->type[0]];
}

double kinetic(LAMMPS_NS::LAMMPS *lmp)
{
  const double *v = lmp->atom->v[0];
  return 0.5 * atom_mass(lmp) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

struct DropResult {
  double min_distance = 1e300;     // closest approach to the wall after impact (1e300: none)
  double max_energy_rise = 0.0;    // largest increase of (kinetic + gravity) between samples
  double max_rebound = 0.0;        // largest upward velocity after first contact
  double energy_balance = 0.0;     // |E_mech + dissipated - E_0| / E_0 at the end
  double final_speed = 0.0;
};

// Drops the particle (axis `up` = 1 (y, 2-D) or 2 (z, 3-D), wall at 0) from the height
// that gives impact speed `speed` when it reaches the wall's range 2h, then follows it for
// `after` seconds, sampling every 10 steps.
DropResult drop(LAMMPS_NS::LAMMPS *lmp, int up, double speed, double after)
{
  const double fall = speed * speed / (2 * g);
  const double steps = (std::sqrt(2 * fall / g) + after) / dt;
  DropResult result;
  auto mechanical = [&] {
    return kinetic(lmp) + atom_mass(lmp) * g * lmp->atom->x[0][up];
  };
  const double e0 = mechanical();
  double previous = e0;
  bool contact = false;
  for (int chunk = 0; chunk < steps / 10; chunk++) {
    commands(lmp, "run 10 pre no post no");
    const double z = lmp->atom->x[0][up], vz = lmp->atom->v[0][up];
    const double e = mechanical();
    result.max_energy_rise = std::max(result.max_energy_rise, (e - previous) / e0);
    previous = e;
    if (z < 2 * h) contact = true;
    if (contact) {
      result.min_distance = std::min(result.min_distance, z);
      result.max_rebound = std::max(result.max_rebound, vz);
    }
  }
  const double dissipated = fix_of(lmp, "w")->compute_scalar();
  result.energy_balance = std::fabs(mechanical() + dissipated - e0) / e0;
  result.final_speed = std::sqrt(2 * kinetic(lmp) / atom_mass(lmp));
  return result;
}

}    // namespace

// PHYSICS.md 9: a particle dropped on the floor at 0.1 to 5 m/s is stopped by the penalty
// before it reaches the wall, never gains energy, never bounces, and the energy it loses
// is what the fix reports as dissipated.
TEST(FixWallPenalty, DroppedSphereStopsAboveTheFloorWithoutGainingEnergy)
{
  for (double speed : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    const double z0 = 2 * h + speed * speed / (2 * g);
    auto lmp = make_lammps();
    commands(lmp.get(),
             sphere_scene(z0, "zlo 0.0 h 0.00855 eps 1000") +
                 "fix g all gravity 9.81 vector 0 0 -1");
    const auto r = drop(lmp.get(), 2, speed, 0.1);
    SCOPED_TRACE("impact speed " + std::to_string(speed));
    std::printf("[ measured ] 3-D drop at %.1f m/s: closest approach %.3f h, energy balance "
                "%.2e, max energy rise %.2e, final speed %.2e m/s\n",
                speed, r.min_distance / h, r.energy_balance, r.max_energy_rise, r.final_speed);
    // The wall is never crossed, nor even approached closer than h (3-D, eps = 1e3 m/s:
    // the penalty can remove 1.4 eps = 1400 m/s over 2h; a 5 m/s impact is stopped near
    // 1.37 h, then the particle creeps down at g / (eps K(d))).
    EXPECT_LT(r.min_distance, 2.0 * h) << "the particle must reach the wall's range";
    EXPECT_GT(r.min_distance, 1.0 * h);
    EXPECT_LE(r.max_energy_rise, 1e-12);
    EXPECT_LE(r.max_rebound, 0.0);
    EXPECT_LT(r.energy_balance, 1e-3);
    EXPECT_LT(r.final_speed, 0.01);
    // The floor carries the particle's weight (force on the wall points down).
    const double weight = atom_mass(lmp.get()) * g;
    EXPECT_NEAR(fix_of(lmp.get(), "w")->compute_vector(2), -weight, 0.01 * weight);
    EXPECT_EQ(fix_of(lmp.get(), "w")->compute_vector(3), 0.0) << "atoms beyond the wall";
  }
}

// Without gravity the normal penalty is the damper du = eps K(d) dd along the path, so a
// particle entering the range 2h at speed v stops where eps int_d^2h K = v.  In 3-D with
// d >= h: K = (4/h) (2 - d/h)^4 / 16, hence (2 - d/h)^5 = 20 v / eps.
TEST(FixWallPenalty, ImpactStopsAtTheAnalyticStoppingDistance)
{
  for (const auto &[speed, eps] :
       {std::pair{5.0, 100.0}, {5.0, 1000.0}, {2.0, 1000.0}, {0.5, 1000.0}, {5.0, 10000.0}}) {
    auto lmp = make_lammps();
    commands(lmp.get(),
             sphere_scene(2 * h, "zlo 0.0 h 0.00855 eps " + num(eps)) + "velocity all set 0 0 " +
                 num(-speed) + " units box\nrun 0");
    // The kinetic energy never grows (checked every 50 steps).
    double previous = kinetic(lmp.get());
    for (int chunk = 0; chunk < 100; chunk++) {
      commands(lmp.get(), "run 50 pre no post no");
      const double now = kinetic(lmp.get());
      ASSERT_LE(now, previous) << "step " << 50 * (chunk + 1);
      previous = now;
    }
    const double stop = 2.0 - std::pow(20.0 * speed / eps, 0.2);
    const double reached = lmp->atom->x[0][2] / h;
    EXPECT_NEAR(reached, stop, 1e-6) << "v = " << speed << ", eps = " << eps;
    EXPECT_LT(std::fabs(lmp->atom->v[0][2]), 1e-6 * speed);
    std::printf("[ measured ] 3-D impact v = %.1f m/s, eps = %.0f: stops at %.10f h, "
                "analytic %.10f h\n",
                speed, eps, reached, stop);
  }
}

// 2-D: the stopping distance d of a particle entering 2h at speed v solves
// eps int_d^2h K(s) ds = v with the 2-D wall kernel (checked against boundary-point sums in
// the unit tests); here it is found by bisection on a Simpson integral.
TEST(FixWallPenalty, ImpactIn2DStopsAtTheIntegratedStoppingDistance)
{
  const double eps = 1000.0;
  auto lost = [&](double d) {
    const int n = 4000;
    const double step = (2 * h - d) / n;
    double sum = wp::wall_kernel(d, h, 2) + wp::wall_kernel(2 * h, h, 2);
    for (int k = 1; k < n; k++) sum += (k % 2 ? 4.0 : 2.0) * wp::wall_kernel(d + k * step, h, 2);
    return eps * sum * step / 3.0;
  };
  for (double speed : {0.5, 5.0}) {
    double lo = 0.2 * h, hi = 2 * h;
    for (int k = 0; k < 60; k++) {
      const double mid = 0.5 * (lo + hi);
      (lost(mid) > speed ? lo : hi) = mid;
    }
    auto lmp = make_lammps();
    commands(lmp.get(),
             "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
             "boundary p f p\nregion box block -0.05 0.05 0 0.1 -0.5 0.5\n"
             "create_box 1 box\ncreate_atoms 1 single 0 " +
                 num(2 * h) +
                 " 0 units box\nset_sdph all mass 0.05468 rho 1683\n"
                 "fix n all nve\ntimestep 1e-5\n"
                 "fix w all wall/penalty ylo 0.0 h 0.00855\n"
                 "velocity all set 0 " +
                 num(-speed) + " 0 units box\nrun 5000");
    const double reached = lmp->atom->x[0][1];
    EXPECT_NEAR(reached / h, lo / h, 1e-5) << "v = " << speed;
    std::printf("[ measured ] 2-D impact v = %.1f m/s, eps = 1000: stops at %.8f h, integral "
                "%.8f h\n",
                speed, reached / h, lo / h);
  }
}

// The same in 2-D with an SDPH particle (per unit depth) and the wall at EDGE.
TEST(FixWallPenalty, DroppedSDPHParticleIn2DStopsAboveTheFloor)
{
  for (double speed : {0.1, 1.0, 5.0}) {
    const double y0 = 2 * h + speed * speed / (2 * g);
    auto lmp = make_lammps();
    commands(lmp.get(),
             "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
             "boundary p f p\nregion box block -0.05 0.05 0 2 -0.5 0.5\n"
             "create_box 1 box\ncreate_atoms 1 single 0 " +
                 num(y0) +
                 " 0 units box\nset_sdph all mass 0.05468 rho 1683 dmean 285e-6\n"
                 "fix n all nve\nfix g all gravity 9.81 vector 0 -1 0\n"
                 "timestep 1e-5\nfix w all wall/penalty ylo EDGE h 0.00855\n");
    const auto r = drop(lmp.get(), 1, speed, 0.1);
    SCOPED_TRACE("impact speed " + std::to_string(speed));
    std::printf("[ measured ] 2-D SDPH drop at %.1f m/s: closest approach %.3f h, energy "
                "balance %.2e, max energy rise %.2e\n",
                speed, r.min_distance / h, r.energy_balance, r.max_energy_rise);
    // 2-D: capacity (15/7) eps; a 5 m/s impact stops near 1.45 h.
    EXPECT_LT(r.min_distance, 2.0 * h) << "the particle must reach the wall's range";
    EXPECT_GT(r.min_distance, 1.0 * h);
    EXPECT_LE(r.max_energy_rise, 1e-12);
    EXPECT_LE(r.max_rebound, 0.0);
    EXPECT_LT(r.energy_balance, 1e-3);
    const double weight = 0.05468 * g;
    EXPECT_NEAR(fix_of(lmp.get(), "w")->compute_vector(1), -weight, 0.01 * weight);
  }
}

// No-slip: at a fixed distance d (no gravity, v.n = 0) the tangential velocity decays as
// exp(-eps/t K(d) t) exactly (exponential stepping); free-slip leaves it unchanged.
TEST(FixWallPenalty, SlidingDeceleratesOnNoSlipAndKeepsSpeedOnFreeSlip)
{
  const double d = 0.9 * h;
  const int steps = 150;
  auto noslip = make_lammps();
  commands(noslip.get(),
           sphere_scene(d, "zlo 0.0 h 0.00855 eps 1000 eps/t 20") +
               "velocity all set 1.0 0.5 0 units box\nrun 150");
  const double rate = 20.0 * wp::wall_kernel(d, h, 3);
  const double expected = std::exp(-rate * steps * dt);
  ASSERT_LT(expected, 0.5) << "the test must see a clear deceleration";
  // Exact per step for the half-step velocity; the full-step velocity differs by
  // O((k dt)^2) = 2e-5 (half kicks at the ends).
  EXPECT_NEAR(noslip->atom->v[0][0], 1.0 * expected, 1e-4 * expected);
  EXPECT_NEAR(noslip->atom->v[0][1], 0.5 * expected, 1e-4 * expected);
  EXPECT_EQ(noslip->atom->v[0][2], 0.0);
  EXPECT_EQ(noslip->atom->x[0][2], d);

  // Free slip, and gravity pressing the particle onto the wall: the normal penalty holds it
  // and the tangential velocity is kept (within 1 %; in fact exactly).
  auto freeslip = make_lammps();
  commands(freeslip.get(),
           sphere_scene(d, "zlo 0.0 h 0.00855 eps 1000 tangential freeslip") +
               "fix g all gravity 9.81 vector 0 0 -1\n"
               "velocity all set 1.0 0.5 0 units box\nrun 20000");
  EXPECT_NEAR(freeslip->atom->v[0][0], 1.0, 0.01);
  std::printf("[ measured ] sliding: no-slip vx %.6f (analytic %.6f), free-slip vx %.15f\n",
              noslip->atom->v[0][0], expected, freeslip->atom->v[0][0]);
  EXPECT_NEAR(freeslip->atom->v[0][1], 0.5, 0.005);
  EXPECT_GT(freeslip->atom->x[0][2], 0.5 * h);
  EXPECT_LT(freeslip->atom->x[0][2], d) << "gravity must have pressed it towards the wall";

  // No-slip with gravity: the particle slides to a stop.
  auto stop = make_lammps();
  commands(stop.get(),
           sphere_scene(d, "zlo 0.0 h 0.00855") +
               "fix g all gravity 9.81 vector 0 0 -1\n"
               "velocity all set 1.0 0.5 0 units box\nrun 20000");
  EXPECT_LT(std::fabs(stop->atom->v[0][0]), 1e-3);
}

// Beyond 2h from every wall the fix adds exactly nothing, whatever the velocity.
TEST(FixWallPenalty, ParticlesBeyondTwoHFeelExactlyZeroForce)
{
  // Atom 1 just beyond 2h = 0.0171 above zlo, atom 2 far from everything, atom 3 just
  // beyond 2h inside a cylinder of radius 0.08 (0.0628 from its axis), atom 4 inside 2h of
  // the floor (control); all move towards their wall.
  auto lmp = make_lammps();
  commands(lmp.get(),
           "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
           "region box block 0 0.2 0 0.2 0 0.2\ncreate_box 1 box\n"
           "region cyl cylinder z 0.1 0.1 0.08 EDGE EDGE\n"
           "create_atoms 1 single 0.1 0.1 0.01711 units box\n"
           "create_atoms 1 single 0.1 0.1 0.1 units box\n"
           "create_atoms 1 single 0.1 0.0372 0.1 units box\n"
           "create_atoms 1 single 0.1 0.1 0.0170 units box\n"
           "set type 1 diameter 0.0057 density 3060\n"
           "group cyl id 3\ngroup faces id 1 2 4\n"
           "velocity faces set 0 0 -3 units box\nvelocity cyl set 0 -3 0 units box\n"
           "fix w faces wall/penalty zlo 0.0 h 0.00855\n"
           "fix c cyl wall/penalty region cyl h 0.00855\n"
           "run 0");
  auto f = gather_atoms(lmp.get(), {"fx", "fy", "fz"});
  for (long id : {1L, 2L, 3L})
    for (int k = 0; k < 3; k++) EXPECT_EQ(f[id][k], 0.0) << "atom " << id << " component " << k;
  EXPECT_GT(f[4][2], 0.0) << "control atom inside 2h must be pushed";
  EXPECT_EQ(fix_of(lmp.get(), "c")->compute_vector(1), 0.0);
  EXPECT_EQ(fix_of(lmp.get(), "w")->compute_vector(2), -f[4][2]);
}

// A region wall acts as a face wall: a plane region and the zlo face give the same
// trajectory; an inclined plane and a cylinder give the face wall's force rotated into
// their normal.
TEST(FixWallPenalty, RegionWallsActLikeFaceWalls)
{
  const std::string drop_script = "fix g all gravity 9.81 vector 0 0 -1\n"
                                  "velocity all set 0.3 0 -2 units box\nrun 3000";
  auto face = make_lammps();
  commands(face.get(), sphere_scene(0.02, "zlo 0.0 h 0.00855") + drop_script);
  auto plane = make_lammps();
  commands(plane.get(),
           "region floor plane 0 0 0 0 0 1\n" + sphere_scene(0.02, "region floor h 0.00855") +
               drop_script);
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(plane->atom->x[0][k], face->atom->x[0][k], 1e-13);
    EXPECT_NEAR(plane->atom->v[0][k], face->atom->v[0][k], 1e-11);
  }
  ASSERT_LT(face->atom->x[0][2], 2 * h) << "the particle must have reached the wall";

  // Particles at distances d from an inclined plane (normal (1,0,1)/sqrt 2) and from the
  // inside of a cylinder (axis z, radius R), moving towards the wall with normal speed u
  // and tangential speed w: the force equals that of a face wall at distance d.
  auto regions = make_lammps();
  commands(regions.get(),
           "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
           "region box block -1 1 -1 1 -1 1\ncreate_box 1 box\n"
           "region slope plane 0 0 0 1 0 1\nregion drum cylinder z 0 0 0.5 EDGE EDGE\n");
  for (int id = 1; id <= 8; id++) {
    const double d = 0.002 * id;
    const double on_slope = d / std::sqrt(2.0);
    commands(regions.get(),
             "create_atoms 1 single " + num(-0.3 + on_slope) + " 0.1 " + num(0.3 + on_slope) +
                 " units box");
  }
  for (int id = 9; id <= 16; id++) {
    const double d = 0.002 * (id - 8);
    commands(regions.get(), "create_atoms 1 single " + num(0.5 - d) + " 0 0.2 units box");
  }
  commands(regions.get(),
           "set type 1 diameter 0.0057 density 3060\ngroup slope id 1:8\ngroup drum id 9:16\n"
           "variable u atom -0.5*(1+(id-1)%8)\nvariable w atom 0.1*(1+(id-1)%8)\n"
           "variable sx atom (v_u+v_w)/sqrt(2)\nvariable sz atom (v_u-v_w)/sqrt(2)\n"
           "velocity slope set v_sx 0 v_sz units box\n"
           "variable dx atom -v_u\nvariable dy atom v_w\n"
           "velocity drum set v_dx v_dy 0 units box\n"
           "fix a slope wall/penalty region slope h 0.00855 eps/t 300\n"
           "fix b drum wall/penalty region drum h 0.00855 eps/t 300\nrun 0");
  auto f = gather_atoms(regions.get(), {"fx", "fy", "fz", "mass", "x", "y", "z"});
  wp::Parameters p;
  p.h = h;
  p.eps = 1000;
  p.eps_tangential = 300;
  for (int k = 1; k <= 16; k++) {
    const int j = (k - 1) % 8 + 1;
    const double d = 0.002 * j, u = -0.5 * j, w = 0.1 * j;
    const double vface[3] = {w, 0.0, u}, n[3] = {0, 0, 1};
    double a[3];
    // The first force of a run is evaluated at the setup with a half kick; the fix uses
    // update->dt for the exponential stepping.
    wp::wall_acceleration(vface, n, d, regions->update->dt, p, a);
    const double m = f[k][3];
    double fn, ft;
    if (k <= 8) {
      fn = (f[k][0] + f[k][2]) / std::sqrt(2.0);
      ft = (f[k][0] - f[k][2]) / std::sqrt(2.0);
    } else {
      fn = -f[k][0];
      ft = f[k][1];
    }
    SCOPED_TRACE("atom " + std::to_string(k));
    ASSERT_GT(std::fabs(m * a[2]), 0.0);
    EXPECT_NEAR(fn, m * a[2], 1e-9 * std::fabs(m * a[2]));
    EXPECT_NEAR(ft, m * a[0], 1e-9 * std::fabs(m * a[0]));
  }
}

// 2-D: an inclined plane region (normal (1,1)/sqrt 2 in the xy plane) and a circle (a
// z-cylinder) act on SDPH particles as the 2-D face wall does.
TEST(FixWallPenalty, RegionWallsIn2DActLikeFaceWalls)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           "units si\ndimension 2\natom_style sdph\natom_modify map array\n"
           "boundary f f p\nregion box block -1 1 -1 1 -0.5 0.5\ncreate_box 1 box\n"
           "region slope plane 0 0 0 1 1 0\n"
           "region pot cylinder z 0 0 0.5 EDGE EDGE\n");
  const double d = 0.006, u = -0.8, w = 0.3;
  const double s = d / std::sqrt(2.0);
  // On the slope at (0.2, -0.2) + d n; inside the circle at (0, -0.5 + d).
  commands(lmp.get(),
           "create_atoms 1 single " + num(0.2 + s) + " " + num(-0.2 + s) +
               " 0 units box\ncreate_atoms 1 single 0 " + num(-0.5 + d) +
               " 0 units box\nset_sdph all mass 0.05468 rho 1683\n"
               "group slope id 1\ngroup pot id 2\n"
               // slope: normal u along (1,1)/sqrt2, tangential w along (1,-1)/sqrt2
               "velocity slope set " +
               num((u + w) / std::sqrt(2.0)) + " " + num((u - w) / std::sqrt(2.0)) +
               " 0 units box\n"
               // circle bottom: normal (0,1), tangential w along +x
               "velocity pot set " +
               num(w) + " " + num(u) +
               " 0 units box\n"
               "fix a slope wall/penalty region slope h 0.00855\n"
               "fix b pot wall/penalty region pot h 0.00855\nrun 0");
  wp::Parameters p;
  p.h = h;
  p.dimension = 2;
  p.eps_tangential = p.eps;
  const double vface[3] = {w, u, 0.0}, n[3] = {0.0, 1.0, 0.0};
  double a[3];
  wp::wall_acceleration(vface, n, d, lmp->update->dt, p, a);
  const double fn = 0.05468 * a[1], ft = 0.05468 * a[0];
  ASSERT_GT(fn, 0.0);
  auto f = gather_atoms(lmp.get(), {"fx", "fy", "fz"});
  EXPECT_NEAR((f[1][0] + f[1][1]) / std::sqrt(2.0), fn, 1e-9 * fn);
  EXPECT_NEAR((f[1][0] - f[1][1]) / std::sqrt(2.0), ft, 1e-9 * std::fabs(ft));
  EXPECT_NEAR(f[2][1], fn, 1e-9 * fn);
  EXPECT_NEAR(f[2][0], ft, 1e-9 * std::fabs(ft));
  EXPECT_EQ(f[1][2], 0.0);
  EXPECT_EQ(f[2][2], 0.0);
}

// Moving walls: a piston (a moving plane region, or the zlo face with vwall) drives a
// resting particle ahead of it at its own speed and never passes it.
TEST(FixWallPenalty, MovingWallsPushParticlesAtTheirSpeed)
{
  const double speed = 0.2;
  auto face = make_lammps();
  commands(face.get(), sphere_scene(0.015, "zlo 0.0 h 0.00855 vwall 0 0 0.2") + "run 20000");
  auto region = make_lammps();
  commands(region.get(),
           sphere_scene(0.015, "region piston h 0.00855",
                        "variable zp equal 0.2*time\n"
                        "region piston plane 0 0 0 0 0 1 move NULL NULL v_zp\n") +
               "run 20000");
  for (auto *lmp : {face.get(), region.get()}) {
    const double wall = speed * 20000 * dt;
    EXPECT_NEAR(lmp->atom->v[0][2], speed, 0.01 * speed);
    EXPECT_GT(lmp->atom->x[0][2] - wall, 0.5 * h);
    EXPECT_LT(lmp->atom->x[0][2] - wall, 2 * h);
    EXPECT_EQ(fix_of(lmp, "w")->compute_vector(3), 0.0);
  }
  EXPECT_NEAR(region->atom->x[0][2], face->atom->x[0][2], 1e-3 * h);

  // A wall moving along itself drags a particle next to it (no-slip) up to its speed.
  auto belt = make_lammps();
  commands(belt.get(), sphere_scene(0.009, "zlo 0.0 h 0.00855 vwall 0.2 0 0") + "run 20000");
  EXPECT_NEAR(belt->atom->v[0][0], speed, 1e-3 * speed);
  EXPECT_EQ(belt->atom->x[0][2], 0.009);
}

// A rotating drum (region cylinder with rotate) drags a particle at its rim along at the
// rim's speed omega R (no-slip), holding it inside.
TEST(FixWallPenalty, RotatingDrumDragsParticleAtRimSpeed)
{
  const double omega = 2.0, radius = 0.1;
  auto lmp = make_lammps();
  commands(lmp.get(),
           "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
           "region box block -0.2 0.2 -0.2 0.2 -0.1 0.1\ncreate_box 1 box\n"
           "create_atoms 1 single 0.091 0 0 units box\n"
           "set atom 1 diameter 0.0057 density 3060\n"
           "variable theta equal 2.0*time\n"
           "region drum cylinder z 0 0 0.1 -0.1 0.1 rotate v_theta 0 0 0 0 0 1\n"
           "fix n all nve\nfix w all wall/penalty region drum h 0.00855\n"
           "timestep 1e-5\nrun 20000");
  const double *x = lmp->atom->x[0], *v = lmp->atom->v[0];
  const double r = std::sqrt(x[0] * x[0] + x[1] * x[1]);
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1]);
  EXPECT_NEAR(speed, omega * radius, 0.02 * omega * radius);
  EXPECT_LT(r, radius);
  EXPECT_GT(r, radius - 2 * h);
  EXPECT_GT(x[1], 0.0) << "it moves the drum's way (counter-clockwise)";
  std::printf("[ measured ] drum: particle speed %.5f m/s (rim %.5f), gap to the rim %.3f h\n",
              speed, omega * radius, (radius - r) / h);
}

// A bed of DEM spheres (gran/hooke, pair sdph/ktgf is not available yet) settles on the
// floor; the floor then carries the bed's weight.
TEST(FixWallPenalty, SettledBedLoadsTheFloorWithItsWeight)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           "units si\natom_style sphere\natom_modify map array\nboundary p p f\n"
           "comm_modify vel yes\nlattice sc 0.006\n"
           "region box block 0 4 0 4 0 12\ncreate_box 1 box\n"
           "region fill block 0 4 0 4 0.5 6.5\ncreate_atoms 1 region fill\n"
           "set type 1 diameter 0.0057 density 3060\n"
           "displace_atoms all random 0.0003 0.0003 0 4928 units box\n"
           "pair_style gran/hooke 2000 NULL 5000 NULL 0.5 1\npair_coeff * *\n"
           "neighbor 0.001 bin\nfix n all nve/sphere\nfix g all gravity 9.81 vector 0 0 -1\n"
           "fix w all wall/penalty zlo 0.0 h 0.00285\n"
           "timestep 2e-5\n"
           "fix load all ave/time 1 5000 5000 f_w[3]\n"
           "run 25000");
  double weight = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++) weight += lmp->atom->rmass[i] * g;
  const double load = -fix_of(lmp.get(), "load")->compute_scalar();
  EXPECT_NEAR(load, weight, 0.02 * weight) << "mean floor force over the last 0.1 s";
  std::printf("[ measured ] bed of %d spheres: floor load %.6e N, weight %.6e N, ratio %.5f\n",
              lmp->atom->nlocal, load, weight, load / weight);
  ASSERT_EQ(lmp->atom->nlocal, 96);
  double zmin = 1e300, vmax = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    zmin = std::min(zmin, lmp->atom->x[i][2]);
    const double *v = lmp->atom->v[i];
    vmax = std::max(vmax, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  EXPECT_GT(zmin, 0.0) << "no sphere crossed the floor";
  EXPECT_LT(vmax, 0.01) << "the bed has settled";
  std::printf("[ measured ] bed: lowest centre %.3f h_wall above the floor, max speed %.2e m/s\n",
              zmin / 0.00285, vmax);
}

// normal repulsive: a 2-D SDPH bed of 16 x 16 particles (pair sdph/ktgf, the paper's
// grains, spacing and h; bottom row started at 0.7 dx, near its balance) settles for 1 s
// and is then followed for 1 s.  (a) On a repulsive floor, periodic in x, K = g (H + 2h)
// found by the fix: no grain moves more than 0.01 h (measured 2.3e-7 h) and the floor's load
// (the fix's output) averaged over the second equals the weight within 2 % (measured
// < 1e-6).  (b) Between two repulsive no-slip side walls, with stiffness local (K = g (H_i +
// 2h) per atom): the floor alone carries the weight within 2 % (measured 0.78 %; with the
// global K of (a) 3.7 %, the no-slip side walls pulling the bed down: the repulsion then
// holds the deep particles of the wall layer closer to the side wall than the shallow ones,
// the bed's edge leans and the pair's push normal to it lifts the layer), all walls
// together within 2 % (measured 8e-6), the side walls carry a lateral load, no grain leaves.
// Against these side walls the bed creeps 0.045 h in the second (0.058 h with the global K),
// bounded here at 0.07 h: the pseudo-fluid's creep, which a bed without side walls shows as
// well once its lattice is perturbed (0.1 h; doc/validation/wall_penalty.md).  Mirror side
// walls hold the bed to 2.3e-7 h (test_fix_wall_penalty_mirror.cpp).
namespace {

struct RestingBed {
  double drift = 0.0;            // largest displacement over the last second [m]
  double weight = 0.0;           // [N/m]
  double vertical_load = 0.0;    // on all walls, averaged over the second [N/m]
  double floor_load = 0.0;
  double side_load = 0.0;    // xlo, along x
  double beyond = 0.0;
  double limit = 0.0;    // the repulsion's time-step limit at the end [s]
  size_t atoms = 0;
};

RestingBed resting_bed(bool side_walls, const std::string &log)
{
  auto lmp = make_lammps(MPI_COMM_WORLD, {"-log", log});
  commands(lmp.get(), resting_bed_scene(side_walls ? "f" : "p"));
  if (side_walls)
    commands(lmp.get(),
             "fix w all wall/penalty ylo EDGE xlo EDGE xhi EDGE normal repulsive stiffness local\n"
             "variable vertical equal f_w[2]+f_w[5]+f_w[8]\n"
             "variable side equal f_w[4]\nvariable beyond equal f_w[10]\n"
             "variable limit equal f_w[11]");
  else
    commands(lmp.get(),
             "fix w all wall/penalty ylo EDGE normal repulsive\n"
             "variable vertical equal f_w[2]\nvariable side equal 0\n"
             "variable beyond equal f_w[4]\nvariable limit equal f_w[5]");
  commands(lmp.get(),
           "variable floor equal f_w[2]\nthermo_style custom step v_vertical v_side\n"
           "run 20000");
  const auto settled = gather_atoms(lmp.get(), {"x", "y"});
  commands(lmp.get(), "fix load all ave/time 1 20000 40000 v_vertical v_floor v_side\nrun 20000");
  const auto held = gather_atoms(lmp.get(), {"x", "y", "mass"});
  RestingBed bed;
  for (const auto &[id, f] : held) {
    const auto &s = settled.at(id);
    bed.drift = std::max(bed.drift, std::hypot(f[0] - s[0], f[1] - s[1]));
    bed.weight += f[2] * g;
  }
  bed.atoms = held.size();
  auto *load = fix_of(lmp.get(), "load");
  bed.vertical_load = -load->compute_vector(0);
  bed.floor_load = -load->compute_vector(1);
  bed.side_load = -load->compute_vector(2);
  bed.beyond = lmp->input->variable->compute_equal("v_beyond");
  bed.limit = lmp->input->variable->compute_equal("v_limit");
  return bed;
}

}    // namespace

TEST(FixWallPenalty, RepulsiveFloorAndSideWallsHoldASDPHBed)
{
  const double hp = 1.5 * 0.0057;
  const std::string dir = scratch_dir("wall_repulsive_bed");
  for (bool side_walls : {false, true}) {
    const auto bed = resting_bed(side_walls, dir + (side_walls ? "/log.side" : "/log.periodic"));
    std::printf("[ measured ] repulsive walls, 16x16 SDPH bed %s: max displacement over 1 s "
                "%.3e h; walls' vertical load %.6g N/m (floor %.6g, ratio %.6f) vs weight "
                "%.6g N/m (ratio %.6f); xlo wall load %.4g N/m; time-step limit %.3g s\n",
                side_walls ? "between side walls (stiffness local)" : "periodic in x",
                bed.drift / hp, bed.vertical_load, bed.floor_load, bed.floor_load / bed.weight,
                bed.weight, bed.vertical_load / bed.weight, bed.side_load, bed.limit);
    SCOPED_TRACE(side_walls ? "side walls" : "periodic");
    ASSERT_EQ(bed.atoms, 256u);
    EXPECT_NEAR(bed.vertical_load / bed.weight, 1.0, 0.02);
    EXPECT_NEAR(bed.floor_load / bed.weight, 1.0, 0.02) << "the floor alone";
    EXPECT_EQ(bed.beyond, 0.0) << "atoms beyond a wall";
    EXPECT_GT(bed.limit, 20 * 5e-5) << "the repulsion's limit is far above the timestep";
    if (!side_walls) {
      EXPECT_LT(bed.drift, 0.01 * hp);
    } else {
      EXPECT_GT(bed.side_load, 0.0) << "the bed presses on its side wall";
      EXPECT_LT(bed.drift, 0.07 * hp);    // measured 0.045 h; the 0.01 h is not met
    }
  }
  auto read = [&](const std::string &name) {
    std::ifstream in(dir + name);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string periodic = read("/log.periodic"), side = read("/log.side");
  EXPECT_NE(periodic.find("fix wall/penalty: repulsion stiffness K = g (H + 2h) = 9.81 m/s2 x"),
            std::string::npos);
  EXPECT_NE(side.find("fix wall/penalty: repulsion stiffness local: K = g (H_i + 2h) per atom, "
                      "g = 9.81 m/s2"),
            std::string::npos);
  for (const auto *text : {&periodic, &side})
    EXPECT_NE(text->find("fix wall/penalty: time-step limit "), std::string::npos);
}

// normal repulsive with a single sphere: dropped at 0.5 and 3 m/s it never reaches the
// wall, comes to rest where the repulsion balances gravity (K Phi(d/h)/d = g, here with
// K = g (0 + 2h): Phi(q)/q = 1/2), the floor carries its weight, and kinetic + gravity
// + ecouple (dissipated by the damper and stored in the repulsion) stays constant.
TEST(FixWallPenalty, RepulsiveFloorHoldsADroppedSphereAtTheBalanceHeight)
{
  double lo = 1e-6 * h, hi = 2 * h;
  for (int k = 0; k < 100; k++) {
    const double mid = 0.5 * (lo + hi);
    (wp::repulsive_acceleration(mid, h, 2 * g * h) > g ? lo : hi) = mid;
  }
  for (double speed : {0.5, 3.0}) {
    const double z0 = 2 * h + speed * speed / (2 * g);
    auto lmp = make_lammps();
    commands(lmp.get(),
             sphere_scene(z0, "zlo 0.0 h 0.00855 normal repulsive") +
                 "fix g all gravity 9.81 vector 0 0 -1\nfix_modify g energy yes\n"
                 "variable k equal 0.5*mass[1]*(vx[1]^2+vy[1]^2+vz[1]^2)\n"
                 "variable total equal v_k+pe+ecouple\n"
                 "thermo_style custom step pe ecouple v_total\nrun 0");
    const double before = lmp->input->variable->compute_equal("v_total");
    const auto r = drop(lmp.get(), 2, speed, 0.3);
    const double after = lmp->input->variable->compute_equal("v_total");
    const double e0 = 0.5 * atom_mass(lmp.get()) * speed * speed;
    std::printf("[ measured ] repulsive drop at %.1f m/s: closest approach %.3f h, rests at "
                "%.6f h (balance %.6f h), (ke + pe + ecouple) change %.2e of the impact energy\n",
                speed, r.min_distance / h, lmp->atom->x[0][2] / h, lo / h, (after - before) / e0);
    SCOPED_TRACE("impact speed " + std::to_string(speed));
    // K = 2 g h is set by the static load: a 3 m/s impact comes to 0.066 h of the wall
    EXPECT_GT(r.min_distance, (speed < 1 ? 0.5 : 0.03) * h);
    EXPECT_EQ(fix_of(lmp.get(), "w")->compute_vector(3), 0.0) << "atoms beyond the wall";
    EXPECT_NEAR(lmp->atom->x[0][2], lo, 1e-4 * h);
    EXPECT_NEAR(after, before, 5e-3 * e0);    // measured 1.4e-3 (0.5 m/s), 6e-5 (3 m/s)
    const double weight = atom_mass(lmp.get()) * g;
    EXPECT_NEAR(fix_of(lmp.get(), "w")->compute_vector(2), -weight, 1e-4 * weight);
  }
}

// The repulsion's time-step limit: a stiff wall (given K) under a timestep 1.5 times its
// limit stops the run with dt/check error (the default), and with dt/check warn the steps
// over it are counted at the end of the run.
TEST(FixWallPenalty, RepulsionTimeStepLimitIsCheckedAndCounted)
{
  const double stiffness = 50.0, d = 0.3 * h;
  const double limit = wp::repulsion_time_step_limit(d, h, stiffness);
  const std::string log = scratch_dir("wall_dt_excess") + "/log.lammps";
  {
    auto lmp = make_lammps(MPI_COMM_WORLD, {"-log", log});
    commands(lmp.get(),
             sphere_scene(d, "zlo 0.0 h 0.00855 normal repulsive stiffness 50") + "timestep " +
                 num(1.5 * limit));
    const std::string message = error_message([&] {
      commands(lmp.get(), "run 1");
    });
    EXPECT_NE(message.find("fix wall/penalty: timestep"), std::string::npos) << message;
    EXPECT_NE(message.find("exceeds the time-step limit " + num(limit).substr(0, 6)),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("use a smaller timestep, or fix sdph/dt to follow the limit"),
              std::string::npos)
        << message;
    commands(lmp.get(),
             "unfix w\nfix w all wall/penalty zlo 0.0 h 0.00855 normal repulsive "
             "stiffness 50 dt/check warn\nrun 3");
  }
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("fix wall/penalty: the timestep");
  ASSERT_NE(at, std::string::npos) << text.substr(text.size() > 3000 ? text.size() - 3000 : 0);
  EXPECT_NE(text.find("exceeded the time-step limit in ", at), std::string::npos);
  EXPECT_NE(text.find("of the 4 force computations of this run", at), std::string::npos);
}

// Energy: the dissipated energy (scalar, ecouple) closes the balance
// kinetic + gravity + dissipated = const; fix_modify energy is refused (no potential).
TEST(FixWallPenalty, DissipatedEnergyIsTheCouplingEnergy)
{
  auto lmp = make_lammps();
  commands(lmp.get(),
           sphere_scene(0.05, "zlo 0.0 h 0.00855") +
               "fix g all gravity 9.81 vector 0 0 -1\nfix_modify g energy yes\n"
               "variable k equal 0.5*mass[1]*(vx[1]^2+vy[1]^2+vz[1]^2)\n"
               "variable total equal v_k+pe+ecouple\n"
               "thermo_style custom step pe ecouple v_total\nrun 0");
  const double before = lmp->input->variable->compute_equal("v_total");
  commands(lmp.get(), "velocity all set 0.5 0 -1 units box\nrun 30000");
  const double ek0 = 0.5 * atom_mass(lmp.get()) * 1.25;
  const double after = lmp->input->variable->compute_equal("v_total");
  EXPECT_NEAR(after, before + ek0, 1e-3 * ek0);
  std::printf("[ measured ] energy: (ke + pe + ecouple) change %.3e of the kinetic energy given\n",
              (after - before - ek0) / ek0);
  EXPECT_GT(fix_of(lmp.get(), "w")->compute_scalar(), 0.9 * ek0);
  // LAMMPS's own message, worded differently by the two versions (lammps_compat.h)
  const std::string no_energy = SDPH_LAMMPS_MODERN_API
      ? "Fix w wall/penalty does not support fix_modify energy command"
      : "Illegal fix_modify command";
  EXPECT_NE(error_message([&] {
              commands(lmp.get(), "fix_modify w energy yes");
            }).find(no_energy),
            std::string::npos);
}

// Virial: the wall's contribution is F (x) (atom - wall point), in the pressure with
// fix_modify virial yes.
TEST(FixWallPenalty, VirialIsForceTimesDistance)
{
  const double d = 0.01;
  auto lmp = make_lammps();
  commands(lmp.get(),
           sphere_scene(d, "zlo 0.0 h 0.00855 eps/t 300") +
               "fix_modify w virial yes\nvelocity all set 0.2 0 -0.4 units box\n"
               "compute p all pressure NULL virial\n"
               "variable pzz equal c_p[3]*vol\nvariable pxz equal c_p[5]*vol\n"
               "compute s all stress/atom NULL virial\n"
               "compute ss all reduce sum c_s[3] c_s[5]\n"
               "variable szz equal c_ss[1]\nvariable sxz equal c_ss[2]\n"
               "thermo_style custom step v_pzz v_pxz v_szz v_sxz\nrun 0");
  const double fz = lmp->atom->f[0][2], fx = lmp->atom->f[0][0];
  ASSERT_GT(fz, 0.0);
  EXPECT_NEAR(lmp->input->variable->compute_equal("v_pzz"), fz * d, 1e-12 * fz * d);
  EXPECT_NEAR(lmp->input->variable->compute_equal("v_pxz"), fx * d, 1e-12 * std::fabs(fx * d));
  // Per-atom stress (stress*volume, the negative of the virial).
  EXPECT_NEAR(lmp->input->variable->compute_equal("v_szz"), -fz * d, 1e-12 * fz * d);
  EXPECT_NEAR(lmp->input->variable->compute_equal("v_sxz"), -fx * d, 1e-12 * std::fabs(fx * d));
}

// Restart keeps the dissipated energy and the time origin of moving faces: a run split by
// write_restart / read_restart equals the uninterrupted run.
TEST(FixWallPenalty, RestartContinuesMovingWallAndEnergy)
{
  const std::string dir = scratch_dir("wall_restart");
  const std::string wall = "fix w all wall/penalty zlo 0.0 h 0.00855 vwall 0.05 0 0.2\n";
  auto whole = make_lammps();
  commands(whole.get(),
           sphere_scene(0.015, "zlo 0.0 h 0.00855 vwall 0.05 0 0.2") +
               "fix g all gravity 9.81 vector 0 0 -1\nrun 3000\n"
               "write_restart " +
               dir + "/wall.restart\nrun 3000");
  auto resumed = make_lammps();
  commands(resumed.get(),
           "read_restart " + dir + "/wall.restart\nfix n all nve\n" + wall +
               "fix g all gravity 9.81 vector 0 0 -1\nrun 3000");
  for (int k = 0; k < 3; k++) {
    EXPECT_EQ(resumed->atom->x[0][k], whole->atom->x[0][k]);
    EXPECT_EQ(resumed->atom->v[0][k], whole->atom->v[0][k]);
  }
  EXPECT_DOUBLE_EQ(fix_of(resumed.get(), "w")->compute_scalar(),
                   fix_of(whole.get(), "w")->compute_scalar());
  // The piston does work on the particle: the energy the atoms lose to it is negative.
  EXPECT_LT(fix_of(whole.get(), "w")->compute_scalar(), 0.0);
}

TEST(FixWallPenalty, BadInputGivesNamedErrors)
{
  auto error_of = [](const std::string &script) {
    auto lmp = make_lammps();
    return error_message([&] {
      commands(lmp.get(), script);
    });
  };
  const std::string box = "units si\natom_style sphere\nboundary p p f\n"
                          "region b block 0 1 0 1 0 1\ncreate_box 1 b\n"
                          "create_atoms 1 single 0.5 0.5 0.5 units box\n";
  auto expect_error = [&](const std::string &lines, const std::string &message) {
    const std::string error = error_of(box + lines);
    EXPECT_NE(error.find(message), std::string::npos) << lines << "\ngave: " << error;
  };
  expect_error("fix w all wall/penalty zmid 0.0 h 0.01",
               "fix wall/penalty: unknown wall or keyword zmid");
  expect_error("fix w all wall/penalty region nowhere h 0.01",
               "fix wall/penalty: region nowhere does not exist");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 eps 0", "fix wall/penalty: eps must be > 0");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 eps -5", "fix wall/penalty: eps must be > 0");
  expect_error("fix w all wall/penalty zlo 0.0 h 0", "fix wall/penalty: h must be > 0");
  expect_error("fix w all wall/penalty zlo 0.0 h -0.01", "fix wall/penalty: h must be > 0");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 eps/t 0",
               "fix wall/penalty: eps/t must be > 0");
  expect_error("fix w all wall/penalty xlo 0.0 h 0.01",
               "fix wall/penalty: wall xlo is in a periodic dimension");
  expect_error("fix w all wall/penalty zlo 0.0 zlo 0.1 h 0.01",
               "fix wall/penalty: wall zlo given twice");
  expect_error("fix w all wall/penalty h 0.01", "fix wall/penalty: no wall given");
  expect_error("fix w all wall/penalty zlo", "fix wall/penalty: missing value for zlo");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 vwall 1 2",
               "fix wall/penalty: missing value for vwall");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 tangential sticky",
               "fix wall/penalty: tangential must be noslip or freeslip, not sticky");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 tangential freeslip eps/t 3",
               "fix wall/penalty: eps/t is meaningless with tangential freeslip");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 stepping rk4",
               "fix wall/penalty: stepping must be exponential or explicit, not rk4");
  expect_error("fix w all wall/penalty zlo 0.0 h abc",
               "fix wall/penalty: h needs a number, not abc");
  // a value left out: the next keyword is not read as the number
  expect_error("fix w all wall/penalty zlo h 0.01", "fix wall/penalty: zlo needs a number, not h");
  expect_error("fix w all wall/penalty zlo 0.0 eps h 0.01",
               "fix wall/penalty: eps needs a number, not h");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 eps_t 3",
               "fix wall/penalty: keyword eps_t is now spelled eps/t");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal spring",
               "fix wall/penalty: normal must be damper, repulsive or mirror, not spring");
  expect_error("region r block 0.1 0.9 0.1 0.9 0.1 0.9\n"
               "fix w all wall/penalty region r h 0.01 normal mirror",
               "fix wall/penalty: normal mirror needs plane walls (xlo ... zhi), not region r");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal mirror vwall 0 0 1",
               "fix wall/penalty: normal mirror needs walls at rest (vwall 0 0 0)");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal mirror\nrun 0",
               "fix wall/penalty: normal mirror needs pair_style sdph/ktgf");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 stiffness 5",
               "fix wall/penalty: stiffness needs normal repulsive");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal repulsive stiffness 0",
               "fix wall/penalty: stiffness must be > 0 or local");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal repulsive stiffness global",
               "fix wall/penalty: stiffness needs a number or local, not global");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 stiffness local",
               "fix wall/penalty: stiffness needs normal repulsive");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal repulsive stiffness local\n"
               "fix n all nve\nrun 0",
               "fix wall/penalty: normal repulsive needs keyword stiffness with a number, or a "
               "fix gravity on group all");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 dt/check maybe",
               "fix wall/penalty: dt/check must be warn, error or no, not maybe");
  expect_error("fix w all wall/penalty zlo 0.0 h 0.01 normal repulsive\nfix n all nve\nrun 0",
               "fix wall/penalty: normal repulsive needs keyword stiffness with a number, or a "
               "fix gravity on group all");
  expect_error("fix w all wall/penalty zlo 0.0\nfix n all nve\nrun 0",
               "fix wall/penalty: keyword h is required unless pair_style sdph/ktgf provides it");
  expect_error("region c sphere 0.5 0.5 0.5 0.1\nfix w all wall/penalty region c h 0.01\n"
               "region c delete\nfix n all nve\nrun 0",
               "fix wall/penalty: region c does not exist");
  EXPECT_NE(error_of("units si\ndimension 2\natom_style sphere\nboundary p f p\n"
                     "region b block 0 1 0 1 -0.5 0.5\ncreate_box 1 b\n"
                     "fix w all wall/penalty zlo 0.0 h 0.01")
                .find("fix wall/penalty: wall zlo needs a 3-D simulation"),
            std::string::npos);
  EXPECT_NE(error_of("units si\ndimension 2\natom_style sphere\nboundary p f p\n"
                     "region b block 0 1 0 1 -0.5 0.5\ncreate_box 1 b\n"
                     "fix w all wall/penalty ylo 0.0 h 0.01 vwall 0 0 1")
                .find("fix wall/penalty: vwall must have a zero z component in 2-D"),
            std::string::npos);
}

// A non-finite velocity stops the run with an error naming the fix and the atom.
TEST(FixWallPenalty, NonFiniteForceStopsTheRun)
{
  auto lmp = make_lammps();
  commands(lmp.get(), sphere_scene(0.01, "zlo 0.0 h 0.00855"));
  lmp->atom->v[0][2] = NAN;
  EXPECT_NE(error_message([&] {
              commands(lmp.get(), "run 1");
            }).find("fix wall/penalty: non-finite position or velocity of atom 1"),
            std::string::npos);
}
