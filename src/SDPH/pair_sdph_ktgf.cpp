/* ----------------------------------------------------------------------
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
   SDPH package for LAMMPS: pair_style sdph/ktgf (PHYSICS.md sections 2-3).

   One force computation is three passes over the half neighbour list:
   1. velocity gradient (grad v)_i = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij,
      summed back from ghosts (newton_pair on);
   2. per particle: KTGF closures, stress sigma_i = -p_s I + tau_s, sound speed,
      conductivities, collisional dissipation; forward comm to the ghosts;
   3. pair forces, continuity, stress work, conduction of Theta and of heat.

   Passes 1 and 3 are compiled per dimension.  In 2-D LAMMPS keeps z = 0 and fix enforce2d
   (or the pair itself, whose z force is then zero) keeps v_z = 0, so every z term of the
   3-D formulas is exactly zero: the 2-D passes leave them out and give the same numbers.
------------------------------------------------------------------------- */

#include "pair_sdph_ktgf.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_wall_penalty.h"
#include "force.h"
#include "lammps_compat.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "potential_file_reader.h"
#include "sdph_conduction.h"
#include "sdph_evaporation.h"
#include "sdph_kernel.h"
#include "sdph_lanes.h"
#include "timer.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

using namespace LAMMPS_NS;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int stress_comm_size = 10;    // sigma (6), c, k_Theta, k_heat, p_fr

enum { XX, YY, ZZ, XY, XZ, YZ };

// the velocity-gradient components a 2-D pass fills: xx xy yx yy (comm_reverse = 4)
constexpr int gradv_2d[4] = {0, 1, 3, 4};
// the stress components a 2-D force pass reads (forward comm 3 + 4 instead of 6 + 4)
constexpr int stress_2d[3] = {XX, YY, XY};

// t = S . g for the symmetric S (xx yy zz xy xz yz); in 2-D g_z = 0 and t_z is not needed.
// V: double, or Lanes (two pairs at a time)
template <int DIM, class V> inline void contract(const V *S, const V *g, V *t)
{
  if constexpr (DIM == 2) {
    t[0] = S[XX] * g[0] + S[XY] * g[1];
    t[1] = S[XY] * g[0] + S[YY] * g[1];
  } else {
    t[0] = S[XX] * g[0] + S[XY] * g[1] + S[XZ] * g[2];
    t[1] = S[XY] * g[0] + S[YY] * g[1] + S[YZ] * g[2];
    t[2] = S[XZ] * g[0] + S[YZ] * g[1] + S[ZZ] * g[2];
  }
}

// t = S . g with S = sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I from the force pass's packed
// stresses (2-D: xx yy xy; 3-D: xx yy zz xy xz yz)
template <int DIM, class V>
inline void pair_traction(const V *si, const V *sj, V pi_ij, const V *g, V *t)
{
  if constexpr (DIM == 2) {
    const V sxx = si[0] + sj[0] - pi_ij, syy = si[1] + sj[1] - pi_ij;
    const V sxy = si[2] + sj[2];
    t[0] = sxx * g[0] + sxy * g[1];
    t[1] = sxy * g[0] + syy * g[1];
  } else {
    V S[6];
    S[XX] = si[0] + sj[0] - pi_ij;
    S[YY] = si[1] + sj[1] - pi_ij;
    S[ZZ] = si[2] + sj[2] - pi_ij;
    S[XY] = si[3] + sj[3];
    S[XZ] = si[4] + sj[4];
    S[YZ] = si[5] + sj[5];
    contract<DIM>(S, g, t);
  }
}

using sdph::lane_min;
#ifdef SDPH_LANES
using sdph::Lanes;

// two ForceSites (or one twice), field by field in the two lanes
template <int DIM> struct SiteLanes {
  Lanes x[DIM], v[DIM], sigma_rho2[DIM == 2 ? 3 : 6];
  Lanes c, p_fr_rho2, k_theta, theta, m, rho, inv_rho;
};
template <int DIM, class Site> inline SiteLanes<DIM> site_lanes(const Site &s0, const Site &s1)
{
  SiteLanes<DIM> s;
  for (int a = 0; a < DIM; a++) {
    s.x[a] = Lanes{s0.x[a], s1.x[a]};
    s.v[a] = Lanes{s0.v[a], s1.v[a]};
  }
  for (int k = 0; k < (DIM == 2 ? 3 : 6); k++)
    s.sigma_rho2[k] = Lanes{s0.sigma_rho2[k], s1.sigma_rho2[k]};
  s.c = Lanes{s0.c, s1.c};
  s.p_fr_rho2 = Lanes{s0.p_fr_rho2, s1.p_fr_rho2};
  s.k_theta = Lanes{s0.k_theta, s1.k_theta};
  s.theta = Lanes{s0.theta, s1.theta};
  s.m = Lanes{s0.m, s1.m};
  s.rho = Lanes{s0.rho, s1.rho};
  s.inv_rho = Lanes{s0.inv_rho, s1.inv_rho};
  return s;
}
#endif

// The terms of a pair but its heat flux (pair_terms below), from i's and j's records:
// ForceSite with V = double, or SiteLanes with V = Lanes for two pairs at once (the same
// operations in the same order in each lane, so the same bits)
template <int DIM, class V> struct PairCore {
  V del[DIM], f[DIM], vgw, work, q_theta;
  // the conduction sums' pair factor (r_ij . grad_i W_ij) / ((r^2 + eta^2) rho_i rho_j), which
  // m_j K_ij (q_i - q_j) multiplies (q = Theta here; T in pair_terms' heat flux)
  V conduction;
};
// 1 / ((r^2 + eta^2)(rho_i + rho_j)): 1 / (r^2 + eta^2) and 1 / mean(rho) from one division
template <int DIM, class V, class Site>
inline V pair_inverse(const Site &si, const Site &sj, double eta2)
{
  V rsq = (si.x[0] - sj.x[0]) * (si.x[0] - sj.x[0]);
  for (int a = 1; a < DIM; a++) rsq += (si.x[a] - sj.x[a]) * (si.x[a] - sj.x[a]);
  return 1.0 / ((rsq + eta2) * (si.rho + sj.rho));
}

// wf: the kernel factor of the velocity-gradient pass; inv_product: pair_inverse's
template <int DIM, class V, class Site, class Constants>
inline PairCore<DIM, V> pair_core(const Site &si, const Site &sj, V wf, V inv_product,
                                  const Constants &k)
{
  PairCore<DIM, V> p;
  V gw[DIM], vij[DIM];
  for (int a = 0; a < DIM; a++) {
    p.del[a] = si.x[a] - sj.x[a];
    gw[a] = p.del[a] * wf;
    vij[a] = si.v[a] - sj.v[a];
  }
  // sums start from their first term, not from 0.0 (x + 0.0 is not free in IEEE)
  V rsq = p.del[0] * p.del[0], vr = vij[0] * p.del[0];
  for (int a = 1; a < DIM; a++) {
    rsq += p.del[a] * p.del[a];
    vr += vij[a] * p.del[a];
  }
  const V r2_eta = rsq + k.eta2, rho_sum = si.rho + sj.rho;
  const V inv_r2 = inv_product * rho_sum;
  const V inv_mean_rho = 2.0 * r2_eta * inv_product;

  // Monaghan artificial viscosity for approaching pairs, without a branch (vr < 0 is
  // unpredictable): for vr >= 0, mu = 0 and Pi_ij = +0, as the zero it replaces
  const V mu = k.h * lane_min(vr, V{}) * inv_r2;
  const V c_ij = 0.5 * (si.c + sj.c);
  const V pi_ij = (-k.alpha * c_ij * mu + k.beta * mu * mu) * inv_mean_rho;

  // S = sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I, t = S . grad_i W_ij
  V t[DIM];
  pair_traction<DIM>(si.sigma_rho2, sj.sigma_rho2, pi_ij, gw, t);
  const V mm = si.m * sj.m;
  for (int a = 0; a < DIM; a++) p.f[a] = mm * t[a];
  p.vgw = vij[0] * gw[0];
  p.work = vij[0] * t[0];
  for (int a = 1; a < DIM; a++) {
    p.vgw += vij[a] * gw[a];
    p.work += vij[a] * t[a];
  }
  // work on the mean flow that becomes granular heat: all of it but that of the packing
  // pressure, which is elastic (stored as e_el(rho) = int p_fr / rho^2 drho)
  p.work += (si.p_fr_rho2 + sj.p_fr_rho2) * p.vgw;

  // conduction (Cleary & Monaghan 1999; sdph_conduction.h): r_ij . grad_i W_ij = rsq wf
  p.conduction = rsq * wf * inv_r2 * si.inv_rho * sj.inv_rho;
  p.q_theta = p.conduction * sdph::arithmetic_pair_conductivity(si.k_theta, sj.k_theta) *
      (si.theta - sj.theta);
  return p;
}

