#include "sdph_fvm_solver.h"

#include "sdph_interphase.h"

#include <algorithm>
#include <cmath>

namespace sdph {
namespace fvm {

  // U + psi(r) (D - U) / 2 with psi(r) = (r + |r|) / (1 + |r|), r = (U - UU) / (D - U),
  // written with one division, (a |d| + |a| d) / (|a| + |d|), a = U - UU, d = D - U (zero
  // where a and d differ in sign).
  double tvd_face(double uu, double up, double dn)
  {
    const double a = up - uu, d = dn - up;
    const double den = std::fabs(a) + std::fabs(d);
    if (den < 1e-300) return up;
    return up + 0.5 * (a * std::fabs(d) + std::fabs(a) * d) / den;
  }

  void band_cholesky(std::vector<double> &a, int n, int band)
  {
    const int w = band + 1;
    for (int r = 0; r < n; r++) {
      double *ar = &a[static_cast<std::size_t>(r) * w];
      const int j0 = std::max(0, r - band);
      for (int j = j0; j < r; j++) {
        const double *aj = &a[static_cast<std::size_t>(j) * w];
        double v = ar[r - j];
        for (int m = std::max(j0, j - band); m < j; m++) v -= ar[r - m] * aj[j - m];
        ar[r - j] = v * aj[0];
      }
      const double diag = ar[0];
      double v = diag;
      for (int m = j0; m < r; m++) v -= ar[r - m] * ar[r - m];
      ar[0] =
          1.0 / (v > 1e-12 * std::fabs(diag) ? std::sqrt(v) : std::sqrt(diag > 0.0 ? diag : 1.0));
    }
  }

  void band_cholesky_solve(const std::vector<double> &l, int n, int band, std::vector<double> &x)
  {
    const int w = band + 1;
    for (int r = 0; r < n; r++) {
      const double *lr = &l[static_cast<std::size_t>(r) * w];
      double v = x[r];
      for (int j = std::max(0, r - band); j < r; j++) v -= lr[r - j] * x[j];
      x[r] = v * lr[0];
    }
    for (int r = n - 1; r >= 0; r--) {
      double v = x[r];
      for (int i = r + 1; i <= std::min(n - 1, r + band); i++)
        v -= l[static_cast<std::size_t>(i) * w + (i - r)] * x[i];
      x[r] = v * l[static_cast<std::size_t>(r) * w];
    }
  }

  GasSolver::GasSolver(const Block &block_in, const std::array<FaceBc, 6> &bc_in,
                       const GasProperties &gas_in, const SolverSettings &settings_in,
                       Exchange &exchange) :
      block(block_in),
      bc(bc_in), gas(gas_in), settings(settings_in), ex(exchange)
  {
    block.finalize();
    const std::size_t n = block.size;
    alpha.assign(n, 1.0);
    alpha_old.assign(n, 1.0);
    p.assign(n, 0.0);
    rho.assign(n, gas.rho);
    rho_old.assign(n, gas.rho);
    pcorr.assign(n, 0.0);
    owned_cells.assign(n, 0);
    for (int d = 0; d < 3; d++) {
      if (block.periodic[d]) {
        bc[face_id(d, 0)].type = Bc::periodic;
        bc[face_id(d, 1)].type = Bc::periodic;
      }
      alpha_face[d].assign(n, 1.0);
      alpha_face_old[d].assign(n, 1.0);
      rho_face[d].assign(n, gas.rho);
      rho_face_old[d].assign(n, gas.rho);
      u[d].assign(n, 0.0);
      u_old[d].assign(n, 0.0);
      dcoef[d].assign(n, 0.0);
      solved[d].assign(n, 0);
    }
    for (int d = 0; d < block.dim; d++)
      for (int s = 0; s < 2; s++)
        if (bc[face_id(d, s)].type == Bc::outlet) has_outlet = true;
    no_drag.clear(block);
    pc.ap.assign(n, 0.0);
    pc.rhs.assign(n, 0.0);
    for (auto &a : pc.an) a.assign(n, 0.0);
    for (int d = 0; d < 3; d++) {
      mom[d].ap.assign(n, 0.0);
      mom[d].rhs.assign(n, 0.0);
      for (auto &a : mom[d].an) a.assign(n, 0.0);
    }
    for (auto *v : {&kr, &kp, &kv, &kz}) v->assign(n, 0.0);
    for (auto *w : {&mw.x, &mw.y, &mw.r, &mw.r0, &mw.p, &mw.v, &mw.s, &mw.t, &mw.z, &mw.zs})
      for (int d = 0; d < block.dim; d++) (*w)[d].assign(n, 0.0);

    const Block &b = block;
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) owned_cells[b.idx(i, j, k)] = 1;
    for (int d = 0; d < b.dim; d++) {
      int hi[3] = {b.n[0], b.n[1], b.n[2]};
      hi[d] = b.face_end(d);
      for (int k = 0; k < hi[2]; k++)
        for (int j = 0; j < hi[1]; j++)
          for (int i = 0; i < hi[0]; i++) {
            const int ijk[3] = {i, j, k};
            solved[d][b.idx(i, j, k)] = face_active(d, b.lo[d] + ijk[d]) ? 1 : 0;
          }
    }
  }

  bool GasSolver::face_active(int d, int gf) const
  {
    if (block.periodic[d]) return true;
    if (gf > 0 && gf < block.nglobal[d]) return true;
    if (gf == 0) return bc[face_id(d, 0)].type == Bc::outlet;
    if (gf == block.nglobal[d]) return bc[face_id(d, 1)].type == Bc::outlet;
    return false;
  }

  int GasSolver::inlet_patch(int axis, int side, const int ijk[3]) const
  {
    const Block &b = block;
    const FaceBc &f = bc[face_id(axis, side)];
    // tangential coordinates of the face centre: the other axes in increasing order
    const int t0 = axis == 0 ? 1 : 0, t1 = axis == 2 ? 1 : 2;
    const double t[2] = {b.origin[t0] + (b.lo[t0] + ijk[t0] + 0.5) * b.h[t0],
                         b.origin[t1] + (b.lo[t1] + ijk[t1] + 0.5) * b.h[t1]};
    return first_patch_holding(f, t, b.dim - 1);
  }

  int GasSolver::patch_face_count(int axis, int side, int p) const
  {
    const Block &b = block;
    const FaceBc &f = bc[face_id(axis, side)];
    const int t0 = axis == 0 ? 1 : 0, t1 = axis == 2 ? 1 : 2;
    const int n1 = b.dim == 3 ? b.nglobal[t1] : 1;
    int count = 0;
    for (int j = 0; j < n1; j++)
      for (int i = 0; i < b.nglobal[t0]; i++) {
        const double t[2] = {b.origin[t0] + (i + 0.5) * b.h[t0],
                             b.origin[t1] + (j + 0.5) * b.h[t1]};
        count += first_patch_holding(f, t, b.dim - 1) == p ? 1 : 0;
      }
    return count;
  }

  double GasSolver::inlet_velocity(int axis, int side, const int ijk[3]) const
  {
    const FaceBc &f = bc[face_id(axis, side)];
    const int p = inlet_patch(axis, side, ijk);
    return p < 0 ? f.velocity : f.patches[p].velocity;
  }

  double GasSolver::inlet_density(int axis, int side, const int ijk[3]) const
  {
    const FaceBc &f = bc[face_id(axis, side)];
    const int p = inlet_patch(axis, side, ijk);
    const double rho_in = p < 0 ? f.density : f.patches[p].density;
    return rho_in > 0.0 ? rho_in : gas.rho;
  }

  // Face densities: the mean of the two cells (a wall or outlet face: the inner cell, through
  // the mirrored ghost), the density of the entering gas on inlet faces.
  void GasSolver::face_density(const std::vector<double> &cell,
                               std::array<std::vector<double>, 3> &face)
  {
    const Block &b = block;
    for (int d = 0; d < b.dim; d++) {
      const int sd = b.stride[d];
      for (std::size_t c = static_cast<std::size_t>(sd); c < b.size; c++)
        face[d][c] = 0.5 * (cell[c - sd] + cell[c]);
      if (b.periodic[d]) continue;
      for (int side = 0; side < 2; side++) {
        if ((side == 0 && !b.at_low(d)) || (side == 1 && !b.at_high(d))) continue;
        if (bc[face_id(d, side)].type != Bc::inlet) continue;
        int lo[3], hi[3];
        b.boundary_face_layer(d, side, lo, hi);
        for (int k = lo[2]; k < hi[2]; k++)
          for (int j = lo[1]; j < hi[1]; j++)
            for (int i = lo[0]; i < hi[0]; i++) {
              const int it[3] = {i, j, k};
              face[d][b.idx(i, j, k)] = inlet_density(d, side, it);
            }
      }
    }
  }

