// fix wall/penalty normal mirror: the images of pair sdph/ktgf (sdph_mirror.h) against a
// system that holds them as real particles, and a bed at rest between mirror side walls.

#include "lammps_fixture.h"

#include "atom.h"
#include "fix.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace sdph_test;

namespace {

constexpr double spacing = 0.0057;
constexpr double h = 1.5 * spacing;

// A perturbed lattice of `dim` dimensions with a smooth, non-symmetric state (position
// offsets, velocity, rho, theta, temp), a function of the distance |q| from the plane q = 0
// of the mirror axis (x in 2-D, y in 3-D) and of the other coordinates, with the normal
// components of the offsets and the velocity odd in q (free slip) or every velocity
// component odd (no slip).  `mirrored`: the box spans [-L, L] along that axis, periodic,
// and holds the bed and its images as real particles; else [0, L] with mirror walls at both
// ends (L = 8 spacings > 4h: no image of an image is in range).  After `run 0`: the forces and rates of every atom.
struct MirrorScene {
  std::map<long, std::vector<double>> atoms;
  double pressure[3] = {0.0, 0.0, 0.0};    // diagonal of the virial pressure tensor
};

MirrorScene mirror_scene(int dim, bool mirrored, bool noslip, const std::string &pair_options)
{
  const std::string q = dim == 2 ? "x" : "y", other = dim == 2 ? "y" : "x";
  auto lmp = make_lammps(MPI_COMM_SELF);
  const std::string low = mirrored ? "-8" : "0";
  const std::string box = dim == 2 ? "region box block " + low + " 8 0 7 -0.5 0.5\n"
                                   : "region box block 0 8 " + low + " 8 0 6\n";
  const std::string boundary = dim == 2 ? (mirrored ? "p f p" : "f f p")
                                        : (mirrored ? "p p f" : "p f f");
  const std::string sign = "(2*(" + q + ">=0)-1)", aq = "abs(" + q + ")";
  // the state: smooth, of every coordinate, no symmetry of its own
  const std::string phase = "(1.3*" + aq + "/" + std::to_string(spacing) + "+0.7*" + other + "/" +
      std::to_string(spacing) + (dim == 3 ? "+0.4*z/" + std::to_string(spacing) : "") + ")";
  const std::string vsign = noslip ? sign : "1";
  std::string script = "units si\ndimension " + std::to_string(dim) +
      "\natom_style sdph\nboundary " + boundary + "\natom_modify map array\n" + "lattice " +
      (dim == 2 ? "sq " : "sc ") + std::to_string(spacing) + " origin 0.5 0.5 " +
      (dim == 2 ? "0\n" : "0.5\n") + box + "create_box 1 box\ncreate_atoms 1 box\n";
  script += "variable dn atom " + sign + "*0.08*" + std::to_string(spacing) + "*sin(2.1+" + phase +
      ")\n" + "variable dt atom 0.06*" + std::to_string(spacing) + "*cos(0.4+" + phase + ")\n";
  script += "displace_atoms all move " +
      (dim == 2 ? std::string("v_dn v_dt 0") : std::string("v_dt v_dn v_dt")) + " units box\n";
  script += "variable vn atom " + sign + "*0.3*sin(1.1+" + phase + ")\n" + "variable vt atom " +
      vsign + "*0.2*cos(0.3+2*" + phase + ")\n" + "variable vz atom " + vsign + "*0.1*sin(0.9+" +
      phase + ")\n" + "variable rho atom 1683*(1+0.04*sin(0.5+" + phase + "))\n" +
      "variable theta atom 1e-3*(1.2+sin(1.7+" + phase + "))\n" +
      "variable temp atom 300+20*sin(2.5+" + phase + ")\n";
  script += dim == 2 ? "velocity all set v_vn v_vt 0\n" : "velocity all set v_vt v_vn v_vz\n";
  script += "set_sdph all mass " + std::to_string(0.55 * 3060 * std::pow(spacing, dim)) +
      " rho v_rho dmean 285e-6 theta v_theta temp v_temp\n" + "pair_style sdph/ktgf " +
      std::to_string(h) + " kernel wendland " + pair_options + "\n" +
      "pair_coeff * * 3060 0.9 30 0.63 840 1.0\nfix int all sdph\n";
  if (dim == 2) script += "fix 2d all enforce2d\n";
  // the fix's own damper acts on its group only: an empty group leaves the images alone
  if (!mirrored)
    script += "group nobody empty\nfix m nobody wall/penalty " + q + "lo EDGE " + q +
        "hi EDGE normal mirror tangential " + (noslip ? "noslip" : "freeslip") + "\n";
  script += "compute pv all pressure NULL virial\nthermo_style custom step c_pv[1] c_pv[2] "
            "c_pv[3]\ntimestep 1e-6\nrun 0\n";
  commands(lmp.get(), script);
  MirrorScene scene;
  for (int k = 0; k < 3; k++) {
    commands(lmp.get(), "variable p equal c_pv[" + std::to_string(k + 1) + "]");
    scene.pressure[k] = lmp->input->variable->compute_equal("v_p");
  }
  scene.atoms =
      gather_atoms(lmp.get(), {"x", "y", "z", "fx", "fy", "fz", "drho", "dtheta", "dtemp"});
  return scene;
}

// The largest difference of each of forces, drho, dtheta, dtemp between the atoms of
// `walls` and the same atoms in `mirrored` (matched by position), relative to the largest
// value of that quantity; -1 where an atom has no match.
std::vector<double> largest_differences(const std::map<long, std::vector<double>> &walls,
                                        const std::map<long, std::vector<double>> &mirrored)
{
  std::vector<double> largest(4, 0.0), scale(4, 0.0);
  for (const auto &[id, a] : walls) {
    const std::vector<double> *match = nullptr;
    for (const auto &[jd, b] : mirrored)
      if (std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]) < 1e-9)
        match = &b;
    if (!match) return {-1.0, -1.0, -1.0, -1.0};
    const double fdiff = std::hypot(a[3] - (*match)[3], a[4] - (*match)[4], a[5] - (*match)[5]);
    largest[0] = std::max(largest[0], fdiff);
    scale[0] = std::max(scale[0], std::hypot(a[3], a[4], a[5]));
    for (int k = 1; k < 4; k++) {
      largest[k] = std::max(largest[k], std::fabs(a[5 + k] - (*match)[5 + k]));
      scale[k] = std::max(scale[k], std::fabs(a[5 + k]));
    }
  }
  for (int k = 0; k < 4; k++) largest[k] = scale[k] > 0.0 ? largest[k] / scale[k] : -1.0;
  return largest;
}

}    // namespace

