// An effect's parameters as JSON, from its declarations (sph/effects/parameter.hpp), with the
// values it reports beside them (reported()): summary.json and `sphflume presets`.
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <tuple>

#include "sph/effects.hpp"

namespace io {

namespace detail {
template <class E>
void put_parameter(nlohmann::json& j, const E& e, const sph::NumberParameter<E>& p) {
  j[std::string(p.key)] = e.*p.member;
}
template <class E>
void put_parameter(nlohmann::json& j, const E& e, const sph::OptionalNumberParameter<E>& p) {
  if (e.*p.member) j[std::string(p.key)] = *(e.*p.member);
}
template <class E, class V, std::size_t N>
void put_parameter(nlohmann::json& j, const E& e, const sph::ChoiceParameter<E, V, N>& p) {
  j[std::string(p.key)] = std::string(p.name_of(e.*p.member));
}
}  // namespace detail

// with_reported: also the values the effect reports beside its parameters (summary.json).
template <class E>
nlohmann::json effect_parameters_json(const E& e, bool with_reported = true) {
  nlohmann::json j = nlohmann::json::object();
  std::apply([&](const auto&... p) { (detail::put_parameter(j, e, p), ...); }, E::parameters());
  if constexpr (requires { e.reported(); })
    if (with_reported)
      for (const auto& [k, v] : e.reported()) j[std::string(k)] = v;
  return j;
}

// The same with each parameter's bounds and description, for `sphflume presets --json`.
template <class E>
nlohmann::json effect_parameter_docs(const E& e) {
  nlohmann::json out = nlohmann::json::array();
  const nlohmann::json values = effect_parameters_json(e, false);
  auto doc = [&](const auto& p) {
    nlohmann::json d{{"key", std::string(p.key)}, {"doc", std::string(p.doc)}};
    if (values.contains(std::string(p.key))) d["default"] = values[std::string(p.key)];
    if constexpr (requires { p.lo; }) { d["min"] = p.lo; d["max"] = p.hi; d["min_excluded"] = p.lo_open; }
    if constexpr (requires { p.options; }) {
      nlohmann::json o = nlohmann::json::array();
      for (const auto& [n, v] : p.options) o.push_back(std::string(n));
      d["options"] = o;
    }
    out.push_back(d);
  };
  std::apply([&](const auto&... p) { (doc(p), ...); }, E::parameters());
  return out;
}

}  // namespace io
