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
   SDPH package for LAMMPS: set_sdph command, sets the per-atom fields of
   atom_style sdph on a group (doc/set_sdph.rst).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(set_sdph,SetSDPH);
// clang-format on
#else

#ifndef LMP_SET_SDPH_H
#define LMP_SET_SDPH_H

#include "command.h"

#include <string>

namespace LAMMPS_NS {

class SetSDPH : public Command {
 public:
  SetSDPH(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  void assign(const std::string &keyword, const char *value);
  void derive(const std::string &keyword, const char *value);
  void derive_wet(const char *core_density, const char *liquid_density);
  void per_atom_values(const std::string &keyword, const char *value, double *values);
  void check_range(const std::string &keyword, const double *field, bool strictly_positive,
                   bool at_most_one = false);

  int igroup = -1, groupbit = 0;
};

}    // namespace LAMMPS_NS

#endif
#endif
