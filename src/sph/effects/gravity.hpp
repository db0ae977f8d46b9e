// Gravity as a body force per unit mass, -g in y.
#pragma once
#include <string>
#include <string_view>
#include <tuple>

#include "base/constants.hpp"
#include "sph/effects/parameter.hpp"

namespace sph {

struct Gravity {
  double g = base::standard_gravity;  // [m/s^2]

  static constexpr std::string_view name = "gravity";
  static constexpr std::string_view summary = "gravity, -g in y";
  static constexpr auto parameters() {
    return std::tuple{number("g_mps2", &Gravity::g, 0, 1e3, "acceleration of gravity [m/s^2]", true)};
  }
  std::string label() const { return std::string(name); }
};

}  // namespace sph
