// k-epsilon transport on the gas grid (PHYSICS.md section 7b); see sdph_fvm_kepsilon.h for
// the discretisation and sdph_fvm_turbulence.h for the positivity argument.
#include "sdph_fvm_kepsilon.h"

#include <algorithm>
#include <cmath>

namespace sdph {
namespace fvm {

  namespace {
    // centre value of the velocity component i in cell q (mean of its two faces)
    double centre_velocity(const GasSolver &s, int i, std::size_t q)
    {
      return 0.5 * (s.u[i][q] + s.u[i][q + s.block.stride[i]]);
    }

    // the side (0 low, 1 high) of the wall along e that cell ijk touches, or -1
    int wall_side(const GasSolver &s, const int ijk[3], int e)
    {
      const Block &b = s.block;
      if (b.periodic[e]) return -1;
      const int gl = b.lo[e] + ijk[e];
      if (gl == 0 && s.bc[face_id(e, 0)].type == Bc::wall) return 0;
      if (gl == b.nglobal[e] - 1 && s.bc[face_id(e, 1)].type == Bc::wall) return 1;
      return -1;
    }

    // tangential speed of the centre of cell q along the wall normal to e
    double tangential_speed(const GasSolver &s, std::size_t q, int e)
    {
      double speed2 = 0.0;
      for (int t = 0; t < s.block.dim; t++)
        if (t != e) speed2 += centre_velocity(s, t, q) * centre_velocity(s, t, q);
      return std::sqrt(speed2);
    }

    // wall shear of the wall along e of cell q: the tangential speed of the cell centre at
    // y = h_e / 2 through the standard wall function
    WallShear cell_wall_shear(const GasSolver &s, std::size_t q, int e, const KEpsilonConstants &c)
    {
      return wall_shear_stress(tangential_speed(s, q, e), 0.5 * s.block.h[e], s.rho[q], s.gas.mu,
                               c);
    }
  }    // namespace

  Tensor3 cell_velocity_gradient(const GasSolver &s, std::size_t c)
  {
    const Block &b = s.block;
    Tensor3 g{};
    for (int i = 0; i < b.dim; i++)
      for (int j = 0; j < b.dim; j++) {
        const int sj = b.stride[j];
        if (i == j)
          g[i][j] = (s.u[i][c + sj] - s.u[i][c]) / b.h[j];
        else
          g[i][j] =
              (centre_velocity(s, i, c + sj) - centre_velocity(s, i, c - sj)) / (2.0 * b.h[j]);
      }
    return g;
  }

  KEpsilonTransport::KEpsilonTransport(GasSolver &solver, const KEpsilonConstants &constants,
                                       const TurbulenceInletSpec &inlet_spec, double k0,
                                       double eps0) :
      s(solver),
      c(constants), inlet(inlet_spec)
  {
    const std::size_t n = s.block.size;
    k.assign(n, k0);
    eps.assign(n, eps0);
    mu_t.assign(n, 0.0);
    alpha_prev = s.alpha;
    rho_prev = s.rho;
    sys.ap.assign(n, 1.0);
    sys.rhs.assign(n, 0.0);
    for (auto &a : sys.an) a.assign(n, 0.0);
    work.assign(n, 0.0);
    production.assign(n, 0.0);
    wall_eps.assign(n, 0.0);
    wall_cell.assign(n, 0);
  }

  void KEpsilonTransport::update_ghosts()
  {
    s.fill_cell_ghosts(k);
    s.fill_cell_ghosts(eps);
  }