  void GasSolver::update_density()
  {
    ex.fill_halo(block, rho.data());
    fill_bc(rho, Kind::scalar, -1);
    face_density(rho, rho_face);
  }

  // Ghost values beyond the non-periodic global edges, over the full stored extent of the
  // other axes (corners follow from the order of the axes).
  void GasSolver::fill_bc(std::vector<double> &f, Kind kind, int comp)
  {
    const Block &b = block;
    for (int a = 0; a < b.dim; a++) {
      if (b.periodic[a]) continue;
      for (int side = 0; side < 2; side++) {
        if (side == 0 && !b.at_low(a)) continue;
        if (side == 1 && !b.at_high(a)) continue;
        const FaceBc &fb = bc[face_id(a, side)];
        const bool staggered = (kind == Kind::face_alpha || kind == Kind::velocity) && comp == a;
        int lo[3], hi[3];
        for (int e = 0; e < 3; e++) {
          lo[e] = -b.g[e];
          hi[e] = b.n[e] + b.g[e];
        }
        lo[a] = 0;
        hi[a] = 1;
        const int sa = b.stride[a];
        for (int k = lo[2]; k < hi[2]; k++)
          for (int j = lo[1]; j < hi[1]; j++)
            for (int i = lo[0]; i < hi[0]; i++) {
              int ijk[3] = {i, j, k};
              if (!staggered) {
                // mirror between cell slots: low ghost -1-m <- m, high ghost n+m <- n-1-m
                double sgn = 1.0, c = 0.0;
                if (kind == Kind::pressure || kind == Kind::pcorr) {
                  if (fb.type == Bc::outlet) {
                    sgn = -1.0;
                    c = (kind == Kind::pressure) ? 2.0 * fb.pressure : 0.0;
                  }
                } else if (kind == Kind::velocity) {
                  sgn = (fb.type == Bc::outlet) ? 1.0 : -1.0;
                }
                for (int m = 0; m < b.g[a]; m++) {
                  ijk[a] = side == 0 ? m : b.n[a] - 1 - m;
                  const std::size_t src = b.idx(ijk[0], ijk[1], ijk[2]);
                  const std::size_t dst = side == 0 ? src - (2 * m + 1) * sa
                                                    : src + (2 * m + 1) * sa;
                  f[dst] = sgn * f[src] + c;
                }
              } else {
                // boundary face slot (0 or n) and ghosts mirrored about it
                ijk[a] = side == 0 ? 0 : b.n[a];
                const std::size_t face = b.idx(ijk[0], ijk[1], ijk[2]);
                if (kind == Kind::face_alpha) {
                  if (fb.type != Bc::outlet) f[face] = 1.0;    // inlet velocity is superficial
                } else if (fb.type == Bc::wall) {
                  f[face] = 0.0;
                } else if (fb.type == Bc::inlet) {
                  const int it[3] = {i, j, k};
                  const double v = inlet_velocity(a, side, it);
                  f[face] = side == 0 ? v : -v;
                }
                for (int m = 1; m <= (side == 0 ? b.g[a] : b.g[a] - 1); m++) {
                  const std::size_t out = side == 0 ? face - m * sa : face + m * sa;
                  const std::size_t in = side == 0 ? face + m * sa : face - m * sa;
                  if (kind == Kind::face_alpha)
                    f[out] = f[in];
                  else if (fb.type == Bc::wall)
                    f[out] = -f[in];
                  else
                    f[out] = f[face];
                }
              }
            }
      }
    }
  }

  void GasSolver::update_ghosts()
  {
    double *fields[3 + 3 * 3];
    int count = 0;
    for (auto *f : {&alpha, &alpha_old, &p}) fields[count++] = f->data();
    for (int d = 0; d < block.dim; d++)
      for (auto *f : {&alpha_face[d], &alpha_face_old[d], &u[d]}) fields[count++] = f->data();
    ex.fill_halo(block, fields, count);    // one exchange for all (each fill_bc sees only its own)
    fill_bc(alpha, Kind::scalar, -1);
    fill_bc(alpha_old, Kind::scalar, -1);
    fill_bc(p, Kind::pressure, -1);
    for (int d = 0; d < block.dim; d++) {
      fill_bc(alpha_face[d], Kind::face_alpha, d);
      fill_bc(alpha_face_old[d], Kind::face_alpha, d);
      fill_bc(u[d], Kind::velocity, d);
    }
  }

  // Within a gas step only p and u change (the fractions and densities are the step's):
  // their ghosts, and with_dcoef the SIMPLEC coefficients' for the pressure correction, in
  // one exchange.
  void GasSolver::update_flow_ghosts(bool with_dcoef)
  {
    double *fields[1 + 2 * 3];
    int count = 0;
    fields[count++] = p.data();
    for (int d = 0; d < block.dim; d++) fields[count++] = u[d].data();
    if (with_dcoef)
      for (int d = 0; d < block.dim; d++) fields[count++] = dcoef[d].data();
    ex.fill_halo(block, fields, count);
    fill_bc(p, Kind::pressure, -1);
    for (int d = 0; d < block.dim; d++) fill_bc(u[d], Kind::velocity, d);
  }

  double GasSolver::local_gas_mass() const
  {
    return local_gas_mass(alpha, rho);
  }

  double GasSolver::local_gas_mass(const std::vector<double> &fraction,
                                   const std::vector<double> &density) const
  {
    double m = 0.0;
    const Block &b = block;
    if (variable_density) {
      for (std::size_t c = 0; c < b.size; c++)
        if (owned_cells[c]) m += fraction[c] * density[c];
      return m * b.cell_volume();
    }
    for (std::size_t c = 0; c < b.size; c++)
      if (owned_cells[c]) m += fraction[c];
    return m * gas.rho * b.cell_volume();
  }

  double GasSolver::gas_mass() const
  {
    return ex.sum(local_gas_mass());
  }

  void GasSolver::boundary_flow(double &in, double &out) const
  {
    double io[2];
    local_boundary_flow(io);
    ex.sum(io, 2);
    in = io[0];
    out = io[1];
  }

  void GasSolver::local_boundary_flow(double io[2]) const
  {
    const Block &b = block;
    io[0] = io[1] = 0.0;
    for (int a = 0; a < b.dim; a++) {
      if (b.periodic[a]) continue;
      const double area = b.cell_volume() / b.h[a];
      for (int side = 0; side < 2; side++) {
        if (side == 0 && !b.at_low(a)) continue;
        if (side == 1 && !b.at_high(a)) continue;
        int hi[3] = {b.n[0], b.n[1], b.n[2]};
        hi[a] = 1;
        for (int k = 0; k < hi[2]; k++)
          for (int j = 0; j < hi[1]; j++)
            for (int i = 0; i < hi[0]; i++) {
              int ijk[3] = {i, j, k};
              ijk[a] = side == 0 ? 0 : b.n[a];
              const std::size_t f = b.idx(ijk[0], ijk[1], ijk[2]);
              double inward = rho_face[a][f] * alpha_face[a][f] * u[a][f] * area;
              if (side == 1) inward = -inward;
              if (inward > 0)
                io[0] += inward;
              else
                io[1] -= inward;
            }
      }
    }
  }

