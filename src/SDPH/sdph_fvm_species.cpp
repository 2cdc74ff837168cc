#include "sdph_fvm_species.h"

#include "sdph_fvm_cell_scalar.h"
#include "sdph_fvm_energy.h"

#include <algorithm>
#include <cmath>

namespace sdph {
namespace fvm {

  namespace {
    enum BoundaryKind { kInterior = 0, kInlet = 1, kOutlet = 2, kWall = 3 };
  }

  double relative_humidity(const LiquidProperties &liquid, double y, double temp, double p_abs,
                           double air_molar_mass)
  {
    return vapour_mole_fraction(y, liquid.molar_mass, air_molar_mass) * p_abs /
        saturation_pressure(liquid, temp);
  }

  GasSpecies::GasSpecies(const GasSolver &solver, double diffusivity_, double initial_y,
                         const std::array<SpeciesBc, 6> &bc_) :
      s(solver),
      diffusivity(diffusivity_), bc(bc_)
  {
    const std::size_t n = s.block.size;
    Y.assign(n, initial_y);
    alpha_prev = s.alpha;
    rho_prev = s.rho;
    pending.assign(n, 0.0);
    flux_sum.assign(n, 0.0);
    draw_sum.assign(n, 0.0);
  }

  double GasSpecies::inlet_mass_fraction(int axis, int side, const int ijk[3]) const
  {
    const SpeciesBc &sb = bc[face_id(axis, side)];
    return patch_or_face_value(sb.patch_y, s.inlet_patch(axis, side, ijk), sb.y);
  }

  void GasSpecies::mass_source(double dt, std::vector<double> &mass) const
  {
    mass.assign(s.block.size, 0.0);
    for_each_owned_cell(s.block, [&](std::size_t q) {
      mass[q] = pending[q] / dt;
    });
  }

  void GasSpecies::set_ideal_density(GasSolver &solver, const GasEnergy &energy, double p_ref,
                                     double air_molar_mass, double vapour_molar_mass) const
  {
    auto density = [&](double y, double temp) {
      return ideal_gas_density(p_ref, mixture_molar_mass(y, vapour_molar_mass, air_molar_mass),
                               temp);
    };
    solver.set_variable_density(
        [&](std::size_t q) {
          return density(Y[q], energy.T[q]);
        },
        [&](int f, int patch) {
          const ThermalBc &tb = energy.bc[f];
          return density(patch_or_face_value(bc[f].patch_y, patch, bc[f].y),
                         patch_or_face_value(tb.patch_temp, patch, tb.temp));
        });
  }

  void GasSpecies::update_ghosts()
  {
    // the boundary faces are treated explicitly in step(); the particle stencils use existing
    // cells only
    s.ex.fill_halo(s.block, Y.data());
  }

  double GasSpecies::local_vapour_mass() const
  {
    const double V = s.block.cell_volume();
    double m = 0.0;
    for_each_owned_cell(s.block, [&](std::size_t q) {
      m += alpha_prev[q] * rho_prev[q] * V * Y[q] + pending[q];
    });
    return m;
  }

  // Gas mass [kg] of cell q at the fraction w of the step: linear from alpha_prev rho_prev V to
  // the solver's alpha rho V, the cell mass of the solver's continuity.
  double GasSpecies::cell_mass(std::size_t q, double w) const
  {
    const double m0 = alpha_prev[q] * rho_prev[q];
    return s.block.cell_volume() * (m0 + w * (s.alpha[q] * s.rho[q] - m0));
  }

