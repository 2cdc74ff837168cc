#include "sdph_fvm_energy.h"

#include "sdph_fvm_cell_scalar.h"

#include <algorithm>
#include <cmath>

namespace sdph {
namespace fvm {

  GasEnergy::GasEnergy(const GasSolver &solver, double cp_, double k_, double initial_temp,
                       const std::array<ThermalBc, 6> &bc_) :
      s(solver),
      cp(cp_), k(k_), bc(bc_)
  {
    const std::size_t n = s.block.size;
    T.assign(n, initial_temp);
    alpha_prev = s.alpha;
    rho_prev = s.rho;
    pending.assign(n, 0.0);
    energy.assign(n, 0.0);
    flux_sum.assign(n, 0.0);
    outflow.assign(n, 0.0);
    conductance.assign(n, 0.0);
  }

  double GasEnergy::inlet_temperature(int axis, int side, const int ijk[3]) const
  {
    const ThermalBc &tb = bc[face_id(axis, side)];
    return patch_or_face_value(tb.patch_temp, s.inlet_patch(axis, side, ijk), tb.temp);
  }

  void GasEnergy::set_ideal_density(GasSolver &solver, double p_ref, double molar_mass) const
  {
    solver.set_variable_density(
        [&](std::size_t q) {
          return ideal_gas_density(p_ref, molar_mass, T[q]);
        },
        [&](int f, int patch) {
          return ideal_gas_density(p_ref, molar_mass,
                                   patch_or_face_value(bc[f].patch_temp, patch, bc[f].temp));
        });
  }

  void GasEnergy::update_ghosts()
  {
    // Only the halo between ranks (and periodic images) is needed: the boundary faces are
    // treated explicitly in step(), and the particle stencils use existing cells only.
    s.ex.fill_halo(s.block, T.data());
  }

