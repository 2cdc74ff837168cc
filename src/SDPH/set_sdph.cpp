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
   SDPH package for LAMMPS: set_sdph group-ID keyword value ...
------------------------------------------------------------------------- */

#include "set_sdph.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "sdph_evaporation.h"
#include "sdph_grains.h"
#include "variable.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

namespace {

bool is_field_keyword(const std::string &keyword)
{
  for (const char *name :
       {"mass", "rho", "ngrain", "dmean", "dvar", "theta", "temp", "mgrain0", "fvol0"})
    if (keyword == name) return true;
  return false;
}

}    // namespace

/* ---------------------------------------------------------------------- */

void SetSDPH::command(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "set_sdph command before simulation box is defined");
  if (atom->natoms == 0) error->all(FLERR, "set_sdph command with no atoms existing");
  if (!AtomVecSDPH::of(atom)) error->all(FLERR, "set_sdph command requires atom_style sdph");
  if (narg < 3)
    error->all(FLERR, "Illegal set_sdph command: expected set_sdph group-ID keyword value ...");

  igroup = group->find(arg[0]);
  if (igroup == -1) error->all(FLERR, "set_sdph: could not find group ID {}", arg[0]);
  groupbit = group->bitmask[igroup];

  // keywords act in the order given, so a derived value may use one set just before
  for (int iarg = 1; iarg < narg;) {
    const std::string keyword = arg[iarg];
    const int nvalues = keyword == "mass/wet" ? 2 : 1;
    if (iarg + nvalues >= narg)
      error->all(FLERR, "Illegal set_sdph command: keyword {} expects {} value{}", keyword, nvalues,
                 nvalues > 1 ? "s" : "");
    if (is_field_keyword(keyword))
      assign(keyword, arg[iarg + 1]);
    else if (keyword == "mass/grains" || keyword == "ngrain/mass")
      derive(keyword, arg[iarg + 1]);
    else if (keyword == "mass/wet")
      derive_wet(arg[iarg + 1], arg[iarg + 2]);
    else
      error->all(FLERR, "set_sdph: unknown keyword {}", keyword);
    iarg += 1 + nvalues;
  }
}

/* ----------------------------------------------------------------------
   constant or atom-style variable value for each local atom of the group
------------------------------------------------------------------------- */

void SetSDPH::per_atom_values(const std::string &keyword, const char *value, double *values)
{
  const int nlocal = atom->nlocal;
  if (utils::strmatch(value, "^v_")) {
    const int ivar = input->variable->find(value + 2);
    if (ivar < 0)
      error->all(FLERR, "set_sdph {}: variable name {} does not exist", keyword, value + 2);
    if (!input->variable->atomstyle(ivar))
      error->all(FLERR, "set_sdph {}: variable {} is not atom-style", keyword, value + 2);
    input->variable->compute_atom(ivar, igroup, values, 1, 0);
  } else {
    const double constant = utils::numeric(FLERR, value, false, lmp);
    for (int i = 0; i < nlocal; i++) values[i] = constant;
  }
}

/* ----------------------------------------------------------------------
   stop with an error naming the keyword and the first offending atom
------------------------------------------------------------------------- */

void SetSDPH::check_range(const std::string &keyword, const double *field, bool strictly_positive,
                          bool at_most_one)
{
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  tagint first_bad = MAXTAGINT;
  double bad_value = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const bool ok = std::isfinite(field[i]) &&
        (strictly_positive ? field[i] > 0.0 : field[i] >= 0.0) && (!at_most_one || field[i] <= 1.0);
    if (!ok && tag[i] < first_bad) {
      first_bad = tag[i];
      bad_value = field[i];
    }
  }
  tagint global_first = MAXTAGINT;
  MPI_Allreduce(&first_bad, &global_first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (global_first == MAXTAGINT) return;
  int owner = (first_bad == global_first) ? comm->me : -1, global_owner = -1;
  MPI_Allreduce(&owner, &global_owner, 1, MPI_INT, MPI_MAX, world);
  MPI_Bcast(&bad_value, 1, MPI_DOUBLE, global_owner, world);
  error->all(FLERR, "set_sdph {}: value {} for atom {} must be {}", keyword, bad_value,
             global_first,
             at_most_one             ? "in [0,1]"
                 : strictly_positive ? "finite and > 0"
                                     : "finite and >= 0");
}

/* ---------------------------------------------------------------------- */

