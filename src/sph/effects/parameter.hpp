// A scene parameter of an effect, declared beside the effect: its key in the effect's
// [physics.<effect>] table, the member it sets, its bounds and a line for the user. The one
// default is the member's initialiser in the effect's struct; the scene reader
// (src/io/scene_physics.cpp), `sphflume presets` and summary.json all read these declarations,
// so a parameter is written down once.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace sph {

// A real number in [lo, hi] (lo excluded when lo_open).
template <class E>
struct NumberParameter {
  std::string_view key;
  double E::*member;
  double lo, hi;
  bool lo_open;
  std::string_view doc;
};

// A number whose default depends on the scene (resolved when the flume is built); unset here.
template <class E>
struct OptionalNumberParameter {
  std::string_view key;
  std::optional<double> E::*member;
  double lo, hi;
  bool lo_open;
  std::string_view doc;
};

// One of a few named options, stored as an enum (or a bool).
template <class E, class Value, std::size_t N>
struct ChoiceParameter {
  std::string_view key;
  Value E::*member;
  std::array<std::pair<std::string_view, Value>, N> options;
  std::string_view doc;
  std::string_view name_of(Value v) const {
    for (const auto& [n, o] : options)
      if (o == v) return n;
    return "?";
  }
};

template <class E>
constexpr NumberParameter<E> number(std::string_view key, double E::*m, double lo, double hi, std::string_view doc,
                                    bool lo_open = false) {
  return {key, m, lo, hi, lo_open, doc};
}
template <class E>
constexpr OptionalNumberParameter<E> optional_number(std::string_view key, std::optional<double> E::*m, double lo,
                                                     double hi, std::string_view doc, bool lo_open = false) {
  return {key, m, lo, hi, lo_open, doc};
}
template <class E, class Value, std::size_t N>
constexpr ChoiceParameter<E, Value, N> choice(std::string_view key, Value E::*m,
                                              const std::pair<std::string_view, Value> (&options)[N],
                                              std::string_view doc) {
  ChoiceParameter<E, Value, N> c{key, m, {}, doc};
  for (std::size_t k = 0; k < N; ++k) c.options[k] = options[k];
  return c;
}

}  // namespace sph
