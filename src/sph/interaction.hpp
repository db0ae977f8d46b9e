// The fluid-fluid pair loop, a gather: each particle i sums over its neighbours j in the
// fixed order of the sorted cells, so the result does not depend on the thread count.
// Kernel and the optional artificial viscosity are template parameters: an effect the
// scene did not ask for is absent from the machine code.
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "sph/effects.hpp"
#include "sph/neighbour_grid.hpp"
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

// Neighbours of one particle within the support; about 20 at h = 1.2 dx, 60 at h = 2 dx with
// the Gaussian's 3h support. A particle with more means the fluid has collapsed.
constexpr std::uint32_t max_neighbours = 512;

template <class Kernel, ViscosityModel Visc, bool WithDiffusion>
std::uint64_t fluid_pair_pass(const Kernel& W, const NeighbourGrid& grid, std::size_t n,
                              const RateInputs& in, const RateOutputs& out) {
  const double support2 = W.support() * W.support();
  std::uint64_t pairs = 0;
  bool overflow = false;
#pragma omp parallel for schedule(static) reduction(+ : pairs) reduction(|| : overflow)
  for (std::size_t i = 0; i < n; ++i) {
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
    // Two phases per particle: collect the neighbours inside the support (a branch-free
    // compress over the candidate ranges), then evaluate the pair terms on them only, in
    // the same order. i itself (r = 0) and coincident particles contribute nothing.
    std::uint32_t nb[max_neighbours];
    std::uint32_t m = 0;
    grid.for_each_candidate_range(xi, yi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j) {
        const double rx = xi - X[j], ry = yi - Y[j];
        const double r2 = rx * rx + ry * ry;
        nb[m] = j;
        m += (r2 < support2 && r2 > 0.0 && m < max_neighbours - 1) ? 1u : 0u;
      }
    });
#pragma omp simd reduction(+ : ax, ay, drho) reduction(max : mu_max)
    for (std::uint32_t k = 0; k < m; ++k) {
      const std::uint32_t j = nb[k];
      const double rx = xi - X[j], ry = yi - Y[j];  // r_ij
      const double r2 = rx * rx + ry * ry;
      const double F = W.grad_over_r_inside(std::sqrt(r2));  // grad_i W_ij = F r_ij
      const double vx = vxi - VX[j], vy = vyi - VY[j];        // v_ij
      const double vr = vx * rx + vy * ry;
      drho += vr * F;  // continuity: drho_i/dt = sum_j m_j v_ij . grad_i W_ij
      if constexpr (WithDiffusion) {
        // delta-SPH: (2 delta h c0) V_j (rho_i - rho_j - (rho_H,i - rho_H,j)) F r^2 / (r^2 + eta^2); m_j applied below
        drho += diffusion / RHO[j] * ((rhoi - RHO[j]) - (rhoh_i - RH[j])) * F * r2 / (r2 + eta2);
      }
      double coeff = pi_term + PR[j];  // p_i/rho_i^2 + p_j/rho_j^2
      if constexpr (Visc == ViscosityModel::Artificial) {
        const double mu = h * vr / (r2 + eta2);
        const double pij = ArtificialViscosity::pi_ij(alpha, beta, mu, 0.5 * (ci + C[j]), 0.5 * (rhoi + RHO[j]));
        coeff += vr < 0.0 ? pij : 0.0;
        mu_max = std::max(mu_max, vr < 0.0 ? -mu : 0.0);
      }
      ax -= coeff * F * rx;  // momentum: dv_i/dt = -sum_j m_j (...) grad_i W_ij
      ay -= coeff * F * ry;
      if constexpr (Visc == ViscosityModel::Laminar) {
        // Morris et al. (1997), Lo & Shao (2002): + m_j 4 nu F r^2 / ((rho_i + rho_j)(r^2 + eta^2)) v_ij
        const double lam = four_nu * F * r2 / ((rhoi + RHO[j]) * (r2 + eta2));
        ax += lam * vx;
        ay += lam * vy;
      }
    }
    if (m >= max_neighbours - 1) overflow = true;
    local = m;
    out.ax[i] = in.mass * ax;
    out.ay[i] = in.mass * ay;
    out.drho[i] = in.mass * drho;
    out.mu_max[i] = mu_max;
    pairs += local;
  }
  if (overflow) throw std::runtime_error("fluid_pair_pass: a particle has more than 511 neighbours (collapsed fluid)");
  return pairs;
}

// Energy equation pass (thesis eq. for de/dt); run only when the scene asks for it.
template <class Kernel>
void energy_pass(const Kernel& W, const NeighbourGrid& grid, std::size_t n,
                 const RateInputs& in, bool with_viscosity, double* de) {
  const double support2 = W.support() * W.support();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = in.x[i], yi = in.y[i], vxi = in.vx[i], vyi = in.vy[i];
    double sum = 0;
    grid.for_each_candidate_range(xi, yi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j) {
        const double rx = xi - in.x[j], ry = yi - in.y[j];
        const double r2 = rx * rx + ry * ry;
        if (r2 >= support2 || j == i) continue;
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
    });
    de[i] = 0.5 * in.mass * sum;
  }
}

// Lennard-Jones wall pass (Monaghan 1994): fluid particle i is pushed away from every wall
// particle closer than r0. Adds to ax, ay.
inline void lennard_jones_pass(const LennardJonesWall& lj, const NeighbourGrid& wall_grid,
                               const WallParticles& w, std::size_t n, const double* x,
                               const double* y, double* ax, double* ay) {
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i];
    double fx = 0, fy = 0;
    wall_grid.for_each_candidate_range(xi, yi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t k = b; k < e; ++k) {
        const double rx = xi - w.x[k], ry = yi - w.y[k];
        const double F = lj.factor(rx * rx + ry * ry);
        fx += F * rx;
        fy += F * ry;
      }
    });
    ax[i] += fx;
    ay[i] += fy;
  }
}

}  // namespace sph
