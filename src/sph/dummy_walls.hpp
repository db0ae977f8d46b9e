// Dummy-particle walls (Adami, Hu & Adams 2012): the two passes of the wall model.
//  1. wall_pressure_pass: each wall particle gathers the fluid inside its support and takes
//     the extrapolated pressure (eq. 27, with the body's acceleration) and its Tait density;
//     with no slip, also the mirrored velocity 2 v_w - v_hat_w for the viscous terms (eq. 23).
//  2. fluid_wall_pass: each fluid particle gathers the wall particles inside its support and
//     adds their continuity, pressure-gradient and (with no slip) viscous terms, exactly the
//     fluid-fluid pair terms with the wall's mass, density and pressure.
// Both are gathers in the fixed order of the sorted cells: the sums do not depend on the
// thread count.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sph/effects.hpp"
#include "sph/eos.hpp"
#include "sph/interaction.hpp"
#include "sph/neighbour_grid.hpp"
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
void wall_pressure_pass(const Kernel& W, const NeighbourGrid& fluid_grid, const TaitEOS& eos,
                        const WallPressureInputs& in, WallParticles& w) {
  const double support2 = W.support() * W.support();
  const std::size_t nw = w.size();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nw; ++k) {
    const double xk = w.x[k], yk = w.y[k];
    double sw = 0, spw = 0, srx = 0, sry = 0, svx = 0, svy = 0;
    fluid_grid.for_each_candidate_range(xk, yk, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t f = b; f < e; ++f) {
        const double rx = xk - in.x[f], ry = yk - in.y[f];  // r_wf
        const double r2 = rx * rx + ry * ry;
        if (r2 >= support2) continue;
        const double Wk = W.W(std::sqrt(r2));
        sw += Wk;
        spw += in.p[f] * Wk;
        srx += in.rho[f] * rx * Wk;
        sry += in.rho[f] * ry * Wk;
        svx += in.vx[f] * Wk;
        svy += in.vy[f] * Wk;
      }
    });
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

// Adds the wall terms to the fluid rates; returns the wall neighbours counted.
template <class Kernel, ViscosityModel Visc>
std::uint64_t fluid_wall_pass(const Kernel& W, const NeighbourGrid& wall_grid, const WallParticles& w,
                              std::size_t n, const RateInputs& in, bool no_slip, const RateOutputs& out) {
  const double support2 = W.support() * W.support();
  const double mw = w.mass, h = in.h, eta2 = in.eta2;
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = in.x[i], yi = in.y[i], vxi = in.vx[i], vyi = in.vy[i];
    const double pi_term = in.p_over_rho2[i], rhoi = in.rho[i], ci = in.c[i];
    double ax = 0, ay = 0, drho = 0, mu_max = 0;
    std::uint64_t local = 0;
    wall_grid.for_each_candidate_range(xi, yi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t k = b; k < e; ++k) {
        const double rx = xi - w.x[k], ry = yi - w.y[k];
        const double r2 = rx * rx + ry * ry;
        if (r2 >= support2 || r2 <= 0.0) continue;
        ++local;
        const double F = W.grad_over_r_inside(std::sqrt(r2));
        // Continuity with the wall's prescribed velocity.
        drho += ((vxi - w.vx[k]) * rx + (vyi - w.vy[k]) * ry) * F;
        double coeff = pi_term + w.p_over_rho2[k];
        if (no_slip) {
          const double vx = vxi - w.vx_visc[k], vy = vyi - w.vy_visc[k];
          const double vr = vx * rx + vy * ry;
          if constexpr (Visc == ViscosityModel::Artificial) {
            const double mu = h * vr / (r2 + eta2);
            if (vr < 0.0) {
              coeff += ArtificialViscosity::pi_ij(in.av.alpha, in.av.beta, mu, 0.5 * (ci + w.c[k]),
                                                  0.5 * (rhoi + w.rho[k]));
              mu_max = std::max(mu_max, -mu);
            }
          }
          if constexpr (Visc == ViscosityModel::Laminar) {
            const double lam = 4.0 * in.nu * F * r2 / ((rhoi + w.rho[k]) * (r2 + eta2));
            ax += lam * vx;
            ay += lam * vy;
          }
        }
        ax -= coeff * F * rx;
        ay -= coeff * F * ry;
      }
    });
    out.ax[i] += mw * ax;
    out.ay[i] += mw * ay;
    out.drho[i] += mw * drho;
    out.mu_max[i] = std::max(out.mu_max[i], mu_max);
    pairs += local;
  }
  return pairs;
}

}  // namespace sph