// What one pair gives, from i's record and j's (a neighbour, or the mirror image of one):
// x_i - x_j, m_i m_j S . grad_i W_ij, v_ij . grad_i W_ij, the stress work v_ij . S . grad_i
// W_ij less the packing pressure's, and the Theta and heat fluxes (force_pass_loop sums them
// on both particles, mirror_force_pass on i only).  Pair by pair: the heat sites hi, hj are
// read with HEAT only.
template <int DIM> struct PairTerms : PairCore<DIM, double> {
  double q_heat;
};
template <int DIM, bool HEAT, class Site, class HeatSite, class Constants>
inline PairTerms<DIM> pair_terms(const Site &si, const HeatSite *hi, const Site &sj,
                                 const HeatSite *hj, double wf, const Constants &k)
{
  PairTerms<DIM> p;
  static_cast<PairCore<DIM, double> &>(p) =
      pair_core<DIM>(si, sj, wf, pair_inverse<DIM, double>(si, sj, k.eta2), k);
  p.q_heat = 0.0;
  if constexpr (HEAT)
    p.q_heat =
        p.conduction * sdph::harmonic_pair_conductivity(hi->k, hj->k) * (hi->temp - hj->temp);
  return p;
}

// alpha_max of a material against the settings: the g0 cap alpha_max - packing/gap above
// alpha/floor (the clip of alpha for g0 needs floor < cap) and, with packing, above alpha/min
void check_packing_limits(double alpha_max, const sdph::ClosureSettings &closures,
                          const std::string &where, Error *error)
{
  const sdph::PackingLaw &law = closures.packing_law;
  if (!(alpha_max - law.gap > closures.alpha_floor))
    error->all(FLERR, "{}: alpha_max {} must exceed alpha/floor + packing/gap = {}", where,
               alpha_max, closures.alpha_floor + law.gap);
  if (closures.packing && !(alpha_max - law.gap > law.alpha_min))
    error->all(FLERR, "{}: alpha_max {} must exceed alpha/min + packing/gap = {}", where, alpha_max,
               law.alpha_min + law.gap);
}

// A number of a material file line; 1e400 reads as inf (caught as not finite), "nan" and
// "inf" are refused: the same on every LAMMPS version (4Feb2025's next_double() refuses
// 1e400 and reads nan, 29Sep2021's the other way round).
double material_value(const std::string &text)
{
  if (!utils::is_double(text)) throw InvalidFloatException(text);
  return std::strtod(text.c_str(), nullptr);
}

// The six values of material `name` from a material file, on rank 0: "" and `values` set,
// or the error message (the file is missing, a line is malformed, the name is absent or twice).
std::string scan_material_file(LAMMPS *lmp, const std::string &file, const std::string &name,
                               double values[6])
{
  const std::string where = "pair_coeff sdph/ktgf";
  if (utils::get_potential_file_path(file).empty())
    return fmt::format("{}: cannot open material file {}", where, file);
  PotentialFileReader reader(lmp, file, "sdph/ktgf material");
  bool found = false;
  while (const char *line = reader.next_line()) {    // one line with words, comments cut
    const std::string text = utils::trim(line);
    const std::string bad = fmt::format("{}: bad line '{}' in material file {} (a line is: name "
                                        "rho_s e phi alpha_max c_s kappa_s)",
                                        where, text, file);
    try {
      ValueTokenizer tokens(text);
      if (tokens.count() != 7) return bad;
      const std::string entry = tokens.next_string();
      double row[6];
      for (double &value : row) value = material_value(tokens.next_string());
      if (entry != name) continue;
      if (found) return fmt::format("{}: material {} appears twice in file {}", where, name, file);
      found = true;
      std::copy(row, row + 6, values);
    } catch (TokenizerException &e) {
      return fmt::format("{}: {}", bad, e.what());
    }
  }
  if (!found) return fmt::format("{}: no material {} in file {}", where, name, file);
  return "";
}

// The number `text`, or an error "<what> must be a number" / "must be finite" (utils::numeric
// refuses "nan" and "inf", and 1e400 on LAMMPS 4Feb2025, without naming the keyword; strtod
// reads 1e400 as inf).
double finite_number(const char *text, const std::string &what, LAMMPS *lmp)
{
  if (!utils::is_double(text)) lmp->error->all(FLERR, "{} must be a number, not {}", what, text);
  const double value = std::strtod(text, nullptr);
  if (!std::isfinite(value)) lmp->error->all(FLERR, "{} must be finite, not {}", what, text);
  return value;
}

// The g0 closure called `name` (a row of sdph::radial_distributions()), or an error that
// lists the valid names.
sdph::RadialDistribution radial_distribution_named(const char *name, Error *error)
{
  const auto models = sdph::radial_distributions();
  const auto *model = models.find(name);
  if (!model)
    error->all(FLERR, "pair_style sdph/ktgf: g0 must be one of {}, not {}", models.names(), name);
  return model->closure;
}

// body(std::true_type) or body(std::false_type): a run-time flag as a template argument
template <class Body> void with_flag(bool flag, Body &&body)
{
  if (flag)
    body(std::true_type());
  else
    body(std::false_type());
}

bool yes_no(const char *value, const char *keyword, LAMMPS *lmp)
{
  const std::string v = value;
  if (v == "yes") return true;
  if (v == "no") return false;
  lmp->error->all(FLERR, "pair_style sdph/ktgf: {} must be yes or no, not {}", keyword, v);
  return false;
}

}    // namespace

/* ---------------------------------------------------------------------- */

PairSDPHKTGF::PairSDPHKTGF(LAMMPS *lmp) :
    Pair(lmp), h(0.0), av_alpha(0.1), av_beta(0.2), cfl(0.25), diffusion_number(0.125),
    production(true), heat(true), dt_check(DtCheck::ERROR), kernel(sdph::Kernel::CubicSpline),
    rho_s(nullptr), restitution(nullptr), friction_angle(nullptr), alpha_max(nullptr), c_s(nullptr),
    kappa_s(nullptr), nmax(0), gradv(nullptr), stress_rho2(nullptr), sound_speed(nullptr),
    theta_conductivity(nullptr), heat_conductivity(nullptr), pressure(nullptr),
    packing_rho2(nullptr), dt_limit(infinity), dt_sound(infinity), dt_diffusion(infinity),
    max_sound_speed(0.0), dt_reported(false), dt_warned(false), limiting_atom()
{
  single_enable = 0;
  restartinfo = 1;
  comm_forward = stress_comm_size;
  comm_reverse = 9;
}

/* ---------------------------------------------------------------------- */

PairSDPHKTGF::~PairSDPHKTGF()
{
  memory->destroy(gradv);
  memory->destroy(stress_rho2);
  memory->destroy(sound_speed);
  memory->destroy(theta_conductivity);
  memory->destroy(heat_conductivity);
  memory->destroy(pressure);
  memory->destroy(packing_rho2);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(rho_s);
    memory->destroy(restitution);
    memory->destroy(friction_angle);
    memory->destroy(alpha_max);
    memory->destroy(c_s);
    memory->destroy(kappa_s);
  }
}

/* ---------------------------------------------------------------------- */

