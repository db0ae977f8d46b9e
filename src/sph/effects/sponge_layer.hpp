// Sponge layer: velocity relaxation over a zone x_start < x < x_end, applied after each step
// as v <- v exp(-dt sigma(x)), sigma = sigma_max s^2 (3 - 2 s) with s = (x - x_start)/(x_end - x_start)
// (a smooth ramp, zero slope at both ends, so the zone's start reflects little). A scene asks
// for it as its absorber ([absorber] type = "sponge"), not in physics.effects.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "sph/particles.hpp"

namespace sph {

struct SpongeLayer {
  double x_start_m = 0, x_end_m = 0;
  double sigma_max_per_s = 0;

  static constexpr std::string_view name = "sponge_layer";
  static constexpr std::string_view summary = "velocity-relaxation sponge layer (the [absorber] of type sponge)";
  static constexpr bool listed_in_physics = false;  // set by the flume from [absorber]
  static constexpr auto parameters() { return std::tuple{}; }
  std::string label() const { return std::string(name); }
  // Reported (summary.json).
  std::vector<std::pair<std::string_view, double>> reported() const {
    return {{"x_start_m", x_start_m}, {"x_end_m", x_end_m}, {"strength_per_s", sigma_max_per_s}};
  }

  double sigma(double x) const {
    if (x <= x_start_m) return 0.0;
    const double s = std::min(1.0, (x - x_start_m) / (x_end_m - x_start_m));
    return sigma_max_per_s * s * s * (3.0 - 2.0 * s);
  }
  // The per-step pass.
  void pass(double dt, FluidParticles& f) const {
    const std::size_t n = f.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double sig = sigma(f.x[i]);
      if (sig > 0) {
        const double damp = std::exp(-dt * sig);
        f.vx[i] *= damp;
        f.vy[i] *= damp;
      }
    }
  }
};

}  // namespace sph