// With free slip the images are the bed's mirror image: every force and rate of the bed
// between mirror walls equals that of the same particle in a periodic box twice as wide
// holding the images as particles (2-D mirror on x, 3-D on y: the stress reflection of both
// axes' shear components).  With no slip the images move against the bed; without shear and
// bulk viscosity (the stress then -p I, which reflects onto itself) the same holds.  Measured:
// 1e-15 to 1e-13 relative; a wrong sign of one stress component, of the images' velocity or
// a missing self-image gives 1e-2 or more.
TEST(FixWallPenaltyMirror, ImagesActAsTheMirroredParticles)
{
  struct Case {
    int dim;
    bool noslip;
    std::string pair_options;
  };
  const Case cases[] = {{2, false, ""},
                        {3, false, ""},
                        {2, true, "viscosity no friction no"},
                        {3, true, "viscosity no friction no"}};
  int compared = 0;
  for (const auto &c : cases) {
    const auto walls_scene = mirror_scene(c.dim, false, c.noslip, c.pair_options);
    const auto mirrored_scene = mirror_scene(c.dim, true, c.noslip, c.pair_options);
    const auto &walls = walls_scene.atoms, &mirrored = mirrored_scene.atoms;
    ASSERT_EQ(mirrored.size(), 2 * walls.size());
    const auto diff = largest_differences(walls, mirrored);
    // an image pair's virial is half a pair's (the share of the particle in the mirrored
    // system), so the virial pressure is the mirrored system's (twice the virial in twice
    // the volume); measured equal within 1e-15 relative, 7-18 % off with the whole pair's
    // virial.  Only with free slip: a system holding no-slip images is not a mirror image
    // of itself (the images' velocity is not the reflected one), so its image half has
    // another virial.
    for (int k = 0; k < (c.noslip ? 0 : c.dim); k++) {
      std::printf("[ measured ] mirror %d-D: virial pressure %d %.10g Pa, mirrored %.10g Pa\n",
                  c.dim, k, walls_scene.pressure[k], mirrored_scene.pressure[k]);
      EXPECT_NEAR(walls_scene.pressure[k], mirrored_scene.pressure[k],
                  1e-10 * std::fabs(mirrored_scene.pressure[k]));
      EXPECT_GT(std::fabs(mirrored_scene.pressure[k]), 0.0);
    }
    std::printf("[ measured ] mirror %d-D %s: largest relative difference to the mirrored "
                "particles: force %.2e, drho %.2e, dtheta %.2e, dtemp %.2e (%zu atoms)\n",
                c.dim, c.noslip ? "noslip" : "freeslip", diff[0], diff[1], diff[2], diff[3],
                walls.size());
    for (int k = 0; k < 4; k++) {
      EXPECT_GE(diff[k], 0.0) << "every atom matched, every quantity non-zero";
      EXPECT_LT(diff[k], 1e-10) << "quantity " << k << ", " << c.dim << "-D";
    }
    compared++;
  }
  EXPECT_EQ(compared, 4);
}