  // Momentum of axis d (T1-3) on the staggered control volumes; returns the sum of |residual|
  // of the current velocity and adds the magnitude of the terms to ref.
  double GasSolver::assemble_momentum(int d, double dt, double &ref)
  {
    const Block &b = block;
    const double V = b.cell_volume();
    const int sd = b.stride[d];
    Stencil &m = mom[d];
    const std::vector<double> &ud = u[d];
    double res = 0.0;
    const double relax = settings.relax_u;
    int hi[3] = {b.n[0], b.n[1], b.n[2]};
    hi[d] = b.face_end(d);    // the face slots that can be solved
    for (int k = 0; k < hi[2]; k++)
      for (int j = 0; j < hi[1]; j++)
        for (int i = 0; i < hi[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          if (!solved[d][c]) continue;
          const int ijk[3] = {i, j, k};
          const std::size_t cw = c - sd;
          double sum_an = 0.0, net = 0.0, diag_fold = 0.0, b_fixed = 0.0, deferred = 0.0;
          for (int e = 0; e < b.dim; e++) {
            const int se = b.stride[e];
            const double A = V / b.h[e];
            double F[2], Dc[2];
            viscous_coefficients(d, c, e, Dc);
            if (e == d) {
              F[1] = rho[c] * alpha[c] * 0.5 * (ud[c] + ud[c + sd]) * A;
              F[0] = rho[cw] * alpha[cw] * 0.5 * (ud[cw] + ud[c]) * A;
            } else {
              const std::vector<double> &ue = u[e];
              const double ahi = 0.25 * (alpha[c] + alpha[cw] + alpha[c + se] + alpha[cw + se]);
              const double alo = 0.25 * (alpha[c] + alpha[cw] + alpha[c - se] + alpha[cw - se]);
              const std::vector<double> &re = rho_face[e];
              const double rhi = 0.5 * (re[c + se] + re[cw + se]), rlo = 0.5 * (re[c] + re[cw]);
              F[1] = rhi * ahi * 0.5 * (ue[c + se] + ue[cw + se]) * A;
              F[0] = rlo * alo * 0.5 * (ue[c] + ue[cw]) * A;
            }
            net += F[1] - F[0];
            if (settings.second_order) {
              const double up1 = F[1] > 0 ? ud[c] : ud[c + se];
              const double hi1 = F[1] > 0 ? tvd_face(ud[c - se], ud[c], ud[c + se])
                                          : tvd_face(ud[c + 2 * se], ud[c + se], ud[c]);
              const double up0 = F[0] > 0 ? ud[c - se] : ud[c];
              const double hi0 = F[0] > 0 ? tvd_face(ud[c - 2 * se], ud[c - se], ud[c])
                                          : tvd_face(ud[c + se], ud[c], ud[c - se]);
              deferred -= F[1] * (hi1 - up1) - F[0] * (hi0 - up0);
            }
            for (int s = 0; s < 2; s++) {
              double a = Dc[s] + (s == 1 ? std::max(-F[1], 0.0) : std::max(F[0], 0.0));
              sum_an += a;
              const std::size_t nb = s == 1 ? c + se : c - se;
              const int gl = b.lo[e] + ijk[e] + (s == 1 ? 1 : -1);    // global index of neighbour
              if (!b.periodic[e]) {
                if (e == d) {
                  if (gl == 0 || gl == b.nglobal[e]) {
                    if (!solved[d][nb]) {    // fixed boundary face (wall, inlet): known value
                      b_fixed += a * ud[nb];
                      a = 0.0;
                    }
                  } else if (gl < 0 ||
                             gl > b.nglobal[e]) {    // beyond an outlet face: zero gradient
                    diag_fold -= a;
                    a = 0.0;
                  }
                } else if (gl < 0 || gl >= b.nglobal[e]) {
                  // tangential ghost beyond a face: no-slip wall / inlet mirror (-u), outlet (+u)
                  const Bc t = bc[face_id(e, gl < 0 ? 0 : 1)].type;
                  const std::vector<double> &wall_mu = wall_viscosity[e];
                  if (t == Bc::wall && !wall_mu.empty()) {    // wall functions: log-law tau_w
                    const double a_wall =
                        0.5 * (alpha[c] * wall_mu[c] + alpha[cw] * wall_mu[cw]) * A / b.h[e];
                    sum_an += a_wall - a;
                    a = a_wall;
                  }
                  diag_fold += (t == Bc::outlet) ? -a : a;
                  a = 0.0;
                }
              }
              m.an[2 * e + s][c] = a;
            }
          }
          const double a0 = rho_face[d][c] * alpha_face[d][c] * V / dt;
          const double ap = sum_an + std::max(a0 + net, 0.0) + drag_->k[d][c] + diag_fold;
          const double bsrc = rho_face_old[d][c] * alpha_face_old[d][c] * V * u_old[d][c] / dt +
              alpha_face[d][c] * (p[cw] - p[c]) * V / b.h[d] +
              alpha_face[d][c] * rho_face[d][c] * gas.gravity[d] * V + drag_->s[d][c] + deferred +
              b_fixed + (settings.full_stress ? extra_stress_force(d, ijk) : 0.0);
          double nbsum = 0.0, nbabs = 0.0;
          for (int e = 0; e < b.dim; e++) {
            const int se = b.stride[e];
            nbsum += m.an[2 * e][c] * ud[c - se] + m.an[2 * e + 1][c] * ud[c + se];
            nbabs +=
                std::fabs(m.an[2 * e][c] * ud[c - se]) + std::fabs(m.an[2 * e + 1][c] * ud[c + se]);
          }
          res += std::fabs(bsrc + nbsum - ap * ud[c]);
          ref += std::fabs(ap * ud[c]) + std::fabs(bsrc) + nbabs;
          m.ap[c] = ap / relax;
          m.rhs[c] = bsrc + (1.0 - relax) / relax * ap * ud[c];
          double an_sum = 0.0;
          for (int e = 0; e < b.dim; e++) an_sum += m.an[2 * e][c] + m.an[2 * e + 1][c];
          const double denom = std::max(m.ap[c] - an_sum, 1e-12 * m.ap[c]);
          dcoef[d][c] = alpha_face[d][c] * (V / b.h[d]) / denom;    // SIMPLEC
        }
    return res;
  }

  double GasSolver::edge_alpha_mu(int d, std::size_t c, int e, int s) const
  {
    const std::size_t cw = c - block.stride[d];
    const int se = s == 1 ? block.stride[e] : -block.stride[e];
    if (mu_eff.empty())
      return 0.25 * (alpha[c] + alpha[cw] + alpha[c + se] + alpha[cw + se]) * gas.mu;
    return 0.25 * (alpha_mu(c) + alpha_mu(cw) + alpha_mu(c + se) + alpha_mu(cw + se));
  }

  void GasSolver::viscous_coefficients(int d, std::size_t c, int e, double Dc[2]) const
  {
    const double area_over_h = block.cell_volume() / (block.h[e] * block.h[e]);
    if (e == d) {
      Dc[1] = alpha_mu(c) * area_over_h;
      Dc[0] = alpha_mu(c - block.stride[d]) * area_over_h;
    } else {
      Dc[1] = edge_alpha_mu(d, c, e, 1) * area_over_h;
      Dc[0] = edge_alpha_mu(d, c, e, 0) * area_over_h;
    }
  }

  // T1-5 beyond div(alpha mu grad u_d): the normal stress alpha mu (du_d/dx_d - (2/3) div v)
  // - (2/3) alpha rho k at the two cells of the face, and the transposed shear alpha mu
  // du_e/dx_d on the edges along each e != d, all in flux form (PHYSICS.md 4, 7b).
  double GasSolver::extra_stress_force(int d, const int ijk[3]) const
  {
    const Block &b = block;
    const std::size_t c = b.idx(ijk[0], ijk[1], ijk[2]);
    const int sd = b.stride[d];
    const std::size_t cw = c - sd;
    const double V = b.cell_volume();
    auto normal_stress = [&](std::size_t q) {
      double div = 0.0;
      for (int e = 0; e < b.dim; e++) div += (u[e][q + b.stride[e]] - u[e][q]) / b.h[e];
      const double dud = (u[d][q + sd] - u[d][q]) / b.h[d];
      double t = alpha_mu(q) * (dud - (2.0 / 3.0) * div);
      if (!turbulence_k.empty()) t -= (2.0 / 3.0) * alpha[q] * rho[q] * turbulence_k[q];
      return t;
    };
    double force = 0.0;
    const int gl = b.lo[d] + ijk[d];
    // an outlet boundary face: zero normal gradient of the stress across it
    if (b.periodic[d] || (gl > 0 && gl < b.nglobal[d]))
      force += (normal_stress(c) - normal_stress(cw)) * V / b.h[d];
    for (int e = 0; e < b.dim; e++) {
      if (e == d) continue;
      const int se = b.stride[e];
      const std::vector<double> &ue = u[e];
      const double high = edge_alpha_mu(d, c, e, 1) * (ue[c + se] - ue[cw + se]) / b.h[d];
      const double low = edge_alpha_mu(d, c, e, 0) * (ue[c] - ue[cw]) / b.h[d];
      force += (high - low) * V / b.h[e];
    }
    return force;
  }

  double GasSolver::stress_force(int d, int i, int j, int k) const
  {
    const Block &b = block;
    const std::size_t c = b.idx(i, j, k);
    const std::vector<double> &ud = u[d];
    double force = 0.0;
    for (int e = 0; e < b.dim; e++) {
      const int se = b.stride[e];
      double Dc[2];
      viscous_coefficients(d, c, e, Dc);
      force += Dc[1] * (ud[c + se] - ud[c]) - Dc[0] * (ud[c] - ud[c - se]);
    }
    const int ijk[3] = {i, j, k};
    if (settings.full_stress) force += extra_stress_force(d, ijk);
    return force;
  }

  void GasSolver::set_turbulence(const std::vector<double> &mu_eff_cells,
                                 const std::vector<double> &k_cells)
  {
    mu_eff = mu_eff_cells;
    turbulence_k = k_cells;
    for (std::vector<double> *f : {&mu_eff, &turbulence_k})
      if (!f->empty()) fill_cell_ghosts(*f);
  }

  void GasSolver::fill_cell_ghosts(std::vector<double> &cells)
  {
    ex.fill_halo(block, cells.data());
    fill_bc(cells, Kind::scalar, -1);
  }

  void GasSolver::multiply(const Block &b, const Stencil &s, const std::vector<char> &mask,
                           const std::vector<double> &x, std::vector<double> &y)
  {
    for (std::size_t c = 0; c < b.size; c++)
      if (mask[c]) y[c] = row_product(b, s, x, c);
  }

  void GasSolver::apply_on(const Block &b, const Stencil &s, const std::vector<char> &mask,
                           std::vector<double> &x, std::vector<double> &y)
  {
    ex.fill_inner_halo(b, x.data());
    multiply(b, s, mask, x, y);
  }

  void GasSolver::build_hierarchy()
  {
    mg.clear();
    Level L0;
    L0.b = block;
    L0.mask = owned_cells;
    L0.z.assign(block.size, 0.0);
    L0.r.assign(block.size, 0.0);
    L0.t.assign(block.size, 0.0);
    mg.push_back(L0);
    for (int level = 0; level < 16; level++) {
      const Block fb = mg.back().b;
      Level C;
      C.b = fb;
      bool any = false;
      for (int d = 0; d < fb.dim; d++) {
        // every rank must be able to halve this axis and keep >= 3 cells (the ghost width)
        const bool can = ex.max(fb.n[d] >= 6 ? 0.0 : 1.0) == 0.0;
        C.coarsened[d] = can;
        if (can) {
          any = true;
          // pairs of cells; of an odd count, one cell is left single at a wall of the block,
          // or, where the block has no wall along d, three make the last aggregate.  On 2
          // ranks of 25 columns each (examples/bubble-orifice, res 1, the first 0.1 s after
          // the jump), CG iterations per gas step: 13.3 so, 13.0 on 1 rank; 16.9 with the
          // triple next to the other rank's block, 16.3 with it at the wall; a single cell
          // at every rank edge cost 30 % more CG iterations (measured before the triples)
          C.b.n[d] = fb.n[d] / 2;
          if (fb.n[d] % 2 == 1 && !fb.periodic[d] && (fb.at_low(d) || fb.at_high(d))) {
            C.lone_at[d] = fb.at_high(d) ? 1 : -1;
            C.b.n[d] += 1;
          }
        }
        // keep the edge flags (at_low / at_high) that the halo exchange relies on
        C.b.lo[d] = fb.at_low(d) ? 0 : 1;
        C.b.nglobal[d] = C.b.lo[d] + C.b.n[d] + (fb.at_high(d) ? 0 : 1);
      }
      if (!any) break;
      C.b.finalize();
      const std::size_t n = C.b.size;
      C.mask.assign(n, 0);
      C.parent.assign(fb.size, 0);
      for (int k = 0; k < fb.n[2]; k++)
        for (int j = 0; j < fb.n[1]; j++)
          for (int i = 0; i < fb.n[0]; i++) {
            const int ic = C.aggregate(0, i), jc = C.aggregate(1, j), kc = C.aggregate(2, k);
            C.parent[fb.idx(i, j, k)] = C.b.idx(ic, jc, kc);
            C.mask[C.b.idx(ic, jc, kc)] = 1;
          }
      C.A.ap.assign(n, 0.0);
      for (auto &a : C.A.an) a.assign(n, 0.0);
      C.z.assign(n, 0.0);
      C.r.assign(n, 0.0);
      C.t.assign(n, 0.0);
      mg.push_back(C);
    }
    setup_direct_coarse();
    setup_ghost_rings();
  }

  // The cells of the two ghost rings around the owned block that other ranks (or the
  // periodic image) own, and the colour their owner gives them (the red-black colouring is
  // by local index parity, so a neighbour's colouring may be shifted against this rank's):
  // one exchange per hierarchy.
  void GasSolver::setup_ghost_rings()
  {
    const Block &b = block;
    std::vector<double> parity(b.size, 0.0);
    for_each_owned_cell(b, [&](std::size_t q, const int *ijk) {
      parity[q] = (ijk[0] + ijk[1] + ijk[2]) & 1;
    });
    ex.fill_halo(b, parity.data());
    ghost_colour.assign(b.size, 0);
    for (auto &r : ghost_ring) r.clear();
    for (int k = -b.g[2]; k < b.n[2] + b.g[2]; k++)
      for (int j = -b.g[1]; j < b.n[1] + b.g[1]; j++)
        for (int i = -b.g[0]; i < b.n[0] + b.g[0]; i++) {
          const int ijk[3] = {i, j, k};
          int dist = 0;
          bool real = true;    // a cell of the grid (not beyond a non-periodic edge)
          for (int d = 0; d < b.dim; d++) {
            const int out = ijk[d] < 0 ? -ijk[d] : (ijk[d] >= b.n[d] ? ijk[d] - b.n[d] + 1 : 0);
            dist = std::max(dist, out);
            const int gl = b.lo[d] + ijk[d];
            if (!b.periodic[d] && (gl < 0 || gl >= b.nglobal[d])) real = false;
          }
          if (!real || dist < 1 || dist > 2) continue;
          const std::size_t c = b.idx(i, j, k);
          ghost_colour[c] = parity[c] != 0.0 ? 1 : 0;
          ghost_ring[dist - 1].push_back(c);
        }
  }

  // The finest level's forward smoothing (from zero) with both half sweeps also done on the
  // ghost rings, as their owners do them (each needs the residual and the operator there:
  // ghost_smoothing): the ghosts then hold what the exchanges before the black half sweep
  // and before the residual would bring, bit for bit, and neither is needed.  The ghosts of
  // a colour are computed from the state before its half sweep (as their owner computes
  // them, from the state it received), then the owned cells, then the ghosts are stored.
  void GasSolver::presmooth_with_ghosts(Level &L)
  {
    std::fill(L.z.begin(), L.z.end(), 0.0);
    for (int colour = 0; colour < 2; colour++) {
      ghost_values.clear();
      // red: both rings (the black half of ring 1 reads ring 2); black: ring 1
      for (int ring = 0; ring < (colour == 0 ? 2 : 1); ring++)
        for (std::size_t c : ghost_ring[ring])
          if (ghost_colour[c] == colour) ghost_values.emplace_back(c, relaxed(L, c));
      half_sweep(L, colour);
      for (const auto &[c, v] : ghost_values) L.z[c] = v;
    }
  }

  // y = A x on the ghost rings (x current on three ghost layers, A on the rings)
  void GasSolver::multiply_on_rings(const Stencil &s, const std::vector<double> &x,
                                    std::vector<double> &y) const
  {
    for (const auto &ring : ghost_ring)
      for (std::size_t c : ring) y[c] = row_product(block, s, x, c);
  }

  void GasSolver::setup_direct_coarse()
  {
    direct = DirectCoarse();
    const Block &b0 = block;
    if (!settings.direct_coarse || !has_outlet || b0.periodic[b0.dim - 1]) return;
    // Each level's global extent and this rank's offset in it, from the level-0 offsets:
    // ranks that share an offset along an axis share their extent along it at every level
    // (a brick decomposition), so summing (extent, 1) at each rank's level-0 offset and
    // dividing gives every rank's extent.
    const std::size_t nlevels = mg.size();
    std::size_t slots = 0;
    for (int d = 0; d < 3; d++) slots += b0.nglobal[d];
    std::vector<double> acc(2 * nlevels * slots, 0.0);
    auto slot = [&](std::size_t l, int d, int s) {
      std::size_t base = l * slots;
      for (int e = 0; e < d; e++) base += b0.nglobal[e];
      return base + s;
    };
    for (std::size_t l = 0; l < nlevels; l++)
      for (int d = 0; d < 3; d++) {
        acc[slot(l, d, b0.lo[d])] += mg[l].b.n[d];
        acc[nlevels * slots + slot(l, d, b0.lo[d])] += 1.0;
      }
    ex.sum(acc.data(), static_cast<int>(acc.size()));
    // the finest level whose banded factorisation costs at most ~16 flops per fine cell
    double fine_cells = 1.0;
    for (int d = 0; d < 3; d++) fine_cells *= b0.nglobal[d];
    const double budget = std::max(16.0 * fine_cells, 4096.0);
    for (std::size_t l = 0; l < nlevels; l++) {
      DirectCoarse dc;
      for (int d = 0; d < 3; d++) {
        dc.n[d] = 0;
        for (int s = 0; s < b0.nglobal[d]; s++) {
          const double count = acc[nlevels * slots + slot(l, d, s)];
          if (count <= 0.0) continue;
          const int extent = static_cast<int>(std::lround(acc[slot(l, d, s)] / count));
          if (s < b0.lo[d]) dc.offset[d] += extent;
          dc.n[d] += extent;
        }
      }
      dc.band = b0.dim == 2 ? dc.n[0] : dc.n[0] * dc.n[1];
      const double total = static_cast<double>(dc.n[0]) * dc.n[1] * dc.n[2];
      if (total * dc.band * dc.band > budget) continue;
      dc.active = true;
      dc.rhs.assign(static_cast<std::size_t>(total), 0.0);
      direct = dc;
      mg.erase(mg.begin() + static_cast<std::ptrdiff_t>(l) + 1, mg.end());
      return;
    }
  }

  // Every rank adds its rows of the coarsest operator into the lower band of the whole
  // level's matrix; one global sum (each entry has one contributor, so the sum is exact and
  // the same on all ranks), which also carries the caller's `count` values `extra`; then the
  // factorisation.
  void GasSolver::factor_direct_coarse(double *extra, int count)
  {
    const Level &C = mg.back();
    const Block &cb = C.b;
    const int w = direct.band + 1;
    const int total = direct.n[0] * direct.n[1] * direct.n[2];
    direct.factor.assign(static_cast<std::size_t>(total) * w, 0.0);
    for (int k = 0; k < cb.n[2]; k++)
      for (int j = 0; j < cb.n[1]; j++)
        for (int i = 0; i < cb.n[0]; i++) {
          const std::size_t c = cb.idx(i, j, k), row = direct.global_index(i, j, k);
          double *a = &direct.factor[row * w];
          a[0] += C.A.ap[c];
          for (int e = 0; e < cb.dim; e++)
            for (int s = 0; s < 2; s++) {
              const double coupling = C.A.an[2 * e + s][c];
              if (coupling == 0.0) continue;
              int g[3] = {direct.offset[0] + i, direct.offset[1] + j, direct.offset[2] + k};
              g[e] += s == 1 ? 1 : -1;
              if (block.periodic[e])
                g[e] = (g[e] + direct.n[e]) % direct.n[e];
              else if (g[e] < 0 || g[e] >= direct.n[e])
                continue;
              const std::size_t col = static_cast<std::size_t>(g[0]) +
                  static_cast<std::size_t>(direct.n[0]) *
                      (g[1] + static_cast<std::size_t>(direct.n[1]) * g[2]);
              if (col < row)
                a[row - col] -= coupling;
              else if (col == row)
                a[0] -= coupling;
            }
        }
    const std::size_t rows = direct.factor.size();
    direct.factor.insert(direct.factor.end(), extra, extra + count);
    ex.sum(direct.factor.data(), static_cast<int>(direct.factor.size()));
    std::copy(direct.factor.begin() + static_cast<std::ptrdiff_t>(rows), direct.factor.end(),
              extra);
    direct.factor.resize(rows);
    band_cholesky(direct.factor, total, direct.band);
  }

  void GasSolver::solve_direct_coarse(Level &L)
  {
    const Block &cb = L.b;
    std::fill(direct.rhs.begin(), direct.rhs.end(), 0.0);
    for (int k = 0; k < cb.n[2]; k++)
      for (int j = 0; j < cb.n[1]; j++)
        for (int i = 0; i < cb.n[0]; i++)
          direct.rhs[direct.global_index(i, j, k)] = L.r[cb.idx(i, j, k)];
    const int total = static_cast<int>(direct.rhs.size());
    if (coarse_check.on) {    // the CG's convergence test in the same reduction
      direct.rhs.push_back(coarse_check.local);
      ex.sum(direct.rhs.data(), total + 1);
      const double rr = direct.rhs.back();
      direct.rhs.pop_back();
      if (std::sqrt(rr) <= coarse_check.target) {
        coarse_check.converged = true;
        return;
      }
    } else {
      ex.sum(direct.rhs.data(), total);
    }
    band_cholesky_solve(direct.factor, total, direct.band, direct.rhs);
    for (int k = 0; k < cb.n[2]; k++)
      for (int j = 0; j < cb.n[1]; j++)
        for (int i = 0; i < cb.n[0]; i++)
          L.z[cb.idx(i, j, k)] = direct.rhs[direct.global_index(i, j, k)];
  }

  // Galerkin coarse operators P^T A P with piecewise-constant P on box aggregates: the coarse
  // diagonal is the sum of the fine diagonals minus the couplings inside the aggregate, the
  // coarse neighbour coefficient the sum of the fine couplings across the aggregate face.
  void GasSolver::coarse_operators(double *extra, int count)
  {
    mg[0].A = pc;
    for (std::size_t l = 1; l < mg.size(); l++) {
      Level &F = mg[l - 1], &C = mg[l];
      std::fill(C.A.ap.begin(), C.A.ap.end(), 0.0);
      for (auto &a : C.A.an) std::fill(a.begin(), a.end(), 0.0);
      const Block &fb = F.b;
      for (int k = 0; k < fb.n[2]; k++)
        for (int j = 0; j < fb.n[1]; j++)
          for (int i = 0; i < fb.n[0]; i++) {
            const std::size_t c = fb.idx(i, j, k), P = C.parent[c];
            const int ijk[3] = {i, j, k};
            C.A.ap[P] += F.A.ap[c];
            for (int e = 0; e < fb.dim; e++)
              for (int s = 0; s < 2; s++) {
                const double a = F.A.an[2 * e + s][c];
                if (a == 0.0) continue;
                const int nb = ijk[e] + (s == 1 ? 1 : -1);
                const bool inside = C.coarsened[e] && nb >= 0 && nb < fb.n[e] &&
                    C.aggregate(e, nb) == C.aggregate(e, ijk[e]);
                if (inside)
                  C.A.ap[P] -= a;
                else
                  C.A.an[2 * e + s][P] += a;
              }
          }
      for (std::size_t c = 0; c < C.b.size; c++)
        if (C.mask[c] && C.A.ap[c] <= 0.0) C.A.ap[c] = 1.0;    // isolated (all-Neumann) block
      // A face between two aggregates sums the couplings of 2 (2-D) or 4 (3-D) fine faces,
      // twice what the operator rediscretised on the coarse cells would have: halving the
      // Galerkin operator restores the size of the coarse correction (Braess 1995), and it
      // cut the CG iterations of the bubble scene threefold.  A constant factor keeps the
      // V-cycle symmetric.
      for (std::size_t c = 0; c < C.b.size; c++) {
        C.A.ap[c] *= 0.5;
        for (auto &a : C.A.an) a[c] *= 0.5;
      }
    }
    if (direct.active)
      factor_direct_coarse(extra, count);
    else if (count > 0)
      ex.sum(extra, count);
  }

  // Red-black Gauss-Seidel half sweeps (colour by local index parity; each half sweep sees
  // the other colour's newest values, also across ranks through the halo).  A forward sweep
  // (red, black) before the coarse correction and a backward one (black, red) after it keep
  // the V-cycle symmetric, as CG needs.
  void GasSolver::smooth(Level &L, int sweeps, bool zero_start, bool backward, bool halo_current)
  {
    const Block &b = L.b;
    if (zero_start) std::fill(L.z.begin(), L.z.end(), 0.0);
    for (int it = 0; it < sweeps; it++)
      for (int half = 0; half < 2; half++) {
        const int colour = backward ? 1 - half : half;
        if (!((zero_start || halo_current) && it == 0 && half == 0))
          ex.fill_inner_halo(b, L.z.data());
        half_sweep(L, colour);
      }
  }

  // the Gauss-Seidel value of cell c from its neighbours' current values
  double GasSolver::relaxed(const Level &L, std::size_t c)
  {
    const Block &b = L.b;
    double v = L.r[c];
    for (int e = 0; e < b.dim; e++) {
      const int se = b.stride[e];
      v += L.A.an[2 * e][c] * L.z[c - se] + L.A.an[2 * e + 1][c] * L.z[c + se];
    }
    return v / L.A.ap[c];
  }

  // the owned cells of one colour (local index parity), in place
  void GasSolver::half_sweep(Level &L, int colour)
  {
    const Block &b = L.b;
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++) {
        const int i0 = (j + k + colour) & 1;
        const std::size_t row = b.idx(0, j, k);
        for (int i = i0; i < b.n[0]; i += 2) {
          const std::size_t c = row + i;
          if (L.mask[c]) L.z[c] = relaxed(L, c);
        }
      }
  }

