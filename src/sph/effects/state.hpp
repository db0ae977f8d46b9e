// The particle arrays an effect owns (its state): what a checkpoint saves for it after the
// state every run has, in registry order, and checks on loading against what the scene builds.
// An effect with state declares
//   template <class Fluid, class Walls> auto state_fields(Fluid& f, Walls& w) const;
// returning the fields (Fluid and Walls const when saving).
#pragma once
#include <cstddef>
#include <type_traits>
#include <vector>

namespace sph {

template <class Vector>
struct StateField {
  const char* what;   // names it in a checkpoint's error ("energy fields")
  Vector* values;
  std::size_t size;   // the values the scene builds
};

// The vector type of a member of particles that may be const.
template <class Particles>
using StateVector = std::conditional_t<std::is_const_v<Particles>, const std::vector<double>, std::vector<double>>;

// fn(field) for every state field of the listed effects, in registry order.
template <class Effects, class Fluid, class Walls, class Fn>
void for_each_state_field(const Effects& effects, Fluid& f, Walls& w, Fn&& fn) {
  effects.for_each([&](const auto& e) {
    if constexpr (requires { e->state_fields(f, w); })
      if (e)
        for (const auto& field : e->state_fields(f, w)) fn(field);
  });
}

}  // namespace sph
