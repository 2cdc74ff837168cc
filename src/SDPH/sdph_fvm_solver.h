// Gas phase of SDPH-FVM on one grid block (PHYSICS.md section 4): continuity (T1-1) and
// momentum (T1-3) of a laminar, isothermal, incompressible gas carrying the volume fraction
// alpha_g of the particles; LAMMPS-free.
//
// Discretisation (documented in doc/fix_fvm_gas.rst):
//  - MAC (staggered) grid, see sdph_fvm_grid.h; finite volumes in conservative form.
//  - time: first-order implicit (backward Euler) in the gas step dt;
//  - convection: implicit upwind plus a deferred correction to the van Leer TVD face value
//    (second order where the flow is smooth), diffusion: central (second order), wall shear
//    through a mirrored ghost (second order);
//  - pressure-velocity coupling: SIMPLEC (van Doormaal & Raithby 1984) outer iterations until
//    the momentum and continuity residuals are below `tolerance`; the momentum systems are
//    solved by Jacobi-preconditioned BiCGStab, the pressure correction by preconditioned CG;
//  - particle coupling enters as a per-face implicit coefficient k [kg/s] and an explicit
//    source s [N] (DragSources: the drag beta V (v_s - v_g) split as s - k v_g);
//  - density: constant (gas.rho), or a per-cell field rho set by the caller before each step
//    (variable_density, the low-Mach ideal gas of sdph_fvm_energy.h): continuity
//    d(alpha rho)/dt + div(alpha rho u) = S_g with the face density rho_face (mean of the two
//    cells, the inlet density on inlet faces) in every mass flux, momentum with the cell and
//    face densities, and the time derivative of alpha rho in the pressure correction;
//  - S_g: the gas mass the particles release (DragSources::mass, evaporation of
//    sdph_fvm_species.h; zero without), a source of the pressure correction.
#pragma once

#include "sdph_fvm_grid.h"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace sdph {
namespace fvm {

  // Face value by the van Leer TVD scheme (second order in smooth regions) from the far-upwind
  // (uu), upwind (up) and downwind (dn) values.
  double tvd_face(double uu, double up, double dn);

  struct GasProperties {
    double rho = 1.225;       // kg/m3 (paper Table 2)
    double mu = 1.7895e-5;    // Pa s
    double gravity[3] = {0.0, 0.0, 0.0};
  };

  struct SolverSettings {
    double tolerance = 1e-5;         // SIMPLEC residuals (momentum and continuity)
    int max_iterations = 200;        // SIMPLEC outer iterations per gas step
    double relax_u = 0.9;            // momentum under-relaxation (SIMPLEC needs none on pressure)
    double pressure_rtol = 1e-10;    // pressure-correction solve of the last outer iteration
    double pressure_rtol_inner = 1e-2;    // ... of the outer iterations before it
    int max_pressure_iterations = 5000;
    double momentum_rtol = 1e-4;    // momentum solves per outer iteration, relative residual
    int max_momentum_iterations = 200;
    bool second_order = true;     // TVD deferred correction (false: pure upwind)
    bool multigrid = true;        // aggregation multigrid V-cycle as the CG preconditioner
    bool direct_coarse = true;    // its coarsest level solved directly (else by sweeps)
    // the multigrid's ghosts computed where their owners' values are known, instead of
    // exchanged (the V-cycle's finest pre-smoothing and the level above the direct solve):
    // the same results bit for bit with fewer exchanges; false, the plain exchanges (for the
    // test that shows it, tests/mpi/test_fvm_solver_ranks.cpp)
    bool halo_shortcuts = true;
    // full gas stress of T1-5 (transpose and -(2/3) div v terms, deferred); false: only the
    // Laplacian part div(alpha mu grad v)
    bool full_stress = true;
  };

  struct StepReport {
    int iterations = 0;             // SIMPLEC outer iterations
    int pressure_iterations = 0;    // CG iterations summed over the outer iterations
    double residual_u = 0.0;        // momentum residual at the last outer iteration
    double residual_c = 0.0;        // continuity residual (before the last correction)
    bool converged = false;
    double mass_in = 0.0, mass_out = 0.0;                    // kg through the boundary in this step
    double mass_source = 0.0;    // kg released into the gas by the particles in this step
    double inventory_before = 0.0, inventory_after = 0.0;    // kg of gas in the grid
  };