  // symmetric V-cycle: z_l ~ A_l^-1 r_l (zero start)
  void GasSolver::vcycle(std::size_t l)
  {
    Level &L = mg[l];
    if (l + 1 == mg.size() && direct.active) {
      solve_direct_coarse(L);
      return;
    }
    if (l + 1 == mg.size()) {
      // coarsest level: symmetric Gauss-Seidel sweeps
      for (int sweep = 0; sweep < 8; sweep++) {
        smooth(L, 1, sweep == 0, false);
        smooth(L, 1, false, true);
      }
      return;
    }
    if (l == 0 && ghost_smoothing) {
      presmooth_with_ghosts(L);
      multiply(L.b, L.A, L.mask, L.z, L.t);    // the inner ghosts are current
    } else {
      smooth(L, 1, true, false);
      apply_on(L.b, L.A, L.mask, L.z, L.t);
    }
    Level &C = mg[l + 1];
    std::fill(C.r.begin(), C.r.end(), 0.0);
    for (std::size_t c = 0; c < L.b.size; c++)
      if (L.mask[c]) C.r[C.parent[c]] += L.r[c] - L.t[c];
    vcycle(l + 1);
    if (coarse_check.converged) return;    // the CG stops: the rest of the cycle is not needed
    for (std::size_t c = 0; c < L.b.size; c++)
      if (L.mask[c]) L.z[c] += C.z[C.parent[c]];
    // above the direct solve the ghosts can be corrected here too: no exchange before the
    // backward smoothing
    const bool above_direct = settings.halo_shortcuts && direct.active && l + 2 == mg.size();
    if (above_direct) correct_inner_halo_from_direct(L);
    smooth(L, 1, false, true, above_direct);
  }