// A 2-D SDPH bed of 16 x 16 particles (the scene of FixWallPenalty's
// RepulsiveFloorAndSideWallsHoldASDPHBed: the paper's grains, spacing and h) on a repulsive
// floor between mirror side walls settles for 1 s and is followed for 1 s.  Free slip: the
// bed with its images is the periodic bed, at rest to 2.3e-7 h (the issue's bound 0.01 h;
// repulsive side walls 0.045 h); the floor carries the weight (measured 1 + 1.2e-8), each
// side wall the same lateral load, 0.935 of rho g H^2 / 2 (the SPH bed's pressure is a few
// per cent below the hydrostatic, as in PairSDPHKTGF's resting bed).  No slip: the side walls
// hold part of the weight (1.5 % measured, a Janssen wall), the walls together all of it,
// and the bed creeps 0.086 h in the second: the pseudo-fluid's own creep, which a bed
// without side walls shows too once its lattice is perturbed (doc/validation/wall_penalty.md).
TEST(FixWallPenaltyMirror, MirrorSideWallsHoldASDPHBed)
{
  for (const std::string slip : {"freeslip", "noslip"}) {
    auto lmp = make_lammps(MPI_COMM_WORLD, {"-log", "none"});
    commands(lmp.get(),
             resting_bed_scene("f") + R"(
fix floor all wall/penalty ylo EDGE normal repulsive
fix sides all wall/penalty xlo EDGE xhi EDGE normal mirror tangential )" +
                 slip + R"(
variable floor equal -f_floor[2]
variable walls equal -f_sides[2]-f_sides[5]
variable xlo equal -f_sides[1]
variable xhi equal f_sides[4]
thermo_style custom step v_floor v_xlo
run 20000
fix ref all store/state 0 x y
variable drift atom sqrt((x-f_ref[1])^2+(y-f_ref[2])^2)
compute drift all reduce max v_drift
fix load all ave/time 1 20000 40000 v_floor v_walls v_xlo v_xhi
thermo_style custom step v_floor v_xlo c_drift
run 20000
variable d equal c_drift
variable beyond equal f_sides[7]+f_floor[4]
)");
    auto *load = lmp->modify->fix[lmp->modify->find_fix("load")];
    double weight = 0.0;
    for (int i = 0; i < lmp->atom->nlocal; i++) weight += lmp->atom->rmass[i] * 9.81;
    const double floor_load = load->compute_vector(0), walls = load->compute_vector(1);
    const double xlo = load->compute_vector(2), xhi = load->compute_vector(3);
    const double drift = lmp->input->variable->compute_equal("v_d");
    const double beyond = lmp->input->variable->compute_equal("v_beyond");
    const double height = 16 * 0.0057, fluid = 0.55 * 3060 * 9.81 * height * height / 2;
    std::printf("[ measured ] 16x16 bed, repulsive floor, mirror side walls (%s): largest "
                "displacement over 1 s %.3e h; floor / weight %.9f, side walls' vertical "
                "load / weight %.6f; lateral loads %.6g and %.6g N/m, %.4f of rho g H^2/2\n",
                slip.c_str(), drift / h, floor_load / weight, walls / weight, xlo, xhi,
                xlo / fluid);
    SCOPED_TRACE(slip);
    ASSERT_EQ(lmp->atom->natoms, 256);
    EXPECT_EQ(beyond, 0.0) << "atoms beyond a wall";
    EXPECT_NEAR((floor_load + walls) / weight, 1.0, 0.02);
    EXPECT_NEAR(xlo, xhi, 1e-6 * xlo) << "the two side walls carry the same load";
    EXPECT_NEAR(xlo / fluid, 0.93, 0.05);    // measured 0.935 (free slip), 0.909 (no slip)
    if (slip == "freeslip") {
      EXPECT_LT(drift, 0.01 * h);
      EXPECT_NEAR(floor_load / weight, 1.0, 1e-6) << "free-slip walls carry no weight";
    } else {
      EXPECT_GT(walls / weight, 0.005) << "no-slip side walls hold part of the weight";
      EXPECT_LT(walls / weight, 0.05);
      EXPECT_LT(drift, 0.15 * h);    // measured 0.086 h: the pseudo-fluid's creep
    }
  }
}