  // What the particle coupling hands to a gas step (PHYSICS.md section 8): the particles'
  // drag on the faces of each axis as an implicit coefficient k [kg/s] and an explicit
  // source s [N], the drag force beta V (v_s - v_g) on the gas split as s - k v_g.  The
  // deposit reaches the ghost layers: the caller sums them into their owners (add_halo)
  // before the step.  `mass` is the gas mass the particles release (evaporation, PHYSICS.md
  // section 7) [kg/s per cell, owned cells], the source S_g of the continuity (T1-1); empty:
  // none.
  struct DragSources {
    std::array<std::vector<double>, 3> k, s;
    std::vector<double> mass;
    // zero, sized to the block's storage (no mass source)
    void clear(const Block &b)
    {
      for (int d = 0; d < 3; d++) {
        k[d].assign(b.size, 0.0);
        s[d].assign(b.size, 0.0);
      }
      mass.clear();
    }
  };

  // Banded Cholesky factorisation, in place, of a symmetric positive definite n x n matrix
  // stored by the rows of its lower band: a[r * (band + 1) + k] = A(r, r - k), k = 0..band
  // (entries before column 0 unused).  A pivot that is not positive (a singular block, e.g.
  // an all-Neumann region) takes the square root of the diagonal instead, so the factor is
  // still a symmetric positive definite preconditioner.  The diagonal slots of the factor
  // hold 1 / L(r, r) (the solve multiplies instead of dividing).
  void band_cholesky(std::vector<double> &a, int n, int band);
  // Solve L L^T x = b with the factor of band_cholesky; b in x on entry.
  void band_cholesky_solve(const std::vector<double> &l, int n, int band, std::vector<double> &x);

  class GasSolver {
   public:
    GasSolver(const Block &block, const std::array<FaceBc, 6> &bc, const GasProperties &gas,
              const SolverSettings &settings, Exchange &exchange);

    // The coupling interface (PHYSICS.md section 8).  In: the gas fraction of the owned
    // cells from the particles (set_gas_fraction: the ghosts of every field are refilled and
    // the face fractions are the mean of their two cells, face_gas_fraction), and the drag
    // of a step.  Out: the fields below (u, p, rho, alpha), read by the coupling.
    void set_gas_fraction(const std::vector<double> &alpha_cells);
    // The current gas fraction as the previous step's too (the first coupling of a run,
    // before any gas step: no change of fraction in the first step).
    void keep_gas_fraction_as_previous();
    // Advance one gas step with the drag of the particles (none: no particles).  On return
    // alpha_old = alpha.
    StepReport step(double dt, const DragSources &drag);
    StepReport step(double dt) { return step(dt, no_drag); }

