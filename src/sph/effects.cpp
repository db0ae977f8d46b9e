#include "sph/effects.hpp"

namespace sph {

std::vector<std::string> physics_effect_names() {
  std::vector<std::string> names;
  EffectSet{}.for_each([&](const auto& e) {
    using E = typename std::decay_t<decltype(e)>::value_type;
    if constexpr (listed_in_physics<E>()) names.emplace_back(E::name);
  });
  return names;
}

}  // namespace sph
