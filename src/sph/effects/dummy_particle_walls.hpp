// Dummy-particle walls with pressure (Adami, Hu & Adams 2012, eqs. 27-28): several layers of
// wall particles, covering the kernel support, take the pressure extrapolated from the fluid
// around them,
//   p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf,  r_wf = x_w - x_f,
// (clamped at zero, so walls push and never pull), and the density of that pressure from the
// Tait EOS. Fluid particles then see them as neighbours in the continuity and momentum
// equations with the wall's prescribed velocity. Free slip by default; no slip gives the
// viscous terms the wall velocity 2 v_w - v_hat_w, v_hat_w the Shepard-averaged fluid velocity
// (Adami et al. eq. 23).
//
// Its two passes, both gathers over Verlet-list rows in a fixed order (the sums do not depend
// on the thread count):
//  1. pressure_pass: each wall particle gathers the fluid inside its support and takes the
//     extrapolated pressure (eq. 27, with the body's acceleration) and its Tait density; with
//     no slip, also the mirrored velocity (eq. 23).
//  2. fluid_wall_pass: each fluid particle gathers the wall particles inside its support and
//     adds the scheme's continuity and pressure-gradient terms with the wall's mass, density and
//     pressure, and (with no slip) the pressure and velocity slots of the listed pair terms
//     (pair.hpp), the very terms of the fluid-fluid pass. Continuity slots (density diffusion)
//     do not act across the wall.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "sph/eos.hpp"
#include "sph/effects/pair.hpp"
#include "sph/effects/parameter.hpp"
#include "sph/effects/state.hpp"
#include "sph/fluid_pair_pass.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace sph {

struct DummyParticleWalls {
  bool no_slip = false;

  static constexpr std::string_view name = "dummy_particle_walls";
  static constexpr std::string_view summary = "Adami, Hu & Adams (2012) dummy-particle walls with pressure";
  static constexpr auto parameters() {
    return std::tuple{choice("slip", &DummyParticleWalls::no_slip,
                             {std::pair{std::string_view("free"), false}, std::pair{std::string_view("no_slip"), true}},
                             "the walls' viscous condition")};
  }
  std::string label() const { return std::string(name) + (no_slip ? " (no slip)" : " (free slip)"); }

  // Its state: each wall particle's pressure, density and sound speed from the last pressure
  // pass, and with no slip its extrapolated velocity.
  template <class Fluid, class Walls>
  auto state_fields(Fluid&, Walls& w) const {
    using V = StateVector<Walls>;
    std::vector<StateField<V>> s;
    for (V* v : {&w.p, &w.rho, &w.p_over_rho2, &w.c}) s.push_back({"wall pressures", v, w.size()});
    if (no_slip)
      for (V* v : {&w.vx_visc, &w.vy_visc}) s.push_back({"wall velocities", v, w.size()});
    return s;
  }

  // The fluid at the evaluation level, each body's acceleration and gravity g (acting in -y).
  struct PressureInputs {
    const double *x, *y, *vx, *vy, *rho, *p;
    std::size_t n_fluid;
    const std::vector<double> *body_ax, *body_ay;
    double g;
  };
  template <class Kernel>
  void pressure_pass(const Kernel& kernel, const NeighbourList& wall_fluid, const TaitEOS& eos,
                     const PressureInputs& in, WallParticles& w) const;

  // Adds the wall terms to the fluid rates; returns the wall neighbours counted. Also adds,
  // per unit mass of fluid particle i, the terms of the energy audit:
  //  - with Moving, power[i]: the rate of work the walls do on i, sum_k f_ik . v_k (zero from
  //    walls at rest, so not computed for them; see LennardJonesWall::pass);
  //  - exchange[i]: what the walls' extrapolated pressure gives i beyond that work. Of a pair's
  //    rates, the fluid's kinetic and elastic energy change by m_i v_i . a_ik + m_i (p_i/rho_i^2)
  //    drho_ik; less the work f_ik . v_k this leaves -m_i m_k (p_k/rho_k^2) (v_i - v_k) . grad W,
  //    which a wall with energy of its own would balance and a dummy wall does not (its pressure
  //    is extrapolated, not earned): a source the audit books as Q_walls, not a work.
  template <class Kernel, bool NoSlip, bool Moving, class... Terms>
  static std::uint64_t fluid_wall_pass(const Kernel& kernel, const NeighbourList& fluid_wall, const WallParticles& w,
                                       std::size_t n, const RateInputs& in, const RateOutputs& out, double* power,
                                       double* exchange, const Terms&... terms);
};

