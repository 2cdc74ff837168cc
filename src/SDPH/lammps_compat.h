/* -*- c++ -*- ----------------------------------------------------------
   SDPH package for LAMMPS: the differences between the LAMMPS versions SDPH builds
   against, in one place, so that the style classes are written once.

   Supported: LAMMPS 29 Sep 2021 (update 2, Debian 12's source package) and 4 Feb 2025
   (Debian 13's).  Between them LAMMPS's C++ API changed in 2022-2023 (AtomVec field
   lists became std::vector<std::string>, Atom::peratom a std::vector, regions are found
   with get_region_by_id, the Comm calls for a Pair are overloads of forward_comm and
   reverse_comm, fix STORE split into STORE/GLOBAL and STORE/PERATOM).  LAMMPS defines no
   compile-time version number (version.h holds only the date string), so the header
   of the split fix STORE tells the two apart; the traditional make build gets the same
   answer, as it needs no flag from CMake.  Define SDPH_LAMMPS_MODERN_API to 0 or 1 to
   override.  Versions between the two are not tested.
------------------------------------------------------------------------- */

#ifndef LMP_SDPH_LAMMPS_COMPAT_H
#define LMP_SDPH_LAMMPS_COMPAT_H

#ifndef SDPH_LAMMPS_MODERN_API
#if __has_include("fix_store_global.h")
#define SDPH_LAMMPS_MODERN_API 1
#else
#define SDPH_LAMMPS_MODERN_API 0
#endif
#endif

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fmt/format.h"
#include "output.h"
#include "utils.h"

#if SDPH_LAMMPS_MODERN_API
#include "fix_store_global.h"
#else
#include "fix_store.h"
#endif

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace compat {

#if SDPH_LAMMPS_MODERN_API

  // the type of AtomVec's fields_grow, fields_copy, ... lists
  using FieldList = std::vector<std::string>;
  // the parameter of AtomVec::property_atom(), for the override's declaration
  using PropertyName = const std::string &;
  // fix STORE holding a global vector or array (restarted with the run)
  using FixStoreGlobal = LAMMPS_NS::FixStoreGlobal;

  // set an AtomVec field list from a string literal of space-separated names
  inline void set_fields(FieldList &fields, const char *names)
  {
    fields = utils::split_words(names);
  }

  // the Atom::peratom entry of that name, nullptr if there is none
  inline Atom::PerAtom *find_peratom(Atom *atom, const std::string &name)
  {
    for (auto &entry : atom->peratom)
      if (entry.name == name) return &entry;
    return nullptr;
  }

  // the region of that ID, nullptr if there is none
  inline Region *find_region(Domain *domain, const std::string &id)
  {
    return domain->get_region_by_id(id);
  }

  // communicate a Pair's own per-atom data (its pack/unpack_forward/reverse_comm)
  inline void forward_comm(Comm *comm, Pair *pair)
  {
    comm->forward_comm(pair);
  }
  inline void reverse_comm(Comm *comm, Pair *pair)
  {
    comm->reverse_comm(pair);
  }

  // the add_fix() command of a global fix STORE of nrow x ncol values (ncol 1: a vector)
  inline std::string fix_store_global_command(const std::string &id, const std::string &group,
                                              int nrow, int ncol)
  {
    return fmt::format("{} {} STORE/GLOBAL {} {}", id, group, nrow, ncol);
  }

  // whether write_data writes atom types as type labels (only AtomVec itself may read them)
  inline bool uses_type_labels(Atom *atom)
  {
    return atom->types_style == Atom::LABELS;
  }

  // outputs whose next step depends on the timestep (dump every/time, thermo): after a
  // change of update->dt, as fix dt/reset does
  inline void reset_output_dt(Output *output)
  {
    output->reset_dt();
  }

#else

  using FieldList = char *;
  using PropertyName = char *;
  using FixStoreGlobal = LAMMPS_NS::FixStore;

  // AtomVec keeps the pointer: names must be a string literal
  inline void set_fields(FieldList &fields, const char *names)
  {
    fields = const_cast<char *>(names);
  }

  inline Atom::PerAtom *find_peratom(Atom *atom, const std::string &name)
  {
    for (int i = 0; i < atom->nperatom; i++)
      if (name == atom->peratom[i].name) return &atom->peratom[i];
    return nullptr;
  }

  inline Region *find_region(Domain *domain, const std::string &id)
  {
    const int index = domain->find_region(id);
    return index < 0 ? nullptr : domain->regions[index];
  }

  inline void forward_comm(Comm *comm, Pair *pair)
  {
    comm->forward_comm_pair(pair);
  }
  inline void reverse_comm(Comm *comm, Pair *pair)
  {
    comm->reverse_comm_pair(pair);
  }

  inline std::string fix_store_global_command(const std::string &id, const std::string &group,
                                              int nrow, int ncol)
  {
    return fmt::format("{} {} STORE global {} {}", id, group, nrow, ncol);
  }

  // LAMMPS 29Sep2021 has no time-based outputs to reschedule
  inline void reset_output_dt(Output *) {}

  // LAMMPS 29Sep2021 has no type labels
  inline bool uses_type_labels(Atom *)
  {
    return false;
  }

#endif

}    // namespace compat
}    // namespace LAMMPS_NS

#endif