void SetSDPH::assign(const std::string &keyword, const char *value)
{
  auto *avec = AtomVecSDPH::of(atom);
  double *field = nullptr;
  bool strictly_positive = false;
  if (keyword == "mass") {
    field = atom->rmass;
    strictly_positive = true;
  } else if (keyword == "rho") {
    field = atom->rho;
    strictly_positive = true;
  } else if (keyword == "ngrain") {
    field = avec->ngrain;
    strictly_positive = true;
  } else if (keyword == "dmean") {
    field = avec->dmean;
  } else if (keyword == "dvar") {
    field = avec->dvar;
  } else if (keyword == "theta") {
    field = avec->theta;
  } else if (keyword == "mgrain0") {
    field = avec->mgrain0;
  } else if (keyword == "fvol0") {
    field = avec->fvol0;
  } else {
    field = avec->temp;
  }

  const int nlocal = atom->nlocal;
  std::vector<double> values(nlocal > 0 ? nlocal : 1);
  per_atom_values(keyword, value, values.data());

  // validate before writing, so a rejected command leaves the atoms unchanged
  check_range(keyword, values.data(), strictly_positive, keyword == "fvol0");
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) field[i] = values[i];
}

/* ----------------------------------------------------------------------
   mass/grains rho_s: mass = ngrain * mean grain mass(dmean, dvar, rho_s)
   ngrain/mass rho_s: ngrain = mass / mean grain mass(dmean, dvar, rho_s)
------------------------------------------------------------------------- */

void SetSDPH::derive(const std::string &keyword, const char *value)
{
  auto *avec = AtomVecSDPH::of(atom);
  const double rho_s = utils::numeric(FLERR, value, false, lmp);
  if (!(rho_s > 0.0)) error->all(FLERR, "set_sdph {}: material density must be > 0", keyword);

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int dimension = domain->dimension;
  // create_atoms leaves dmean 0: the grain size must be set (in this or an earlier
  // set_sdph, before the keyword) for a grain mass to exist
  std::vector<double> diameter(nlocal > 0 ? nlocal : 1, 1.0);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) diameter[i] = avec->dmean[i];
  check_range(keyword + " needs dmean set before it: dmean", diameter.data(), true);
  std::vector<double> grain_mass(nlocal > 0 ? nlocal : 1, 1.0);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      grain_mass[i] = sdph::mean_grain_mass(avec->dmean[i], avec->dvar[i], rho_s, dimension);
  check_range(keyword + " (grain mass from dmean and dvar)", grain_mass.data(), true);

  std::vector<double> result(nlocal > 0 ? nlocal : 1);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      result[i] = (keyword == "mass/grains") ? avec->ngrain[i] * grain_mass[i]
                                             : atom->rmass[i] / grain_mass[i];
  check_range(keyword, result.data(), true);
  double *target = (keyword == "mass/grains") ? atom->rmass : avec->ngrain;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) target[i] = result[i];
}

/* ----------------------------------------------------------------------
   mass/wet rho_core rho_l: wet grains of volatile fraction fvol0 (PHYSICS.md section 7),
   mgrain0 = V_g(dmean, dvar) / ((1 - f_v0)/rho_core + f_v0/rho_l), mass = ngrain mgrain0
------------------------------------------------------------------------- */

void SetSDPH::derive_wet(const char *core_density, const char *liquid_density)
{
  auto *avec = AtomVecSDPH::of(atom);
  const double rho_core = utils::numeric(FLERR, core_density, false, lmp);
  const double rho_l = utils::numeric(FLERR, liquid_density, false, lmp);
  if (!(rho_core > 0.0) || !std::isfinite(rho_core))
    error->all(FLERR, "set_sdph mass/wet: core density must be > 0 (got {})", rho_core);
  if (!(rho_l > 0.0) || !std::isfinite(rho_l))
    error->all(FLERR, "set_sdph mass/wet: liquid density must be > 0 (got {})", rho_l);

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  std::vector<double> diameter(nlocal > 0 ? nlocal : 1, 1.0);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) diameter[i] = avec->dmean[i];
  check_range("mass/wet needs dmean set before it: dmean", diameter.data(), true);
  std::vector<double> grain_mass(nlocal > 0 ? nlocal : 1, 1.0);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      grain_mass[i] = sdph::wet_grain_density(rho_core, rho_l, avec->fvol0[i]) *
          sdph::mean_grain_volume(avec->dmean[i], avec->dvar[i], domain->dimension);
  check_range("mass/wet (wet grain mass from dmean, dvar and fvol0)", grain_mass.data(), true);
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      avec->mgrain0[i] = grain_mass[i];
      atom->rmass[i] = avec->ngrain[i] * grain_mass[i];
    }
}
