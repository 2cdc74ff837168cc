#include "lammps_fixture.h"

#include "atom.h"
#include "compute.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <unistd.h>

namespace sdph_test {

Lammps make_lammps(MPI_Comm comm, const std::vector<std::string> &extra_args)
{
  std::vector<std::string> args = {"sdph_test", "-nocite", "-log", "none"};
  if (!std::getenv("SDPH_TEST_VERBOSE")) {
    args.insert(args.end(), {"-echo", "none", "-screen", "none"});
  }
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<char *> argv;
  for (auto &arg : args) argv.push_back(arg.data());
  return Lammps(new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), comm));
}

void commands(LAMMPS_NS::LAMMPS *lmp, const std::string &script)
{
  std::istringstream lines(script);
  std::string line;
  while (std::getline(lines, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    lmp->input->one(line);
  }
}

std::string error_message(const std::function<void()> &action)
{
  try {
    action();
  } catch (LAMMPS_NS::LAMMPSAbortException &abort) {
    return abort.what();    // what(): the member message is protected in LAMMPS 2025
  } catch (LAMMPS_NS::LAMMPSException &error) {
    return error.what();
  }
  return "";
}

std::map<long, std::vector<double>> gather_atoms(LAMMPS_NS::LAMMPS *lmp,
                                                 const std::vector<std::string> &properties)
{
  std::string names;
  for (const auto &name : properties) names += " " + name;
  lmp->input->one("compute sdph_test_gather all property/atom" + names);
  LAMMPS_NS::Compute *compute = lmp->modify->compute[lmp->modify->find_compute("sdph_test_gather")];
  compute->compute_peratom();

  const int nvalues = static_cast<int>(properties.size());
  const int nlocal = lmp->atom->nlocal;
  std::vector<double> local;
  local.reserve(static_cast<size_t>(nlocal) * (nvalues + 1));
  for (int i = 0; i < nlocal; i++) {
    local.push_back(static_cast<double>(lmp->atom->tag[i]));
    for (int k = 0; k < nvalues; k++)
      local.push_back(nvalues == 1 ? compute->vector_atom[i] : compute->array_atom[i][k]);
  }
  lmp->input->one("uncompute sdph_test_gather");

  MPI_Comm world = lmp->world;
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  int count = static_cast<int>(local.size());
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) offsets[p] = offsets[p - 1] + counts[p - 1];
  std::vector<double> all(static_cast<size_t>(offsets[nprocs - 1] + counts[nprocs - 1]));
  MPI_Allgatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, world);

  std::map<long, std::vector<double>> result;
  for (size_t i = 0; i < all.size(); i += nvalues + 1)
    result[static_cast<long>(all[i])] = std::vector<double>(
        all.begin() + static_cast<long>(i) + 1, all.begin() + static_cast<long>(i) + 1 + nvalues);
  return result;
}

std::string source_path(const std::string &relative)
{
  return std::string(SDPH_SOURCE_DIR) + "/" + relative;
}

