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
   SDPH package for LAMMPS: VTK files, gas state lists and global diagnostics of fix
   fvm/gas (fvm_gas_output.h).
------------------------------------------------------------------------- */

#include "fvm_gas_output.h"

#include "sdph_fvm_energy.h"
#include "sdph_fvm_kepsilon.h"
#include "sdph_fvm_solver.h"
#include "sdph_fvm_species.h"

#include "fmt/format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdph {
namespace fvm {

  namespace {

    struct FieldRef {
      std::vector<double> *f;
      int axis;    // -1: cell field, d: face field of axis d
    };

    // The fields of the state, in the order of the list.
    std::vector<FieldRef> state_fields(GasSolver &s, GasEnergy *e, GasSpecies *sp, bool ideal,
                                       KEpsilonTransport *t)
    {
      std::vector<FieldRef> r = {{&s.alpha_old, -1}, {&s.p, -1}};
      for (int d = 0; d < s.block.dim; d++) {
        r.push_back({&s.u[d], d});
        r.push_back({&s.u_old[d], d});
        r.push_back({&s.alpha_face_old[d], d});
      }
      if (e) {
        r.push_back({&e->T, -1});
        r.push_back({&e->alpha_prev, -1});
        r.push_back({&e->pending, -1});
      }
      if (e && ideal) {
        r.push_back({&s.rho_old, -1});
        r.push_back({&e->rho_prev, -1});
      }
      if (t)
        for (auto *f : {&t->k, &t->eps, &t->alpha_prev, &t->rho_prev}) r.push_back({f, -1});
      if (sp) {
        r.push_back({&sp->Y, -1});
        r.push_back({&sp->alpha_prev, -1});
        r.push_back({&sp->pending, -1});
        if (ideal) r.push_back({&sp->rho_prev, -1});
      }
      return r;
    }
    constexpr int kEnergyScalars = 2;    // after the fields: heat to the solids, boundary heat
    constexpr int kSpeciesScalars = 3;    // then: vapour in, out, deposited
    constexpr int kHeader = 15;

    // fn(local storage index, global slot index) over the owned slots of a field
    template <class F> void for_each_owned_slot(const Block &b, int axis, F &&fn)
    {
      const int G[3] = {b.nglobal[0] + 1, b.nglobal[1] + 1, b.dim == 3 ? b.nglobal[2] + 1 : 1};
      int hi[3] = {b.n[0], b.n[1], b.n[2]};
      if (axis >= 0) hi[axis] = b.face_end(axis);
      for (int k = 0; k < hi[2]; k++)
        for (int j = 0; j < hi[1]; j++)
          for (int i = 0; i < hi[0]; i++) {
            const std::size_t gi = (b.lo[0] + i) + G[0] * ((b.lo[1] + j) + G[1] * (b.lo[2] + k));
            fn(b.idx(i, j, k), gi);
          }
    }

    std::size_t global_slots(const Block &b)
    {
      return static_cast<std::size_t>(b.nglobal[0] + 1) * (b.nglobal[1] + 1) *
          (b.dim == 3 ? b.nglobal[2] + 1 : 1);
    }

    std::string base_name(const std::string &path)
    {
      const auto slash = path.find_last_of('/');
      return slash == std::string::npos ? path : path.substr(slash + 1);
    }

  }    // namespace