template <class Kernel>
void DummyParticleWalls::pressure_pass(const Kernel& kernel, const NeighbourList& wall_fluid, const TaitEOS& eos,
                                       const PressureInputs& in, WallParticles& w) const {
  const double support2 = kernel.support() * kernel.support();
  const std::size_t nw = w.size();
  const double *__restrict X = in.x, *__restrict Y = in.y, *__restrict VX = in.vx, *__restrict VY = in.vy;
  const double *__restrict P = in.p, *__restrict RHO = in.rho;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nw; ++k) {
    const Kernel W = kernel;  // a private copy: its constants stay in registers
    const double xk = w.x[k], yk = w.y[k];
    double sw = 0, spw = 0, srx = 0, sry = 0, svx = 0, svy = 0;
    const std::uint32_t* __restrict nb = wall_fluid.row(k);
    const std::uint32_t m = wall_fluid.size(k), padded = wall_fluid.padded_size(k);
#pragma omp simd reduction(+ : sw, spw, srx, sry, svx, svy)
    for (std::uint32_t q = 0; q < padded; ++q) {
      const std::uint32_t f = nb[q];
      const double rx = xk - X[f], ry = yk - Y[f];  // r_wf
      const double r2 = rx * rx + ry * ry;
      const double W_any = W.W_inside(std::sqrt(r2));  // evaluated on every lane, then masked
      const double Wk = ((q < m) & (r2 < support2)) ? W_any : 0.0;
      sw += Wk;
      spw += P[f] * Wk;
      srx += RHO[f] * rx * Wk;
      sry += RHO[f] * ry * Wk;
      svx += VX[f] * Wk;
      svy += VY[f] * Wk;
    }
    const std::size_t b = w.body[k];
    const double ax = b < in.body_ax->size() ? (*in.body_ax)[b] : 0.0;
    const double ay = b < in.body_ay->size() ? (*in.body_ay)[b] : 0.0;
    // Adami et al. (2012) eq. 27: (g - a_w) . sum rho_f r_wf W_wf, g = (0, -g).
    const double p = sw > 0 ? std::max(0.0, (spw + (-ax) * srx + (-in.g - ay) * sry) / sw) : 0.0;
    const double rho = eos.density(p);
    w.p[k] = p;
    w.rho[k] = rho;
    w.p_over_rho2[k] = p / (rho * rho);
    w.c[k] = eos.sound_speed(rho);
    if (no_slip) {
      // eq. 23: the velocity the viscous terms see, 2 v_w - v_hat_w (v_w itself with no fluid near).
      w.vx_visc[k] = sw > 0 ? 2.0 * w.vx[k] - svx / sw : w.vx[k];
      w.vy_visc[k] = sw > 0 ? 2.0 * w.vy[k] - svy / sw : w.vy[k];
    }
  }
}