void PairSDPHKTGF::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) setflag[i][j] = 0;
  for (double **field : {&rho_s, &restitution, &friction_angle, &alpha_max, &c_s, &kappa_s}) {
    memory->create(*field, n + 1, "pair:material");
    for (int i = 0; i <= n; i++) (*field)[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   pair_style sdph/ktgf h keyword value ...
------------------------------------------------------------------------- */

void PairSDPHKTGF::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Illegal pair_style sdph/ktgf command: expected h");
  auto number = [&](const char *keyword, const char *value) {
    return finite_number(value, fmt::format("pair_style sdph/ktgf: {}", keyword), lmp);
  };
  h = number("h", arg[0]);
  if (!(h > 0.0)) error->all(FLERR, "pair_style sdph/ktgf: h must be > 0, not {}", arg[0]);

  closures = sdph::ClosureSettings();
  av_alpha = 0.1;
  av_beta = 0.2;
  cfl = 0.25;
  production = heat = true;
  dt_check = DtCheck::ERROR;
  kernel = sdph::Kernel::CubicSpline;

  auto need = [&](int iarg, int count, const char *keyword) {
    if (iarg + count >= narg)
      error->all(FLERR, "pair_style sdph/ktgf: keyword {} needs {} value(s)", keyword, count);
  };

  int iarg = 1;
  while (iarg < narg) {
    const std::string keyword = arg[iarg];
    if (keyword == "alpha" || keyword == "beta") {
      need(iarg, 1, arg[iarg]);
      const double value = number(arg[iarg], arg[iarg + 1]);
      if (value < 0.0)
        error->all(FLERR, "pair_style sdph/ktgf: {} must be >= 0, not {}", keyword, arg[iarg + 1]);
      (keyword == "alpha" ? av_alpha : av_beta) = value;
      iarg += 2;
    } else if (keyword == "g0") {
      need(iarg, 1, arg[iarg]);
      closures.g0_model = radial_distribution_named(arg[iarg + 1], error);
      iarg += 2;
    } else if (keyword == "kernel") {
      need(iarg, 1, arg[iarg]);
      const std::string name = arg[iarg + 1];
      if (name == "cubic")
        kernel = sdph::Kernel::CubicSpline;
      else if (name == "wendland")
        kernel = sdph::Kernel::WendlandC2;
      else
        error->all(FLERR, "pair_style sdph/ktgf: kernel must be cubic or wendland, not {}", name);
      iarg += 2;
    } else if (keyword == "packing") {
      need(iarg, 1, arg[iarg]);
      if (strcmp(arg[iarg + 1], "no") == 0) {
        closures.packing = false;
        iarg += 2;
      } else {
        need(iarg, 3, arg[iarg]);
        closures.packing = true;
        closures.packing_law.coefficient = number("packing", arg[iarg + 1]);
        closures.packing_law.exponent_n = number("packing", arg[iarg + 2]);
        closures.packing_law.exponent_p = number("packing", arg[iarg + 3]);
        if (!(closures.packing_law.coefficient > 0.0) || closures.packing_law.exponent_n < 1.0 ||
            closures.packing_law.exponent_p < 0.0)
          error->all(FLERR,
                     "pair_style sdph/ktgf: packing needs Fr > 0, n >= 1, p >= 0, not {} {} {}",
                     arg[iarg + 1], arg[iarg + 2], arg[iarg + 3]);
        iarg += 4;
      }
    } else if (keyword == "alpha/min") {
      need(iarg, 1, arg[iarg]);
      closures.packing_law.alpha_min = number("alpha/min", arg[iarg + 1]);
      if (!(closures.packing_law.alpha_min > 0.0 && closures.packing_law.alpha_min < 1.0))
        error->all(FLERR, "pair_style sdph/ktgf: alpha/min must be in (0,1), not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (keyword == "packing/gap") {
      need(iarg, 1, arg[iarg]);
      closures.packing_law.gap = number("packing/gap", arg[iarg + 1]);
      if (!(closures.packing_law.gap > 0.0 && closures.packing_law.gap < 1.0))
        error->all(FLERR, "pair_style sdph/ktgf: packing/gap must be in (0,1), not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (keyword == "mu/fr/max") {
      need(iarg, 1, arg[iarg]);
      closures.mu_fr_max = number("mu/fr/max", arg[iarg + 1]);
      if (closures.mu_fr_max < 0.0)
        error->all(FLERR, "pair_style sdph/ktgf: mu/fr/max must be >= 0, not {}", arg[iarg + 1]);
      iarg += 2;
    } else if (keyword == "alpha/floor") {
      need(iarg, 1, arg[iarg]);
      closures.alpha_floor = number("alpha/floor", arg[iarg + 1]);
      if (!(closures.alpha_floor > 0.0 && closures.alpha_floor < 0.5))
        error->all(FLERR, "pair_style sdph/ktgf: alpha/floor must be in (0,0.5), not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (keyword == "cfl") {
      need(iarg, 1, arg[iarg]);
      cfl = number("cfl", arg[iarg + 1]);
      if (!(cfl > 0.0 && cfl <= 1.0))
        error->all(FLERR, "pair_style sdph/ktgf: cfl must be in (0,1], not {}", arg[iarg + 1]);
      iarg += 2;
    } else if (keyword == "dt/check") {
      need(iarg, 1, arg[iarg]);
      const std::string mode = arg[iarg + 1];
      if (mode == "warn")
        dt_check = DtCheck::WARN;
      else if (mode == "error")
        dt_check = DtCheck::ERROR;
      else if (mode == "no")
        dt_check = DtCheck::NONE;
      else
        error->all(FLERR, "pair_style sdph/ktgf: dt/check must be warn, error or no, not {}", mode);
      iarg += 2;
    } else if (keyword == "kinetic/pressure" || keyword == "viscosity" || keyword == "friction" ||
               keyword == "conduction" || keyword == "dissipation" || keyword == "production" ||
               keyword == "heat") {
      need(iarg, 1, arg[iarg]);
      const bool on = yes_no(arg[iarg + 1], arg[iarg], lmp);
      if (keyword == "kinetic/pressure") closures.kinetic_pressure = on;
      if (keyword == "viscosity") closures.viscosity = on;
      if (keyword == "friction") closures.friction = on;
      if (keyword == "conduction") closures.conduction = on;
      if (keyword == "dissipation") closures.dissipation = on;
      if (keyword == "production") production = on;
      if (keyword == "heat") heat = on;
      iarg += 2;
    } else {
      error->all(FLERR, "pair_style sdph/ktgf: unknown keyword {}", keyword);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho_s e phi alpha_max c_s kappa_s
   pair_coeff I J file material-name
   the material is a property of one type: I and J name the same type(s)
------------------------------------------------------------------------- */

void PairSDPHKTGF::coeff(int narg, char **arg)
{
  if (narg != 8 && narg != 4)
    error->all(FLERR,
               "Incorrect args for pair coefficients: pair_coeff I J rho_s e phi alpha_max c_s "
               "kappa_s, or pair_coeff I J file material (pair_style sdph/ktgf)");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR,
               "pair_coeff sdph/ktgf: the material belongs to a type; use I I (or * *), "
               "not {} {}",
               arg[0], arg[1]);

  sdph::SolidsMaterial m;
  std::string where;
  if (narg == 8) {
    where = "pair_coeff sdph/ktgf";
    auto number = [&](const char *text, const char *name) {
      return finite_number(text, fmt::format("{}: {}", where, name), lmp);
    };
    m.rho_s = number(arg[2], "rho_s");
    m.restitution = number(arg[3], "e");
    m.friction_angle = number(arg[4], "phi") * M_PI / 180.0;
    m.alpha_max = number(arg[5], "alpha_max");
    m.heat_capacity = number(arg[6], "c_s");
    m.conductivity = number(arg[7], "kappa_s");
  } else {
    m = read_material_file(arg[2], arg[3]);
    where = fmt::format("pair_coeff sdph/ktgf: material {} in {}", arg[3], arg[2]);
  }
  set_material(ilo, ihi, m, where);
}

/* ---------------------------------------------------------------------- */

void PairSDPHKTGF::set_material(int ilo, int ihi, const sdph::SolidsMaterial &m,
                                const std::string &where)
{
  const std::pair<const char *, double> values[6] = {
      {"rho_s", m.rho_s},         {"e", m.restitution},     {"phi", m.friction_angle},
      {"alpha_max", m.alpha_max}, {"c_s", m.heat_capacity}, {"kappa_s", m.conductivity}};
  for (const auto &value : values)
    if (!std::isfinite(value.second))
      error->all(FLERR, "{}: {} must be finite, not {}", where, value.first, value.second);
  if (!(m.rho_s > 0.0)) error->all(FLERR, "{}: rho_s must be > 0", where);
  if (!(m.restitution > 0.0 && m.restitution <= 1.0))
    error->all(FLERR, "{}: e must be in (0,1]", where);
  if (!(m.friction_angle >= 0.0 && m.friction_angle < 0.5 * M_PI))
    error->all(FLERR, "{}: friction angle phi must be in [0,90) degrees", where);
  if (!(m.alpha_max > 0.0 && m.alpha_max < 1.0))
    error->all(FLERR, "{}: alpha_max must be in (0,1)", where);
  check_packing_limits(m.alpha_max, closures, where, error);
  if (!(m.heat_capacity > 0.0)) error->all(FLERR, "{}: c_s must be > 0", where);
  if (!(m.conductivity >= 0.0)) error->all(FLERR, "{}: kappa_s must be >= 0", where);

  for (int i = ilo; i <= ihi; i++) {
    rho_s[i] = m.rho_s;
    restitution[i] = m.restitution;
    friction_angle[i] = m.friction_angle;
    alpha_max[i] = m.alpha_max;
    c_s[i] = m.heat_capacity;
    kappa_s[i] = m.conductivity;
    setflag[i][i] = 1;
  }
}

/* ----------------------------------------------------------------------
   material file (potentials/NAME.sdph): lines "name rho_s e phi alpha_max c_s kappa_s",
   read on rank 0 with LAMMPS's potential-file reader and broadcast; every line is checked
------------------------------------------------------------------------- */

sdph::SolidsMaterial PairSDPHKTGF::read_material_file(const std::string &file,
                                                      const std::string &name)
{
  double values[6] = {0, 0, 0, 0, 0, 0};
  // rank 0 reads; the message goes to every rank so that all stop with error->all
  std::string problem;
  if (comm->me == 0) problem = scan_material_file(lmp, file, name, values);
  int length = static_cast<int>(problem.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  problem.resize(length);
  MPI_Bcast(problem.data(), length, MPI_CHAR, 0, world);
  if (!problem.empty()) error->all(FLERR, problem);
  MPI_Bcast(values, 6, MPI_DOUBLE, 0, world);
  sdph::SolidsMaterial m;
  m.rho_s = values[0];
  m.restitution = values[1];
  m.friction_angle = values[2] * M_PI / 180.0;
  m.alpha_max = values[3];
  m.heat_capacity = values[4];
  m.conductivity = values[5];
  return m;
}

/* ---------------------------------------------------------------------- */

sdph::SolidsMaterial PairSDPHKTGF::material(int type) const
{
  sdph::SolidsMaterial m;
  m.rho_s = rho_s[type];
  m.restitution = restitution[type];
  m.friction_angle = friction_angle[type];
  m.alpha_max = alpha_max[type];
  m.heat_capacity = c_s[type];
  m.conductivity = kappa_s[type];
  return m;
}

/* ---------------------------------------------------------------------- */

void PairSDPHKTGF::init_style()
{
  if (!AtomVecSDPH::of(atom)) error->all(FLERR, "pair_style sdph/ktgf requires atom_style sdph");
  if (domain->dimension != 2 && domain->dimension != 3)
    error->all(FLERR, "pair_style sdph/ktgf: dimension must be 2 or 3");

  // every particle of this pair's types needs a grain diameter for the closures (with
  // atom_style hybrid and pair_style hybrid, DEM spheres of other types may be present)
  auto *avec = AtomVecSDPH::of(atom);
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (setflag[atom->type[i]][atom->type[i]] && (!(avec->dmean[i] > 0.0) || !(atom->rho[i] > 0.0)))
      bad++;
  int bad_all = 0;
  MPI_Allreduce(&bad, &bad_all, 1, MPI_INT, MPI_SUM, world);
  if (bad_all)
    error->all(
        FLERR,
        "pair_style sdph/ktgf: {} atoms have dmean <= 0 or rho <= 0 (set them with set_sdph)",
        bad_all);

  // pair_style may have changed alpha/min, packing/gap or alpha/floor since pair_coeff
  for (int i = 1; i <= atom->ntypes; i++)
    if (setflag[i][i])
      check_packing_limits(alpha_max[i], closures, fmt::format("pair_style sdph/ktgf: type {}", i),
                           error);

  bool integrator = false;
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, "sdph") == 0) integrator = true;
  if (!integrator && comm->me == 0)
    error->warning(FLERR,
                   "pair_style sdph/ktgf without fix sdph: vest, rho, theta and temp are "
                   "not integrated");

  // the comms carry what a pass of this dimension fills or reads
  comm_reverse = domain->dimension == 2 ? 4 : 9;
  comm_forward = domain->dimension == 2 ? stress_comm_size - 3 : stress_comm_size;

  find_mirror_planes();
  // F . r over the atoms would count an image's force without its partner: pairwise virial
  no_virial_fdotr_compute = mirrors.empty() ? 0 : 1;
  neighbor->request(this, instance_me);
  dt_reported = dt_warned = false;
  time_step_tally.clear();
}

/* ---------------------------------------------------------------------- */

double PairSDPHKTGF::init_one(int, int)
{
  return 2.0 * h;
}

/* ---------------------------------------------------------------------- */

void PairSDPHKTGF::grow_peratom()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->destroy(gradv);
  memory->destroy(stress_rho2);
  memory->destroy(sound_speed);
  memory->destroy(theta_conductivity);
  memory->destroy(heat_conductivity);
  memory->destroy(pressure);
  memory->destroy(packing_rho2);
  memory->create(gradv, nmax, 9, "pair:gradv");
  memory->create(stress_rho2, nmax, 6, "pair:stress_rho2");
  memory->create(sound_speed, nmax, "pair:sound_speed");
  memory->create(theta_conductivity, nmax, "pair:theta_conductivity");
  memory->create(heat_conductivity, nmax, "pair:heat_conductivity");
  memory->create(pressure, nmax, "pair:pressure");
  memory->create(packing_rho2, nmax, "pair:packing_rho2");
}

/* ---------------------------------------------------------------------- */

void PairSDPHKTGF::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  grow_peratom();
  const int newton = force->newton_pair;

  const bool wendland = kernel == sdph::Kernel::WendlandC2;
  if (domain->dimension == 2) {
    if (wendland)
      velocity_gradient_pass<2, sdph::Kernel::WendlandC2>(newton);
    else
      velocity_gradient_pass<2, sdph::Kernel::CubicSpline>(newton);
  } else {
    if (wendland)
      velocity_gradient_pass<3, sdph::Kernel::WendlandC2>(newton);
    else
      velocity_gradient_pass<3, sdph::Kernel::CubicSpline>(newton);
  }
  // The two communications (and their waits for the other ranks) are timed as Comm, not
  // Pair: the Pair time is then each rank's own work, which fix balance weight time needs to
  // see an imbalance.
  if (!mirrors.empty()) {
    if (domain->dimension == 2)
      mirror_gradient_pass<2>(newton);
    else
      mirror_gradient_pass<3>(newton);
  }
  if (newton) {
    timer->stamp(Timer::PAIR);
    compat::reverse_comm(comm, this);    // gradient contributions of ghosts
    timer->stamp(Timer::COMM);
  }

  double local_dt[2] = {infinity, infinity}, local_cmax = 0.0;
  stress_pass(local_dt[0], local_dt[1], local_cmax);
  timer->stamp(Timer::PAIR);
  compat::forward_comm(comm, this);    // stress, c, conductivities, p_fr to the ghosts
  timer->stamp(Timer::COMM);

  if (domain->dimension == 2)
    force_pass<2>(newton);
  else
    force_pass<3>(newton);
  if (vflag_fdotr) virial_fdotr_compute();

  timer->stamp(Timer::PAIR);
  check_time_step(local_dt[0], local_dt[1], local_cmax);    // reductions: timed as Comm
  timer->stamp(Timer::COMM);
}

/* ----------------------------------------------------------------------
   pass 1: (grad v)_i = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij  (PHYSICS.md 2)
------------------------------------------------------------------------- */

template <int DIM> PairSDPHKTGF::PassBuffers<DIM> &PairSDPHKTGF::buffers()
{
  if constexpr (DIM == 2)
    return buffers_2d;
  else
    return buffers_3d;
}

template <int DIM, sdph::Kernel KERNEL> void PairSDPHKTGF::velocity_gradient_pass(int newton_pair)
{
  double **x = atom->x, **vest = atom->vest;
  double *rmass = atom->rmass, *rho = atom->rho;
  const int nlocal = atom->nlocal;
  const int nzero = newton_pair ? nlocal + atom->nghost : nlocal;
  const double cutsq_all = 4.0 * h * h;
  const sdph::GradientFactor<KERNEL> kernel_factor(h, DIM);
  double **const grad = gradv;    // a local: not reloaded from `this` after every store

  // the components a 2-D pass never fills (z rows and columns) stay zero
  for (int i = 0; i < nzero; i++)
    for (int k = 0; k < 9; k++) grad[i][k] = 0.0;

  // m / rho of every particle once, not one division per pair
  const int nall = nlocal + atom->nghost;
  particle_volume.resize(nall);
  double *volume = particle_volume.data();
  for (int i = 0; i < nall; i++) volume[i] = rmass[i] / rho[i];

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  size_t npairs = 0;
  for (int ii = 0; ii < inum; ii++) npairs += numneigh[ilist[ii]];
  pair_factor.resize(npairs);
  double *factor = pair_factor.data();

  size_t k_pair = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *xi = x[i], *vi = vest[i];
    const double wmi = volume[i];
    // i's sum in registers: gradv[j] may be written in between, so the compiler could not
    // keep gradv[i] there itself
    double gi[DIM * DIM];
    for (int k = 0; k < DIM * DIM; k++) gi[k] = 0.0;
    // the kernel factors of i's pairs first, kept for the force pass (same list, same
    // order): in a loop of their own the square roots and divisions do not wait on each
    // other's pair sums
    double *wfi = factor + k_pair;
    int jj = 0;
#ifdef SDPH_LANES
    for (; jj + 1 < jnum; jj += 2) {    // two at a time
      const double *x0 = x[jlist[jj] & NEIGHMASK], *x1 = x[jlist[jj + 1] & NEIGHMASK];
      Lanes d = Lanes{xi[0], xi[0]} - Lanes{x0[0], x1[0]};
      Lanes rsq = d * d;
      for (int a = 1; a < DIM; a++) {
        d = Lanes{xi[a], xi[a]} - Lanes{x0[a], x1[a]};
        rsq += d * d;
      }
      const Lanes wf = rsq < cutsq_all ? kernel_factor(rsq) : Lanes{};
      std::memcpy(wfi + jj, &wf, sizeof wf);
    }
#endif
    for (; jj < jnum; jj++) {
      const double *xj = x[jlist[jj] & NEIGHMASK];
      double rsq = (xi[0] - xj[0]) * (xi[0] - xj[0]);
      for (int a = 1; a < DIM; a++) rsq += (xi[a] - xj[a]) * (xi[a] - xj[a]);
      wfi[jj] = rsq < cutsq_all ? kernel_factor(rsq) : 0.0;
    }
    k_pair += jnum;
    for (int jj = 0; jj < jnum; jj++) {
      const double wf = wfi[jj];
      if (wf == 0.0) continue;
      const int j = jlist[jj] & NEIGHMASK;
      double del[DIM];
      for (int a = 0; a < DIM; a++) del[a] = xi[a] - x[j][a];
      double dv[DIM];
      for (int a = 0; a < DIM; a++) dv[a] = vest[j][a] - vi[a];
      // grad_i W_ij = del wf; the j side has (v_i - v_j) (x) grad_j W_ji = dv (x) del wf too
      const double wi = volume[j] * wf, wj = wmi * wf;
      for (int a = 0; a < DIM; a++)
        for (int b = 0; b < DIM; b++) gi[DIM * a + b] += wi * dv[a] * del[b];
      if (newton_pair || j < nlocal) {
        double *gj = grad[j];
        for (int a = 0; a < DIM; a++)
          for (int b = 0; b < DIM; b++) gj[3 * a + b] += wj * dv[a] * del[b];
      }
    }
    double *g = grad[i];
    for (int a = 0; a < DIM; a++)
      for (int b = 0; b < DIM; b++) g[3 * a + b] += gi[DIM * a + b];
  }
}

/* ----------------------------------------------------------------------
   pass 2: closures, stress and local rates of each owned particle
------------------------------------------------------------------------- */

// What the stress pass gives a particle: with V = double, or with V = Lanes for two particles
// of one material at once (each lane the scalar's operations in the same order)
template <class V> struct PairSDPHKTGF::ParticleStress {
  V sigma[6];          // sigma = -p I + tau (T1-6)
  V stress_rho2[6];    // sigma / rho^2
  V sound_speed, conductivity, heat_conductivity, pressure, packing_rho2, dissipation;
  V dtheta_loss;    // (2/3) gamma_Theta / rho
  V speed, dt_sound, dt_diffusion;
};

namespace {
struct StressConstants {
  double h, cfl, diffusion_number, sin_friction;
  bool heat;
};

template <class Stress, class V>
inline Stress particle_stress(const sdph::SolidsMaterial &m, const sdph::ClosureSettings &closures,
                              const StressConstants &k, V rho, V theta, V dmean, const V G[9],
                              const V v[3])
{
  const sdph::SolidsStateOf<V> s = sdph::evaluate_solids_state_of(m, closures, rho, theta, dmean);
  Stress p;
  V D[3][3];
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) D[a][b] = 0.5 * (G[3 * a + b] + G[3 * b + a]);
  const V divv = G[0] + G[4] + G[8];

  // Schaeffer frictional viscosity on the packing pressure (PHYSICS.md 3, T1-29)
  V mu_fr{};
  if (closures.friction)
    mu_fr = sdph::lane_select(s.packing_pressure > 0.0,
                              sdph::schaeffer_viscosity_from_sine(
                                  s.packing_pressure, k.sin_friction,
                                  sdph::deviatoric_second_invariant(D), closures.mu_fr_max),
                              V{});
  const V mu = s.shear_viscosity + mu_fr;

  // sigma = -p I + alpha mu (grad v + grad v^T) + alpha (lambda - 2/3 mu) div v I  (T1-6)
  const V shear = 2.0 * s.alpha * mu;
  const V normal = -s.pressure + s.alpha * (s.bulk_viscosity - 2.0 / 3.0 * mu) * divv;
  p.sigma[XX] = normal + shear * D[0][0];
  p.sigma[YY] = normal + shear * D[1][1];
  p.sigma[ZZ] = normal + shear * D[2][2];
  p.sigma[XY] = shear * D[0][1];
  p.sigma[XZ] = shear * D[0][2];
  p.sigma[YZ] = shear * D[1][2];
  // the force pass needs sigma / rho^2 and p_fr / rho^2: scaled once per particle here
  // instead of once per pair there
  const V inv_rho2 = 1.0 / (rho * rho);
  for (int c = 0; c < 6; c++) p.stress_rho2[c] = p.sigma[c] * inv_rho2;
  p.sound_speed = sdph::lane_sqrt(sdph::lane_max(s.sound_speed2, V{}));
  p.conductivity = s.conductivity;
  p.heat_conductivity = k.heat ? s.alpha * m.conductivity : V{};
  p.pressure = s.pressure;
  p.packing_rho2 = s.packing_pressure * inv_rho2;
  p.dissipation = s.dissipation;
  // collisional dissipation: (3/2) rho dTheta/dt = ... - gamma  (T1-21, T1-23)
  p.dtheta_loss = 2.0 / 3.0 * s.dissipation / rho;

  // explicit limits: sound + advection, viscous, Theta and heat diffusion (PHYSICS.md 2)
  p.speed = sdph::lane_sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  p.dt_sound = sdph::sound_speed_time_step(k.h, p.sound_speed, p.speed, k.cfl);
  const V nu = s.alpha * (mu + s.bulk_viscosity) / rho;
  const V theta_diffusivity = s.conductivity / (1.5 * rho);
  const V heat_diffusivity = p.heat_conductivity / (rho * m.heat_capacity);
  // std::max({nu, theta, heat}): the first of the largest
  const V diffusivity = sdph::lane_max(sdph::lane_max(nu, theta_diffusivity), heat_diffusivity);
  p.dt_diffusion = sdph::diffusion_time_step(k.h, diffusivity, k.diffusion_number);
  return p;
}

}    // namespace

// particle i's stress from lane l of p (l = 0 for a double); inlined into both loops of the
// stress pass (out of line it is 2 % of the pair)
template <class V>
SDPH_ALWAYS_INLINE void
PairSDPHKTGF::store_stress(int i, AtomVecSDPH *avec, const ParticleStress<V> &p, int l,
                           double &local_dt_sound, double &local_dt_diffusion, double &local_cmax)
{
  using sdph::lane;
  const double *rho = atom->rho;
  double sigma[6];
  for (int k = 0; k < 6; k++) {
    sigma[k] = lane(p.sigma[k], l);
    stress_rho2[i][k] = lane(p.stress_rho2[k], l);
  }
  const double c = lane(p.sound_speed, l), conductivity = lane(p.conductivity, l);
  const double dissipation = lane(p.dissipation, l);
  sound_speed[i] = c;
  theta_conductivity[i] = conductivity;
  heat_conductivity[i] = lane(p.heat_conductivity, l);
  pressure[i] = lane(p.pressure, l);
  packing_rho2[i] = lane(p.packing_rho2, l);

  bool finite = std::isfinite(c) && std::isfinite(conductivity) && std::isfinite(dissipation);
  for (int k = 0; k < 6; k++) finite = finite && std::isfinite(sigma[k]);
  if (!finite)
    error->one(FLERR,
               "pair_style sdph/ktgf: non-finite stress at atom {} (rho {}, theta {}, dmean {}) "
               "on step {}",
               atom->tag[i], rho[i], avec->theta[i], avec->dmean[i], update->ntimestep);
  avec->dtheta[i] -= lane(p.dtheta_loss, l);

  const double dt_sound = lane(p.dt_sound, l), dt_diffusion = lane(p.dt_diffusion, l);
  local_dt_sound = std::min(local_dt_sound, dt_sound);
  local_cmax = std::max(local_cmax, c);
  local_dt_diffusion = std::min(local_dt_diffusion, dt_diffusion);
  const double dt_i = std::min(dt_sound, dt_diffusion);
  if (dt_i < limiting_atom[0]) {
    const double *xi = atom->x[i];
    const double atom_data[8] = {
        dt_i, static_cast<double>(atom->tag[i]), xi[0], xi[1], xi[2], c, lane(p.speed, l), rho[i]};
    std::copy(atom_data, atom_data + 8, limiting_atom);
  }
}

void PairSDPHKTGF::stress_of_particle(int i, AtomVecSDPH *avec, double &local_dt_sound,
                                      double &local_dt_diffusion, double &local_cmax)
{
  const int itype = atom->type[i];
  if (!setflag[itype][itype]) {    // an atom of another sub-style of pair_style hybrid
    for (int k = 0; k < 6; k++) stress_rho2[i][k] = 0.0;
    sound_speed[i] = theta_conductivity[i] = heat_conductivity[i] = 0.0;
    pressure[i] = packing_rho2[i] = 0.0;
    return;
  }
  sdph::SolidsMaterial m = material(itype);
  // a wet group (PHYSICS.md 7): its grains' density changes as they dry, rho_s is theirs now
  if (avec->is_wet(i))
    m.rho_s = sdph::particle_grain_density(atom->rmass[i], avec->ngrain[i], avec->dmean[i],
                                           avec->dvar[i], domain->dimension);
  const StressConstants constants{h, cfl, diffusion_number, sin_friction[itype], heat != 0};
  const auto p =
      particle_stress<ParticleStress<double>>(m, closures, constants, atom->rho[i], avec->theta[i],
                                              avec->dmean[i], gradv[i], atom->vest[i]);
  store_stress(i, avec, p, 0, local_dt_sound, local_dt_diffusion, local_cmax);
}

void PairSDPHKTGF::stress_pass(double &local_dt_sound, double &local_dt_diffusion,
                               double &local_cmax)
{
  auto *avec = AtomVecSDPH::of(atom);
  const int nlocal = atom->nlocal;

  limiting_atom[0] = infinity;
  sin_friction.resize(atom->ntypes + 1);
  for (int t = 1; t <= atom->ntypes; t++) sin_friction[t] = std::sin(friction_angle[t]);
  int i = 0;
#ifdef SDPH_LANES
  // two particles at a time where they share a material: same type, dry, of this sub-style
  const int *type = atom->type;
  double *rho = atom->rho, **vest = atom->vest;
  const double *theta = avec->theta, *dmean = avec->dmean;
  for (; i + 1 < nlocal; i += 2) {
    const int j = i + 1, itype = type[i];
    if (type[j] != itype || !setflag[itype][itype] || avec->is_wet(i) || avec->is_wet(j)) {
      stress_of_particle(i, avec, local_dt_sound, local_dt_diffusion, local_cmax);
      stress_of_particle(j, avec, local_dt_sound, local_dt_diffusion, local_cmax);
      continue;
    }
    Lanes G[9], v[3];
    for (int c = 0; c < 9; c++) G[c] = Lanes{gradv[i][c], gradv[j][c]};
    for (int a = 0; a < 3; a++) v[a] = Lanes{vest[i][a], vest[j][a]};
    const StressConstants constants{h, cfl, diffusion_number, sin_friction[itype], heat != 0};
    const auto two = particle_stress<ParticleStress<Lanes>>(
        material(itype), closures, constants, Lanes{rho[i], rho[j]}, Lanes{theta[i], theta[j]},
        Lanes{dmean[i], dmean[j]}, G, v);
    store_stress(i, avec, two, 0, local_dt_sound, local_dt_diffusion, local_cmax);
    store_stress(j, avec, two, 1, local_dt_sound, local_dt_diffusion, local_cmax);
  }
#endif
  for (; i < nlocal; i++)
    stress_of_particle(i, avec, local_dt_sound, local_dt_diffusion, local_cmax);
}

/* ----------------------------------------------------------------------
   pass 3: pair forces and rates (PHYSICS.md 2)
   f_i    += m_i m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij
   drho_i += m_j (v_i - v_j) . grad_i W_ij
   (3/2) dTheta_i += -(1/2) m_j v_ij . (...) . grad_i W_ij     (the work of the pair on the
                     mean flow, split evenly: returned exactly as granular heat, except the
                     elastic work of the packing pressure p_fr)
                   + (1/rho_i) div(k_Theta grad Theta)          (Cleary-Monaghan)
   c_s dT_i       += (1/rho_i) div(k grad T)                    (Cleary-Monaghan)
------------------------------------------------------------------------- */

bool PairSDPHKTGF::heat_flows() const
{
  if (!heat) return false;
  bool conducting = false;
  for (int t = 1; t <= atom->ntypes; t++) conducting = conducting || kappa_s[t] > 0.0;
  if (!conducting) return false;
  // (T_i - T_j) is exactly 0 for every pair when all T are equal (a NaN counts as unequal)
  const double *temp = AtomVecSDPH::of(atom)->temp;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 1; i < nall; i++)
    if (!(temp[i] == temp[0])) return true;
  return nall > 0 && !(temp[0] == temp[0]);
}

