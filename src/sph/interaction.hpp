// The fluid-fluid pair loop, a gather: each particle i sums over its neighbours j in the
// fixed order of its Verlet-list row, so the result does not depend on the thread count.
// Kernel and the optional artificial viscosity are template parameters: an effect the
// scene did not ask for is absent from the machine code.
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "sph/effects.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace sph {

enum class ViscosityModel { None, Artificial, Laminar };

struct RateInputs {
  const double *x, *y, *vx, *vy, *rho, *p_over_rho2, *c;
  double mass, h, eta2;
  ArtificialViscosity av;
  double nu = 0;              // laminar kinematic viscosity [m^2/s]
  double diffusion = 0;       // 2 delta h c0 of the density diffusion [m^2/s]
  const double* rho_h = nullptr;  // hydrostatic density per particle (Fourtakas), or all rho0
};
struct RateOutputs {
  double *ax, *ay, *drho, *mu_max;
};

// The fluid-fluid pass over the Verlet list (neighbour_list.hpp): every entry of a row is
// evaluated as one SIMD lane; padding (k >= size), candidates beyond the support and
// coincident particles get F = 0, so they add nothing. Returns the pairs inside the support.
template <class Kernel, ViscosityModel Visc, bool WithDiffusion>
std::uint64_t fluid_pair_pass(const Kernel& kernel, const NeighbourList& list, std::size_t n,
                              const RateInputs& in, const RateOutputs& out) {
  const double support2 = kernel.support() * kernel.support();
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::size_t i = 0; i < n; ++i) {
    const Kernel W = kernel;  // a private copy: its constants stay in registers (not loads through the shared pointer)
    const double xi = in.x[i], yi = in.y[i], vxi = in.vx[i], vyi = in.vy[i];
    const double pi_term = in.p_over_rho2[i], rhoi = in.rho[i], ci = in.c[i];
    double ax = 0, ay = 0, drho = 0, mu_max = 0;
    std::uint64_t local = 0;
    const double *__restrict X = in.x, *__restrict Y = in.y, *__restrict VX = in.vx, *__restrict VY = in.vy;
    const double *__restrict PR = in.p_over_rho2, *__restrict C = in.c, *__restrict RHO = in.rho;
    const double h = in.h, eta2 = in.eta2, alpha = in.av.alpha, beta = in.av.beta;
    const double four_nu = 4.0 * in.nu, diffusion = in.diffusion;
    const double *__restrict RH = in.rho_h;
    const double rhoh_i = WithDiffusion ? RH[i] : 0.0;
    const std::uint32_t* __restrict nb = list.row(i);
    const std::uint32_t m = list.size(i), padded = list.padded_size(i);
#pragma omp simd reduction(+ : ax, ay, drho, local) reduction(max : mu_max)
    for (std::uint32_t k = 0; k < padded; ++k) {
      const std::uint32_t j = nb[k];
      const double rx = xi - X[j], ry = yi - Y[j];  // r_ij
      const double r2 = rx * rx + ry * ry;
      const bool inside = k < m && r2 < support2 && r2 > 0.0;
      local += inside ? 1u : 0u;
      const double F_any = W.grad_over_r_inside(std::sqrt(r2));  // evaluated on every lane, then masked
      const double F = inside ? F_any : 0.0;                     // grad_i W_ij = F r_ij
      const double vx = vxi - VX[j], vy = vyi - VY[j];                     // v_ij
      const double vr = vx * rx + vy * ry;
      drho += vr * F;  // continuity: drho_i/dt = sum_j m_j v_ij . grad_i W_ij
      // One division for all the denominators the scene's terms need (r^2 + eta^2, rho_j,
      // rho_i + rho_j), as 1/a = bc/(abc): divisions are the slowest operation of the loop.
      constexpr bool uses_r2e = WithDiffusion || Visc != ViscosityModel::None;
      constexpr bool uses_rho_j = WithDiffusion, uses_rho_sum = Visc != ViscosityModel::None;
      const double rho_j = RHO[j];
      const double a = uses_r2e ? r2 + eta2 : 1.0, b = uses_rho_j ? rho_j : 1.0, c = uses_rho_sum ? rhoi + rho_j : 1.0;
      const double inv_abc = 1.0 / (a * b * c);
      const double inv_r2e = b * c * inv_abc, inv_rho_j = a * c * inv_abc, inv_rho_sum = a * b * inv_abc;
      if constexpr (WithDiffusion) {
        // delta-SPH: (2 delta h c0) V_j (rho_i - rho_j - (rho_H,i - rho_H,j)) F r^2 / (r^2 + eta^2); m_j applied below
        drho += diffusion * inv_rho_j * ((rhoi - rho_j) - (rhoh_i - RH[j])) * F * r2 * inv_r2e;
      }
      double coeff = pi_term + PR[j];  // p_i/rho_i^2 + p_j/rho_j^2
      if constexpr (Visc == ViscosityModel::Artificial) {
        const double mu = h * vr * inv_r2e;
        // Pi_ij with 1/rho_ij = 2/(rho_i + rho_j)
        const double pij = ArtificialViscosity::pi_ij_times_rho(alpha, beta, mu, 0.5 * (ci + C[j])) * 2.0 * inv_rho_sum;
        coeff += vr < 0.0 ? pij : 0.0;
        mu_max = std::max(mu_max, (inside && vr < 0.0) ? -mu : 0.0);
      }
      ax -= coeff * F * rx;  // momentum: dv_i/dt = -sum_j m_j (...) grad_i W_ij
      ay -= coeff * F * ry;
      if constexpr (Visc == ViscosityModel::Laminar) {
        // Morris et al. (1997), Lo & Shao (2002): + m_j 4 nu F r^2 / ((rho_i + rho_j)(r^2 + eta^2)) v_ij
        const double lam = four_nu * F * r2 * inv_rho_sum * inv_r2e;
        ax += lam * vx;
        ay += lam * vy;
      }
    }
    out.ax[i] = in.mass * ax;
    out.ay[i] = in.mass * ay;
    out.drho[i] = in.mass * drho;
    out.mu_max[i] = mu_max;
    pairs += local;
  }
  return pairs;
}

