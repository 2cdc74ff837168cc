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
   SDPH package for LAMMPS: atom_style sdph (PHYSICS.md section 1).
------------------------------------------------------------------------- */

#include "atom_vec_sdph.h"

#include "atom.h"
#include "atom_vec_hybrid.h"
#include "error.h"
#include "memory.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

namespace {

// The fields this style reports to compute property/atom, in index order.
const char *const property_names[] = {"rho",    "drho", "ngrain", "dmean",   "dvar",  "theta",
                                      "dtheta", "temp", "dtemp",  "mgrain0", "fvol0", "mliquid"};
constexpr int num_properties = sizeof(property_names) / sizeof(property_names[0]);

// Where stale Atom::peratom entries point once their owner is gone.
double *orphaned_field = nullptr;

}    // namespace

/* ---------------------------------------------------------------------- */

AtomVecSDPH::AtomVecSDPH(LAMMPS *lmp) :
    AtomVec(lmp), ngrain(nullptr), dmean(nullptr), dvar(nullptr), theta(nullptr), dtheta(nullptr),
    temp(nullptr), dtemp(nullptr), mgrain0(nullptr), fvol0(nullptr), rmass(nullptr), rho(nullptr),
    drho(nullptr), vest(nullptr)
{
  molecular = Atom::ATOMIC;
  mass_type = PER_ATOM;
  forceclearflag = 1;

  atom->rmass_flag = 1;
  atom->rho_flag = 1;
  atom->vest_flag = 1;

  register_field("ngrain", &ngrain);
  register_field("dmean", &dmean);
  register_field("dvar", &dvar);
  register_field("theta", &theta);
  register_field("dtheta", &dtheta);
  register_field("temp", &temp);
  register_field("dtemp", &dtemp);
  register_field("mgrain0", &mgrain0);
  register_field("fvol0", &fvol0);

  // Ghosts carry everything the pair and gas styles read (forward comm every step, so
  // that mass and size changes by evaporation reach the ghosts too); rates are summed
  // back from ghosts for newton_pair on; rates never migrate, they are recomputed.  The wet
  // state (mgrain0 fvol0) is read for owned atoms only: it migrates and is in restart files,
  // not in ghosts; it is in the Atoms section of data files only with atom_style sdph wet
  // (process_args), so that existing data files stay valid.
  compat::set_fields(fields_grow,
                     "rmass rho drho vest ngrain dmean dvar theta dtheta temp dtemp mgrain0 fvol0");
  compat::set_fields(fields_copy,
                     "rmass rho drho vest ngrain dmean dvar theta dtheta temp dtemp mgrain0 fvol0");
  compat::set_fields(fields_comm, "rmass rho vest dmean dvar theta temp");
  compat::set_fields(fields_comm_vel, "rmass rho vest dmean dvar theta temp");
  compat::set_fields(fields_reverse, "drho dtheta dtemp");
  compat::set_fields(fields_border, "rmass rho vest ngrain dmean dvar theta temp");
  compat::set_fields(fields_border_vel, "rmass rho vest ngrain dmean dvar theta temp");
  compat::set_fields(fields_exchange, "rmass rho vest ngrain dmean dvar theta temp mgrain0 fvol0");
  compat::set_fields(fields_restart, "rmass rho vest ngrain dmean dvar theta temp mgrain0 fvol0");
  compat::set_fields(fields_create,
                     "rmass rho vest ngrain dmean dvar theta dtheta temp dtemp drho mgrain0 fvol0");
  compat::set_fields(fields_data_atom, "id type rmass rho ngrain dmean dvar theta temp x");
  compat::set_fields(fields_data_vel, "id v");

  setup_fields();
}

/* ----------------------------------------------------------------------
   atom_style sdph [wet]: with wet, the Atoms section of data files carries the wet state
   mgrain0 fvol0 after temp (before x)
------------------------------------------------------------------------- */

void AtomVecSDPH::process_args(int narg, char **arg)
{
  if (narg == 0) return;
  if (narg > 1 || strcmp(arg[0], "wet") != 0)
    error->all(FLERR, "atom_style sdph: unknown argument {} (the only one is wet)", arg[0]);
  wet_data = true;
  compat::set_fields(fields_data_atom,
                     "id type rmass rho ngrain dmean dvar theta temp mgrain0 fvol0 x");
  setup_fields();
}

/* ---------------------------------------------------------------------- */

AtomVecSDPH::~AtomVecSDPH()
{
  for (double **field : {&ngrain, &dmean, &dvar, &theta, &dtheta, &temp, &dtemp, &mgrain0, &fvol0})
    memory->destroy(*field);

  // Atom keeps its peratom table across atom_style commands; do not leave it pointing
  // into this object.
  for (const char *own :
       {"ngrain", "dmean", "dvar", "theta", "dtheta", "temp", "dtemp", "mgrain0", "fvol0"})
    if (auto *entry = compat::find_peratom(atom, own)) entry->address = &orphaned_field;
}

/* ---------------------------------------------------------------------- */

AtomVecSDPH *AtomVecSDPH::of(Atom *atom)
{
  if (auto *sdph = dynamic_cast<AtomVecSDPH *>(atom->avec)) return sdph;
  if (auto *hybrid = dynamic_cast<AtomVecHybrid *>(atom->avec))
    for (int k = 0; k < hybrid->nstyles; k++)
      if (auto *sdph = dynamic_cast<AtomVecSDPH *>(hybrid->styles[k])) return sdph;
  return nullptr;
}

double AtomVecSDPH::liquid_mass(int i) const
{
  if (!is_wet(i)) return 0.0;
  return std::max(rmass[i] - ngrain[i] * (1.0 - fvol0[i]) * mgrain0[i], 0.0);
}