    // Halo exchange plus boundary-condition ghosts of every field.
    void update_ghosts();
    // Turbulent gas (PHYSICS.md 7b): the effective viscosity mu_g + mu_t [Pa s] and k [m2/s2]
    // of the owned cells (storage-indexed, the ghosts are filled here); the momentum then
    // uses mu_eff in its stress and the -(2/3) alpha rho k term of T1-5.  Empty vectors:
    // laminar (mu = gas.mu, k = 0).
    void set_turbulence(const std::vector<double> &mu_eff_cells,
                        const std::vector<double> &k_cells);
    // Halo exchange plus zero-gradient boundary ghosts of a cell field.
    void fill_cell_ghosts(std::vector<double> &cells);
    // Viscous force div tau_g integrated over the control volume of face slot c of axis d
    // face slot (i,j,k) of axis d [N] from the current fields (T1-5, with full_stress), the
    // operator of the momentum assembly: the flux form on cell centres (normal stress) and
    // cell edges (shear) makes the sum over a periodic box vanish to round-off.  Valid on
    // interior and periodic faces (the assembly folds the boundary ghosts).
    double stress_force(int d, int i, int j, int k) const;
    // Variable density: after setting rho on the owned cells (and FaceBc / InletPatch
    // density on the inlets), fill its ghosts and the face densities rho_face.
    void update_density();
    // Switch to variable density with rho = cell(q) on the owned cells q and the density of the
    // entering gas inlet(f, p) on face f (p = -1) and on each of its inlet patches p, then
    // update_density() (the ideal gas of sdph_fvm_energy.h, the mixture of sdph_fvm_species.h).
    template <class Cell, class Inlet> void set_variable_density(Cell &&cell, Inlet &&inlet)
    {
      for_each_owned_cell(block, [&](std::size_t q) {
        rho[q] = cell(q);
      });
      for (int f = 0; f < 6; f++) {
        bc[f].density = inlet(f, -1);
        for (std::size_t p = 0; p < bc[f].patches.size(); p++)
          bc[f].patches[p].density = inlet(f, static_cast<int>(p));
      }
      variable_density = true;
      update_density();
    }
    // Whether the domain has an outlet (else it is closed or periodic: the gas mass is fixed).
    bool open() const { return has_outlet; }
    // Density of the gas entering through boundary face slot ijk (local indices) of the
    // given axis and side (variable density; gas.rho when the face or patch gives none).
    double inlet_density(int axis, int side, const int ijk[3]) const;
    // Gas mass flux [kg/s] along +d through face slot f of axis d.
    double mass_flux(int d, std::size_t f) const
    {
      return rho_face[d][f] * alpha_face[d][f] * u[d][f] * (block.cell_volume() / block.h[d]);
    }
    // Fill only the boundary faces and boundary ghosts of u (after changing inlet velocities).
    double gas_mass() const;          // global, kg (per metre of depth in 2-D)
    double local_gas_mass() const;    // this rank's owned cells' share
    // Net mass flow rate into the domain through the boundary, kg/s, from the current fields.
    void boundary_flow(double &in, double &out) const;
    void local_boundary_flow(double in_out[2]) const;    // this rank's boundary faces
    // Inlet velocity (into the domain) of boundary face slot ijk.
    double inlet_velocity(int axis, int side, const int ijk[3]) const;
    // Index of the first inlet patch of the face that holds the centre of boundary face slot
    // ijk (its tangential coordinates: the other axes in increasing order), or -1.
    int inlet_patch(int axis, int side, const int ijk[3]) const;
    // How many face centres of the whole grid on the face of `axis` and `side` take patch p
    // (the first patch holding a centre takes it; the same on every rank).
    int patch_face_count(int axis, int side, int p) const;
    // Whether face slot (i,j,k) of axis d holds an unknown of this block (interior face,
    // periodic face, or outlet boundary face); wall and inlet faces are fixed.
    bool face_solved(int d, int i, int j, int k) const { return solved[d][block.idx(i, j, k)]; }
    // Whether the face with global index gf along axis d carries a velocity that moves with
    // the gas (every face but wall and inlet boundary faces); used by the coupling kernels.
    bool face_active(int d, int gf) const;

    Block block;
    std::array<FaceBc, 6> bc;
    GasProperties gas;
    SolverSettings settings;
    Exchange &ex;

    std::vector<double> alpha, alpha_old, p;
    // turbulent gas: cell effective viscosity and k, with ghosts (empty: laminar)
    std::vector<double> mu_eff, turbulence_k;
    // wall functions: per axis e, the viscosity [Pa s] that gives the wall shear tau_w of the
    // log law on the wall normal to e of each wall cell (tau_w = mu_w U / (h_e / 2)); empty:
    // no-slip with mu_eff over the half cell
    std::array<std::vector<double>, 3> wall_viscosity;
    std::array<std::vector<double>, 3> alpha_face, alpha_face_old, u, u_old;
    // gas density: cells (with ghosts) and faces, of this step and of the previous one; all
    // gas.rho unless variable_density (on return from step(), rho_old = rho)
    bool variable_density = false;
    std::vector<double> rho, rho_old;
    std::array<std::vector<double>, 3> rho_face, rho_face_old;
    // face densities from the cell field `cell` (inlet faces: inlet_density)
    void face_density(const std::vector<double> &cell, std::array<std::vector<double>, 3> &face);