  // The coarse correction of the level just above the direct coarse solve, on the inner
  // ghost layer (the one fill_inner_halo refreshes: towards a neighbour rank or a periodic
  // image) from the whole level's coarse solution that every rank holds (direct.rhs): the
  // neighbour adds the same value to the same (exchanged) cell, so the ghost ends up as the
  // exchange would make it, bit for bit, and the backward smoothing needs no exchange
  // first.  Needs the ghosts current before (apply_on filled them after the pre-smoothing).
  void GasSolver::correct_inner_halo_from_direct(Level &L)
  {
    const Level &C = mg.back();
    const Block &b = L.b;
    for (int d = 0; d < b.dim; d++)
      for (int side = 0; side < 2; side++) {
        if (!b.periodic[d] && (side == 0 ? b.at_low(d) : b.at_high(d))) continue;
        int lo[3] = {0, 0, 0}, hi[3] = {b.n[0], b.n[1], b.n[2]};
        lo[d] = side == 0 ? -1 : b.n[d];
        hi[d] = lo[d] + 1;
        // the neighbour's last (low side) or first (high side) coarse cell along d
        int gd = side == 0 ? direct.offset[d] - 1 : direct.offset[d] + C.b.n[d];
        if (b.periodic[d]) gd = (gd + direct.n[d]) % direct.n[d];
        for (int k = lo[2]; k < hi[2]; k++)
          for (int j = lo[1]; j < hi[1]; j++)
            for (int i = lo[0]; i < hi[0]; i++) {
              const int ijk[3] = {i, j, k};
              std::size_t g[3];
              for (int e = 0; e < 3; e++)
                g[e] = static_cast<std::size_t>(e == d ? gd
                                                       : direct.offset[e] + C.aggregate(e, ijk[e]));
              const std::size_t row =
                  g[0] + static_cast<std::size_t>(direct.n[0]) * (g[1] + direct.n[1] * g[2]);
              L.z[b.idx(i, j, k)] += direct.rhs[row];
            }
      }
  }

