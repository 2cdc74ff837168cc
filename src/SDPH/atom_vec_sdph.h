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
   SDPH package for LAMMPS: smoothed discrete particle hydrodynamics.
   atom_style sdph: per-atom state of one SDPH particle (a group of grains),
   see doc/atom_style_sdph.rst and PHYSICS.md section 1.
------------------------------------------------------------------------- */

#ifdef ATOM_CLASS
// clang-format off
AtomStyle(sdph,AtomVecSDPH);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_SDPH_H
#define LMP_ATOM_VEC_SDPH_H

#include "atom_vec.h"
#include "lammps_compat.h"

namespace LAMMPS_NS {

class AtomVecSDPH : public AtomVec {
 public:
  AtomVecSDPH(class LAMMPS *);
  ~AtomVecSDPH() override;

  void process_args(int, char **) override;
  void grow_pointers() override;
  void force_clear(int, size_t) override;
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  void write_data(FILE *, int, double **) override;
  int property_atom(compat::PropertyName) override;
  void pack_property_atom(int, double *, int, int) override;

  // The atom_style sdph of this run: the atom style itself or a sub-style of atom_style
  // hybrid; nullptr if there is none.
  static AtomVecSDPH *of(class Atom *);

  // Per-atom fields that LAMMPS's Atom class does not know; owned here and registered
  // with Atom::add_peratom() so the generic AtomVec machinery grows, communicates and
  // stores them.  Public so that SDPH styles can reach them via sdph::fields().
  double *ngrain, *dmean, *dvar, *theta, *dtheta, *temp, *dtemp;
  // Wet grains (PHYSICS.md section 7): initial grain mass m_0 and volatile mass fraction f_v0
  // (0 0: a dry group).  The liquid left follows from rmass (sdph::wet_grain_of_particle).
  double *mgrain0, *fvol0;
  bool is_wet(int i) const { return fvol0[i] > 0.0; }
  // liquid mass of particle i: rmass - ngrain (1 - f_v0) m_0, >= 0 (0 for a dry group)
  double liquid_mass(int i) const;

 private:
  double *rmass, *rho, *drho;
  double **vest;
  bool wet_data = false;    // atom_style sdph wet: mgrain0 fvol0 in the Atoms section

  void register_field(const char *name, double **address);
};

}    // namespace LAMMPS_NS

#endif
#endif
