/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   Steve Plimpton, sjplimp@sandia.gov

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: SDPH project (smoothed discrete particle hydrodynamics
   package for LAMMPS; see LICENSE and doc/Packages_sdph.rst)
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   SDPH package for LAMMPS: pair_style sdph/ktgf, the solid pseudo-fluid of
   SDPH (PHYSICS.md sections 2-3, doc/pair_sdph_ktgf.rst): KTGF stress,
   packing pressure, Monaghan artificial viscosity, and the rates drho,
   dtheta, dtemp.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sdph/ktgf,PairSDPHKTGF);
// clang-format on
#else

#ifndef LMP_PAIR_SDPH_KTGF_H
#define LMP_PAIR_SDPH_KTGF_H

#include "pair.h"
#include "sdph_kernel.h"
#include "sdph_ktgf.h"
#include "sdph_mirror.h"
#include "sdph_time_step.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class AtomVecSDPH;

class PairSDPHKTGF : public Pair {
 public:
  PairSDPHKTGF(class LAMMPS *);
  ~PairSDPHKTGF() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;

  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  void *extract(const char *, int &) override;
  // the end of a run (fix sdph post_run): how many steps exceeded the time-step limit
  void report_time_step_excess();
  // "" or how often the timestep exceeded the limit in this run so far (every rank)
  std::string time_step_excess_summary() const;
  // fix wall/penalty normal mirror (fix post_force): adds to force_on_walls (3 per wall of
  // `wall_fix`) minus the force its walls' images exerted on this rank's particles
  void add_mirror_loads(const class FixWallPenalty *wall_fix,
                        std::vector<double> &force_on_walls) const;
  double memory_usage() override;

 private:
  enum class DtCheck { NONE, WARN, ERROR };

  // settings
  double h;                    // smoothing length (kernel support 2h)
  double av_alpha, av_beta;    // Monaghan artificial viscosity
  double cfl;                  // Courant number of the sound-speed limit
  double diffusion_number;     // coefficient of the h^2/nu limits
  bool production, heat;       // stress work into Theta; grain heat conduction
  DtCheck dt_check;
  sdph::Kernel kernel;
  sdph::ClosureSettings closures;

  // per type (1..ntypes): the material
  double *rho_s, *restitution, *friction_angle, *alpha_max, *c_s, *kappa_s;

  // per atom (local + ghost), grown with atom->nmax
  int nmax;
  double **gradv;                     // (grad v)_ab = d v_a / d x_b, row-major 9 values
  double **stress_rho2;               // sigma / rho^2: xx yy zz xy xz yz (the force pass's form)
  double *sound_speed;                // c = sqrt(d p_s / d rho)
  double *theta_conductivity;         // k_Theta
  double *heat_conductivity;          // alpha_s kappa_s
  double *pressure;                   // p_s (local atoms; diagnostics)
  double *packing_rho2;               // p_fr / rho^2: its work is elastic, not granular heat
  std::vector<double> pair_factor;    // (1/r) dW/dr of each listed pair, pass 1 -> pass 3
  std::vector<double> sin_friction;         // sin(friction angle) per type, for the stress pass
  std::vector<int> support_j;               // force pass: i's neighbours with wf != 0
  std::vector<double> support_wf;           // and their kernel factors
  std::vector<double> support_inverse;      // and 1 / ((r^2 + eta^2)(rho_i + rho_j))