// Energy equation pass (thesis eq. for de/dt); run only when the scene asks for it.
template <class Kernel>
void energy_pass(const Kernel& W, const NeighbourList& list, std::size_t n,
                 const RateInputs& in, bool with_viscosity, double* de) {
  const double support2 = W.support() * W.support();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = in.x[i], yi = in.y[i], vxi = in.vx[i], vyi = in.vy[i];
    double sum = 0;
    const std::uint32_t* nb = list.row(i);
    for (std::uint32_t k = 0; k < list.size(i); ++k) {
      const std::uint32_t j = nb[k];
      const double rx = xi - in.x[j], ry = yi - in.y[j];
      const double r2 = rx * rx + ry * ry;
      if (r2 >= support2) continue;
      const double F = W.grad_over_r(std::sqrt(r2));
      const double vr = (vxi - in.vx[j]) * rx + (vyi - in.vy[j]) * ry;
      double coeff = in.p_over_rho2[i] + in.p_over_rho2[j];
      if (with_viscosity && vr < 0.0) {
        const double mu = in.h * vr / (r2 + in.eta2);
        coeff += ArtificialViscosity::pi_ij(in.av.alpha, in.av.beta, mu,
                                            0.5 * (in.c[i] + in.c[j]),
                                            0.5 * (in.rho[i] + in.rho[j]));
      }
      sum += coeff * vr * F;
    }
    de[i] = 0.5 * in.mass * sum;
  }
}

// Lennard-Jones wall pass (Monaghan 1994): fluid particle i is pushed away from every wall
// particle closer than r0. Adds to ax, ay. With Power, also writes power[i], the rate of work
// per unit mass the walls do on i, sum_k f_ik . v_k (zero from walls at rest): a moving
// paddle's work on the water, for the energy audit.
template <bool Power = false>
void lennard_jones_pass(const LennardJonesWall& lj, const NeighbourList& wall_list,
                        const WallParticles& w, std::size_t n, const double* x,
                        const double* y, double* ax, double* ay, double* power = nullptr) {
  const double r02 = lj.r0 * lj.r0, D = lj.D;
  const double *__restrict WX = w.x.data(), *__restrict WY = w.y.data();
  const double *__restrict WVX = w.vx.data(), *__restrict WVY = w.vy.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i];
    double fx = 0, fy = 0, pw = 0;
    const std::uint32_t* __restrict nb = wall_list.row(i);
    const std::uint32_t m = wall_list.size(i), padded = wall_list.padded_size(i);
#pragma omp simd reduction(+ : fx, fy, pw)
    for (std::uint32_t k = 0; k < padded; ++k) {
      const std::uint32_t j = nb[k];
      const double rx = xi - WX[j], ry = yi - WY[j];
      const double r2 = rx * rx + ry * ry;
      const bool inside = k < m && r2 < r02 && r2 > 0.0;
      const double r2s = inside ? r2 : r02;
      const double s2 = r02 / r2s;  // (r0/r)^2
      const double F = inside ? D * (s2 * s2 - s2) / r2s : 0.0;  // LennardJonesWall::factor
      fx += F * rx;
      fy += F * ry;
      if constexpr (Power) pw += F * (rx * WVX[j] + ry * WVY[j]);
    }
    ax[i] += fx;
    ay[i] += fy;
    if constexpr (Power) power[i] += pw;
  }
}

}  // namespace sph