/* ----------------------------------------------------------------------
   add a field to Atom's peratom table, or re-point an entry left by an earlier
   atom_style sdph command (Atom never removes entries)
------------------------------------------------------------------------- */

void AtomVecSDPH::register_field(const char *name, double **address)
{
  if (auto *entry = compat::find_peratom(atom, name)) {
    if (entry->datatype != Atom::DOUBLE || entry->cols != 0)
      error->all(FLERR, "atom_style sdph: per-atom field {} already exists with another type",
                 name);
    entry->address = address;
    return;
  }
  atom->add_peratom(name, address, Atom::DOUBLE, 0);
}

/* ---------------------------------------------------------------------- */

void AtomVecSDPH::grow_pointers()
{
  rmass = atom->rmass;
  rho = atom->rho;
  drho = atom->drho;
  vest = atom->vest;
}

/* ----------------------------------------------------------------------
   zero the rates that the pair style accumulates, like forces
------------------------------------------------------------------------- */

void AtomVecSDPH::force_clear(int n, size_t nbytes)
{
  memset(&drho[n], 0, nbytes);
  memset(&dtheta[n], 0, nbytes);
  memset(&dtemp[n], 0, nbytes);
}

/* ----------------------------------------------------------------------
   create_atoms defaults: unit mass and density, one grain; set the real values
   with set_sdph
------------------------------------------------------------------------- */

void AtomVecSDPH::create_atom_post(int ilocal)
{
  rmass[ilocal] = 1.0;
  rho[ilocal] = 1.0;
  ngrain[ilocal] = 1.0;
}

/* ----------------------------------------------------------------------
   check what AtomVec::data_atom() just unpacked and clear the rates
------------------------------------------------------------------------- */

void AtomVecSDPH::data_atom_post(int ilocal)
{
  const struct {
    const char *name;
    double value;
    bool strictly_positive;
  } checks[] = {{"mass", rmass[ilocal], true},    {"rho", rho[ilocal], true},
                {"ngrain", ngrain[ilocal], true}, {"dmean", dmean[ilocal], false},
                {"dvar", dvar[ilocal], false},    {"theta", theta[ilocal], false},
                {"temp", temp[ilocal], false}};
  for (const auto &check : checks) {
    const bool ok = std::isfinite(check.value) &&
        (check.strictly_positive ? check.value > 0.0 : check.value >= 0.0);
    if (!ok)
      error->one(FLERR, "Invalid {} {} in Atoms section of data file for atom {} (atom_style sdph)",
                 check.name, check.value, atom->tag[ilocal]);
  }
  vest[ilocal][0] = vest[ilocal][1] = vest[ilocal][2] = 0.0;
  drho[ilocal] = dtheta[ilocal] = dtemp[ilocal] = 0.0;
  if (!wet_data) {
    mgrain0[ilocal] = fvol0[ilocal] = 0.0;    // not in the data file: a dry group until set_sdph
  } else if (!(fvol0[ilocal] >= 0.0 && fvol0[ilocal] <= 1.0) ||
             !(std::isfinite(mgrain0[ilocal]) && mgrain0[ilocal] >= 0.0)) {
    error->one(FLERR,
               "Invalid wet state mgrain0 {} fvol0 {} in Atoms section of data file for atom {} "
               "(atom_style sdph wet): mgrain0 >= 0 and fvol0 in [0,1]",
               mgrain0[ilocal], fvol0[ilocal], atom->tag[ilocal]);
  }
}

/* ----------------------------------------------------------------------
   write the Atoms section of a data file, every double in the shortest text that
   reads back to the same bits: LAMMPS 4Feb2025's AtomVec::write_data rounds the scalar
   doubles to 16 digits, one bit short of an exact round trip (29Sep2021 wrote them
   exactly); the layout is AtomVec's: fields_data_atom (id, type, ...), 3 image flags.
   Type labels are private to AtomVec: with them, AtomVec writes the data (16 digits).
------------------------------------------------------------------------- */

void AtomVecSDPH::write_data(FILE *fp, int n, double **buf)
{
  if (compat::uses_type_labels(atom)) {
    AtomVec::write_data(fp, n, buf);
    return;
  }
  for (int i = 0; i < n; i++) {
    std::string line = fmt::format("{}", ubuf(buf[i][0]).i);
    int j = 1;
    for (int nn = 1; nn < ndata_atom; nn++) {
      const int values = mdata_atom.cols[nn] == 0 ? 1 : mdata_atom.cols[nn];
      const bool is_double = mdata_atom.datatype[nn] == Atom::DOUBLE;
      for (int m = 0; m < values; m++, j++)
        line += is_double ? fmt::format(" {}", buf[i][j]) : fmt::format(" {}", ubuf(buf[i][j]).i);
    }
    line +=
        fmt::format(" {} {} {}\n", ubuf(buf[i][j]).i, ubuf(buf[i][j + 1]).i, ubuf(buf[i][j + 2]).i);
    fputs(line.c_str(), fp);
  }
}

/* ----------------------------------------------------------------------
   index of a named per-atom property for compute property/atom, -1 if unknown
------------------------------------------------------------------------- */

int AtomVecSDPH::property_atom(compat::PropertyName name)
{
  const std::string property(name);
  for (int i = 0; i < num_properties; i++)
    if (property == property_names[i]) return i;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecSDPH::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const double *const sources[num_properties] = {rho,    drho, ngrain, dmean,   dvar,  theta,
                                                 dtheta, temp, dtemp,  mgrain0, fvol0, nullptr};
  if (index < 0 || index >= num_properties) return;
  const double *field = sources[index];
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues)
    buf[n] = !(mask[i] & groupbit) ? 0.0 : field ? field[i] : liquid_mass(i);
}
