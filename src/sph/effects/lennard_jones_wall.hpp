// Lennard-Jones repulsive boundary force (Monaghan 1994), thesis eq. for the wall force,
// per unit mass of the fluid particle:
//   f(r) = D [(r0/r)^p1 - (r0/r)^p2] r_vec / r^2  for r < r0, else 0, p1 = 4, p2 = 2,
// with r_vec from the wall particle to the fluid particle.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "sph/effects/parameter.hpp"
#include "sph/effects/scales.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace sph {

struct LennardJonesWall {
  // D [m^2/s^2]. Monaghan (1994) asks for D of the order of the largest squared velocity;
  // by default D = strength_factor g d, 5 g d as in SPHysics for waves and dam breaks, which
  // holds the bottom layer up against the weight of the column at rest. A backstop behind
  // dummy walls (cutoff_ratio < 1) needs less: the dummy walls carry the column.
  std::optional<double> D;
  double r0 = 0.0;  // cut-off distance [m]: cutoff_ratio x the initial particle spacing (resolve())
  double cutoff_ratio = 1.0;
  double strength_factor = 5.0;
  static constexpr int p1 = 4, p2 = 2;

  static constexpr std::string_view name = "lennard_jones_wall";
  static constexpr std::string_view summary = "Monaghan (1994) Lennard-Jones repulsive wall force";
  static constexpr auto parameters() {
    return std::tuple{optional_number("strength_m2ps2", &LennardJonesWall::D, 0, std::numeric_limits<double>::infinity(),
                                      "strength D [m^2/s^2] (default strength_factor g depth)", true),
                      number("strength_factor", &LennardJonesWall::strength_factor, 0.01, 100,
                             "D / (g depth) when strength_m2ps2 is not given [-]"),
                      number("cutoff_ratio", &LennardJonesWall::cutoff_ratio, 0.1, 2, "r0 / dx [-]")};
  }
  std::string label() const { return std::string(name); }
  // Reported beside the parameters (summary.json).
  std::vector<std::pair<std::string_view, double>> reported() const { return {{"r0_m", r0}, {"p1", p1}, {"p2", p2}}; }
  void resolve(const FlumeScales& s) {
    if (!D) D = strength_factor * s.g_mps2 * s.depth_m;
    r0 = cutoff_ratio * s.spacing_m;
  }

  // F such that a_i += F (x_i - x_wall), for 0 < r < r0: D [(r0/r)^4 - (r0/r)^2] / r^2
  // (scalars in, so the pass vectorises).
  static double factor_inside(double D, double r02, double r2) {
    const double s2 = r02 / r2;  // (r0/r)^2
    return D * (s2 * s2 - s2) / r2;
  }

  // The pass (a gather over each fluid particle's wall neighbours): adds to ax, ay. With Power,
  // also adds to power[i] the rate of work per unit mass the walls do on i, sum_k f_ik . v_k
  // (zero from walls at rest): a moving paddle's work on the water, for the energy audit.
  template <bool Power = false>
  void pass(const NeighbourList& wall_list, const WallParticles& w, std::size_t n, const double* x, const double* y,
            double* ax, double* ay, double* power = nullptr) const;
};

template <bool Power>
void LennardJonesWall::pass(const NeighbourList& wall_list, const WallParticles& w, std::size_t n, const double* x,
                            const double* y, double* ax, double* ay, double* power) const {
  const double r02 = r0 * r0, strength = *D;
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
      const bool inside = (k < m) & (r2 < r02) & (r2 > 0.0);
      const double F = inside ? factor_inside(strength, r02, inside ? r2 : r02) : 0.0;  // on every lane, then masked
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