// The force pass compiled per dimension and with the heat fluxes, the stress work into Theta
// and the energy/virial tally each on or off: the terms that are off are exact zeros (heat)
// or not asked for, and leaving them out of the loop saves their loads and branches.
template <int DIM> void PairSDPHKTGF::force_pass(int newton_pair)
{
  with_flag(heat_flows(), [&](auto heat) {
    with_flag(production, [&](auto work) {
      with_flag(evflag != 0, [&](auto tally) {
        force_pass_loop<DIM, decltype(heat)::value, decltype(work)::value, decltype(tally)::value>(
            newton_pair);
      });
      if (!mirrors.empty())
        mirror_force_pass<DIM, decltype(heat)::value, decltype(work)::value>(newton_pair);
    });
  });
}

#ifdef SDPH_LANES
// i's pairs of the force pass two at a time: its neighbours in the support (wf from the
// velocity-gradient pass != 0) listed first, their divisions done back to back (in the pair
// loop each would stall its pair), then the pair terms of two in the two lanes, handed to
// `add` one pair after the other in the list's order.  Inlined: out of line, i's sums that
// `add` holds by reference would go through memory at every pair (6 % slower)
template <int DIM, class Add>
SDPH_ALWAYS_INLINE void PairSDPHKTGF::pairs_in_lanes(const ForceSite<DIM> &si, const int *jlist,
                                                     int jnum, const double *factor,
                                                     const ForceSite<DIM> *site,
                                                     const PairConstants &constants, Add &add)
{
  int *js = support_j.data();
  double *ws = support_wf.data(), *inverse = support_inverse.data();
  int n = 0;
  for (int jj = 0; jj < jnum; jj++) {    // without a branch: unpredictable
    js[n] = jlist[jj] & NEIGHMASK;
    ws[n] = factor[jj];
    n += ws[n] != 0.0;
  }
  const SiteLanes<DIM> li = site_lanes<DIM>(si, si);
  for (int m = 0; m + 1 < n; m += 2) {
    const Lanes v =
        pair_inverse<DIM, Lanes>(li, site_lanes<DIM>(site[js[m]], site[js[m + 1]]), constants.eta2);
    std::memcpy(inverse + m, &v, sizeof v);
  }
  int m = 0;
  for (; m + 1 < n; m += 2) {
    const int j0 = js[m], j1 = js[m + 1];
    const PairCore<DIM, Lanes> p =
        pair_core<DIM>(li, site_lanes<DIM>(site[j0], site[j1]), Lanes{ws[m], ws[m + 1]},
                       Lanes{inverse[m], inverse[m + 1]}, constants);
    for (int lane = 0; lane < 2; lane++) {
      double fij[DIM];
      for (int a = 0; a < DIM; a++) fij[a] = p.f[a][lane];
      add(lane ? j1 : j0, fij, p.vgw[lane], p.work[lane], p.q_theta[lane], 0.0);
    }
  }
  if (m < n) {
    const double inv_product = pair_inverse<DIM, double>(si, site[js[m]], constants.eta2);
    const PairCore<DIM, double> p = pair_core<DIM>(si, site[js[m]], ws[m], inv_product, constants);
    add(js[m], p.f, p.vgw, p.work, p.q_theta, 0.0);
  }
}
#endif