template <class Kernel, bool NoSlip, bool Moving, class... Terms>
std::uint64_t DummyParticleWalls::fluid_wall_pass(const Kernel& kernel, const NeighbourList& fluid_wall,
                                                  const WallParticles& w, std::size_t n, const RateInputs& in,
                                                  const RateOutputs& out, double* power, double* exchange,
                                                  const Terms&... terms) {
  const double support2 = kernel.support() * kernel.support();
  const double mw = w.mass, eta2 = in.eta2;
  const double *__restrict WX = w.x.data(), *__restrict WY = w.y.data(), *__restrict WVX = w.vx.data(),
                           *__restrict WVY = w.vy.data(), *__restrict WPR = w.p_over_rho2.data(),
                           *__restrict WC = w.c.data(), *__restrict WRHO = w.rho.data();
  const double *__restrict WVXV = NoSlip ? w.vx_visc.data() : WVX, *__restrict WVYV = NoSlip ? w.vy_visc.data() : WVY;
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::size_t i = 0; i < n; ++i) {
    const Kernel W = kernel;  // a private copy: its constants stay in registers
    const double xi = in.x[i], yi = in.y[i], vxi = in.vx[i], vyi = in.vy[i];
    const double pi_term = in.p_over_rho2[i], rhoi = in.rho[i], ci = in.c[i];
    double ax = 0, ay = 0, drho = 0, mu_max = 0, pw = 0, xw = 0;
    const std::uint32_t i_32 = static_cast<std::uint32_t>(i);
    std::uint64_t local = 0;
    const std::uint32_t* __restrict nb = fluid_wall.row(i);
    const std::uint32_t m = fluid_wall.size(i), padded = fluid_wall.padded_size(i);
#pragma omp simd reduction(+ : ax, ay, drho, local, pw, xw) reduction(max : mu_max)
    for (std::uint32_t q = 0; q < padded; ++q) {
      const std::uint32_t k = nb[q];
      const double rx = xi - WX[k], ry = yi - WY[k];
      const double r2 = rx * rx + ry * ry;
      const bool inside = (q < m) & (r2 < support2) & (r2 > 0.0);
      local += inside ? 1u : 0u;
      const double F_any = W.grad_over_r_inside(std::sqrt(r2));  // evaluated on every lane, then masked
      const double F = inside ? F_any : 0.0;
      // Continuity with the wall's prescribed velocity.
      drho += ((vxi - WVX[k]) * rx + (vyi - WVY[k]) * ry) * F;
      // (the audit's exchange, in a form that leaves the rates' rounding as it was)
      xw -= WPR[k] * F * ((vxi - WVX[k]) * rx + (vyi - WVY[k]) * ry);
      double coeff = pi_term + WPR[k];
      if constexpr (NoSlip) {
        const double vx = vxi - WVXV[k], vy = vyi - WVYV[k];
        const double vr = vx * rx + vy * ry;
        const double r2e = r2 + eta2, rho_k = WRHO[k], rho_sum = rhoi + WRHO[k];
#define SPHFLUME_PAIR i_32, k, rx, ry, r2, F, vx, vy, vr, rhoi, rho_k, ci, WC[k], r2e, rho_k, rho_sum
        if constexpr (any_pressure<Terms...>) {
          coeff += pressure_coefficient_of<DirectDivision>(SPHFLUME_PAIR, terms...);
          mu_max = std::max(mu_max, (inside & (vr < 0.0)) ? signal_speed_of<DirectDivision>(SPHFLUME_PAIR, terms...) : 0.0);
        }
        if constexpr (any_velocity<Terms...>) {
          const double kv = velocity_factor_of<DirectDivision>(SPHFLUME_PAIR, terms...);
          ax += kv * vx;
          ay += kv * vy;
          if constexpr (Moving) pw += kv * (vx * WVX[k] + vy * WVY[k]);  // its power against the wall's velocity
        }
#undef SPHFLUME_PAIR
      }
      ax -= coeff * F * rx;
      ay -= coeff * F * ry;
      if constexpr (Moving) pw -= coeff * F * (rx * WVX[k] + ry * WVY[k]);
    }
    out.ax[i] += mw * ax;
    out.ay[i] += mw * ay;
    out.drho[i] += mw * drho;
    out.mu_max[i] = std::max(out.mu_max[i], mu_max);
    if constexpr (Moving) power[i] += mw * pw;
    exchange[i] += mw * xw;
    pairs += local;
  }
  return pairs;
}

}  // namespace sph