  void KEpsilonTransport::update_solver()
  {
    const Block &b = s.block;
    std::vector<double> mu_eff(b.size, s.gas.mu);
    for (int d = 0; d < b.dim; d++) s.wall_viscosity[d].assign(b.size, s.gas.mu);
    for_each_owned_cell(b, [&](std::size_t q, const int *ijk) {
      mu_eff[q] = effective_viscosity(s.gas.mu, turbulent_viscosity(s.rho[q], k[q], eps[q], c));
      for (int e = 0; e < b.dim; e++) {
        if (wall_side(s, ijk, e) < 0) continue;
        // mu_w = tau_w y / U (mu_g on the laminar branch, where tau_w = mu_g U / y)
        const double speed = tangential_speed(s, q, e);
        const WallShear w = cell_wall_shear(s, q, e, c);
        s.wall_viscosity[e][q] = speed > 0 ? w.tau_w * 0.5 * b.h[e] / speed : s.gas.mu;
      }
    });
    // the momentum of a face reads the wall viscosity of both its cells (a halo or an outlet
    // ghost at the block's edge)
    for (int d = 0; d < b.dim; d++) s.fill_cell_ghosts(s.wall_viscosity[d]);
    refresh_viscosity();
    s.set_turbulence(mu_eff, k);
  }

  void KEpsilonTransport::cell_production()
  {
    const Block &b = s.block;
    for_each_owned_cell(b, [&](std::size_t q) {
      production[q] = turbulence_production(mu_t[q], cell_velocity_gradient(s, q));
    });
  }

  void KEpsilonTransport::wall_functions()
  {
    const Block &b = s.block;
    std::fill(wall_cell.begin(), wall_cell.end(), 0);
    for_each_owned_cell(b, [&](std::size_t q, const int *ijk) {
      double wall_production = 0.0, y_min = 0.0;
      for (int e = 0; e < b.dim; e++) {
        if (wall_side(s, ijk, e) < 0) continue;
        const double y = 0.5 * b.h[e];
        const WallShear w = cell_wall_shear(s, q, e, c);
        wall_production += wall_cell_production(w, y, c);
        y_min = wall_cell[q] ? std::min(y_min, y) : y;
        wall_cell[q] = 1;
      }
      if (!wall_cell[q]) return;
      production[q] = wall_production;
      // Launder & Spalding: eps = C_mu^(3/4) k^(3/2) / (kappa y) of the cell's own k (the
      // wall_cell_epsilon u_tau^3 / (kappa y) of the log layer in local equilibrium, k =
      // u_tau^2 / sqrt(C_mu)); its destruction rate eps/k vanishes with k, so that a wall
      // cell of little shear keeps its k instead of collapsing to underflow
      wall_eps[q] = wall_cell_epsilon(std::pow(c.c_mu, 0.25) * std::sqrt(k[q]), y_min, c);
    });
  }

  double KEpsilonTransport::inlet_value(bool is_k, int axis, int side, const int ijk[3]) const
  {
    const double speed = std::fabs(s.inlet_velocity(axis, side, ijk));
    const TurbulenceState st = inlet_turbulence(inlet.intensity, speed, inlet.length, c);
    return is_k ? st.k : st.eps;
  }

