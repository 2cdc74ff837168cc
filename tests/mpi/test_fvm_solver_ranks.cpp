// The gas solver's exchange shortcuts (SolverSettings::halo_shortcuts, sdph_fvm_solver.h) on
// 2 ranks: the multigrid's ghosts computed where their owners' values are known (the finest
// pre-smoothing and the CG residual on two ghost rings, the coarse correction above the
// direct solve) instead of exchanged give the same gas steps bit for bit as the plain
// exchanges, with fewer waits.  Cuts after an odd count of columns (the ranks' red-black
// colourings, by local index parity, shifted against each other there; with the colour of
// this rank taken for the ghosts both tests fail), one of them periodic, with the gas
// fraction changing between the steps so that every outer iteration solves the pressure
// correction.
#include "fvm_mpi_exchange.h"
#include "sdph_fvm_solver.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace sdph::fvm;

namespace {

struct Run {
  std::vector<double> p, u0, u1;    // owned cells, in storage order
  int waits = 0, pressure_iterations = 0;
};

// 4 gas steps on the grid of nx x 24 cells cut in half along x between the 2 ranks, or
// (serial) the whole grid on each rank alone
Run run_steps(int nx, bool periodic_x, bool shortcuts, bool serial = false)
{
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Block b;
  b.dim = 2;
  b.nglobal[0] = nx;
  b.nglobal[1] = 24;
  b.h[0] = b.h[1] = 0.01;
  b.periodic[0] = periodic_x;
  const int cut = serial ? nx : nx / 2;
  const int part = serial ? 0 : rank;
  b.lo[0] = part == 0 ? 0 : cut;
  b.n[0] = part == 0 ? cut : nx - cut;
  b.n[1] = 24;
  b.finalize();
  // the neighbours along x: the other rank, or this one (rank 0 of MPI_COMM_SELF) alone
  const int self = serial ? 0 : rank, other = serial ? 0 : 1 - rank;
  int procneigh[3][2], procgrid[3] = {serial ? 1 : 2, 1, 1};
  for (int d = 0; d < 3; d++) procneigh[d][0] = procneigh[d][1] = d == 0 ? other : self;
  Run out;
  MpiExchange ex(serial ? MPI_COMM_SELF : MPI_COMM_WORLD, procneigh, procgrid, [&out](bool before) {
    if (before) out.waits++;
  });
  std::array<FaceBc, 6> bc;
  bc[face_id(1, 0)].type = Bc::inlet;
  bc[face_id(1, 0)].velocity = 0.3;
  bc[face_id(1, 1)].type = Bc::outlet;
  GasProperties gas;
  gas.gravity[1] = -9.81;
  SolverSettings settings;
  settings.halo_shortcuts = shortcuts;
  GasSolver s(b, bc, gas, settings, ex);
  std::vector<double> alpha(s.block.size, 1.0);
  for (int step = 0; step < 4; step++) {
    for_each_owned_cell(s.block, [&](std::size_t q, const int *ijk) {
      const double x = (s.block.lo[0] + ijk[0] + 0.5) / nx, y = (ijk[1] + 0.5) / 24.0;
      alpha[q] = 0.7 + 0.2 * std::sin(6.283185307179586 * (x + 0.1 * step)) * std::cos(3.0 * y);
    });
    s.set_gas_fraction(alpha);
    if (step == 0) s.keep_gas_fraction_as_previous();
    const StepReport rep = s.step(2e-3);
    out.pressure_iterations += rep.pressure_iterations;
  }
  for_each_owned_cell(s.block, [&](std::size_t q) {
    out.p.push_back(s.p[q]);
    out.u0.push_back(s.u[0][q]);
    out.u1.push_back(s.u[1][q]);
  });
  return out;
}

void check_same_steps(int nx, bool periodic_x, const std::string &name)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2);
  const Run plain = run_steps(nx, periodic_x, false), fast = run_steps(nx, periodic_x, true);
  ASSERT_EQ(plain.p.size(), fast.p.size());
  ASSERT_GT(plain.p.size(), 0u);
  int differ = 0;
  for (std::size_t c = 0; c < plain.p.size(); c++)
    if (plain.p[c] != fast.p[c] || plain.u0[c] != fast.u0[c] || plain.u1[c] != fast.u1[c]) differ++;
  EXPECT_EQ(differ, 0) << name << ": cells whose p or u differ with the shortcuts";
  EXPECT_EQ(plain.pressure_iterations, fast.pressure_iterations) << name;
  // the multigrid preconditioner ran: CG iterations in every step
  EXPECT_GT(plain.pressure_iterations, 4) << name;
  // the waits (halo exchanges and reductions) of the 4 steps, measured: 2537 with the
  // shortcuts against 3001 without (23 columns), 2227 against 2663 (periodic): 0.85 of them
  EXPECT_LT(fast.waits, 0.9 * plain.waits)
      << name << ": waits " << fast.waits << " with the shortcuts, " << plain.waits << " without";
  EXPECT_GT(fast.waits, 0) << name;
}

}    // namespace

TEST(FvmSolverRanks, ShortcutsGiveTheSameStepsWithAnOddCountBeforeTheCut)
{
  check_same_steps(23, false, "23 columns, walls");
}

TEST(FvmSolverRanks, ShortcutsGiveTheSameStepsAcrossAPeriodicCut)
{
  check_same_steps(22, true, "22 columns, periodic");
}

// Ranks of an odd count of columns each: the multigrid leaves one column single at each
// rank's wall (sdph_fvm_solver.cpp, build_hierarchy), and the CG needs about the iterations of
// one rank.  Measured, 4 steps on 2 x 11 columns: 134 on 2 ranks, 130 on one; with a triple
// at the rank edge instead (before), 176 against 137.
TEST(FvmSolverRanks, AnOddCountPerRankNeedsTheIterationsOfOneRank)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2);
  const ::Run parallel = run_steps(22, false, true), serial = run_steps(22, false, true, true);
  ASSERT_EQ(serial.p.size(), 2 * parallel.p.size());
  EXPECT_GT(serial.pressure_iterations, 4);
  EXPECT_LE(parallel.pressure_iterations, 1.1 * serial.pressure_iterations)
      << "CG iterations of 4 gas steps on 2 ranks " << parallel.pressure_iterations
      << ", on 1 rank " << serial.pressure_iterations;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("[ odd count per rank ] CG iterations of 4 gas steps, 2 x 11 columns: %d on 2 "
                "ranks, %d on 1\n",
                parallel.pressure_iterations, serial.pressure_iterations);
}