   private:
    DragSources no_drag;
    const DragSources *drag_ = &no_drag;    // that of the step being solved
    struct Stencil {
      std::vector<double> ap;
      std::array<std::vector<double>, 6> an;    // 2e: low neighbour along e, 2e+1: high
      std::vector<double> rhs;
    };
    std::array<std::vector<char>, 3> solved;
    std::vector<char> owned_cells;
    std::array<Stencil, 3> mom;
    std::array<std::vector<double>, 3> dcoef;
    Stencil pc;
    std::vector<double> pcorr;
    // this rank's gas mass with the given cell fractions and densities (density unused
    // unless variable_density)
    double local_gas_mass(const std::vector<double> &fraction,
                          const std::vector<double> &density) const;
    bool has_outlet = false;
    // work vectors of the Krylov solvers: pressure CG, momentum BiCGStab (one per axis;
    // x holds the velocity being solved for, swapped in and out of u)
    std::vector<double> kr, kp, kv, kz;
    struct MomentumWork {
      std::array<std::vector<double>, 3> x, y, r, r0, p, v, s, t, z, zs;
    } mw;

    enum class Kind { scalar, pressure, pcorr, face_alpha, velocity };
    void fill_bc(std::vector<double> &f, Kind kind, int comp);
    double assemble_momentum(int d, double dt, double &ref);
    // alpha_g mu_eff of cell c, and its mean over the four cells around the edge of face c of
    // axis d at the side s (0 low, 1 high) of axis e != d
    double alpha_mu(std::size_t c) const
    {
      return alpha[c] * (mu_eff.empty() ? gas.mu : mu_eff[c]);
    }
    double edge_alpha_mu(int d, std::size_t c, int e, int s) const;
    // diffusion coefficients alpha mu A / h of the two faces along e of the control volume of
    // face c of axis d (Dc[0] low, Dc[1] high)
    void viscous_coefficients(int d, std::size_t c, int e, double Dc[2]) const;
    // the part of stress_force beyond the Laplacian of the assembly (transpose, -(2/3) div v
    // and -(2/3) rho k terms), explicit in each outer iteration
    double extra_stress_force(int d, const int ijk[3]) const;
    // (A x)_c, the five- (seven-) point row of cell c
    static double row_product(const Block &b, const Stencil &s, const std::vector<double> &x,
                              std::size_t c)
    {
      double v = s.ap[c] * x[c];
      for (int e = 0; e < b.dim; e++) {
        const int se = b.stride[e];
        v -= s.an[2 * e][c] * x[c - se] + s.an[2 * e + 1][c] * x[c + se];
      }
      return v;
    }
    // y = A x on the cells of mask (x's ghost layer already filled)
    static void multiply(const Block &b, const Stencil &s, const std::vector<char> &mask,
                         const std::vector<double> &x, std::vector<double> &y);
    void momentum_start(double *rr);
    int solve_momentum(double rtol, int maxit, const double *rr);
    // operators_ready: the multigrid's coarse operators are built for s (coarse_operators and
    // factor_direct_coarse done); r0_squared: the summed squared norm of the masked right-hand
    // side when the caller has it (nullptr: computed here; not for a singular system)
    int pcg(const Stencil &s, const std::vector<char> &mask, std::vector<double> &x, double rtol,
            double atol, int maxit, bool singular, bool operators_ready = false,
            const double *r0_squared = nullptr);
    void update_flow_ghosts(bool with_dcoef);
    double local_dot(const std::vector<double> &a, const std::vector<double> &b,
                     const std::vector<char> &mask) const;    // this rank's part
    double dot(const std::vector<double> &a, const std::vector<double> &b,
               const std::vector<char> &mask);
    double pressure_correction(double dt, int &iterations, bool final_iteration_u);

