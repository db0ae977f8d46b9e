// Dummy-particle walls (Adami, Hu & Adams 2012): the two passes of the wall model.
//  1. wall_pressure_pass: each wall particle gathers the fluid inside its support and takes
//     the extrapolated pressure (eq. 27, with the body's acceleration) and its Tait density;
//     with no slip, also the mirrored velocity 2 v_w - v_hat_w for the viscous terms (eq. 23).
//  2. fluid_wall_pass: each fluid particle gathers the wall particles inside its support and
//     adds their continuity, pressure-gradient and (with no slip) viscous terms, exactly the
//     fluid-fluid pair terms with the wall's mass, density and pressure.
// Both are gathers over Verlet-list rows in a fixed order: the sums do not depend on the
// thread count.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sph/effects.hpp"
#include "sph/eos.hpp"
#include "sph/interaction.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace sph {

// Body acceleration of each wall particle's body, and gravity g (acting in -y).
struct WallPressureInputs {
  const double *x, *y, *vx, *vy, *rho, *p;  // fluid, at the evaluation level
  std::size_t n_fluid;
  const std::vector<double> *body_ax, *body_ay;
  double g;
  bool no_slip;
};

template <class Kernel>
void wall_pressure_pass(const Kernel& kernel, const NeighbourList& wall_fluid, const TaitEOS& eos,
                        const WallPressureInputs& in, WallParticles& w) {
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
      const double Wk = (q < m && r2 < support2) ? W_any : 0.0;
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
    if (in.no_slip) {
      // eq. 23: the velocity the viscous terms see, 2 v_w - v_hat_w (v_w itself with no fluid near).
      w.vx_visc[k] = sw > 0 ? 2.0 * w.vx[k] - svx / sw : w.vx[k];
      w.vy_visc[k] = sw > 0 ? 2.0 * w.vy[k] - svy / sw : w.vy[k];
    }
  }
}

// Adds the wall terms to the fluid rates; returns the wall neighbours counted. With free slip
// the viscous terms see no wall; with no slip they see the velocity of eq. 23.
// With Power, also adds to power[i] the rate of work per unit mass the walls do on i,
// sum_k f_ik . v_k (zero from walls at rest; see lennard_jones_pass).
template <class Kernel, ViscosityModel Visc, bool NoSlip, bool Power = false>
std::uint64_t fluid_wall_pass(const Kernel& kernel, const NeighbourList& fluid_wall, const WallParticles& w,
                              std::size_t n, const RateInputs& in, const RateOutputs& out, double* power = nullptr) {
  const double support2 = kernel.support() * kernel.support();
  const double mw = w.mass, h = in.h, eta2 = in.eta2, alpha = in.av.alpha, beta = in.av.beta;
  const double four_nu = 4.0 * in.nu;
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
    double ax = 0, ay = 0, drho = 0, mu_max = 0, pw = 0;
    std::uint64_t local = 0;
    const std::uint32_t* __restrict nb = fluid_wall.row(i);
    const std::uint32_t m = fluid_wall.size(i), padded = fluid_wall.padded_size(i);
#pragma omp simd reduction(+ : ax, ay, drho, local, pw) reduction(max : mu_max)
    for (std::uint32_t q = 0; q < padded; ++q) {
      const std::uint32_t k = nb[q];
      const double rx = xi - WX[k], ry = yi - WY[k];
      const double r2 = rx * rx + ry * ry;
      const bool inside = q < m && r2 < support2 && r2 > 0.0;
      local += inside ? 1u : 0u;
      const double F_any = W.grad_over_r_inside(std::sqrt(r2));  // evaluated on every lane, then masked
      const double F = inside ? F_any : 0.0;
      // Continuity with the wall's prescribed velocity.
      drho += ((vxi - WVX[k]) * rx + (vyi - WVY[k]) * ry) * F;
      double coeff = pi_term + WPR[k];
      if constexpr (NoSlip) {
        const double vx = vxi - WVXV[k], vy = vyi - WVYV[k];
        const double vr = vx * rx + vy * ry;
        if constexpr (Visc == ViscosityModel::Artificial) {
          const double mu = h * vr / (r2 + eta2);
          const double pij = ArtificialViscosity::pi_ij(alpha, beta, mu, 0.5 * (ci + WC[k]), 0.5 * (rhoi + WRHO[k]));
          coeff += vr < 0.0 ? pij : 0.0;
          mu_max = std::max(mu_max, (inside && vr < 0.0) ? -mu : 0.0);
        }
        if constexpr (Visc == ViscosityModel::Laminar) {
          const double lam = four_nu * F * r2 / ((rhoi + WRHO[k]) * (r2 + eta2));
          ax += lam * vx;
          ay += lam * vy;
          if constexpr (Power) pw += lam * (vx * WVX[k] + vy * WVY[k]);
        }
      }
      ax -= coeff * F * rx;
      ay -= coeff * F * ry;
      if constexpr (Power) pw -= coeff * F * (rx * WVX[k] + ry * WVY[k]);
    }
    out.ax[i] += mw * ax;
    out.ay[i] += mw * ay;
    out.drho[i] += mw * drho;
    out.mu_max[i] = std::max(out.mu_max[i], mu_max);
    if constexpr (Power) power[i] += mw * pw;
    pairs += local;
  }
  return pairs;
}

}  // namespace sph