  // Vapour flux [kg/s] along +d through face slot (i,j,kk) of axis d (between cells f - s_d and
  // f) at the current Y, with the gas fractions alpha_low / alpha_high of the two cells; sets
  // draw_low / draw_high to the coefficients [kg/s] with which the flux draws on the low /
  // high cell's own Y (for the stability limit), and boundary_kind.
  double GasSpecies::face_flux(int d, int i, int j, int kk, double alpha_low, double alpha_high,
                               double &draw_low, double &draw_high, int &boundary_kind) const
  {
    const Block &b = s.block;
    const int sd = b.stride[d];
    const std::size_t f = b.idx(i, j, kk);
    const double F = s.mass_flux(d, f);    // kg/s along +d
    const int ijk[3] = {i, j, kk};
    const bool low_edge = !b.periodic[d] && b.at_low(d) && ijk[d] == 0;
    const bool high_edge = !b.periodic[d] && b.at_high(d) && ijk[d] == b.n[d];
    draw_low = draw_high = 0.0;
    if (!low_edge && !high_edge) {
      boundary_kind = kInterior;
      const double area = b.cell_volume() / b.h[d];
      const double g =
          0.5 * (alpha_low + alpha_high) * s.rho_face[d][f] * diffusivity * area / b.h[d];
      draw_low = (F > 0 ? F : 0.0) + g;
      draw_high = (F < 0 ? -F : 0.0) + g;
      const double yup = F > 0 ? Y[f - sd] : Y[f];
      return F * yup - g * (Y[f] - Y[f - sd]);
    }
    const int side = low_edge ? 0 : 1;
    const std::size_t inside = low_edge ? f : f - sd;
    const Bc type = s.bc[face_id(d, side)].type;
    boundary_kind = type == Bc::inlet ? kInlet : type == Bc::outlet ? kOutlet : kWall;
    const bool inflow = low_edge ? F > 0 : F < 0;
    double flux = 0.0;
    if (type == Bc::inlet && inflow) {
      flux = F * inlet_mass_fraction(d, side, ijk);
    } else {
      flux = F * Y[inside];    // outflow, or zero-gradient backflow at an outlet
      const double draw = inflow ? 0.0 : std::fabs(F);
      (low_edge ? draw_high : draw_low) = draw;
    }
    return flux;
  }

  // Sub-steps of a step dt: every cell keeps >= 10 % weight on its own old Y.
  int GasSpecies::substep_count(double dt)
  {
    const Block &b = s.block;
    sum_face_draws(b, alpha_prev, s.alpha, draw_sum,
                   [&](int d, const int ijk[3], double al, double ah, double &dl, double &dh) {
                     int kind;
                     face_flux(d, ijk[0], ijk[1], ijk[2], al, ah, dl, dh, kind);
                   });
    return explicit_substep_count(b, s.ex, draw_sum, dt, [&](std::size_t q) {
      return std::min(cell_mass(q, 0.0), cell_mass(q, 1.0));
    });
  }

  // Sub-step m of nsub, of length h: face fluxes at the gas fraction of its end, the share of
  // the deposited vapour; adds inlet inflow, outlet outflow and (m = 0) the deposit to sums.
  void GasSpecies::substep(int m, int nsub, double h, double sums[3])
  {
    const Block &b = s.block;
    const double w0 = static_cast<double>(m) / nsub, w1 = static_cast<double>(m + 1) / nsub;
    update_ghosts();
    sum_face_fluxes(b, alpha_prev, s.alpha, w1, flux_sum,
                    [&](int d, const int ijk[3], double al, double ah) {
                      double dl, dh;
                      int kind;
                      const double G = face_flux(d, ijk[0], ijk[1], ijk[2], al, ah, dl, dh, kind);
                      const double into_domain = (ijk[d] == 0 ? G : -G) * h;
                      if (kind == kInlet) sums[0] += into_domain;
                      if (kind == kOutlet) sums[1] -= into_domain;
                      return G;
                    });
    for_each_owned_cell(b, [&](std::size_t q) {
      if (m == 0) sums[2] += pending[q];
      const double vapour = cell_mass(q, w0) * Y[q] + h * flux_sum[q] + pending[q] / nsub;
      Y[q] = vapour / cell_mass(q, w1);
    });
  }

  SpeciesReport GasSpecies::step(double dt)
  {
    SpeciesReport rep;
    const int nsub = substep_count(dt);
    rep.substeps = nsub;
    const double h = dt / nsub;
    double sums[3] = {0.0, 0.0, 0.0};    // inflow, outflow, deposited
    for (int m = 0; m < nsub; m++) substep(m, nsub, h, sums);
    s.ex.sum(sums, 3);
    rep.inflow = sums[0];
    rep.outflow = sums[1];
    rep.deposited = sums[2];
    std::fill(pending.begin(), pending.end(), 0.0);
    alpha_prev = s.alpha;
    rho_prev = s.rho;
    update_ghosts();
    return rep;
  }

}    // namespace fvm
}    // namespace sdph