// The pairs of i with its neighbours in the support (wf != 0), in the list's order.  Without
// heat fluxes and tally, two pairs at a time (pairs_in_lanes): the sums are formed pair by
// pair as one at a time would, so they are the same bits.
template <int DIM, bool HEAT, bool WORK, bool TALLY>
void PairSDPHKTGF::force_pass_loop(int newton_pair)
{
  double **f = atom->f;
  auto *avec = AtomVecSDPH::of(atom);
  double *drho = atom->drho, *dtheta = avec->dtheta, *dtemp = avec->dtemp;
  const int nlocal = atom->nlocal;
  const int nsum = newton_pair ? nlocal + atom->nghost : nlocal;
  const double *factor = pair_factor.data();
  const double third = 1.0 / 3.0;
  const PairConstants constants = pair_constants();

  gather_force_data<DIM, HEAT>(nsum);
  PassBuffers<DIM> &buf = buffers<DIM>();
  const ForceSite<DIM> *site = buf.force_sites.data();
  const HeatSite *heat_site = HEAT ? buf.heat_sites.data() : nullptr;
  ForceSums<DIM> *sums = buf.force_sums.data();

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
#ifdef SDPH_LANES
  constexpr bool lanes = !HEAT && !TALLY;
#else
  constexpr bool lanes = false;
#endif
  if constexpr (lanes) {
    int max_jnum = 0;
    for (int ii = 0; ii < inum; ii++) max_jnum = std::max(max_jnum, numneigh[ilist[ii]]);
    support_j.resize(max_jnum);
    support_wf.resize(max_jnum);
    support_inverse.resize(max_jnum);
  }
  size_t k_pair = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    // i's record copied: read in every pair, it cannot change when the sums of j are written
    const ForceSite<DIM> si = site[i];
    const HeatSite *hi = HEAT ? &heat_site[i] : nullptr;
    const double mi = si.m;
    const double inv_ci = HEAT ? hi->inv_c : 0.0;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // i's sums in registers (the sums of j are written in between)
    double fi[DIM], drhoi = 0.0, dthetai = 0.0, dtempi = 0.0;
    for (int a = 0; a < DIM; a++) fi[a] = 0.0;
    // the pair's terms summed on i, and on j with the opposite sign
    auto add = [&](int j, const double *fij, double vgw, double work, double q_theta,
                   double q_heat) {
      const double mj = site[j].m;
      for (int a = 0; a < DIM; a++) fi[a] += fij[a];
      drhoi += mj * vgw;
      if constexpr (WORK) dthetai -= mj * work * third;
      dthetai += 2.0 / 3.0 * mj * q_theta;
      if constexpr (HEAT) dtempi += mj * q_heat * inv_ci;
      if (newton_pair || j < nlocal) {
        ForceSums<DIM> &sum = sums[j];
        for (int a = 0; a < DIM; a++) sum.f[a] -= fij[a];
        sum.drho += mi * vgw;
        if constexpr (WORK) sum.dtheta -= mi * work * third;
        sum.dtheta -= 2.0 / 3.0 * mi * q_theta;
        if constexpr (HEAT) sum.dtemp -= mi * q_heat * heat_site[j].inv_c;
      }
    };
    if constexpr (lanes) {
      pairs_in_lanes<DIM>(si, jlist, jnum, factor + k_pair, site, constants, add);
      k_pair += jnum;
    } else {
      for (int jj = 0; jj < jnum; jj++, k_pair++) {
        const double wf = factor[k_pair];    // from the velocity-gradient pass
        if (wf == 0.0) continue;
        const int j = jlist[jj] & NEIGHMASK;
        const HeatSite *hj = HEAT ? &heat_site[j] : nullptr;
        const PairTerms<DIM> p = pair_terms<DIM, HEAT>(si, hi, site[j], hj, wf, constants);
        add(j, p.f, p.vgw, p.work, p.q_theta, p.q_heat);
        if constexpr (TALLY)
          ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, p.f[0], p.f[1],
                       DIM == 3 ? p.f[DIM - 1] : 0.0, p.del[0], p.del[1],
                       DIM == 3 ? p.del[DIM - 1] : 0.0);    // z: 0 in 2-D
      }
    }
    ForceSums<DIM> &sum = sums[i];
    for (int a = 0; a < DIM; a++) sum.f[a] += fi[a];
    sum.drho += drhoi;
    sum.dtheta += dthetai;
    if constexpr (HEAT) sum.dtemp += dtempi;
  }

  for (int i = 0; i < nsum; i++) {
    for (int a = 0; a < DIM; a++) f[i][a] = sums[i].f[a];
    drho[i] = sums[i].drho;
    dtheta[i] = sums[i].dtheta;
    if constexpr (HEAT) dtemp[i] = sums[i].dtemp;
  }
}