std::string scratch_dir(const std::string &test_name)
{
  namespace fs = std::filesystem;
  // Rank 0's process ID makes the folder private to this test program, so that two test
  // runs on one machine (two build trees, or ctest -j) never share or delete each other's.
  long owner = static_cast<long>(getpid());
  MPI_Bcast(&owner, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  fs::path dir =
      fs::temp_directory_path() / ("sdph_test_" + test_name + "_" + std::to_string(owner));
  if (world_rank() == 0) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir.string();
}

int world_rank()
{
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size()
{
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

std::string scene_data_file(const std::string &name, const std::string &build,
                            const std::string &file)
{
  const std::string path = scratch_dir(name) + "/" + file;
  if (world_rank() == 0) {
    auto builder = make_lammps(MPI_COMM_SELF);
    commands(builder.get(), build);
    commands(builder.get(), "write_data " + path);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

std::pair<Lammps, Lammps> serial_and_parallel(const std::string &serial_script,
                                              const std::string &parallel_script)
{
  auto serial = make_lammps(MPI_COMM_SELF);
  commands(serial.get(), serial_script);
  auto parallel = make_lammps(MPI_COMM_WORLD);
  commands(parallel.get(), parallel_script);
  return {std::move(serial), std::move(parallel)};
}

std::pair<Lammps, Lammps> unbroken_and_restarted(const std::string &scene, const std::string &setup,
                                                 int steps, int split,
                                                 const std::string &restart_file,
                                                 const std::string &after_read)
{
  auto whole = make_lammps();
  commands(whole.get(), scene + setup + "run " + std::to_string(steps));
  {
    auto first = make_lammps();
    commands(first.get(),
             scene + setup + "run " + std::to_string(split) + "\nwrite_restart " + restart_file);
  }
  auto second = make_lammps();
  commands(second.get(),
           "read_restart " + restart_file + "\n" + after_read + setup + "run " +
               std::to_string(steps - split));
  return {std::move(whole), std::move(second)};
}

void expect_same_atoms(LAMMPS_NS::LAMMPS *a, LAMMPS_NS::LAMMPS *b,
                       const std::vector<std::string> &properties, double rel, double floor)
{
  const auto va = gather_atoms(a, properties);
  const auto vb = gather_atoms(b, properties);
  ASSERT_FALSE(va.empty()) << "no atoms to compare";
  ASSERT_FALSE(properties.empty()) << "no properties to compare";
  ASSERT_EQ(va.size(), vb.size());
  for (const auto &[id, f] : va) {
    ASSERT_EQ(vb.count(id), 1u) << "atom " << id;
    for (size_t k = 0; k < f.size(); k++)
      EXPECT_NEAR(vb.at(id)[k], f[k], rel * std::max(std::fabs(f[k]), floor))
          << "atom " << id << " " << properties[k];
  }
}

AtomDifferences planar_atom_differences(const std::map<long, std::vector<double>> &one,
                                        const std::map<long, std::vector<double>> &two)
{
  AtomDifferences d;
  EXPECT_EQ(two.size(), one.size());
  for (const auto &[id, v] : one) d.max_speed = std::max(d.max_speed, std::hypot(v[2], v[3]));
  for (const auto &[id, v] : one) {
    if (two.count(id) != 1) {
      ADD_FAILURE() << "atom " << id << " missing";
      continue;
    }
    const std::vector<double> &w = two.at(id);
    for (int k : {2, 3}) d.velocity = std::max(d.velocity, std::fabs(w[k] - v[k]) / d.max_speed);
    for (int k : {0, 1}) d.position = std::max(d.position, std::fabs(w[k] - v[k]));
  }
  return d;
}

std::string resting_bed_scene(const std::string &x_boundary)
{
  return "units si\ndimension 2\natom_style sdph\nboundary " + x_boundary + R"( f p
atom_modify map array
lattice sq 0.0057 origin 0.5 0.7 0
region box block 0 16 0 24 -0.5 0.5
create_box 1 box
region bed block 0 16 0 16 -0.5 0.5
create_atoms 1 region bed
set_sdph all mass $(0.55*3060*0.0057^2) rho $(0.55*3060) dmean 285e-6 theta 0 temp 300
pair_style sdph/ktgf 0.00855 kernel wendland
pair_coeff * * 3060 0.9 30 0.63 840 1.0
fix int all sdph
fix g all gravity 9.81 vector 0 -1 0
fix 2d all enforce2d
timestep 5e-5
)";
}

std::string stirred_bed_scene(int columns, int rows)
{
  const std::string c = std::to_string(columns), r = std::to_string(rows);
  return R"(
units si
dimension 2
atom_style sdph
atom_modify map array
boundary f f p
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 )" +
      c + " 0 " + std::to_string(rows + 4) + " -0.5 0.5\ncreate_box 1 box\nregion bed block 0 " +
      c + " 0 " + r + R"( -0.5 0.5
create_atoms 1 region bed
set_sdph all mass $(0.55*3060*0.0057^2) rho $(0.55*3060) dmean 285e-6 theta 1e-3 temp 300
variable vx atom 0.3*sin(x/0.01+y/0.013)
variable vy atom 0.2*cos(x/0.007-y/0.011)
velocity all set v_vx v_vy 0 units box
)";
}

std::string case_a_column_scene()
{
  return R"(
units si
dimension 2
atom_style sdph
boundary p f p
atom_modify map array
lattice sq 0.0057 origin 0.5 0.5 0
region box block 0 10 -4 60 -0.5 0.5
create_box 2 box
region bed block 0 10 0 35 -0.5 0.5
region floor block 0 10 -4 0 -0.5 0.5
create_atoms 1 region bed
create_atoms 2 region floor
group grains type 1
group floor type 2
set_sdph all mass $(0.55*3060*0.0057*0.0057) rho $(0.55*3060) dmean 285e-6 dvar 0 theta 0 temp 293.15
set_sdph all ngrain/mass 3060
set_sdph floor rho $(0.59*3060)
pair_style sdph/ktgf $(1.5*0.0057) kernel wendland
pair_coeff * * )" +
      source_path("potentials/sdph_materials.sdph") + " case-A-285um\n";
}

}    // namespace sdph_test