    // Pressure-correction preconditioner: unsmoothed-aggregation multigrid on the block
    // structure (2 cells per aggregate along each axis that every rank can halve, 3 in the
    // last one of an odd count, halved Galerkin coarse operators, red-black Gauss-Seidel
    // smoothing), one symmetric V-cycle per CG iteration.
    struct Level {
      Block b;
      std::vector<char> mask;
      Stencil A;
      std::vector<double> z, r, t;
      std::vector<std::size_t> parent;    // finer level's storage index -> this level's
      bool coarsened[3] = {false, false, false};
      // an odd count of finer cells along d: pairs and one single cell at a wall (lone_at 1:
      // the high end, -1: the low end), or, in a block without a wall along d, pairs and a
      // triple at the high end (lone_at 0)
      int lone_at[3] = {0, 0, 0};
      // this level's cell along axis d of the finer level's cell i
      int aggregate(int d, int i) const
      {
        if (!coarsened[d]) return i;
        if (lone_at[d] < 0) return (i + 1) / 2;
        if (lone_at[d] > 0) return i / 2;
        return std::min(i / 2, b.n[d] - 1);
      }
    };
    std::vector<Level> mg;    // mg[0]: the pressure grid itself (coefficients copied from pc)
    // The coarsest level solved directly instead of by Gauss-Seidel sweeps: each rank sums
    // the whole level's rows from all ranks into one banded matrix (once per pressure solve),
    // factors it and, in every V-cycle, solves it for the summed residual: one reduction
    // instead of the sweeps' dozens of halo exchanges, and an exact coarse correction.  Used
    // when the gas has an outlet (a non-singular operator) and the slowest axis of the
    // storage order is not periodic (its wrap-around coupling would leave the band).
    struct DirectCoarse {
      bool active = false;
      int n[3] = {1, 1, 1};         // cells of the whole level
      int offset[3] = {0, 0, 0};    // global index of this rank's first cell of the level
      int band = 0;
      std::vector<double> factor, rhs;
      std::size_t global_index(int i, int j, int k) const
      {
        return static_cast<std::size_t>(offset[0] + i) +
            static_cast<std::size_t>(n[0]) *
            (static_cast<std::size_t>(offset[1] + j) +
             static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(offset[2] + k));
      }
    } direct;
    // The CG's convergence test |r| <= target summed with the direct coarse solve's
    // right-hand side (local: this rank's part of r.r); converged: the V-cycle stopped there.
    struct CoarseCheck {
      bool on = false, converged = false;
      double local = 0.0, target = 0.0;
    } coarse_check;
    void setup_direct_coarse();
    // sums the coarsest level's rows (assembled by coarse_operators) over the ranks, with the
    // caller's `count` further values appended to the same reduction, and factors them
    void factor_direct_coarse(double *extra = nullptr, int count = 0);
    void solve_direct_coarse(Level &L);
    void build_hierarchy();
    // Galerkin operators of the coarse levels from pc; `count` values of the caller summed in
    // the same reduction as the direct coarse rows (alone without the direct solve)
    void coarse_operators(double *extra = nullptr, int count = 0);
    // halo_current: L.z's inner ghost layer is current, the first half sweep needs no fill
    void smooth(Level &L, int sweeps, bool zero_start, bool backward, bool halo_current = false);
    void vcycle(std::size_t l);
    void correct_inner_halo_from_direct(Level &L);
    // The finest level's pre-smoothing and the CG's residual also on the two ghost rings that
    // other ranks own (no exchange in the pre-smoothing, GasSolver::presmooth_with_ghosts):
    // their cells (ring 0: next to the owned block, ring 1: beyond), their owners' colour,
    // whether pc's halo is filled for this solve, and whether the solve uses them.
    std::array<std::vector<std::size_t>, 2> ghost_ring;
    std::vector<char> ghost_colour;
    std::vector<std::pair<std::size_t, double>> ghost_values;
    bool halo_ready = false, ghost_smoothing = false;
    void setup_ghost_rings();
    void presmooth_with_ghosts(Level &L);
    static double relaxed(const Level &L, std::size_t c);
    static void half_sweep(Level &L, int colour);
    void multiply_on_rings(const Stencil &s, const std::vector<double> &x,
                           std::vector<double> &y) const;
    void apply_on(const Block &b, const Stencil &s, const std::vector<char> &mask,
                  std::vector<double> &x, std::vector<double> &y);
  };

}    // namespace fvm
}    // namespace sdph
