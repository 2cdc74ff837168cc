// atom_style sdph on 2 ranks: atoms migrate between ranks and every field arrives intact;
// ghosts across the rank boundary carry the owners' values; 1 rank == 2 ranks bit for bit.
#include "lammps_fixture.h"

#include "atom.h"
#include "atom_vec_sdph.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <set>

using namespace sdph_test;

namespace {

const std::vector<std::string> fields = {"x",   "y",      "z",     "vx",   "vy",    "vz",  "mass",
                                         "rho", "ngrain", "dmean", "dvar", "theta", "temp"};

// Atoms fly through a periodic box with no forces and per-atom velocities that do not
// depend on the decomposition, so every atom crosses the rank boundary and 1 and 2 ranks
// must agree bit for bit.
// create_atoms numbers atoms in the order of the ranks, so the bed is built on one rank
// and handed to both runs as a data file.
const char *build_script = R"(
units si
atom_style sdph
atom_modify map array
boundary p p p
lattice sc 0.01
region box block 0 6 0 4 0 4
create_box 1 box
create_atoms 1 box
variable m atom 1e-4*(1+id/7.0)
variable r atom 1683*(1+0.01*sin(id))
variable n atom 220+id/3.0
variable d atom 285e-6*(1+0.1*cos(id))
variable th atom 1e-3*(id%5)/3.0
variable t atom 293.15+id/11.0
set_sdph all mass v_m rho v_r ngrain v_n dmean v_d dvar 1e-11 theta v_th temp v_t
variable vx atom 0.05+0.01*sin(id)
variable vy atom 0.02*cos(3*id)
variable vz atom 0.01*sin(7*id)
velocity all set v_vx v_vy v_vz
)";

const char *drift_script = R"(
pair_style zero 0.015
pair_coeff * *
neighbor 0.002 bin
neigh_modify every 1 delay 0 check yes
fix move all nve
timestep 1e-3
)";

// The same bed as a serial run on this rank and as a run on both ranks.
std::pair<Lammps, Lammps> serial_and_parallel(const std::string &name)
{
  const std::string dir = scratch_dir("ranks_" + name);
  const std::string data = dir + "/bed.data";
  auto serial = make_lammps(MPI_COMM_SELF);
  commands(serial.get(), build_script);
  if (world_rank() == 0) commands(serial.get(), "write_data " + data);
  MPI_Barrier(MPI_COMM_WORLD);
  auto parallel = make_lammps(MPI_COMM_WORLD);
  commands(parallel.get(), "units si\natom_style sdph\natom_modify map array\nread_data " + data);
  serial = make_lammps(MPI_COMM_SELF);
  commands(serial.get(), "units si\natom_style sdph\natom_modify map array\nread_data " + data);
  commands(serial.get(), drift_script);
  commands(parallel.get(), drift_script);
  return {std::move(serial), std::move(parallel)};
}

}    // namespace

TEST(AtomStyleRanks, MigrationKeepsFieldsAndMatchesOneRank)
{
  ASSERT_EQ(world_size(), 2) << "run with mpirun -np 2";
  auto [serial, parallel] = serial_and_parallel("migration");

  std::set<long> owned_before;
  for (int i = 0; i < parallel->atom->nlocal; i++) owned_before.insert(parallel->atom->tag[i]);

  commands(parallel.get(), "run 200");
  commands(serial.get(), "run 200");

  int moved = 0;
  for (int i = 0; i < parallel->atom->nlocal; i++)
    if (!owned_before.count(parallel->atom->tag[i])) moved++;
  int moved_total = 0;
  MPI_Allreduce(&moved, &moved_total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GT(moved_total, 10) << "atoms must migrate for this test to mean anything";

  const auto one = gather_atoms(serial.get(), fields);
  const auto two = gather_atoms(parallel.get(), fields);
  ASSERT_EQ(one.size(), 96u);
  ASSERT_EQ(two.size(), 96u);
  for (const auto &[id, values] : one)
    for (size_t k = 0; k < values.size(); k++)
      EXPECT_EQ(values[k], two.at(id)[k]) << "atom " << id << " field " << fields[k];
}

TEST(AtomStyleRanks, GhostsAcrossRanksCarryTheOwnersValues)
{
  auto lmp = serial_and_parallel("ghosts").second;
  commands(lmp.get(), "run 50");
  const auto owners = gather_atoms(lmp.get(), fields);
  auto *atom = lmp->atom;
  auto *avec = dynamic_cast<LAMMPS_NS::AtomVecSDPH *>(atom->avec);
  ASSERT_GT(atom->nghost, 0);
  for (int j = atom->nlocal; j < atom->nlocal + atom->nghost; j++) {
    const auto &owner = owners.at(atom->tag[j]);
    EXPECT_EQ(atom->rmass[j], owner[6]);
    EXPECT_EQ(atom->rho[j], owner[7]);
    EXPECT_EQ(avec->ngrain[j], owner[8]);
    EXPECT_EQ(avec->dmean[j], owner[9]);
    EXPECT_EQ(avec->dvar[j], owner[10]);
    EXPECT_EQ(avec->theta[j], owner[11]);
    EXPECT_EQ(avec->temp[j], owner[12]);
  }
}
