// The physics a scene can switch on, each a small unit named after its paper.
// Every effect here is optional: when a scene does not list it, it is not instantiated in
// the pair loop (see interaction.hpp), not allocated and not written.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sph {

// Monaghan & Gingold (1983) artificial viscosity, thesis eq. for Pi_ij:
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  if v_ij . r_ij < 0, else 0,
//   mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2), eta^2 = 0.01 h^2,
// with c_ij and rho_ij the pair means.
struct ArtificialViscosity {
  double alpha = 0.01;  // linear (bulk) coefficient [-]
  double beta = 0.0;    // quadratic (von Neumann-Richtmyer) coefficient [-]
  static constexpr std::string_view name = "artificial_viscosity";
  // Returns Pi_ij [m^5/(kg s^2)]; mu is mu_ij [m/s] for the time-step control.
  static double pi_ij(double alpha, double beta, double mu, double c_ij, double rho_ij) {
    return pi_ij_times_rho(alpha, beta, mu, c_ij) / rho_ij;
  }
  // rho_ij Pi_ij, for loops that multiply by a reciprocal they share with other terms.
  static double pi_ij_times_rho(double alpha, double beta, double mu, double c_ij) {
    return -alpha * c_ij * mu + beta * mu * mu;
  }
};

// Lennard-Jones repulsive boundary force (Monaghan 1994), thesis eq. for the wall force,
// per unit mass of the fluid particle:
//   f(r) = D [(r0/r)^p1 - (r0/r)^p2] r_vec / r^2  for r < r0, else 0, p1 = 4, p2 = 2.
struct LennardJonesWall {
  double D = 0.0;   // strength [m^2/s^2]; default 5 g depth (set by the flume)
  double r0 = 0.0;  // cut-off distance [m]; default the initial particle spacing
  static constexpr int p1 = 4, p2 = 2;
  static constexpr std::string_view name = "lennard_jones_wall";
  // Force factor F such that a_i += F * (x_i - x_wall); zero beyond r0.
  double factor(double r2) const {
    if (r2 >= r0 * r0 || r2 <= 0.0) return 0.0;
    const double s2 = r0 * r0 / r2;  // (r0/r)^2
    return D * (s2 * s2 - s2) / r2;
  }
};

// Dummy-particle walls with pressure (Adami, Hu & Adams 2012, eqs. 27-28): several layers
// of wall particles, covering the kernel support, take the pressure extrapolated from the
// fluid around them,
//   p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf,  r_wf = x_w - x_f,
// (clamped at zero, so walls push and never pull), and the density of that pressure from the
// Tait EOS. Fluid particles then see them as neighbours in the continuity and momentum
// equations with the wall's prescribed velocity. Free slip by default; no slip gives the
// viscous terms the wall velocity 2 v_w - v_hat_w, v_hat_w the Shepard-averaged fluid velocity
// (Adami et al. eq. 23).
struct DummyParticleWalls {
  bool no_slip = false;
  static constexpr std::string_view name = "dummy_particle_walls";
};

// Particle shifting (Lind, Xu, Stansby & Rogers 2012, eq. 13, with the coefficient of Skillen
// et al. 2013): after each step every particle moves by
//   dr_i = -A h |v_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij  (fluid and wall particles),
// towards lower particle concentration, which keeps the distribution regular. Particles at the
// free surface (divergence of position sum_j V_j r_ji . grad_i W_ij below surface_threshold;
// 2 inside the fluid in 2-D) are not shifted, so the surface is not smeared out.
struct ParticleShifting {
  double A = 2.0;                  // [-]
  double surface_threshold = 1.5;  // [-]
  static constexpr std::string_view name = "particle_shifting";
};

// Energy equation (thesis eq. for de/dt), for the specific internal energy:
//   de_i/dt = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij.
// With the barotropic Tait EOS it feeds back into nothing; it is integrated and reported.
struct EnergyEquation {
  static constexpr std::string_view name = "energy";
};

// Laminar viscosity (Morris, Fox & Zhu 1997, in the form of Lo & Shao 2002):
//   dv_i/dt += sum_j m_j 4 nu (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r_ij^2 + eta^2)) v_ij.
// The alternative to the artificial viscosity; a scene takes one or the other.
struct LaminarViscosity {
  double nu = 1e-6;  // kinematic viscosity [m^2/s]
  static constexpr std::string_view name = "laminar_viscosity";
};

// Density diffusion (delta-SPH): drho_i/dt += delta h c0 Laplacian(rho), the Laplacian in
// Brookshaw's form 2 sum_j V_j (rho_i - rho_j) (r_ij . grad_i W_ij) / (r_ij^2 + eta^2).
// Molteni & Colagrossi (2009) diffuse the whole density; Fourtakas et al. (2019) only its
// departure from the hydrostatic profile rho_H(y) = rho0 (1 + rho0 g (y_s - y) / B)^(1/gamma),
// so a still tank stays hydrostatic near its free surface and bed.
struct DensityDiffusion {
  enum class Variant { MolteniColagrossi, Fourtakas } variant = Variant::Fourtakas;
  double delta = 0.1;                // [-]
  double still_level_m = 0.0;        // y_s of the hydrostatic profile (Fourtakas)
  static constexpr std::string_view name = "density_diffusion";
};

// Sponge layer: velocity relaxation over a zone x_start < x < x_end, applied after each step
// as v <- v exp(-dt sigma(x)), sigma = sigma_max s^2 (3 - 2 s) with s = (x - x_start)/(x_end - x_start)
// (a smooth ramp, zero slope at both ends, so the zone's start reflects little).
struct SpongeLayer {
  double x_start_m = 0, x_end_m = 0;
  double sigma_max_per_s = 0;
  static constexpr std::string_view name = "sponge_layer";
  double sigma(double x) const {
    if (x <= x_start_m) return 0.0;
    const double s = std::min(1.0, (x - x_start_m) / (x_end_m - x_start_m));
    return sigma_max_per_s * s * s * (3.0 - 2.0 * s);
  }
};

// Gravity as a body force per unit mass, -g in y.
struct Gravity {
  double g = 9.81;  // [m/s^2]
  static constexpr std::string_view name = "gravity";
};

}  // namespace sph