  // Row of cell q for phi = k (is_k) or eps: backward Euler, implicit upwind and central
  // diffusion on the matrix, the deferred TVD correction on the right-hand side or (its
  // negative part) on the diagonal, the sources split P - D phi (sdph_fvm_kepsilon.h).
  void KEpsilonTransport::assemble(bool is_k, double dt, double w0, double w1,
                                   const ParticleTurbulenceSources *particles)
  {
    const Block &b = s.block;
    const double V = b.cell_volume();
    const std::vector<double> &phi = is_k ? k : eps;
    const double sigma = is_k ? c.sigma_k : c.sigma_eps;
    for_each_owned_cell(b, [&](std::size_t q, const int *ijk) {
      for (auto &a : sys.an) a[q] = 0.0;
      if (!is_k && wall_cell[q]) {    // eps of the wall function
        sys.ap[q] = 1.0;
        sys.rhs[q] = wall_eps[q];
        return;
      }
      TurbulenceCell cell;
      cell.alpha_g = s.alpha[q];
      cell.rho_g = s.rho[q];
      cell.k = k[q];
      cell.eps = wall_cell[q] ? wall_eps[q] : eps[q];
      cell.production = production[q];
      if (particles) {
        // only the product alpha_s rho_s enters Simonin's terms (particle_damping_rate)
        cell.beta = particles->beta[q];
        cell.alpha_s = 1.0;
        cell.rho_s = particles->solids_mass[q];
      }
      const KEpsilonSources src = k_epsilon_cell_sources(cell, c);
      const LinearisedSource &ls = is_k ? src.k : src.eps;
      const double m_prev = alpha_prev[q] * rho_prev[q] * V, m_now = s.alpha[q] * s.rho[q] * V;
      const double m0 = m_prev + w0 * (m_now - m_prev), m1 = m_prev + w1 * (m_now - m_prev);
      double ap = m1 / dt + V * ls.implicit_coefficient;
      double rhs = m0 * phi[q] / dt + V * ls.explicit_source;
      double deferred = 0.0;
      for (int e = 0; e < b.dim; e++)
        for (int side = 0; side < 2; side++) {
          const int o = side == 1 ? b.stride[e] : -b.stride[e];
          const std::size_t f = side == 1 ? q + b.stride[e] : q;
          const double flux = s.mass_flux(e, f);
          const double out = side == 1 ? flux : -flux;    // kg/s out of the cell
          const int gl = b.lo[e] + ijk[e] + (side == 1 ? 1 : -1);
          if (!b.periodic[e] && (gl < 0 || gl >= b.nglobal[e])) {
            const Bc type = s.bc[face_id(e, side)].type;
            int face_ijk[3] = {ijk[0], ijk[1], ijk[2]};
            face_ijk[e] = side == 1 ? b.n[e] : 0;
            if (type == Bc::inlet && out < 0)
              rhs += -out * inlet_value(is_k, e, side, face_ijk);
            else if (type == Bc::outlet && out < 0)
              rhs += -out * phi[q];    // backflow at zero gradient, lagged
            else if (type != Bc::wall)
              ap += std::max(out, 0.0);
            continue;
          }
          const std::size_t nb = q + o;
          const double mu_face = s.gas.mu + 0.5 * (mu_t[q] + mu_t[nb]) / sigma;
          const double D = s.alpha_face[e][f] * mu_face * V / (b.h[e] * b.h[e]);
          sys.an[2 * e + side][q] = D + std::max(-out, 0.0);
          ap += D + std::max(out, 0.0);
          if (s.settings.second_order) {
            const double up = out > 0 ? phi[q] : phi[nb];
            const double high = out > 0 ? tvd_face(phi[q - o], phi[q], phi[nb])
                                        : tvd_face(phi[nb + o], phi[nb], phi[q]);
            deferred -= out * (high - up);
          }
        }
      // Patankar: a negative correction is a sink, onto the diagonal with the lagged phi
      if (deferred >= 0)
        rhs += deferred;
      else
        ap += -deferred / std::max(phi[q], floor);
      sys.ap[q] = ap;
      sys.rhs[q] = rhs;
    });
  }

  // Jacobi iterations from the field in phi: every iterate is (rhs + sum a_nb phi_nb) / a_p
  // with non-negative terms, so phi stays non-negative; the same arithmetic on any split of
  // the grid over ranks.
  int KEpsilonTransport::solve(std::vector<double> &phi, bool &converged)
  {
    const Block &b = s.block;
    converged = false;
    int it = 0;
    while (it < max_iterations) {
      it++;
      s.fill_cell_ghosts(phi);
      double change = 0.0, scale = 0.0;
      for_each_owned_cell(b, [&](std::size_t q) {
        double v = sys.rhs[q];
        for (int e = 0; e < b.dim; e++)
          v +=
              sys.an[2 * e][q] * phi[q - b.stride[e]] + sys.an[2 * e + 1][q] * phi[q + b.stride[e]];
        v /= sys.ap[q];
        work[q] = v;
        change = std::max(change, std::fabs(v - phi[q]));
        scale = std::max(scale, std::fabs(v));
      });
      for_each_owned_cell(b, [&](std::size_t q) {
        phi[q] = work[q];
      });
      change = s.ex.max(change);
      scale = s.ex.max(scale);
      if (!(change > tolerance * scale)) {
        converged = std::isfinite(change);
        break;
      }
    }
    return it;
  }

