/* -*- c++ -*- ----------------------------------------------------------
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
  void per_atom_values(const std::string &keyword, const char *value, double *values);
  void check_range(const std::string &keyword, const double *field, bool strictly_positive);

  int igroup = -1, groupbit = 0;
};

}    // namespace LAMMPS_NS

#endif
#endif