  std::vector<double> particle_volume;    // m / rho (local + ghost), for the gradient pass
  // What the force pass reads and sums of a neighbour, packed per particle (local + ghost): a
  // neighbour is one to two cache lines instead of a load from each of a dozen arrays.
  // Gathered from the atom and pair arrays before the pass; the sums start from the atom's
  // values and are written back after it, so every sum is formed in the same order.
  template <int DIM> struct alignas(64) ForceSite {
    double x[DIM], v[DIM];
    double sigma_rho2[DIM == 2 ? 3 : 6];    // sigma / rho^2: xx yy xy (2-D), xx yy zz xy xz yz
    double c, p_fr_rho2, k_theta, theta, m, rho, inv_rho;
  };
  // read only when heat conduction has something to conduct
  struct HeatSite {
    double k, temp, inv_c;    // alpha_s kappa_s, T, 1 / c_s
  };
  template <int DIM> struct alignas(64) ForceSums {
    double f[DIM], drho, dtheta, dtemp;
  };
  // what a pair's terms (pair_terms in the .cpp) are computed with
  struct PairConstants {
    double alpha, beta, h, eta2;    // artificial viscosity, smoothing length, 0.01 h^2
  };
  PairConstants pair_constants() const { return {av_alpha, av_beta, h, 0.01 * h * h}; }
  template <int DIM> struct PassBuffers {
    std::vector<ForceSite<DIM>> force_sites;
    std::vector<HeatSite> heat_sites;
    std::vector<ForceSums<DIM>> force_sums;
  };
  PassBuffers<2> buffers_2d;
  PassBuffers<3> buffers_3d;
  template <int DIM> PassBuffers<DIM> &buffers();

  // time-step limits of the last force computation (all ranks)
  double dt_limit, dt_sound, dt_diffusion, max_sound_speed;
  bool dt_reported, dt_warned;
  // this rank's atom with the smallest step in the last force computation: step, tag, x y z,
  // c, |v|, rho (named in the message when the timestep exceeds the limit)
  double limiting_atom[8];
  std::string limiting_atom_text();
  // this run: steps whose timestep exceeded the limit, and the smallest limit
  sdph::TimeStepTally time_step_tally;

  void allocate();
  void grow_peratom();
  void set_material(int ilo, int ihi, const sdph::SolidsMaterial &, const std::string &where);
  sdph::SolidsMaterial read_material_file(const std::string &file, const std::string &name);
  sdph::SolidsMaterial material(int type) const;
  // the pair passes are compiled per dimension (and kernel): in 2-D the z parts of every
  // vector and tensor are zero, and skipping them is most of the saving
  template <int DIM, sdph::Kernel KERNEL> void velocity_gradient_pass(int newton_pair);
  void stress_pass(double &local_dt_sound, double &local_dt_diffusion, double &local_cmax);
  template <class V> struct ParticleStress;    // what the stress pass gives a particle
  void stress_of_particle(int i, AtomVecSDPH *avec, double &local_dt_sound,
                          double &local_dt_diffusion, double &local_cmax);
  template <class V>
  void store_stress(int i, AtomVecSDPH *avec, const ParticleStress<V> &, int lane,
                    double &local_dt_sound, double &local_dt_diffusion, double &local_cmax);
  // true when the heat fluxes of the force pass can be non-zero (heat yes, some kappa_s > 0
  // and T not the same at every local and ghost particle); otherwise they are exactly 0
  bool heat_flows() const;
  template <int DIM> void force_pass(int newton_pair);
  template <int DIM, bool HEAT, bool WORK, bool TALLY> void force_pass_loop(int newton_pair);
  template <int DIM, bool HEAT> void gather_force_data(int nsum);
  template <int DIM, class Add>
  void pairs_in_lanes(const ForceSite<DIM> &si, const int *jlist, int jnum, const double *factor,
                      const ForceSite<DIM> *site, const PairConstants &constants, Add &add);
  void check_time_step(double, double, double);

  // mirror boundaries (sdph_mirror.h): the planes, and the force their images exert on this
  // rank's particles in the last force computation (3 per plane)
  std::vector<sdph::MirrorPlane> mirrors;
  std::vector<std::pair<const class FixWallPenalty *, int>> mirror_owners;    // fix, its wall
  std::vector<double> mirror_force;
  void find_mirror_planes();
  template <class Fn> void for_each_mirror_pair(Fn fn);
  template <int DIM> void mirror_gradient_pass(int newton_pair);
  template <int DIM, bool HEAT, bool WORK> void mirror_force_pass(int newton_pair);
};

}    // namespace LAMMPS_NS

#endif
#endif