// A run continued from write_restart / read_restart (the fixes re-specified) is the run
// continued by a second run command: the mirror planes are found again from the walls, the
// pair's settings come from the restart file.  Measured: positions, velocities and Theta bit
// for bit, the walls' loads equal.  (Against one unbroken run a split differs: a run's setup
// computes the forces with vest = v and the corrected rho, Theta, T instead of the predicted
// ones, 1e-6 of the largest velocity after one step.)
TEST(FixWallPenaltyMirror, RestartContinuesLikeASecondRun)
{
  const std::string scene = stirred_bed_scene(10, 10) + R"(
pair_style sdph/ktgf 0.00855 kernel wendland
pair_coeff * * 3060 0.9 30 0.63 840 1.0
timestep 5e-5
)";
  const std::string setup = "fix int all sdph\nfix 2d all enforce2d\n"
                            "fix g all gravity 9.81 vector 0 -1 0\n"
                            "fix floor all wall/penalty ylo EDGE normal repulsive stiffness 2\n"
                            "fix m all wall/penalty xlo EDGE xhi EDGE normal mirror\n";
  const std::string file = scratch_dir("wall_mirror_restart") + "/mirror.restart";
  auto whole = make_lammps();
  commands(whole.get(), scene + setup + "run 100\nwrite_restart " + file + "\nrun 100");
  auto second = make_lammps();
  commands(second.get(), "read_restart " + file + "\n" + setup + "run 100");
  expect_same_atoms(whole.get(), second.get(), {"x", "y", "vx", "vy", "theta"}, 0.0, 1e-300);
  auto *m1 = whole->modify->fix[whole->modify->find_fix("m")];
  auto *m2 = second->modify->fix[second->modify->find_fix("m")];
  int compared = 0;
  for (int k = 0; k < 6; k++, compared++) EXPECT_EQ(m1->compute_vector(k), m2->compute_vector(k));
  EXPECT_GT(std::fabs(m1->compute_vector(0)), 1.0) << "the bed presses on the xlo mirror";
  EXPECT_EQ(compared, 6);
}