  double GasSolver::local_dot(const std::vector<double> &a, const std::vector<double> &b,
                              const std::vector<char> &mask) const
  {
    double s = 0.0;
    for (std::size_t c = 0; c < block.size; c++)
      if (mask[c]) s += a[c] * b[c];
    return s;
  }

  double GasSolver::dot(const std::vector<double> &a, const std::vector<double> &b,
                        const std::vector<char> &mask)
  {
    return ex.sum(local_dot(a, b, mask));
  }

  // Jacobi-preconditioned BiCGStab (van der Vorst 1992) for the momentum systems of all
  // axes at once: the systems are independent, but iterating them in lockstep lets one halo
  // message and one reduction serve all of them, and the reductions of each iteration are
  // grouped into three (r0.v; s.s, t.s, t.t; r.r, r0.r), since the gas step is bound by
  // their latency.  Each system stops on its own criterion; the iterates are those of
  // separate solves.  The initial residuals r = rhs - A u and this rank's parts of their
  // squared norms (rr[d]) come first, from momentum_start, whose caller sums them with its
  // own reduction: u's ghosts are current (the last update_ghosts or update_flow_ghosts), so
  // neither needs an exchange or a reduction of its own.  Returns the largest iteration count.
  void GasSolver::momentum_start(double *rr)
  {
    const Block &b = block;
    for (int d = 0; d < b.dim; d++) {
      multiply(b, mom[d], solved[d], u[d], mw.y[d]);
      const std::vector<char> &mask = solved[d];
      for (std::size_t c = 0; c < b.size; c++) {
        mw.r[d][c] = mask[c] ? mom[d].rhs[c] - mw.y[d][c] : 0.0;
        mw.r0[d][c] = mw.r[d][c];
        mw.p[d][c] = mw.v[d][c] = 0.0;
      }
      rr[d] = local_dot(mw.r[d], mw.r[d], solved[d]);
    }
  }

