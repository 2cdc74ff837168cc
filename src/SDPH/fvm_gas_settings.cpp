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
   SDPH package for LAMMPS: the keywords of fix fvm/gas (doc/fix_fvm_gas.rst,
   doc/fix_fvm_gas_energy.rst).
------------------------------------------------------------------------- */

#include "fvm_gas_settings.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

using namespace LAMMPS_NS;

namespace sdph {
namespace fvm {

  const char *const kFaceNames[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

  namespace {

    const std::string kCommand = "fix fvm/gas";

    // The spellings before the package took LAMMPS's `/` convention: rejected with the new name.
    const std::pair<const char *, const char *> kOldSpellings[] = {{"rho_g", "rho/g"},
                                                                   {"mu_g", "mu/g"},
                                                                   {"rho_s", "rho/s"},
                                                                   {"alpha_min", "alpha/gas/min"},
                                                                   {"cp_g", "cp/g"},
                                                                   {"k_g", "k/g"},
                                                                   {"temp_g", "temp/g"},
                                                                   {"c_s", "c/s"},
                                                                   {"temp_bc", "temp/bc"},
                                                                   {"temp_patch", "temp/patch"},
                                                                   {"heat_group", "heat/group"}};

    // The parser's state: the words, the position, and the settings being filled.
    class Parser {
     public:
      Parser(LAMMPS *lmp, int narg, char **arg) :
          lmp_(lmp), error_(lmp->error), narg_(narg), arg_(arg), dim_(lmp->domain->dimension)
      {
      }
      FvmGasSettings run();

     private:
      LAMMPS *lmp_;
      Error *error_;
      int narg_;
      char **arg_;
      int dim_;
      int iarg_ = 3;
      FvmGasSettings s_;
      bool by_size_ = false;
      double cell_size_[3] = {0.0, 0.0, 0.0};
      std::string first_energy_keyword_;
      std::string first_turbulence_keyword_;

      void need(int count, const std::string &kw) const
      {
        if (iarg_ + count >= narg_)
          error_->all(FLERR, kCommand + ": keyword {} needs {} value(s)", kw, count);
      }
      const char *value(int k) const { return arg_[iarg_ + k]; }
      // the values of the keyword at arg[iarg_]: a word that is not a number (a value left
      // out, so the next keyword is read in its place) gives an error naming the keyword
      double number(int k) const
      {
        if (!utils::is_double(value(k)))
          error_->all(FLERR, kCommand + ": keyword {} needs a number, not {}", arg_[iarg_],
                      value(k));
        // strtod, not utils::numeric: LAMMPS 4Feb2025's refuses 1e400 without naming the
        // keyword; the callers check the range and name it (the same on both versions)
        return std::strtod(value(k), nullptr);
      }
      int integer(int k) const
      {
        if (!utils::is_integer(value(k)))
          error_->all(FLERR, kCommand + ": keyword {} needs an integer, not {}", arg_[iarg_],
                      value(k));
        return utils::inumeric(FLERR, value(k), false, lmp_);
      }
      double positive(int k, const std::string &kw) const
      {
        const double v = number(k);
        if (!(v > 0.0) || !std::isfinite(v)) error_->all(FLERR, kCommand + ": {} must be > 0", kw);
        return v;
      }
      int face_index(const char *name) const;
      VelocitySpec velocity(int k) const;
      bool grid_keyword(const std::string &kw);
      bool solver_keyword(const std::string &kw);
      bool boundary_keyword(const std::string &kw);
      bool closure_keyword(const std::string &kw);
      bool energy_keyword(const std::string &kw);
      bool thermal_keyword(const std::string &kw);
      bool turbulence_keyword(const std::string &kw);
      bool species_keyword(const std::string &kw);
      double mass_fraction(int k, const std::string &kw) const;
      void check_grid();
      void check_turbulence();
      void check_patches() const;
      void check_dp() const;
      void check_energy() const;
      void check_species() const;
      std::string first_species_keyword_;
      std::vector<int> species_patch_faces_;    // the FACE of each species/inlet FACE patch
    };

    int Parser::face_index(const char *name) const
    {
      for (int f = 0; f < 6; f++)
        if (strcmp(name, kFaceNames[f]) == 0) {
          if (f / 2 >= dim_) error_->all(FLERR, kCommand + ": face {} does not exist in 2-D", name);
          return f;
        }
      error_->all(FLERR, kCommand + ": unknown face {} (xlo xhi ylo yhi zlo zhi)", name);
      return -1;
    }

    VelocitySpec Parser::velocity(int k) const
    {
      VelocitySpec v;
      if (utils::strmatch(value(k), "^v_"))
        v.variable = value(k) + 2;
      else
        v.value = number(k);
      if (!std::isfinite(v.value))
        error_->all(FLERR, kCommand + ": inlet velocity {} is not finite", value(k));
      if (!(v.value >= 0.0 && v.value <= kMaxInletVelocity))
        error_->all(FLERR,
                    kCommand +
                        ": inlet velocity {} must be in [0,{}] m/s (into the domain; an "
                        "outlet takes outflow)",
                    value(k), kMaxInletVelocity);
      return v;
    }

    // cells, size, every, kernel, floor, vtk, dp, coupling, rho/s, alpha/gas/min
    bool Parser::grid_keyword(const std::string &kw)
    {
      if (kw == "cells" || kw == "size") {
        need(dim_, kw);
        by_size_ = kw == "size";
        for (int d = 0; d < dim_; d++) {
          if (by_size_) {
            cell_size_[d] = number(1 + d);
            if (!(cell_size_[d] > 0.0)) error_->all(FLERR, kCommand + ": size must be > 0");
          } else {
            s_.ncells[d] = integer(1 + d);
            if (s_.ncells[d] < 1) error_->all(FLERR, kCommand + ": cells must be >= 1");
          }
        }
        iarg_ += 1 + dim_;
      } else if (kw == "every") {
        need(1, kw);
        s_.nevery = integer(1);
        if (s_.nevery < 1) error_->all(FLERR, kCommand + ": every must be >= 1");
        iarg_ += 2;
      } else if (kw == "kernel") {
        need(1, kw);
        s_.kernel = number(1);
        if (!(s_.kernel >= 0.5 && s_.kernel <= 1.0))
          error_->all(FLERR, kCommand + ": kernel must be in [0.5,1]");
        iarg_ += 2;
      } else if (kw == "alpha/gas/min") {
        need(1, kw);
        s_.alpha_gas_min = number(1);
        if (!(s_.alpha_gas_min > 0.0 && s_.alpha_gas_min < 1.0))
          error_->all(FLERR, kCommand + ": alpha/gas/min must be in (0,1)");
        iarg_ += 2;
      } else if (kw == "rho/s") {
        need(1, kw);
        s_.rho_s = positive(1, kw);
        iarg_ += 2;
      } else if (kw == "coupling") {
        need(1, kw);
        const std::string c = value(1);
        if (c != "two" && c != "one")
          error_->all(FLERR, kCommand + ": coupling must be two or one");
        s_.two_way = c == "two";
        iarg_ += 2;
      } else if (kw == "dp") {
        need(2, kw);
        s_.dp_lo = number(1);
        s_.dp_hi = number(2);
        if (!(s_.dp_hi > s_.dp_lo)) error_->all(FLERR, kCommand + ": dp needs lo < hi");
        s_.dp_set = true;
        iarg_ += 3;
      } else if (kw == "floor") {
        need(1, kw);
        s_.floor_height = number(1);
        s_.floor_set = true;
        iarg_ += 2;
      } else if (kw == "vtk") {
        need(2, kw);
        s_.vtk_every = integer(1);
        s_.vtk_prefix = value(2);
        if (s_.vtk_every < 1) error_->all(FLERR, kCommand + ": vtk interval must be >= 1");
        iarg_ += 3;
      } else {
        return false;
      }
      return true;
    }

    // rho/g (a value), mu/g, tol, iterations, relax, gravity
    bool Parser::solver_keyword(const std::string &kw)
    {
      if ((kw == "rho/g" && !(iarg_ + 1 < narg_ && strcmp(value(1), "ideal") == 0)) ||
          kw == "mu/g" || kw == "tol") {
        need(1, kw);
        double &target = kw == "rho/g" ? s_.rho_g : kw == "mu/g" ? s_.mu_g : s_.tolerance;
        target = positive(1, kw);
        if (kw == "tol" && !(s_.tolerance < 1.0))
          error_->all(FLERR,
                      kCommand + ": tol must be in (0,1) (the SIMPLEC residuals are relative)");
        iarg_ += 2;
      } else if (kw == "iterations") {
        need(1, kw);
        s_.max_iterations = integer(1);
        if (s_.max_iterations < 1) error_->all(FLERR, kCommand + ": iterations must be >= 1");
        iarg_ += 2;
      } else if (kw == "relax") {
        need(1, kw);
        s_.relax = number(1);
        if (!(s_.relax > 0.0 && s_.relax <= 1.0))
          error_->all(FLERR, kCommand + ": relax must be in (0,1]");
        iarg_ += 2;
      } else if (kw == "gravity") {
        need(3, kw);
        for (int d = 0; d < 3; d++) {
          s_.gravity[d] = number(1 + d);
          // 1e4 g: far beyond any bed, short of what overflows the gas step
          if (!(std::fabs(s_.gravity[d]) <= 1e5))
            error_->all(FLERR, kCommand + ": gravity component {} is beyond 1e5 m/s^2",
                        value(1 + d));
        }
        iarg_ += 4;
      } else {
        return false;
      }
      return true;
    }

    // drag NAME, nusselt NAME: a row of the closure family's table, whose names the error lists
    bool Parser::closure_keyword(const std::string &kw)
    {
      if (kw != "drag" && kw != "nusselt") return false;
      need(1, kw);
      const std::string name = value(1);
      if (kw == "drag") {
        const auto laws = sdph::drag_laws();
        const auto *row = laws.find(name);
        if (!row)
          error_->all(FLERR, kCommand + ": drag must be one of {}, not {}", laws.names(), name);
        s_.drag = row->closure;
      } else {
        const auto correlations = sdph::nusselt_correlations();
        const auto *row = correlations.find(name);
        if (!row)
          error_->all(FLERR, kCommand + ": nusselt must be one of {}, not {}", correlations.names(),
                      name);
        s_.nusselt = row->closure;
      }
      iarg_ += 2;
      return true;
    }

    // bc FACE wall | inlet U | outlet P, patch FACE lo hi [lo hi] U
    bool Parser::boundary_keyword(const std::string &kw)
    {
      if (kw == "bc") {
        need(2, kw);
        const int f = face_index(value(1));
        if (lmp_->domain->periodicity[f / 2])
          error_->all(FLERR, kCommand + ": bc on {}: the box is periodic along this axis",
                      kFaceNames[f]);
        const std::string type = value(2);
        FaceSpec &face = s_.faces[f];
        if (type == "wall") {
          face.type = Bc::wall;
          iarg_ += 3;
        } else if (type == "inlet") {
          need(3, "bc inlet");
          face.type = Bc::inlet;
          face.velocity = velocity(3);
          iarg_ += 4;
        } else if (type == "outlet") {
          need(3, "bc outlet");
          face.type = Bc::outlet;
          face.pressure = number(3);
          if (!(std::fabs(face.pressure) <= 1e9))
            error_->all(FLERR, kCommand + ": bc {} outlet: pressure {} is beyond 1e9 Pa",
                        kFaceNames[f], value(3));
          iarg_ += 4;
        } else {
          error_->all(FLERR, kCommand + ": bc type {} unknown (wall, inlet, outlet)", type);
        }
      } else if (kw == "patch") {
        const int ntan = dim_ - 1;
        need(2 + 2 * ntan, kw);
        PatchSpec p;
        p.face = face_index(value(1));
        for (int t = 0; t < ntan; t++) {
          p.lo[t] = number(2 + 2 * t);
          p.hi[t] = number(3 + 2 * t);
        }
        p.velocity = velocity(2 + 2 * ntan);
        s_.patches.push_back(p);
        iarg_ += 3 + 2 * ntan;
      } else {
        return false;
      }
      return true;
    }

    // energy, rho/g ideal, cp/g, k/g, temp/g, c/s, heat/group (then thermal_keyword)
    bool Parser::energy_keyword(const std::string &kw)
    {
      if (kw == "energy") {
        need(1, kw);
        const std::string v = value(1);
        if (v != "yes" && v != "no")
          error_->all(FLERR, kCommand + ": energy must be yes or no, not {}", v);
        s_.energy = v == "yes";
        iarg_ += 2;
        return true;
      }
      if (kw == "rho/g") {    // rho/g ideal p_ref M (a plain value: solver_keyword)
        if (first_energy_keyword_.empty()) first_energy_keyword_ = "rho/g ideal";
        if (iarg_ + 3 >= narg_)
          error_->all(FLERR, kCommand + ": keyword rho/g ideal needs 2 values (p_ref molar_mass)");
        s_.p_ref = number(2);
        s_.molar_mass = number(3);
        if (!(s_.p_ref > 0.0)) error_->all(FLERR, kCommand + ": rho/g ideal: p_ref must be > 0");
        if (!(s_.molar_mass > 0.0))
          error_->all(FLERR, kCommand + ": rho/g ideal: the molar mass must be > 0 (kg/mol)");
        s_.ideal_gas = true;
        iarg_ += 4;
        return true;
      }
      const std::pair<const char *, double *> positive_values[] = {
          {"cp/g", &s_.cp_g}, {"k/g", &s_.k_g}, {"temp/g", &s_.temp_g0}, {"c/s", &s_.c_s}};
      for (const auto &[name, target] : positive_values)
        if (kw == name) {
          if (first_energy_keyword_.empty()) first_energy_keyword_ = kw;
          need(1, kw);
          *target = positive(1, kw);
          iarg_ += 2;
          return true;
        }
      if (kw == "heat/group") {
        if (first_energy_keyword_.empty()) first_energy_keyword_ = kw;
        need(1, kw);
        const int ig = lmp_->group->find(value(1));
        if (ig < 0) error_->all(FLERR, kCommand + ": heat/group {} does not exist", value(1));
        s_.heat_groupbit = lmp_->group->bitmask[ig];
        iarg_ += 2;
        return true;
      }
      return thermal_keyword(kw);
    }

    // temp/bc FACE adiabatic | T | v_name, temp/patch N T | v_name
    bool Parser::thermal_keyword(const std::string &kw)
    {
      if (kw != "temp/bc" && kw != "temp/patch") return false;
      if (first_energy_keyword_.empty()) first_energy_keyword_ = kw;
      need(2, kw);
      ThermalSpec spec;
      spec.kind = ThermalKind::temperature;
      if (kw == "temp/bc" && strcmp(value(2), "adiabatic") == 0) {
        spec.kind = ThermalKind::adiabatic;
      } else if (utils::strmatch(value(2), "^v_")) {
        spec.variable = value(2) + 2;
      } else {
        spec.temp = number(2);
        if (!(spec.temp > 0.0)) error_->all(FLERR, kCommand + ": {} temperature must be > 0", kw);
      }
      if (kw == "temp/bc") {
        int f = -1;
        for (int q = 0; q < 2 * dim_; q++)
          if (strcmp(value(1), kFaceNames[q]) == 0) f = q;
        if (f < 0) error_->all(FLERR, kCommand + ": temp/bc: unknown face {}", value(1));
        s_.faces[f].thermal = spec;
      } else {
        const int index = integer(1);
        if (index < 1) error_->all(FLERR, kCommand + ": temp/patch index must be >= 1");
        s_.temp_patches.emplace_back(index - 1, spec);
      }
      iarg_ += 3;
      return true;
    }

    // turbulence laminar | kepsilon, turbulence/inlet I l, turbulence/constants C_mu C_1 C_2
    // sigma_k sigma_eps C_3, turbulence/wall kappa E, turbulence/initial k eps
    bool Parser::turbulence_keyword(const std::string &kw)
    {
      if (kw == "turbulence") {
        need(1, kw);
        const std::string v = value(1);
        if (v != "laminar" && v != "kepsilon")
          error_->all(FLERR, kCommand + ": turbulence must be laminar or kepsilon, not {}", v);
        s_.kepsilon = v == "kepsilon";
        iarg_ += 2;
        return true;
      }
      const std::pair<const char *, int> keywords[] = {{"turbulence/inlet", 2},
                                                       {"turbulence/constants", 6},
                                                       {"turbulence/wall", 2},
                                                       {"turbulence/initial", 2}};
      int count = 0;
      for (const auto &[name, values] : keywords)
        if (kw == name) count = values;
      if (count == 0) return false;
      if (first_turbulence_keyword_.empty()) first_turbulence_keyword_ = kw;
      need(count, kw);
      double v[6];
      for (int k = 0; k < count; k++) v[k] = number(k + 1);
      if (kw == "turbulence/inlet") {
        const std::string why = sdph::validate_turbulence_inlet(v[0], v[1]);
        if (!why.empty()) error_->all(FLERR, kCommand + ": turbulence/inlet: {}", why);
        s_.turbulence_inlet = {v[0], v[1]};
      } else if (kw == "turbulence/constants") {
        sdph::KEpsilonConstants &c = s_.k_eps;
        c.c_mu = v[0], c.c_1 = v[1], c.c_2 = v[2], c.sigma_k = v[3], c.sigma_eps = v[4];
        c.c_3 = v[5];
      } else if (kw == "turbulence/wall") {
        s_.k_eps.kappa = v[0];
        s_.k_eps.wall_e = v[1];
      } else {
        s_.k_initial = positive(1, "turbulence/initial k");
        s_.eps_initial = positive(2, "turbulence/initial eps");
      }
      iarg_ += count + 1;
      return true;
    }

    // the turbulence keywords need turbulence kepsilon; the model needs 2 cells per axis
    void Parser::check_turbulence()
    {
      if (!s_.kepsilon) {
        if (!first_turbulence_keyword_.empty())
          error_->all(FLERR, kCommand + ": keyword {} needs turbulence kepsilon",
                      first_turbulence_keyword_);
        return;
      }
      const std::string why = sdph::validate_k_epsilon_constants(s_.k_eps);
      if (!why.empty())
        error_->all(FLERR, kCommand + ": turbulence/constants or turbulence/wall: {}", why);
      for (int d = 0; d < dim_; d++)
        if (s_.ncells[d] < 2)
          error_->all(FLERR,
                      kCommand +
                          ": turbulence kepsilon needs at least 2 cells along {} (the wall "
                          "functions and the velocity gradients of G_k)",
                      "xyz"[d]);
      // the inlet relation eps = C_mu^(3/4) k^(3/2) / l for the initial k (PHYSICS.md 7b)
      if (!(s_.eps_initial > 0.0))
        s_.eps_initial = std::pow(s_.k_eps.c_mu, 0.75) * std::pow(s_.k_initial, 1.5) /
            s_.turbulence_inlet.length;
    }

    double Parser::mass_fraction(int k, const std::string &kw) const
    {
      const double y = number(k);
      if (!(y >= 0.0 && y <= 1.0))
        error_->all(FLERR, kCommand + ": {}: the vapour mass fraction {} must be in [0,1]", kw,
                    value(k));
      return y;
    }

    // species NAME FILE LIQUID, species/init Y, species/inlet FACE Y | FACE patch P Y
    bool Parser::species_keyword(const std::string &kw)
    {
      if (kw == "species") {
        need(3, kw);
        s_.species = true;
        s_.species_name = value(1);
        s_.liquid_file = value(2);
        s_.liquid = read_liquid_properties(lmp_, s_.liquid_file, value(3),
                                           kCommand + ": species " + s_.species_name);
        iarg_ += 4;
        return true;
      }
      if (kw != "species/init" && kw != "species/inlet") return false;
      if (first_species_keyword_.empty()) first_species_keyword_ = kw;
      if (kw == "species/init") {
        need(1, kw);
        s_.species_y0 = mass_fraction(1, kw);
        iarg_ += 2;
        return true;
      }
      need(2, kw);
      int f = -1;
      for (int q = 0; q < 2 * dim_; q++)
        if (strcmp(value(1), kFaceNames[q]) == 0) f = q;
      if (f < 0) error_->all(FLERR, kCommand + ": species/inlet: unknown face {}", value(1));
      if (strcmp(value(2), "patch") == 0) {
        need(4, kw);
        const int index = integer(3);
        if (index < 1) error_->all(FLERR, kCommand + ": species/inlet: patch index must be >= 1");
        s_.species_patches.emplace_back(index - 1, mass_fraction(4, kw));
        species_patch_faces_.push_back(f);
        iarg_ += 5;
      } else {
        s_.face_y[f] = mass_fraction(2, kw);
        iarg_ += 3;
      }
      return true;
    }

    // the grid must cover the box exactly
    void Parser::check_grid()
    {
      const Domain *domain = lmp_->domain;
      const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
      for (int d = 0; d < dim_; d++) {
        if (by_size_) {
          const double count = prd[d] / cell_size_[d];
          s_.ncells[d] = static_cast<int>(std::lround(count));
          if (s_.ncells[d] < 1 || std::fabs(count - s_.ncells[d]) > 1e-6 * count)
            error_->all(FLERR,
                        kCommand +
                            ": size {} does not divide the box length {} along {} (the grid "
                            "must cover the box)",
                        cell_size_[d], prd[d], "xyz"[d]);
        }
        if (s_.ncells[d] < 1) error_->all(FLERR, kCommand + ": give the grid with cells or size");
      }
    }

    // the dp heights lie inside the box along the vertical axis (y in 2-D, z in 3-D)
    void Parser::check_dp() const
    {
      if (!s_.dp_set) return;
      const int a = dim_ - 1;
      const double lo = lmp_->domain->boxlo[a], hi = lmp_->domain->boxhi[a];
      if (s_.dp_lo < lo || s_.dp_hi > hi)
        error_->all(FLERR, kCommand + ": dp {} {} must lie inside the box along {} ([{},{}])",
                    s_.dp_lo, s_.dp_hi, "xyz"[a], lo, hi);
    }

    void Parser::check_patches() const
    {
      const Domain *domain = lmp_->domain;
      for (const auto &p : s_.patches) {
        if (s_.faces[p.face].type != Bc::inlet)
          error_->all(FLERR, kCommand + ": patch on {} needs bc {} inlet", kFaceNames[p.face],
                      kFaceNames[p.face]);
        const int a = p.face / 2;
        const int t[2] = {a == 0 ? 1 : 0, a == 2 ? 1 : 2};
        for (int k = 0; k < dim_ - 1; k++) {
          const double lo = domain->boxlo[t[k]], hi = domain->boxhi[t[k]];
          const double eps = 1e-9 * (hi - lo);
          if (!(p.lo[k] < p.hi[k]) || p.lo[k] < lo - eps || p.hi[k] > hi + eps)
            error_->all(FLERR, kCommand + ": patch on {} extends outside the face ({} in [{},{}])",
                        kFaceNames[p.face], "xyz"[t[k]], lo, hi);
        }
      }
    }

    // the heat-transfer keywords need energy yes, and their faces must take them
    void Parser::check_energy() const
    {
      if (!s_.energy) {
        if (!first_energy_keyword_.empty())
          error_->all(FLERR, kCommand + ": keyword {} needs energy yes", first_energy_keyword_);
        return;
      }
      if (!s_.sdph_atoms && s_.c_s <= 0.0)
        error_->all(FLERR, kCommand + ": energy yes with atom_style sphere needs the keyword c/s");
      // the spheres' temperature would need its own integration next to fix sdph's
      if (s_.sdph_atoms && lmp_->atom->radius_flag)
        error_->all(FLERR,
                    kCommand + ": energy yes with atom_style hybrid sdph sphere is not supported");
      if (s_.ideal_gas) {
        bool outlet = false;
        for (const auto &face : s_.faces) outlet = outlet || face.type == Bc::outlet;
        if (!outlet)
          error_->all(FLERR,
                      kCommand +
                          ": rho/g ideal needs an outlet (the thermodynamic pressure p_ref is "
                          "held constant; a closed box would need it to vary)");
      }
      for (int f = 0; f < 6; f++) {
        const FaceSpec &face = s_.faces[f];
        const ThermalSpec &t = face.thermal;
        if (t.kind == ThermalKind::unset) continue;
        if (face.type == Bc::outlet || face.type == Bc::periodic)
          error_->all(FLERR,
                      kCommand + ": temp/bc on {}: only wall and inlet faces take a temperature",
                      kFaceNames[f]);
        if (t.kind == ThermalKind::adiabatic && face.type != Bc::wall)
          error_->all(FLERR, kCommand + ": temp/bc {} adiabatic: the face is not a wall",
                      kFaceNames[f]);
        if (!t.variable.empty() && face.type != Bc::inlet)
          error_->all(FLERR, kCommand + ": temp/bc {}: a variable temperature needs an inlet face",
                      kFaceNames[f]);
      }
      for (const auto &tp : s_.temp_patches)
        if (tp.first >= static_cast<int>(s_.patches.size()))
          error_->all(FLERR, kCommand + ": temp/patch {}: there are only {} patches", tp.first + 1,
                      s_.patches.size());
    }

    // species needs energy yes and an outlet; species/inlet names inlet faces and their patches
    void Parser::check_species() const
    {
      if (!s_.species) {
        if (!first_species_keyword_.empty())
          error_->all(FLERR, kCommand + ": keyword {} needs the keyword species",
                      first_species_keyword_);
        return;
      }
      if (!s_.energy)
        error_->all(FLERR,
                    kCommand +
                        ": species {} needs energy yes (the vapour's saturation and the gas "
                        "density need the gas temperature)",
                    s_.species_name);
      bool outlet = false;
      for (const auto &face : s_.faces) outlet = outlet || face.type == Bc::outlet;
      if (!outlet)
        error_->all(FLERR,
                    kCommand +
                        ": species {} needs an outlet (the vapour released into the gas adds "
                        "gas mass at the constant pressure; a closed box cannot take it)",
                    s_.species_name);
      for (int f = 0; f < 6; f++)
        if (s_.face_y[f] >= 0.0 && s_.faces[f].type != Bc::inlet)
          error_->all(FLERR, kCommand + ": species/inlet {}: the face is not an inlet",
                      kFaceNames[f]);
      for (std::size_t k = 0; k < s_.species_patches.size(); k++) {
        const int index = s_.species_patches[k].first;
        if (index >= static_cast<int>(s_.patches.size()))
          error_->all(FLERR, kCommand + ": species/inlet {} patch {}: there are only {} patches",
                      kFaceNames[species_patch_faces_[k]], index + 1, s_.patches.size());
        if (s_.patches[index].face != species_patch_faces_[k])
          error_->all(FLERR, kCommand + ": species/inlet {} patch {}: patch {} lies on {}",
                      kFaceNames[species_patch_faces_[k]], index + 1, index + 1,
                      kFaceNames[s_.patches[index].face]);
      }
    }

    FvmGasSettings Parser::run()
    {
      Domain *domain = lmp_->domain;
      for (int f = 0; f < 6; f++)
        if (domain->periodicity[f / 2]) s_.faces[f].type = Bc::periodic;
      if (AtomVecSDPH::of(lmp_->atom))
        s_.sdph_atoms = true;
      else if (lmp_->atom->radius_flag && lmp_->atom->rmass_flag)
        s_.sdph_atoms = false;
      else
        error_->all(FLERR,
                    kCommand +
                        ": the group must be atom_style sdph or sphere (needs rmass and "
                        "dmean, or rmass and radius)");

      while (iarg_ < narg_) {
        const std::string kw = arg_[iarg_];
        for (const auto &[old_name, new_name] : kOldSpellings)
          if (kw == old_name)
            error_->all(FLERR, kCommand + ": keyword {} is now spelled {}", old_name, new_name);
        if (!grid_keyword(kw) && !solver_keyword(kw) && !boundary_keyword(kw) &&
            !closure_keyword(kw) && !energy_keyword(kw) && !turbulence_keyword(kw) &&
            !species_keyword(kw))
          error_->all(FLERR, kCommand + ": unknown keyword {}", kw);
      }
      check_grid();
      check_patches();
      check_dp();
      check_energy();
      check_turbulence();
      check_species();
      return s_;
    }

  }    // namespace

  FvmGasSettings parse_fvm_gas_settings(LAMMPS *lmp, int narg, char **arg)
  {
    return Parser(lmp, narg, arg).run();
  }

  sdph::LiquidProperties read_liquid_properties(LAMMPS *lmp, const std::string &file,
                                                const std::string &name, const std::string &where)
  {
    // rank 0 reads the lines; the text goes to every rank, which all parse it (and stop
    // together on an error)
    std::string text;
    int found = 0;
    if (lmp->comm->me == 0) {
      const std::string path = utils::get_potential_file_path(file);
      std::ifstream in(path);
      if (!path.empty() && in) {
        found = 1;
        std::string line;
        while (std::getline(in, line)) text += line + "\n";
      }
    }
    MPI_Bcast(&found, 1, MPI_INT, 0, lmp->world);
    if (!found) lmp->error->all(FLERR, "{}: cannot open liquids file {}", where, file);
    int length = static_cast<int>(text.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, lmp->world);
    text.resize(length);
    MPI_Bcast(text.data(), length, MPI_CHAR, 0, lmp->world);
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      lines.push_back(text.substr(start, end - start));
      start = end + 1;
    }
    sdph::LiquidProperties liquid;
    const std::string problem = sdph::parse_liquid_properties(lines, name, liquid);
    if (!problem.empty()) lmp->error->all(FLERR, "{}: file {}: {}", where, file, problem);
    return liquid;
  }

}    // namespace fvm
}    // namespace sdph
