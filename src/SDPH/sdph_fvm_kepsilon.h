// Transport of the k-epsilon model (PHYSICS.md section 7b, T1-7..T1-9) on the gas solver's
// grid; LAMMPS-free.  The local physics (mu_t, G_k, the source split, Simonin's particle
// terms, inlet values, wall functions) is sdph_fvm_turbulence.h; this class transports k and
// eps and hands mu_eff = mu_g + mu_t, k and the wall-function viscosity to the momentum.
//
// Discretisation (doc/fix_fvm_gas.rst, "Turbulence"):
//  - k and eps at the cell centres (the pressure cells), conservative finite volumes for
//    alpha_g rho_g phi with the face mass fluxes of the gas step just solved (segregated: the
//    momentum of a step uses mu_t of the previous one);
//  - backward Euler in time; convection as in the momentum: implicit upwind plus a deferred
//    correction to the van Leer TVD face value, whose negative part (per cell) moves onto the
//    diagonal divided by the lagged phi (Patankar's rule) so that the right-hand side stays
//    non-negative; central diffusion with alpha_face (mu_g + mu_t/sigma) (mu_t the mean of
//    the two cells); the sources split as P - D phi (k_epsilon_cell_sources);
//  - the linear systems (M-matrices: positive diagonal, non-positive off-diagonals, diagonally
//    dominant by the time term) are solved by Jacobi iterations, each of which maps a
//    non-negative field to a non-negative one: k and eps stay positive without clipping; a
//    clip (a value that ends up not positive or not finite, set to a floor) is counted;
//  - sub-steps: the production is lagged, so a gas step is split where it would raise k by
//    more than max_growth (a jet switched on in turbulence of long k/eps: without the limit
//    k overshot by orders of magnitude and the gas step diverged), the cell masses going
//    linearly from the previous step's to the solver's;
//  - boundaries: inlets carry k, eps of inlet_turbulence (intensity I, length l, the face's
//    speed) into the domain by convection; outlets zero gradient; walls no flux of k, and
//    standard wall functions in the wall cells (the first cell centre at y = h/2): eps fixed
//    to C_mu^(3/4) k^(3/2)/(kappa y) of the cell's k (Launder & Spalding; u_tau^3/(kappa y)
//    in local equilibrium), the production of k replaced by tau_w u_tau/(kappa y), and the
//    wall shear of the momentum tau_w of the log law for the cell's tangential speed
//    (GasSolver::wall_viscosity).
#pragma once

#include "sdph_fvm_solver.h"
#include "sdph_fvm_turbulence.h"

#include <array>
#include <vector>

namespace sdph {
namespace fvm {

  // Turbulence at the inlets (PHYSICS.md 7b): intensity I and length scale l [m].
  struct TurbulenceInletSpec {
    double intensity = 0.05;
    double length = 0.01;
  };

  // The particles of each cell for Pi_k and Pi_eps (PHYSICS.md 7b): the drag coefficient
  // beta [kg/m3/s] and the solids mass concentration alpha_s rho_s [kg/m3], deposited with
  // the cell weights of the coupling (the ghosts summed into their owners by the caller).
  struct ParticleTurbulenceSources {
    std::vector<double> beta, solids_mass;
    void clear(const Block &b)
    {
      beta.assign(b.size, 0.0);
      solids_mass.assign(b.size, 0.0);
    }
  };

  struct TurbulenceReport {
    int iterations_k = 0, iterations_eps = 0;    // Jacobi iterations of the two solves
    bool converged = false;
    int k_clips = 0, eps_clips = 0;    // cells set to the floor in this step (global)
    int substeps = 0;                  // sub-steps of the step (growth limit)
  };

  class KEpsilonTransport {
   public:
    // k0, eps0: the initial uniform state (> 0).  Needs at least 2 cells along every axis
    // of the grid (the wall functions).
    KEpsilonTransport(GasSolver &solver, const KEpsilonConstants &constants,
                      const TurbulenceInletSpec &inlet, double k0, double eps0);

    // Advance k and eps over dt with the solver's velocities, face fluxes and gas fractions
    // of the step just solved (the cell masses going from alpha_prev rho_prev to the
    // solver's), the particles of `particles` (nullptr: none); then hand mu_eff, k and the
    // wall viscosity to the solver for its next step (update_solver).
    TurbulenceReport step(double dt, const ParticleTurbulenceSources *particles);
    // mu_t of the current k, eps, then GasSolver::set_turbulence and wall_viscosity.
    void update_solver();
    // Halo exchange of k and eps plus their boundary ghosts (zero gradient).
    void update_ghosts();
    // Owned sums: turbulent kinetic energy sum alpha rho k V [J], and max mu_t / mu_g.
    double local_kinetic_energy() const;
    double local_max_viscosity_ratio() const;

    GasSolver &s;
    KEpsilonConstants c;
    TurbulenceInletSpec inlet;
    std::vector<double> k, eps, mu_t;            // cells, with ghosts
    std::vector<double> alpha_prev, rho_prev;    // cell mass at which k, eps were advanced
    int max_iterations = 2000;
    double tolerance = 1e-10;    // Jacobi: max change relative to max |phi|
    double floor = 1e-30;        // clip value for a non-positive or non-finite result
    double max_growth = 0.5;     // G_k h / (alpha rho k) of a sub-step h
    int max_substeps = 1000;     // per step (the last takes the rest)

   private:
    struct System {
      std::vector<double> ap, rhs;
      std::array<std::vector<double>, 6> an;
    };
    System sys;
    std::vector<double> work, production, wall_eps, next_k, next_eps;
    std::vector<char> wall_cell;
    // G_k of the interior cells, and the wall-function production, eps and viscosity of the
    // wall cells
    void cell_production();
    void wall_functions();
    // rows of a sub-step dt from the fraction w0 to w1 of the gas step
    void assemble(bool is_k, double dt, double w0, double w1,
                  const ParticleTurbulenceSources *particles);
    void refresh_viscosity();    // mu_t of the current k, eps (owned cells and ghosts)
    double growth_rate() const;
    int solve(std::vector<double> &phi, bool &converged);
    int clip(std::vector<double> &phi);
    double inlet_value(bool is_k, int axis, int side, const int ijk[3]) const;
  };

  // Velocity gradient g[i][j] = d u_i / d x_j at the centre of cell c (MAC faces: the normal
  // derivatives from the two faces, the cross ones by central differences of the cell-centre
  // velocities), from the solver's current u with its ghosts.
  Tensor3 cell_velocity_gradient(const GasSolver &s, std::size_t c);

}    // namespace fvm
}    // namespace sdph