  int GasSolver::solve_momentum(double rtol, int maxit, const double *rr)
  {
    const Block &b = block;
    const std::size_t n = b.size;
    const int dim = b.dim;
    double *halo[3];
    auto exchange_all = [&](std::array<std::vector<double>, 3> MomentumWork::*field,
                            const bool *which) {
      int count = 0;
      for (int d = 0; d < dim; d++)
        if (which[d]) halo[count++] = (mw.*field)[d].data();
      ex.fill_halo(b, halo, count, 1);    // the five-point operator reads one layer
    };
    bool active[3] = {false, false, false};
    double r0n[3] = {0, 0, 0}, rho_old[3] = {1, 1, 1}, rho_new[3] = {0, 0, 0};
    double alpha[3] = {1, 1, 1}, omega[3] = {1, 1, 1}, red[9];
    for (int d = 0; d < dim; d++) mw.x[d].swap(u[d]);    // solve in place
    for (int d = 0; d < dim; d++) {
      r0n[d] = std::sqrt(rr[d]);
      rho_new[d] = rr[d];    // r0 = r
      active[d] = r0n[d] > 0.0;
    }
    int it = 0, worst = 0;
    for (it = 1; it <= maxit; it++) {
      bool any = false;
      for (int d = 0; d < dim; d++) any = any || active[d];
      if (!any) break;
      for (int d = 0; d < dim; d++) {
        if (!active[d]) continue;
        worst = it;
        const std::vector<char> &mask = solved[d];
        const double beta = (rho_new[d] / rho_old[d]) * (alpha[d] / omega[d]);
        for (std::size_t c = 0; c < n; c++)
          if (mask[c]) mw.p[d][c] = mw.r[d][c] + beta * (mw.p[d][c] - omega[d] * mw.v[d][c]);
        for (std::size_t c = 0; c < n; c++) mw.z[d][c] = mask[c] ? mw.p[d][c] / mom[d].ap[c] : 0.0;
      }
      exchange_all(&MomentumWork::z, active);
      for (int d = 0; d < dim; d++) {
        red[d] = 0.0;
        if (!active[d]) continue;
        multiply(b, mom[d], solved[d], mw.z[d], mw.v[d]);
        red[d] = local_dot(mw.r0[d], mw.v[d], solved[d]);
      }
      ex.sum(red, dim);
      for (int d = 0; d < dim; d++) {
        if (!active[d]) continue;
        if (red[d] == 0.0) {
          active[d] = false;
          continue;
        }
        const std::vector<char> &mask = solved[d];
        alpha[d] = rho_new[d] / red[d];
        for (std::size_t c = 0; c < n; c++)
          if (mask[c]) {
            mw.x[d][c] += alpha[d] * mw.z[d][c];
            mw.s[d][c] = mw.r[d][c] - alpha[d] * mw.v[d][c];
          }
        for (std::size_t c = 0; c < n; c++) mw.zs[d][c] = mask[c] ? mw.s[d][c] / mom[d].ap[c] : 0.0;
      }
      exchange_all(&MomentumWork::zs, active);
      for (int d = 0; d < dim; d++) {
        red[3 * d] = red[3 * d + 1] = red[3 * d + 2] = 0.0;
        if (!active[d]) continue;
        multiply(b, mom[d], solved[d], mw.zs[d], mw.t[d]);
        red[3 * d] = local_dot(mw.s[d], mw.s[d], solved[d]);
        red[3 * d + 1] = local_dot(mw.t[d], mw.s[d], solved[d]);
        red[3 * d + 2] = local_dot(mw.t[d], mw.t[d], solved[d]);
      }
      ex.sum(red, 3 * dim);
      bool continuing[3] = {false, false, false};
      for (int d = 0; d < dim; d++) {
        if (!active[d]) continue;
        const std::vector<char> &mask = solved[d];
        if (std::sqrt(red[3 * d]) <= rtol * r0n[d]) {    // converged at the half step
          for (std::size_t c = 0; c < n; c++)
            if (mask[c]) mw.r[d][c] = mw.s[d][c];
          active[d] = false;
          continue;
        }
        const double tt = red[3 * d + 2];
        omega[d] = tt > 0 ? red[3 * d + 1] / tt : 0.0;
        for (std::size_t c = 0; c < n; c++)
          if (mask[c]) {
            mw.x[d][c] += omega[d] * mw.zs[d][c];
            mw.r[d][c] = mw.s[d][c] - omega[d] * mw.t[d][c];
          }
        continuing[d] = true;
      }
      for (int d = 0; d < dim; d++) {
        red[2 * d] = red[2 * d + 1] = 0.0;
        if (!continuing[d]) continue;
        red[2 * d] = local_dot(mw.r[d], mw.r[d], solved[d]);
        red[2 * d + 1] = local_dot(mw.r0[d], mw.r[d], solved[d]);
      }
      bool any_continuing = false;
      for (int d = 0; d < dim; d++) any_continuing = any_continuing || continuing[d];
      if (!any_continuing) continue;
      ex.sum(red, 2 * dim);
      for (int d = 0; d < dim; d++) {
        if (!continuing[d]) continue;
        if (std::sqrt(red[2 * d]) <= rtol * r0n[d] || omega[d] == 0.0) {
          active[d] = false;
          continue;
        }
        rho_old[d] = rho_new[d];
        rho_new[d] = red[2 * d + 1];
        if (rho_new[d] == 0.0) active[d] = false;    // breakdown: keep the iterate
      }
    }
    for (int d = 0; d < dim; d++) mw.x[d].swap(u[d]);
    return worst;
  }