// the force pass's records of every local and ghost particle, and its sums started from
// the atom's values (nsum particles: with newton_pair the ghosts too)
template <int DIM, bool HEAT> void PairSDPHKTGF::gather_force_data(int nsum)
{
  auto *avec = AtomVecSDPH::of(atom);
  double **x = atom->x, **vest = atom->vest, **f = atom->f;
  const double *rmass = atom->rmass, *rho = atom->rho, *theta = avec->theta;
  const int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  constexpr int NS = DIM == 2 ? 3 : 6;
  // the stress components in the packed order (2-D: xx yy xy)
  constexpr int stress_order[6] = {XX, YY, DIM == 2 ? XY : ZZ, XY, XZ, YZ};

  PassBuffers<DIM> &buf = buffers<DIM>();
  buf.force_sites.resize(nall);
  ForceSite<DIM> *site = buf.force_sites.data();
  for (int i = 0; i < nall; i++) {
    ForceSite<DIM> &s = site[i];
    for (int a = 0; a < DIM; a++) {
      s.x[a] = x[i][a];
      s.v[a] = vest[i][a];
    }
    for (int k = 0; k < NS; k++) s.sigma_rho2[k] = stress_rho2[i][stress_order[k]];
    s.c = sound_speed[i];
    s.p_fr_rho2 = packing_rho2[i];
    s.k_theta = theta_conductivity[i];
    s.theta = theta[i];
    s.m = rmass[i];
    s.rho = rho[i];
    s.inv_rho = 1.0 / rho[i];
  }
  if constexpr (HEAT) {
    buf.heat_sites.resize(nall);
    for (int i = 0; i < nall; i++)
      buf.heat_sites[i] = {heat_conductivity[i], avec->temp[i], 1.0 / c_s[type[i]]};
  }
  buf.force_sums.resize(nsum);
  ForceSums<DIM> *sums = buf.force_sums.data();
  for (int i = 0; i < nsum; i++) {
    for (int a = 0; a < DIM; a++) sums[i].f[a] = f[i][a];
    sums[i].drho = atom->drho[i];
    sums[i].dtheta = avec->dtheta[i];
    sums[i].dtemp = HEAT ? avec->dtemp[i] : 0.0;
  }
}

