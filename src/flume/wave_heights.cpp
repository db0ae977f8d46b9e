#include "flume/wave_heights.hpp"

#include <algorithm>
#include <cmath>

#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"
#include "waves/wavemaker.hpp"

namespace flume {

std::optional<SteadyWaveHeight> steady_wave_height(const FlumeSpec& spec, std::size_t k, const std::vector<double>& t,
                                                   const std::vector<double>& eta, std::string* reason) {
  const auto& wm = spec.wavemaker;
  auto fail = [&](const char* why) -> std::optional<SteadyWaveHeight> {
    if (reason) *reason = why;
    return std::nullopt;
  };
  if (wm.type != WavemakerSpec::Type::Piston || !wm.trajectory_csv.empty() || wm.period_s <= 0)
    return fail("not a regular piston wave");
  if (t.empty()) return fail("empty record");
  const auto w = waves::dispersion(spec.depth_m, wm.period_s, spec.g_mps2);
  const double x = spec.gauges.at(k).x_m, T = wm.period_s, cg = w.group_celerity_mps;
  const double from = x / cg + wm.ramp_periods * T + T;
  const double reflected = (2.0 * spec.length_m - x) / cg;
  const double to = std::min(t.back(), reflected);
  const int periods = static_cast<int>(std::floor((to - from) / T + 1e-9));
  if (periods < 1) return fail("no whole steady period before the record ends or the reflection arrives");
  const auto h = waves::harmonic_analysis(t, eta, T, from, from + periods * T, 3);
  const auto z = waves::zero_up_crossing_heights(t, eta, from, from + periods * T);
  SteadyWaveHeight r;
  r.gauge = spec.gauges[k].name;
  r.x_m = x;
  r.t_from_s = from;
  r.t_to_s = from + periods * T;
  r.periods = periods;
  r.height_m = 2.0 * h.amplitude[0];
  r.crossing_height_m = z.mean;
  r.biesel_height_m = wm.stroke_m * waves::piston_height_over_stroke(w.kh);
  r.ratio = r.height_m / r.biesel_height_m;
  return r;
}

}  // namespace flume
