// Helpers for tests that drive LAMMPS through its C++ API.
#pragma once

#include <mpi.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace sdph_test {

using Lammps = std::unique_ptr<LAMMPS_NS::LAMMPS>;

// A quiet LAMMPS instance on `comm` (no log, no screen output unless SDPH_TEST_VERBOSE is set).
Lammps make_lammps(MPI_Comm comm = MPI_COMM_WORLD, const std::vector<std::string> &extra_args = {});

// Run input-script lines (one command per line; blank lines and '#' comments allowed).
void commands(LAMMPS_NS::LAMMPS *lmp, const std::string &script);

// The message of the LAMMPS error that `action` raises, or "" when it raises none.
std::string error_message(const std::function<void()> &action);

// Per-atom values of the named LAMMPS per-atom properties (as for compute property/atom,
// e.g. "x", "vx", "mass", "rho", "theta"), gathered from all ranks on every rank and
// keyed by atom ID.
std::map<long, std::vector<double>> gather_atoms(LAMMPS_NS::LAMMPS *lmp,
                                                 const std::vector<std::string> &properties);

// Path of a file inside the SDPH source tree, and a fresh scratch directory for a test.
std::string source_path(const std::string &relative);
std::string scratch_dir(const std::string &test_name);

// A run of `steps` steps of `scene + setup`, unbroken, and the same split after `split`
// steps by write_restart into `restart_file` and continued by a new LAMMPS that reads it,
// re-specifies `setup` (the fixes and settings a restart file does not keep) plus
// `after_read`, and runs the rest.  Returns {unbroken, continued}.
std::pair<Lammps, Lammps> unbroken_and_restarted(const std::string &scene, const std::string &setup,
                                                 int steps, int split,
                                                 const std::string &restart_file,
                                                 const std::string &after_read = "");

// Expects the named per-atom properties (as for gather_atoms) of `a` and `b` to agree atom by
// atom within rel * max(|value of a|, floor); fails if the atom sets differ or are empty.
void expect_same_atoms(LAMMPS_NS::LAMMPS *a, LAMMPS_NS::LAMMPS *b,
                       const std::vector<std::string> &properties, double rel, double floor);

// The largest differences between two gathers of the same atoms whose first four properties
// are x, y, vx, vy (e.g. serial and parallel runs of a 2-D scene): velocity relative to the
// largest speed of `one`, and position (absolute); fails if the atom sets differ.
struct AtomDifferences {
  double max_speed = 0.0, velocity = 0.0, position = 0.0;
};
AtomDifferences planar_atom_differences(const std::map<long, std::vector<double>> &one,
                                        const std::map<long, std::vector<double>> &two);

// Builds a scene with the input lines `build` on one rank, writes it to `file` in a fresh
// scratch directory named `name` (rank 0 writes, all ranks wait) and returns the path: the
// one starting point of a comparison between rank counts.
std::string scene_data_file(const std::string &name, const std::string &build,
                            const std::string &file = "scene.data");

// Runs `serial_script` on one rank (every rank its own copy, on MPI_COMM_SELF) and
// `parallel_script` on all ranks of MPI_COMM_WORLD.  Returns {serial, parallel}.
std::pair<Lammps, Lammps> serial_and_parallel(const std::string &serial_script,
                                              const std::string &parallel_script);

// The paper's case-A fluidisation column (2-D): 10 x 35 SDPH particles (group grains, type
// 1) on four rows of fixed floor particles (group floor, type 2), spacing 5.7 mm, alpha_s 0.55,
// pair sdph/ktgf (h 1.5 spacings, Wendland) with the case-A material; no fixes.
std::string case_a_column_scene();

// The resting bed of the wall tests (2-D): 16 x 16 SDPH particles of the paper's grains
// (spacing 5.7 mm, alpha_s 0.55, the bottom row at 0.7 spacings), pair sdph/ktgf (h 1.5
// spacings, Wendland), fix sdph, gravity, dt 5e-5 s; the box 16 x 24 spacings, with x
// boundary `x_boundary` ("p" or "f"); no walls.
std::string resting_bed_scene(const std::string &x_boundary);

// A stirred bed (2-D, boundary f f p): `columns` x `rows` SDPH particles of the paper's
// grains (spacing 5.7 mm, alpha_s 0.55, Theta 1e-3) in a box 4 rows taller, moving with a
// smooth velocity field of 0.3 m/s; no pair, no fixes.
std::string stirred_bed_scene(int columns, int rows);

// Rank and size of MPI_COMM_WORLD.
int world_rank();
int world_size();

}    // namespace sdph_test