  std::vector<double> gather_gas_state(GasSolver &s, GasEnergy *energy, GasSpecies *species,
                                       bool ideal_gas, const GasRunRecord &record, MPI_Comm world,
                                       bool on_every_rank, KEpsilonTransport *turbulence)
  {
    const Block &b = s.block;
    const std::size_t gsize = global_slots(b);
    const auto fields = state_fields(s, energy, species, ideal_gas, turbulence);
    std::vector<double> mine;
    for (std::size_t q = 0; q < fields.size(); q++)
      for_each_owned_slot(b, fields[q].axis, [&](std::size_t c, std::size_t gi) {
        mine.push_back(static_cast<double>(q * gsize + gi));
        mine.push_back((*fields[q].f)[c]);
      });
    int me = 0, nprocs = 1;
    MPI_Comm_rank(world, &me);
    MPI_Comm_size(world, &nprocs);
    int nmine = static_cast<int>(mine.size());
    std::vector<int> counts(nprocs), displs(nprocs, 0);
    const bool here = on_every_rank || me == 0;
    if (on_every_rank)
      MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    else
      MPI_Gather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    std::vector<double> all;
    if (here) {
      for (int r = 1; r < nprocs; r++) displs[r] = displs[r - 1] + counts[r - 1];
      all.resize(displs.back() + counts.back());
    }
    if (on_every_rank)
      MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                     MPI_DOUBLE, world);
    else
      MPI_Gatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                  MPI_DOUBLE, 0, world);
    double heat_total = 0.0;
    MPI_Allreduce(&record.heat_to_solids, &heat_total, 1, MPI_DOUBLE, MPI_SUM, world);
    std::vector<double> list;
    if (!here) return list;
    const std::size_t scalars = kHeader + fields.size() * gsize;
    list.assign(scalars + (energy ? kEnergyScalars : 0) + (species ? kSpeciesScalars : 0), 0.0);
    if (energy) {
      list[scalars] = heat_total;
      list[scalars + 1] = record.heat_boundary;
    }
    if (species) {
      const std::size_t v = scalars + (energy ? kEnergyScalars : 0);
      list[v] = record.vapour_in_total;
      list[v + 1] = record.vapour_out_total;
      list[v + 2] = record.vapour_deposited_total;
    }
    list[0] = b.nglobal[0];
    list[1] = b.nglobal[1];
    list[2] = b.nglobal[2];
    list[3] = b.dim + (turbulence ? kTurbulentStateFlag : 0);
    list[4] = record.have_state ? 1.0 : 0.0;
    list[5] = static_cast<double>(record.last_gas_step);
    list[6] = record.mass_in_total;
    list[7] = record.mass_out_total;
    list[8] = static_cast<double>(fields.size());
    list[9] = record.last_imbalance;
    list[10] = record.last_res_u;
    list[11] = record.last_res_c;
    list[12] = static_cast<double>(record.last_force_step);
    list[13] = static_cast<double>(record.natoms_at_force);
    list[14] = static_cast<double>(record.unconverged_steps);
    for (std::size_t m = 0; m + 1 < all.size(); m += 2)
      list[kHeader + static_cast<std::size_t>(all[m])] = all[m + 1];
    return list;
  }

  bool load_gas_state(GasSolver &s, GasEnergy *energy, GasSpecies *species, bool ideal_gas,
                      const double *list, int me, GasRunRecord &record,
                      KEpsilonTransport *turbulence)
  {
    const Block &b = s.block;
    const auto fields = state_fields(s, energy, species, ideal_gas, turbulence);
    const int dim = static_cast<int>(list[3]) % kTurbulentStateFlag;
    if (static_cast<int>(list[0]) != b.nglobal[0] || static_cast<int>(list[1]) != b.nglobal[1] ||
        static_cast<int>(list[2]) != b.nglobal[2] || dim != b.dim ||
        gas_state_is_turbulent(list) != (turbulence != nullptr) ||
        static_cast<std::size_t>(list[8]) != fields.size())
      return false;
    record.have_state = list[4] != 0.0;
    record.last_gas_step = static_cast<std::int64_t>(list[5]);
    record.mass_in_total = list[6];
    record.mass_out_total = list[7];
    record.last_imbalance = list[9];
    record.last_res_u = list[10];
    record.last_res_c = list[11];
    record.last_force_step = static_cast<std::int64_t>(list[12]);
    record.natoms_at_force = static_cast<std::int64_t>(list[13]);
    record.unconverged_steps = static_cast<std::int64_t>(list[14]);
    const std::size_t gsize = global_slots(b);
    for (std::size_t q = 0; q < fields.size(); q++)
      for_each_owned_slot(b, fields[q].axis, [&](std::size_t c, std::size_t gi) {
        (*fields[q].f)[c] = list[kHeader + q * gsize + gi];
      });
    Exchange &ex = s.ex;
    if (energy) {
      record.heat_to_solids = me == 0 ? list[kHeader + fields.size() * gsize] : 0.0;
      record.heat_boundary = list[kHeader + fields.size() * gsize + 1];
      for (auto *f : {&energy->T, &energy->alpha_prev}) ex.fill_halo(b, f->data());
    }
    if (species) {
      const std::size_t v = kHeader + fields.size() * gsize + (energy ? kEnergyScalars : 0);
      record.vapour_in_total = list[v];
      record.vapour_out_total = list[v + 1];
      record.vapour_deposited_total = list[v + 2];
      for (auto *f : {&species->Y, &species->alpha_prev, &species->rho_prev})
        ex.fill_halo(b, f->data());
    }
    s.alpha = s.alpha_old;
    for (int d = 0; d < b.dim; d++) s.alpha_face[d] = s.alpha_face_old[d];
    if (energy && ideal_gas) {
      // between gas steps rho = rho_old (the density of the last step's flow)
      ex.fill_halo(b, energy->rho_prev.data());
      s.rho = s.rho_old;
      s.update_density();
      s.rho_old = s.rho;
      for (int d = 0; d < b.dim; d++) s.rho_face_old[d] = s.rho_face[d];
    }
    s.update_ghosts();
    for (int d = 0; d < b.dim; d++) ex.fill_halo(b, s.u_old[d].data());
    if (turbulence) {    // mu_t, mu_eff and the wall viscosity of the loaded k, eps and u
      turbulence->update_ghosts();
      turbulence->update_solver();
    }
    return true;
  }

  /* ---------------------------------------------------------------------- */

  void GasVtkWriter::set_species_output(const std::string &name, const LiquidProperties &liquid,
                                        double absolute_pressure, double air_molar_mass)
  {
    species_name_ = name;
    liquid_ = liquid;
    absolute_pressure_ = absolute_pressure;
    air_molar_mass_ = air_molar_mass;
  }

  std::string GasVtkWriter::write(const GasSolver &s, const GasEnergy *energy,
                                  const GasSpecies *species, std::int64_t step, double time,
                                  MPI_Comm world)
  {
    const Block &b = s.block;
    int me = 0, nprocs = 1;
    MPI_Comm_rank(world, &me);
    MPI_Comm_size(world, &nprocs);
    int ext[6] = {b.lo[0], b.lo[0] + b.n[0], b.lo[1], b.lo[1] + b.n[1], b.lo[2], b.lo[2] + b.n[2]};
    const std::string failed = write_piece(s, energy, species, step, me, ext);
    if (!failed.empty()) return failed;
    std::vector<int> all(6 * nprocs);
    MPI_Gather(ext, 6, MPI_INT, all.data(), 6, MPI_INT, 0, world);
    if (me != 0) return {};
    const std::string assembly_failed = write_assembly(s, energy, species, step, nprocs, all);
    if (!assembly_failed.empty()) return assembly_failed;
    series_.emplace_back(time, base_name(fmt::format("{}_{}.pvti", prefix_, step)));
    const std::string pvd = prefix_ + ".pvd";
    FILE *fp = fopen(pvd.c_str(), "w");
    if (!fp) return pvd;
    fmt::print(fp,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
               "<Collection>\n");
    for (const auto &[t, name] : series_)
      fmt::print(fp, "<DataSet timestep=\"{:.10g}\" part=\"0\" file=\"{}\"/>\n", t, name);
    fmt::print(fp, "</Collection>\n</VTKFile>\n");
    fclose(fp);
    return {};
  }

  std::string GasVtkWriter::write_piece(const GasSolver &s, const GasEnergy *energy,
                                        const GasSpecies *species, std::int64_t step, int rank,
                                        const int ext[6]) const
  {
    const Block &b = s.block;
    const std::string name = fmt::format("{}_{}_{}.vti", prefix_, step, rank);
    FILE *fp = fopen(name.c_str(), "w");
    if (!fp) return name;
    const double h2 = b.dim == 3 ? b.h[2] : 1.0;
    fmt::print(fp,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 {} 0 {} 0 {}\" "
               "Origin=\"{} {} {}\" Spacing=\"{} {} {}\">\n<Piece Extent=\"{} {} {} {} {} {}\">\n"
               "<CellData Scalars=\"alpha_g\" Vectors=\"velocity\">\n",
               b.nglobal[0], b.nglobal[1], b.nglobal[2], b.origin[0], b.origin[1], b.origin[2],
               b.h[0], b.h[1], h2, ext[0], ext[1], ext[2], ext[3], ext[4], ext[5]);
    auto scalar = [&](const char *field_name, const std::vector<double> &fld) {
      fmt::print(fp, "<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", field_name);
      for (int k = 0; k < b.n[2]; k++)
        for (int j = 0; j < b.n[1]; j++)
          for (int i = 0; i < b.n[0]; i++) fmt::print(fp, "{:.10g}\n", fld[b.idx(i, j, k)]);
      fmt::print(fp, "</DataArray>\n");
    };
    scalar("alpha_g", s.alpha);
    scalar("pressure", s.p);
    if (energy) scalar("temperature", energy->T);
    if (turbulence_) {
      scalar("k", turbulence_->k);
      scalar("epsilon", turbulence_->eps);
      scalar("mu_t", turbulence_->mu_t);
    }
    if (species && energy) {
      scalar(("Y_" + species_name_).c_str(), species->Y);
      std::vector<double> rh(b.size, 0.0);
      for (int k = 0; k < b.n[2]; k++)
        for (int j = 0; j < b.n[1]; j++)
          for (int i = 0; i < b.n[0]; i++) {
            const std::size_t c = b.idx(i, j, k);
            rh[c] = relative_humidity(liquid_, species->Y[c], energy->T[c], absolute_pressure_,
                                      air_molar_mass_);
          }
      scalar(("RH_" + species_name_).c_str(), rh);
    }
    fmt::print(fp,
               "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
               "format=\"ascii\">\n");
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          double uc[3] = {0, 0, 0};
          for (int d = 0; d < b.dim; d++) uc[d] = 0.5 * (s.u[d][c] + s.u[d][c + b.stride[d]]);
          fmt::print(fp, "{:.10g} {:.10g} {:.10g}\n", uc[0], uc[1], uc[2]);
        }
    fmt::print(fp, "</DataArray>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
    fclose(fp);
    return {};
  }

  std::string GasVtkWriter::write_assembly(const GasSolver &s, const GasEnergy *energy,
                                           const GasSpecies *species, std::int64_t step, int nprocs,
                                           const std::vector<int> &all)
  {
    const Block &b = s.block;
    const std::string pvti = fmt::format("{}_{}.pvti", prefix_, step);
    std::string scalar_arrays;    // the cell scalars after alpha_g and pressure
    if (energy) scalar_arrays += "<PDataArray type=\"Float64\" Name=\"temperature\"/>\n";
    if (turbulence_)
      scalar_arrays += "<PDataArray type=\"Float64\" Name=\"k\"/>\n<PDataArray type=\"Float64\" "
                       "Name=\"epsilon\"/>\n<PDataArray type=\"Float64\" Name=\"mu_t\"/>\n";
    if (species && energy)
      scalar_arrays += fmt::format("<PDataArray type=\"Float64\" Name=\"Y_{}\"/>\n<PDataArray "
                                   "type=\"Float64\" Name=\"RH_{}\"/>\n",
                                   species_name_, species_name_);
    FILE *fp = fopen(pvti.c_str(), "w");
    if (!fp) return pvti;
    const double h2 = b.dim == 3 ? b.h[2] : 1.0;
    fmt::print(fp,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"PImageData\" version=\"0.1\" "
               "byte_order=\"LittleEndian\">\n<PImageData WholeExtent=\"0 {} 0 {} 0 {}\" "
               "GhostLevel=\"0\" Origin=\"{} {} {}\" Spacing=\"{} {} {}\">\n<PCellData "
               "Scalars=\"alpha_g\" Vectors=\"velocity\">\n<PDataArray type=\"Float64\" "
               "Name=\"alpha_g\"/>\n<PDataArray type=\"Float64\" Name=\"pressure\"/>\n{}"
               "<PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
               "</PCellData>\n",
               b.nglobal[0], b.nglobal[1], b.nglobal[2], b.origin[0], b.origin[1], b.origin[2],
               b.h[0], b.h[1], h2, scalar_arrays);
    for (int r = 0; r < nprocs; r++)
      fmt::print(fp, "<Piece Extent=\"{} {} {} {} {} {}\" Source=\"{}\"/>\n", all[6 * r],
                 all[6 * r + 1], all[6 * r + 2], all[6 * r + 3], all[6 * r + 4], all[6 * r + 5],
                 base_name(fmt::format("{}_{}_{}.vti", prefix_, step, r)));
    fmt::print(fp, "</PImageData>\n</VTKFile>\n");
    fclose(fp);
    return {};
  }

  /* ---------------------------------------------------------------------- */

  double plane_average(const GasSolver &s, const std::vector<double> &fld, double height,
                       double &alpha_mean, MPI_Comm world)
  {
    const Block &b = s.block;
    const int a = b.dim - 1;
    double xi = (height - b.origin[a]) / b.h[a] - 0.5;
    xi = std::max(0.0, std::min(xi, b.nglobal[a] - 1.0));
    const int j0 = std::min(static_cast<int>(std::floor(xi)), b.nglobal[a] - 1);
    const int j1 = std::min(j0 + 1, b.nglobal[a] - 1);
    const double t = xi - j0;
    double sums[5] = {0, 0, 0, 0, 0};    // f(j0), f(j1), count, alpha(j0), alpha(j1)
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const int ijk[3] = {i, j, k};
          const int gl = b.lo[a] + ijk[a];
          const std::size_t c = b.idx(i, j, k);
          if (gl == j0) {
            sums[0] += fld[c];
            sums[2] += 1.0;
            sums[3] += s.alpha[c];
          }
          if (gl == j1) {
            sums[1] += fld[c];
            sums[4] += s.alpha[c];
          }
        }
    double tot[5];
    MPI_Allreduce(sums, tot, 5, MPI_DOUBLE, MPI_SUM, world);
    alpha_mean = ((1 - t) * tot[3] + t * tot[4]) / tot[2];
    return ((1 - t) * tot[0] + t * tot[1]) / tot[2];
  }

  double pressure_drop(const GasSolver &s, double lo, double hi, double *alpha_mean, MPI_Comm world)
  {
    double a0, a1;
    const double dp = plane_average(s, s.p, lo, a0, world) - plane_average(s, s.p, hi, a1, world);
    if (!alpha_mean) return dp;
    const Block &b = s.block;
    const int a = b.dim - 1;
    double sums[2] = {0, 0};
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const int ijk[3] = {i, j, k};
          const double z = b.origin[a] + (b.lo[a] + ijk[a] + 0.5) * b.h[a];
          if (z >= lo && z <= hi) {
            sums[0] += s.alpha[b.idx(i, j, k)];
            sums[1] += 1.0;
          }
        }
    double tot[2];
    MPI_Allreduce(sums, tot, 2, MPI_DOUBLE, MPI_SUM, world);
    *alpha_mean = tot[1] > 0 ? tot[0] / tot[1] : 0.0;
    return dp;
  }

  void gas_momentum(const GasSolver &s, double momentum[3], MPI_Comm world)
  {
    const Block &b = s.block;
    double m[3] = {0.0, 0.0, 0.0};
    for (int d = 0; d < b.dim; d++)
      for (int k = 0; k < b.n[2] + (d == 2 ? b.face_end(2) - b.n[2] : 0); k++)
        for (int j = 0; j < b.n[1] + (d == 1 ? b.face_end(1) - b.n[1] : 0); j++)
          for (int i = 0; i < b.n[0] + (d == 0 ? b.face_end(0) - b.n[0] : 0); i++)
            if (s.face_solved(d, i, j, k)) {
              const std::size_t c = b.idx(i, j, k);
              m[d] += s.rho_face[d][c] * s.alpha_face[d][c] * s.u[d][c] * b.cell_volume();
            }
    MPI_Allreduce(m, momentum, 3, MPI_DOUBLE, MPI_SUM, world);
  }

}    // namespace fvm
}    // namespace sdph