  double GasEnergy::local_enthalpy() const
  {
    const Block &b = s.block;
    double e = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      const double c = rho_prev[q] * cp * b.cell_volume();
      e += c * alpha_prev[q] * T[q] + pending[q];
    });
    return e;
  }

  void GasEnergy::local_means(double &alpha_v_t, double &alpha_v) const
  {
    const Block &b = s.block;
    alpha_v_t = alpha_v = 0.0;
    for_each_owned_cell(b, [&](std::size_t q) {
      alpha_v_t += alpha_prev[q] * b.cell_volume() * T[q];
      alpha_v += alpha_prev[q] * b.cell_volume();
    });
  }

  // Heat capacity [J/K] of the gas in cell q at the fraction w of the step: its mass alpha rho
  // V goes linearly from the previous step's to the solver's (the cell mass of the solver's
  // continuity); constant density: rho c_p V alpha with alpha going linearly.
  double GasEnergy::capacity(std::size_t q, double w) const
  {
    const double V = s.block.cell_volume();
    if (!s.variable_density)
      return s.gas.rho * cp * V * (alpha_prev[q] + w * (s.alpha[q] - alpha_prev[q]));
    const double m0 = alpha_prev[q] * rho_prev[q];
    return cp * V * (m0 + w * (s.alpha[q] * s.rho[q] - m0));
  }

  // Heat flux [W] along +d through face slot (i,j,kk) of axis d (between cells f - s_d and f),
  // at the current T, with the gas fractions alpha_low / alpha_high of the two cells; sets
  // draw_low / draw_high to the coefficients [W/K] with which the flux draws on the low /
  // high cell's own temperature (for the stability limit), and boundary to whether the face
  // is a global boundary face.
  double GasEnergy::face_flux(int d, int i, int j, int kk, double alpha_low, double alpha_high,
                              double &draw_low, double &draw_high, bool &boundary) const
  {
    const Block &b = s.block;
    const double V = b.cell_volume();
    const int sd = b.stride[d];
    const std::size_t f = b.idx(i, j, kk);
    const double area = V / b.h[d];
    const double F = s.mass_flux(d, f);    // kg/s along +d
    const int ijk[3] = {i, j, kk};
    const bool low_edge = !b.periodic[d] && b.at_low(d) && ijk[d] == 0;
    const bool high_edge = !b.periodic[d] && b.at_high(d) && ijk[d] == b.n[d];
    draw_low = draw_high = 0.0;
    boundary = low_edge || high_edge;
    if (!boundary) {
      const double g = 0.5 * (alpha_low + alpha_high) * k * area / b.h[d];
      draw_low = (F > 0 ? cp * F : 0.0) + g;
      draw_high = (F < 0 ? -cp * F : 0.0) + g;
      const double tup = F > 0 ? T[f - sd] : T[f];
      return cp * F * tup - g * (T[f] - T[f - sd]);
    }
    const int side = low_edge ? 0 : 1;
    const std::size_t inside = low_edge ? f : f - sd;
    const double alpha_in = low_edge ? alpha_high : alpha_low;
    const FaceBc &fb = s.bc[face_id(d, side)];
    const ThermalBc &tb = bc[face_id(d, side)];
    const bool inflow = low_edge ? F > 0 : F < 0;
    double flux = 0.0, draw = inflow ? 0.0 : std::fabs(cp * F);
    if (fb.type == Bc::inlet && inflow) {
      flux = cp * F * inlet_temperature(d, side, ijk);
    } else {
      flux = cp * F * T[inside];    // outflow, or zero-gradient backflow at an outlet
      if (inflow) draw = 0.0;
    }
    if (fb.type == Bc::wall && tb.fixed) {
      // conduction through the half cell between the wall and the cell centre
      const double g = alpha_in * k * area / (0.5 * b.h[d]);
      const double q_in = g * (tb.temp - T[inside]);    // W into the domain
      flux += low_edge ? q_in : -q_in;
      draw += g;
    }
    if (low_edge)
      draw_high = draw;
    else
      draw_low = draw;
    return flux;
  }

  // Sub-steps of a step dt: every cell keeps >= 10 % weight on its own old temperature.
  int GasEnergy::substep_count(double dt)
  {
    const Block &b = s.block;
    const double V = b.cell_volume();
    sum_face_draws(b, alpha_prev, s.alpha, outflow,
                   [&](int d, const int ijk[3], double al, double ah, double &dl, double &dh) {
                     bool boundary;
                     face_flux(d, ijk[0], ijk[1], ijk[2], al, ah, dl, dh, boundary);
                   });
    return explicit_substep_count(b, s.ex, outflow, dt, [&](std::size_t q) {
      return s.variable_density ? std::min(capacity(q, 0.0), capacity(q, 1.0))
                                : s.gas.rho * cp * V * std::min(alpha_prev[q], s.alpha[q]);
    });
  }

  // Sub-step m of nsub, of length h: the face fluxes at the gas fraction of its end, the
  // share of the deposited heat; adds the boundary heat and (m = 0) the deposited heat to
  // sums.
  void GasEnergy::substep(int m, int nsub, double h, double sums[2])
  {
    const Block &b = s.block;
    const double w0 = static_cast<double>(m) / nsub, w1 = static_cast<double>(m + 1) / nsub;
    update_ghosts();
    sum_face_fluxes(
        b, alpha_prev, s.alpha, w1, flux_sum, [&](int d, const int ijk[3], double al, double ah) {
          double dl, dh;
          bool boundary;
          const double H = face_flux(d, ijk[0], ijk[1], ijk[2], al, ah, dl, dh, boundary);
          if (boundary) sums[0] += (ijk[d] == 0 ? H : -H) * h;
          return H;
        });
    for_each_owned_cell(b, [&](std::size_t q) {
      const double share = pending[q] / nsub;
      if (m == 0) sums[1] += pending[q];
      const double e = capacity(q, w0) * T[q] + h * flux_sum[q] + share;
      T[q] = e / capacity(q, w1);
    });
  }

  EnergyReport GasEnergy::step(double dt)
  {
    EnergyReport rep;
    const int nsub = substep_count(dt);
    rep.substeps = nsub;
    const double h = dt / nsub;
    double sums[2] = {0.0, 0.0};    // boundary heat, deposited heat
    for (int m = 0; m < nsub; m++) substep(m, nsub, h, sums);
    s.ex.sum(sums, 2);
    rep.boundary_heat = sums[0];
    rep.deposited_heat = sums[1];
    std::fill(pending.begin(), pending.end(), 0.0);
    alpha_prev = s.alpha;
    rho_prev = s.rho;
    update_ghosts();
    return rep;
  }

}    // namespace fvm
}    // namespace sdph