  // Preconditioned conjugate gradients for the (symmetric) pressure-correction equation.  A
  // closed or fully periodic domain makes it singular: the right-hand side is projected onto
  // the range and the mean of the solution removed.
  int GasSolver::pcg(const Stencil &s, const std::vector<char> &mask, std::vector<double> &x,
                     double rtol, double atol, int maxit, bool singular, bool operators_ready,
                     const double *r0_squared)
  {
    const std::size_t n = block.size;
    const Block &b = block;
    double ncell = 0.0;    // only a singular system needs it
    if (singular) {
      for (std::size_t c = 0; c < n; c++) ncell += mask[c];
      ncell = ex.sum(ncell);
    }
    std::vector<double> rhs = s.rhs;
    if (singular) {
      double mean = 0.0;
      for (std::size_t c = 0; c < n; c++)
        if (mask[c]) mean += rhs[c];
      mean = ex.sum(mean) / ncell;
      for (std::size_t c = 0; c < n; c++)
        if (mask[c]) rhs[c] -= mean;
    }
    std::fill(x.begin(), x.end(), 0.0);
    for (std::size_t c = 0; c < n; c++) kr[c] = mask[c] ? rhs[c] : 0.0;
    // the residual kept on the ghost rings too (the caller filled the operator's and the
    // right-hand side's halo): the finest smoothing then needs no exchange
    ghost_smoothing = settings.multigrid && &s == &pc && !mg.empty() && !singular && halo_ready;
    if (ghost_smoothing)
      for (const auto &ring : ghost_ring)
        for (std::size_t c : ring) kr[c] = rhs[c];
    const double r0n = std::sqrt(r0_squared ? *r0_squared : dot(kr, kr, mask));
    const double target = std::max(rtol * r0n, atol);
    // a non-finite residual (the caller's fields overflowed) ends the solve at once: the
    // fix's check of the fields then stops the run, instead of 5000 iterations on NaN
    if (r0n <= target || !std::isfinite(r0n)) {
      ghost_smoothing = false;
      return 0;
    }
    const bool use_mg = settings.multigrid && &s == &pc && !mg.empty();
    if (use_mg && !operators_ready) coarse_operators();
    auto precondition = [&]() {
      if (use_mg) {
        mg[0].r = kr;
        vcycle(0);
        for (std::size_t c = 0; c < n; c++) kz[c] = mask[c] ? mg[0].z[c] : 0.0;
        if (singular) {    // keep the correction in the range of the operator
          double mean = 0.0;
          for (std::size_t c = 0; c < n; c++)
            if (mask[c]) mean += kz[c];
          mean = ex.sum(mean) / ncell;
          for (std::size_t c = 0; c < n; c++)
            if (mask[c]) kz[c] -= mean;
        }
      } else {
        for (std::size_t c = 0; c < n; c++) kz[c] = mask[c] ? kr[c] / s.ap[c] : 0.0;
      }
    };
    precondition();
    for (std::size_t c = 0; c < n; c++) kp[c] = kz[c];
    double rz = dot(kr, kz, mask);
    int it = 0;
    for (it = 1; it <= maxit; it++) {
      if (ghost_smoothing) {    // A p also on the rings, from three ghost layers of p
        double *pf = kp.data();
        ex.fill_halo(b, &pf, 1, 3);
        multiply(b, s, mask, kp, kv);
        multiply_on_rings(s, kp, kv);
      } else {
        apply_on(block, s, mask, kp, kv);
      }
      const double pv = dot(kp, kv, mask);
      if (!(pv > 0.0)) break;    // also NaN
      const double a = rz / pv;
      for (std::size_t c = 0; c < n; c++)
        if (mask[c]) {
          x[c] += a * kp[c];
          kr[c] -= a * kv[c];
        }
      if (ghost_smoothing)
        for (const auto &ring : ghost_ring)
          for (std::size_t c : ring) kr[c] -= a * kv[c];
      if (use_mg && direct.active) {
        // the test of |r| rides on the direct coarse solve's reduction (one fewer per
        // iteration); in the last iteration the V-cycle stops after that reduction
        coarse_check = CoarseCheck{true, false, local_dot(kr, kr, mask), target};
        precondition();
        const bool converged = coarse_check.converged;
        coarse_check = CoarseCheck();
        if (converged) break;
      } else {
        if (std::sqrt(dot(kr, kr, mask)) <= target) break;
        precondition();
      }
      const double rz_new = dot(kr, kz, mask);
      const double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t c = 0; c < n; c++)
        if (mask[c]) kp[c] = kz[c] + beta * kp[c];
    }
    if (singular) {
      double mean = 0.0;
      for (std::size_t c = 0; c < n; c++)
        if (mask[c]) mean += x[c];
      mean = ex.sum(mean) / ncell;
      for (std::size_t c = 0; c < n; c++)
        if (mask[c]) x[c] -= mean;
    }
    ghost_smoothing = false;
    return it;
  }

  // SIMPLEC pressure correction: solve for p', correct u and p.  Returns the continuity
  // residual of the predicted velocity.
  double GasSolver::pressure_correction(double dt, int &iterations, bool final_iteration_u)
  {
    const Block &b = block;
    const double V = b.cell_volume();
    double imb_sum = 0.0, ref = 0.0;
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          const int ijk[3] = {i, j, k};
          // time derivative of the cell's gas mass alpha rho V
          double m = variable_density ? V * (alpha[c] * rho[c] - alpha_old[c] * rho_old[c]) / dt
                                      : gas.rho * V * (alpha[c] - alpha_old[c]) / dt;
          ref += std::fabs(m);
          if (!drag_->mass.empty()) {    // the particles' mass source S_g (T1-1)
            m -= drag_->mass[c];
            ref += std::fabs(drag_->mass[c]);
          }
          double diag = 0.0;
          for (int e = 0; e < b.dim; e++) {
            const int se = b.stride[e];
            const double A = V / b.h[e];
            const std::size_t flo = c, fhi = c + se;
            const double Fhi = rho_face[e][fhi] * alpha_face[e][fhi] * u[e][fhi] * A;
            const double Flo = rho_face[e][flo] * alpha_face[e][flo] * u[e][flo] * A;
            m += Fhi - Flo;
            ref += 0.5 * (std::fabs(Fhi) + std::fabs(Flo));
            for (int s = 0; s < 2; s++) {
              const std::size_t f = s == 1 ? fhi : flo;
              // a face whose velocity can change: solved here or on the neighbouring rank
              const int ijk_e = ijk[e];
              const int gf = b.lo[e] + ijk_e + s;
              double a = 0.0;
              if (face_active(e, gf)) a = rho_face[e][f] * alpha_face[e][f] * A * dcoef[e][f];
              const int gc = b.lo[e] + ijk_e + (s == 1 ? 1 : -1);
              if (!b.periodic[e] && (gc < 0 || gc >= b.nglobal[e])) {
                diag += 2.0 * a;    // outlet: p' = 0 on the boundary face (ghost = -p')
                a = 0.0;
              } else {
                diag += a;
              }
              pc.an[2 * e + s][c] = a;
            }
          }
          pc.ap[c] = diag > 0 ? diag : 1.0;
          pc.rhs[c] = -m;
          imb_sum += std::fabs(m);
        }
    // the gas inventory (for the reference below), the squared norm of the CG's first
    // residual (the right-hand side) and the rows of the multigrid's direct coarse solve in the
    // same reduction
    double sums[5] = {imb_sum, ref, 0.0, local_gas_mass(), local_dot(pc.rhs, pc.rhs, owned_cells)};
    for (std::size_t c = 0; c < b.size; c++)
      if (owned_cells[c]) sums[2] += pc.rhs[c];
    const bool use_mg = settings.multigrid && !mg.empty();
    // the operator and right-hand side on the ghost rings, for the finest smoothing of the
    // multigrid (GasSolver::presmooth_with_ghosts): one exchange per solve saves two per
    // V-cycle
    halo_ready = settings.halo_shortcuts && use_mg && has_outlet;
    if (halo_ready) {
      double *fields[2 + 6];
      int count = 0;
      fields[count++] = pc.ap.data();
      fields[count++] = pc.rhs.data();
      for (int q = 0; q < 2 * b.dim; q++) fields[count++] = pc.an[q].data();
      ex.fill_halo(b, fields, count);
    }
    if (use_mg)
      coarse_operators(sums, 5);
    else
      ex.sum(sums, 5);
    if (!has_outlet) {
      // closed or periodic: the mean imbalance is the round-off of sum(alpha - alpha_old),
      // which no velocity can remove; measure the residual without it
      double ncell = 0.0;
      for (std::size_t c = 0; c < b.size; c++) ncell += owned_cells[c];
      const double mean = sums[2] / ex.sum(ncell);
      double sdev = 0.0;
      for (std::size_t c = 0; c < b.size; c++)
        if (owned_cells[c]) sdev += std::fabs(pc.rhs[c] - mean);
      sums[0] = ex.sum(sdev);
    }
    const double inventory_rate = sums[3] / dt;
    // reference: the mass fluxes, or 1e-8 of the gas inventory per step for a gas at rest
    const double residual = sums[0] / (sums[1] + 1e-8 * inventory_rate);
    // an outer iteration that will be followed by another only needs a rough correction (the
    // next one corrects the rest); the last one, after which the step ends, is solved tightly
    // so that the gas mass balance closes to round-off
    const bool last = final_iteration_u && residual < settings.tolerance;
    const double rtol = last ? settings.pressure_rtol : settings.pressure_rtol_inner;
    iterations +=
        pcg(pc, owned_cells, pcorr, rtol, 1e-15 * inventory_rate, settings.max_pressure_iterations,
            !has_outlet, use_mg, has_outlet ? &sums[4] : nullptr);
    halo_ready = false;
    ex.fill_halo(b, pcorr.data());
    fill_bc(pcorr, Kind::pcorr, -1);
    for (int d = 0; d < b.dim; d++) {
      const int sd = b.stride[d];
      for (std::size_t c = 0; c < b.size; c++)
        if (solved[d][c]) u[d][c] += dcoef[d][c] * (pcorr[c - sd] - pcorr[c]);
    }
    for (std::size_t c = 0; c < b.size; c++)
      if (owned_cells[c]) p[c] += pcorr[c];
    update_flow_ghosts(false);
    return residual;
  }

  void GasSolver::set_gas_fraction(const std::vector<double> &alpha_cells)
  {
    const Block &b = block;
    for (int k = 0; k < b.n[2]; k++)
      for (int j = 0; j < b.n[1]; j++)
        for (int i = 0; i < b.n[0]; i++) {
          const std::size_t c = b.idx(i, j, k);
          alpha[c] = alpha_cells[c];
        }
    update_ghosts();
    // the face fractions' ghosts are filled by the gas step, their only reader
    for (int d = 0; d < b.dim; d++) {
      const int sd = b.stride[d];
      int hi[3] = {b.n[0], b.n[1], b.n[2]};
      hi[d] = b.face_end(d);
      for (int k = 0; k < hi[2]; k++)
        for (int j = 0; j < hi[1]; j++)
          for (int i = 0; i < hi[0]; i++) {
            const std::size_t c = b.idx(i, j, k);
            alpha_face[d][c] = face_gas_fraction(alpha[c - sd], alpha[c]);
          }
    }
  }

  void GasSolver::keep_gas_fraction_as_previous()
  {
    alpha_old = alpha;
    for (int d = 0; d < block.dim; d++) alpha_face_old[d] = alpha_face[d];
  }

  StepReport GasSolver::step(double dt, const DragSources &drag)
  {
    drag_ = &drag;
    if (settings.multigrid && mg.empty()) build_hierarchy();
    StepReport rep;
    const Block &b = block;
    for (int d = 0; d < b.dim; d++) u_old[d] = u[d];
    update_ghosts();
    // alpha_old and rho_old do not change in the step: summed with the balances at its end
    const double inventory_before = local_gas_mass(alpha_old, rho_old);
    for (int it = 1; it <= settings.max_iterations; it++) {
      rep.iterations = it;
      double res = 0.0, ref = 0.0;
      for (int d = 0; d < b.dim; d++) res += assemble_momentum(d, dt, ref);
      // the momentum residual and the norms of the momentum solves' first residuals summed in
      // one reduction (the gas step is bound by the latency of its reductions)
      double rr[2 + 3] = {res, ref, 0.0, 0.0, 0.0};
      momentum_start(rr + 2);
      ex.sum(rr, 2 + b.dim);
      rep.residual_u = rr[1] > 0 ? rr[0] / rr[1] : 0.0;
      if (!std::isfinite(rep.residual_u)) break;    // overflowed: the caller's check stops the run
      solve_momentum(settings.momentum_rtol, settings.max_momentum_iterations, rr + 2);
      update_flow_ghosts(true);
      rep.residual_c =
          pressure_correction(dt, rep.pressure_iterations, rep.residual_u < settings.tolerance);
      if (rep.residual_u < settings.tolerance && rep.residual_c < settings.tolerance) {
        rep.converged = true;
        break;
      }
    }
    // in, out, inventory, source, inventory before
    double flows[5] = {0.0, 0.0, local_gas_mass(), 0.0, inventory_before};
    local_boundary_flow(flows);
    if (!drag.mass.empty())
      for (std::size_t c = 0; c < b.size; c++)
        if (owned_cells[c]) flows[3] += drag.mass[c];
    ex.sum(flows, 5);
    rep.inventory_before = flows[4];
    rep.mass_in = flows[0] * dt;
    rep.mass_out = flows[1] * dt;
    rep.inventory_after = flows[2];
    rep.mass_source = flows[3] * dt;
    alpha_old = alpha;
    for (int d = 0; d < b.dim; d++) alpha_face_old[d] = alpha_face[d];
    if (variable_density) {
      rho_old = rho;
      for (int d = 0; d < b.dim; d++) rho_face_old[d] = rho_face[d];
    }
    drag_ = &no_drag;
    return rep;
  }

}    // namespace fvm
}    // namespace sdph