/* ----------------------------------------------------------------------
   mirror boundaries (sdph_mirror.h): the images of the neighbours across each mirror plane
   within 2h of a particle, added to the three passes as neighbours of that particle only
------------------------------------------------------------------------- */

// the planes of every fix wall/penalty with normal mirror
void PairSDPHKTGF::find_mirror_planes()
{
  mirrors.clear();
  mirror_owners.clear();
  for (int f = 0; f < modify->nfix; f++) {
    const auto *wall_fix = dynamic_cast<const FixWallPenalty *>(modify->fix[f]);
    if (!wall_fix) continue;
    const auto planes = wall_fix->mirror_planes();
    for (std::size_t w = 0; w < planes.size(); w++) {
      mirrors.push_back(planes[w]);
      mirror_owners.emplace_back(wall_fix, static_cast<int>(w));
    }
  }
  mirror_force.assign(3 * mirrors.size(), 0.0);
}

void PairSDPHKTGF::add_mirror_loads(const FixWallPenalty *wall_fix,
                                    std::vector<double> &force_on_walls) const
{
  for (std::size_t p = 0; p < mirrors.size(); p++)
    if (mirror_owners[p].first == wall_fix)
      for (int k = 0; k < 3; k++)
        force_on_walls[3 * mirror_owners[p].second + k] -= mirror_force[3 * p + k];
}

// fn(i, j, plane) for every listed pair (i, j) and every self pair (i, i) whose image
// distance can be below 2h: |x_i - x_j'| >= d_i + d_j, so only particles within 2h of the
// plane and pairs with d_i + d_j < 2h can have an image in range.  A particle beyond the
// plane (d <= 0) has no images (the wall's repulsion brings it back).
template <class Fn> void PairSDPHKTGF::for_each_mirror_pair(Fn fn)
{
  double **x = atom->x;
  const double range = 2.0 * h;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  for (const auto &plane : mirrors)
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      const double di = plane.distance(x[i]);
      if (di <= 0.0 || di >= range) continue;
      fn(i, i, plane);
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double dj = plane.distance(x[j]);
        if (dj > 0.0 && di + dj < range) fn(i, j, plane);
      }
    }
}

template <int DIM> void PairSDPHKTGF::mirror_gradient_pass(int newton_pair)
{
  double **x = atom->x, **vest = atom->vest;
  const double *volume = particle_volume.data();
  const int nlocal = atom->nlocal;
  const double cutsq_all = 4.0 * h * h;
  // (grad v)_i += (m_j/rho_j) (v_j' - v_i) (x) grad_i W(x_i - x_j')
  auto image_on = [&](int i, int j, const sdph::MirrorPlane &plane) {
    double xj[DIM], vj[DIM], del[DIM];
    sdph::mirror_position<DIM>(plane, x[j], xj);
    sdph::mirror_velocity<DIM>(plane, vest[j], vj);
    double rsq = 0.0;
    for (int a = 0; a < DIM; a++) {
      del[a] = x[i][a] - xj[a];
      rsq += del[a] * del[a];
    }
    if (rsq >= cutsq_all) return;
    const double w = volume[j] * sdph::kernel_gradient_factor(kernel, std::sqrt(rsq), h, DIM);
    for (int a = 0; a < DIM; a++)
      for (int b = 0; b < DIM; b++) gradv[i][3 * a + b] += w * (vj[a] - vest[i][a]) * del[b];
  };
  for_each_mirror_pair([&](int i, int j, const sdph::MirrorPlane &plane) {
    image_on(i, j, plane);
    if (j != i && (newton_pair || j < nlocal)) image_on(j, i, plane);
  });
}

template <int DIM, bool HEAT, bool WORK> void PairSDPHKTGF::mirror_force_pass(int newton_pair)
{
  double **f = atom->f;
  auto *avec = AtomVecSDPH::of(atom);
  double *drho = atom->drho, *dtheta = avec->dtheta, *dtemp = avec->dtemp;
  const int nlocal = atom->nlocal;
  const double cutsq_all = 4.0 * h * h, third = 1.0 / 3.0;
  const PairConstants constants = pair_constants();
  const PassBuffers<DIM> &buf = buffers<DIM>();
  const ForceSite<DIM> *site = buf.force_sites.data();
  const HeatSite *heat_site = HEAT ? buf.heat_sites.data() : nullptr;
  mirror_force.assign(3 * mirrors.size(), 0.0);

  // the pair terms of i with the image j' of j (force_pass_loop's, with j's record at x_j',
  // v_j' and R sigma_j R); on i only, the wall takes the reaction
  auto image_on = [&](int i, int j, const sdph::MirrorPlane &plane, std::size_t w) {
    ForceSite<DIM> image = site[j];
    sdph::mirror_position<DIM>(plane, site[j].x, image.x);
    double rsq = 0.0;
    for (int a = 0; a < DIM; a++) rsq += (site[i].x[a] - image.x[a]) * (site[i].x[a] - image.x[a]);
    if (rsq >= cutsq_all) return;
    sdph::mirror_velocity<DIM>(plane, site[j].v, image.v);
    sdph::mirror_stress<DIM>(plane, site[j].sigma_rho2, image.sigma_rho2);
    const double wf = sdph::kernel_gradient_factor(kernel, std::sqrt(rsq), h, DIM);
    const HeatSite *hi = HEAT ? &heat_site[i] : nullptr, *hj = HEAT ? &heat_site[j] : nullptr;
    const PairTerms<DIM> p = pair_terms<DIM, HEAT>(site[i], hi, image, hj, wf, constants);
    const double mj = image.m;
    for (int a = 0; a < DIM; a++) {
      f[i][a] += p.f[a];
      mirror_force[3 * w + a] += p.f[a];    // a ghost's: summed into its owner
    }
    // the virial of a wall force, f . (x_i - x_plane) for the self image: half that of a pair
    // with its partner at x_j', i's share of the pair in a system holding the images (so the
    // virial pressure is that system's), all of it to i (i twice)
    if (evflag)
      ev_tally_xyz(i, i, nlocal, newton_pair, 0.0, 0.0, 0.5 * p.f[0], 0.5 * p.f[1],
                   DIM == 3 ? 0.5 * p.f[DIM - 1] : 0.0, p.del[0], p.del[1],
                   DIM == 3 ? p.del[DIM - 1] : 0.0);
    drho[i] += mj * p.vgw;
    if constexpr (WORK) dtheta[i] -= mj * p.work * third;
    dtheta[i] += 2.0 / 3.0 * mj * p.q_theta;
    if constexpr (HEAT) dtemp[i] += mj * p.q_heat * hi->inv_c;
  };
  for_each_mirror_pair([&](int i, int j, const sdph::MirrorPlane &plane) {
    const auto w = static_cast<std::size_t>(&plane - mirrors.data());
    image_on(i, j, plane, w);
    if (j != i && (newton_pair || j < nlocal)) image_on(j, i, plane, w);
  });
}

/* ----------------------------------------------------------------------
   global time-step limit; report it once per run, warn or stop when dt exceeds it
------------------------------------------------------------------------- */