  int KEpsilonTransport::clip(std::vector<double> &phi)
  {
    const Block &b = s.block;
    double count = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      if (phi[q] > 0 && std::isfinite(phi[q])) return;
      phi[q] = floor;
      count += 1.0;
    });
    s.ex.sum(&count, 1);
    return static_cast<int>(count);
  }

  // The largest production rate G_k / (alpha rho k) of the owned cells [1/s] (global).
  double KEpsilonTransport::growth_rate() const
  {
    const Block &b = s.block;
    double rate = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      if (k[q] > 0) rate = std::max(rate, production[q] / (s.alpha[q] * s.rho[q] * k[q]));
    });
    return s.ex.max(rate);
  }

  void KEpsilonTransport::refresh_viscosity()
  {
    const Block &b = s.block;
    for_each_owned_cell(b, [&](std::size_t q) {
      mu_t[q] = turbulent_viscosity(s.rho[q], k[q], eps[q], c);
    });
    s.fill_cell_ghosts(mu_t);
  }

  // Sub-steps: the production is lagged, so a step in which it multiplies k many times over
  // (G_k dt / (alpha rho k) >> 1: a jet switched on in turbulence of a long time scale k/eps)
  // would overshoot by orders of magnitude before eps catches up; each sub-step is limited
  // to a growth of max_growth of k by production, the cell masses going linearly from the
  // previous step's to the solver's (the continuity of the step holds for each sub-step).
  TurbulenceReport KEpsilonTransport::step(double dt, const ParticleTurbulenceSources *particles)
  {
    TurbulenceReport rep;
    rep.converged = true;
    double t = 0.0;
    while (t < dt) {
      update_ghosts();
      refresh_viscosity();
      cell_production();
      wall_functions();
      const double rate = growth_rate();
      double h = dt - t;
      if (rate * h > max_growth && rep.substeps + 1 < max_substeps) h = max_growth / rate;
      const double w0 = t / dt, w1 = h == dt - t ? 1.0 : (t + h) / dt;
      // both rows from the lagged k and eps, then both solves
      assemble(true, h, w0, w1, particles);
      std::vector<double> &k_new = next_k;
      k_new = k;
      bool converged_k = false, converged_eps = false;
      rep.iterations_k += solve(k_new, converged_k);
      assemble(false, h, w0, w1, particles);
      std::vector<double> &eps_new = next_eps;
      eps_new = eps;
      rep.iterations_eps += solve(eps_new, converged_eps);
      rep.converged = rep.converged && converged_k && converged_eps;
      rep.k_clips += clip(k_new);
      rep.eps_clips += clip(eps_new);
      k.swap(k_new);
      eps.swap(eps_new);
      rep.substeps++;
      t = w1 == 1.0 ? dt : t + h;
    }
    alpha_prev = s.alpha;
    rho_prev = s.rho;
    update_ghosts();
    update_solver();
    return rep;
  }

  double KEpsilonTransport::local_kinetic_energy() const
  {
    const Block &b = s.block;
    double e = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      e += s.alpha[q] * s.rho[q] * k[q] * b.cell_volume();
    });
    return e;
  }

  double KEpsilonTransport::local_max_viscosity_ratio() const
  {
    const Block &b = s.block;
    double r = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      r = std::max(r, mu_t[q] / s.gas.mu);
    });
    return r;
  }

}    // namespace fvm
}    // namespace sdph