void PairSDPHKTGF::check_time_step(double local_sound, double local_diffusion, double local_cmax)
{
  // one reduction: the largest c is the smallest -c
  double local[3] = {local_sound, local_diffusion, -local_cmax}, global[3];
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MIN, world);
  dt_sound = global[0];
  dt_diffusion = global[1];
  max_sound_speed = -global[2];
  dt_limit = std::min(dt_sound, dt_diffusion);

  if (!dt_reported) {
    dt_reported = true;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "pair sdph/ktgf: time-step limit {:.6g} s (sound {:.6g} s with max c = {:.6g} "
                     "m/s, diffusion {:.6g} s); timestep {:.6g} s\n",
                     dt_limit, dt_sound, max_sound_speed, dt_diffusion, update->dt);
  }
  if (dt_check == DtCheck::NONE || !time_step_tally.record(update->dt, dt_limit, update->ntimestep))
    return;
  if (dt_check == DtCheck::WARN && dt_warned) return;
  const std::string excess = fmt::format(
      "pair_style sdph/ktgf: timestep {} exceeds the time-step limit {} (sound {}, diffusion {}) "
      "on step {}, {}",
      update->dt, dt_limit, dt_sound, dt_diffusion, update->ntimestep, limiting_atom_text());
  // the default: over the limit an explicit run can blow up within a few steps (an
  // over-packed bed at 0.5 % over it did, doc/pair_sdph_ktgf.rst), so stop with the remedy
  if (dt_check == DtCheck::ERROR) {
    const double digits = std::pow(10.0, std::floor(std::log10(dt_limit)) - 2.0);
    error->all(FLERR,
               "{}; use a timestep <= {:.3g} s (timestep command) or a less compressed start, or "
               "dt/check warn where brief excesses are known to pass",
               excess, std::floor(dt_limit / digits) * digits);    // 3 digits, rounded down
  }
  dt_warned = true;
  if (comm->me == 0)
    error->warning(FLERR, excess + "; the steps over the limit are counted at the end of the run");
}

// collective: the atom with the smallest step over all ranks
std::string PairSDPHKTGF::limiting_atom_text()
{
  struct {
    double dt;
    int rank;
  } mine = {limiting_atom[0], comm->me}, smallest;
  MPI_Allreduce(&mine, &smallest, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double a[8];
  std::copy(limiting_atom, limiting_atom + 8, a);
  MPI_Bcast(a, 8, MPI_DOUBLE, smallest.rank, world);
  return fmt::format("set by atom {} at ({:.6g}, {:.6g}, {:.6g}) m with c = {:.6g} m/s, |v| = "
                     "{:.6g} m/s, rho = {:.6g} kg/m3",
                     static_cast<tagint>(a[1]), a[2], a[3], a[4], a[5], a[6], a[7]);
}

std::string PairSDPHKTGF::time_step_excess_summary() const
{
  if (time_step_tally.steps_over() == 0) return "";
  return "pair sdph/ktgf: " + time_step_tally.summary();
}

void PairSDPHKTGF::report_time_step_excess()
{
  if (time_step_tally.steps_over() > 0 && comm->me == 0)
    utils::logmesg(lmp, time_step_excess_summary() + "\n");
  time_step_tally.clear();
}

/* ---------------------------------------------------------------------- */

int PairSDPHKTGF::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    if (comm_forward < stress_comm_size)
      for (int c : stress_2d) buf[m++] = stress_rho2[j][c];
    else
      for (int c = 0; c < 6; c++) buf[m++] = stress_rho2[j][c];
    buf[m++] = sound_speed[j];
    buf[m++] = theta_conductivity[j];
    buf[m++] = heat_conductivity[j];
    buf[m++] = packing_rho2[j];
  }
  return m;
}

void PairSDPHKTGF::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_forward < stress_comm_size)
      for (int c : stress_2d) stress_rho2[i][c] = buf[m++];
    else
      for (int c = 0; c < 6; c++) stress_rho2[i][c] = buf[m++];
    sound_speed[i] = buf[m++];
    theta_conductivity[i] = buf[m++];
    heat_conductivity[i] = buf[m++];
    packing_rho2[i] = buf[m++];
  }
}

int PairSDPHKTGF::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_reverse == 4)
      for (int c : gradv_2d) buf[m++] = gradv[i][c];
    else
      for (int c = 0; c < 9; c++) buf[m++] = gradv[i][c];
  }
  return m;
}

void PairSDPHKTGF::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    if (comm_reverse == 4)
      for (int c : gradv_2d) gradv[j][c] += buf[m++];
    else
      for (int c = 0; c < 9; c++) gradv[j][c] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void PairSDPHKTGF::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (setflag[i][i]) {
      const double values[6] = {rho_s[i],     restitution[i], friction_angle[i],
                                alpha_max[i], c_s[i],         kappa_s[i]};
      fwrite(values, sizeof(double), 6, fp);
    }
  }
}

void PairSDPHKTGF::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) utils::sfread(FLERR, &setflag[i][i], sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&setflag[i][i], 1, MPI_INT, 0, world);
    if (setflag[i][i]) {
      double values[6];
      if (me == 0) utils::sfread(FLERR, values, sizeof(double), 6, fp, nullptr, error);
      MPI_Bcast(values, 6, MPI_DOUBLE, 0, world);
      rho_s[i] = values[0];
      restitution[i] = values[1];
      friction_angle[i] = values[2];
      alpha_max[i] = values[3];
      c_s[i] = values[4];
      kappa_s[i] = values[5];
    }
  }
}

void PairSDPHKTGF::write_restart_settings(FILE *fp)
{
  const sdph::PackingLaw &law = closures.packing_law;
  const double reals[12] = {h,
                            av_alpha,
                            av_beta,
                            cfl,
                            law.coefficient,
                            law.exponent_n,
                            law.exponent_p,
                            law.alpha_min,
                            law.gap,
                            closures.alpha_floor,
                            closures.mu_fr_max,
                            diffusion_number};
  // the g0 closure as its row of radial_distributions()
  const int flags[11] = {static_cast<int>(sdph::radial_distributions().index_of(closures.g0_model)),
                         closures.kinetic_pressure,
                         closures.viscosity,
                         closures.friction,
                         closures.packing,
                         closures.conduction,
                         closures.dissipation,
                         production,
                         heat,
                         static_cast<int>(dt_check),
                         static_cast<int>(kernel)};
  fwrite(reals, sizeof(double), 12, fp);
  fwrite(flags, sizeof(int), 11, fp);
}

void PairSDPHKTGF::read_restart_settings(FILE *fp)
{
  double reals[12];
  int flags[11];
  if (comm->me == 0) {
    utils::sfread(FLERR, reals, sizeof(double), 12, fp, nullptr, error);
    utils::sfread(FLERR, flags, sizeof(int), 11, fp, nullptr, error);
  }
  MPI_Bcast(reals, 12, MPI_DOUBLE, 0, world);
  MPI_Bcast(flags, 11, MPI_INT, 0, world);
  sdph::PackingLaw &law = closures.packing_law;
  h = reals[0];
  av_alpha = reals[1];
  av_beta = reals[2];
  cfl = reals[3];
  law.coefficient = reals[4];
  law.exponent_n = reals[5];
  law.exponent_p = reals[6];
  law.alpha_min = reals[7];
  law.gap = reals[8];
  closures.alpha_floor = reals[9];
  closures.mu_fr_max = reals[10];
  diffusion_number = reals[11];
  const auto models = sdph::radial_distributions();
  if (flags[0] < 0 || flags[0] >= static_cast<int>(models.size()))
    error->all(FLERR, "pair_style sdph/ktgf: restart file has no valid g0 model ({})", flags[0]);
  closures.g0_model = models[flags[0]].closure;
  closures.kinetic_pressure = flags[1];
  closures.viscosity = flags[2];
  closures.friction = flags[3];
  closures.packing = flags[4];
  closures.conduction = flags[5];
  closures.dissipation = flags[6];
  production = flags[7];
  heat = flags[8];
  dt_check = static_cast<DtCheck>(flags[9]);
  kernel = static_cast<sdph::Kernel>(flags[10]);
}

/* ----------------------------------------------------------------------
   agreed interface (PHYSICS/DESIGN): per type rho_s, restitution, c_s, kappa_s (dim 1,
   1..ntypes), alpha_max, friction_angle (rad); scalars h, dt_limit (dim 0);
   per local atom "pressure" (solids pressure of the last force computation, dim 1)
------------------------------------------------------------------------- */

void *PairSDPHKTGF::extract(const char *name, int &dim)
{
  dim = 1;
  if (strcmp(name, "rho_s") == 0) return (void *) rho_s;
  if (strcmp(name, "restitution") == 0) return (void *) restitution;
  if (strcmp(name, "c_s") == 0) return (void *) c_s;
  if (strcmp(name, "kappa_s") == 0) return (void *) kappa_s;
  if (strcmp(name, "alpha_max") == 0) return (void *) alpha_max;
  if (strcmp(name, "friction_angle") == 0) return (void *) friction_angle;
  if (strcmp(name, "pressure") == 0) return (void *) pressure;
  dim = 0;
  if (strcmp(name, "h") == 0) return (void *) &h;
  if (strcmp(name, "dt_limit") == 0) return (void *) &dt_limit;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

double PairSDPHKTGF::memory_usage()
{
  double bytes = static_cast<double>(nmax) * (9 + 6 + 5) * sizeof(double);
  bytes +=
      static_cast<double>(pair_factor.capacity() + particle_volume.capacity()) * sizeof(double);
  auto add = [&bytes](const auto &buffers) {
    bytes += buffers.force_sites.capacity() * sizeof(buffers.force_sites[0]) +
        buffers.heat_sites.capacity() * sizeof(HeatSite) +
        buffers.force_sums.capacity() * sizeof(buffers.force_sums[0]);
  };
  add(buffers_2d);
  add(buffers_3d);
  return bytes;
}
