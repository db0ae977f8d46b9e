#include "flume/wave_heights.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"
#include "waves/wavemaker.hpp"

namespace flume {

namespace {
// The records these analyses read: a regular wave from a piston (no trajectory).
bool regular_piston_wave(const WavemakerSpec& wm) {
  return wm.type == WavemakerSpec::Type::Piston && wm.trajectory_csv.empty() && wm.period_s > 0;
}
}  // namespace

SteadyWindow steady_window(const FlumeSpec& spec, std::size_t k) {
  const auto& wm = spec.wavemaker;
  const double cg = waves::dispersion(spec.depth_m, wm.period_s, spec.g_mps2()).group_celerity_mps;
  const double x = spec.gauges.at(k).x_m;
  return {x / cg + wm.ramp_periods * wm.period_s + wm.period_s, (2.0 * spec.length_m - x) / cg};
}

std::optional<SteadyWaveHeight> steady_wave_height(const FlumeSpec& spec, std::size_t k, const std::vector<double>& t,
                                                   const std::vector<double>& eta, std::string* reason) {
  const auto& wm = spec.wavemaker;
  auto fail = [&](const char* why) -> std::optional<SteadyWaveHeight> {
    if (reason) *reason = why;
    return std::nullopt;
  };
  if (!regular_piston_wave(wm)) return fail("not a regular piston wave");
  if (t.empty()) return fail("empty record");
  const auto w = waves::dispersion(spec.depth_m, wm.period_s, spec.g_mps2());
  const double x = spec.gauges.at(k).x_m, T = wm.period_s;
  const auto [from, reflected] = steady_window(spec, k);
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

WaveDecay wave_decay(const FlumeSpec& spec, const std::vector<double>& t, const std::vector<std::vector<double>>& eta) {
  WaveDecay d;
  if (!regular_piston_wave(spec.wavemaker)) return d;  // before the dispersion relation, which needs a period
  const auto w = waves::dispersion(spec.depth_m, spec.wavemaker.period_s, spec.g_mps2());
  double prev_phase = 0;
  for (std::size_t k = 0; k < spec.gauges.size() && k < eta.size(); ++k) {
    const auto h = steady_wave_height(spec, k, t, eta[k]);
    if (!h || h->periods < 2) continue;
    const auto an = waves::harmonic_analysis(t, eta[k], spec.wavemaker.period_s, h->t_from_s, h->t_to_s, 3);
    // Unwrap the phase along x: it grows by about k dx from gauge to gauge.
    double ph = an.phase[0];
    if (!d.x.empty()) {
      const double expect = prev_phase + w.k * (h->x_m - d.x.back());
      ph += 2 * std::numbers::pi * std::round((expect - ph) / (2 * std::numbers::pi));
    }
    prev_phase = ph;
    d.x.push_back(h->x_m);
    d.H.push_back(h->height_m);
    d.phase.push_back(ph);
    if (std::abs(h->x_m - w.wavelength_m) < 1e-6 * w.wavelength_m + 1e-9) d.H1_over_biesel = h->ratio;
  }
  if (d.x.size() < 3) return d;
  const double kappa = waves::exponential_decay_fit(d.x, d.H).kappa;   // H = H0 exp(-kappa x)
  const double k_sph = waves::least_squares_line(d.x, d.phase).slope;  // phase = k x + const
  d.decay_percent_per_L = 100.0 * (1.0 - std::exp(-kappa * w.wavelength_m));
  d.celerity_error_percent = 100.0 * (w.k / k_sph - 1.0);
  d.ok = true;
  return d;
}

SecondHarmonicAlongFlume second_harmonic_along_flume(const FlumeSpec& spec, const std::vector<double>& t,
                                                     const std::vector<std::vector<double>>& eta, double t_from_s,
                                                     int periods) {
  const auto& wm = spec.wavemaker;
  if (!regular_piston_wave(wm))
    throw std::invalid_argument("second harmonic along the flume: needs a regular piston wave");
  if (eta.size() != spec.gauges.size() || eta.size() < 2)
    throw std::invalid_argument("second harmonic along the flume: needs a record per gauge, two gauges at least");
  const double T = wm.period_s, t_to = t_from_s + periods * T;
  SecondHarmonicAlongFlume r;
  std::vector<double> phase;
  for (std::size_t g = 0; g < eta.size(); ++g) {
    const auto h = waves::harmonic_analysis(t, eta[g], T, t_from_s, t_to + 1e-9, 3);
    r.x.push_back(spec.gauges[g].x_m);
    r.first.push_back(h.amplitude[0]);
    r.second.push_back(h.amplitude[1]);
    phase.push_back(h.phase[1]);
    r.mean_first_m += h.amplitude[0] / eta.size();
  }
  const double g = spec.g_mps2(), omega = 2.0 * std::numbers::pi / T;
  const double k = waves::wavenumber(omega, spec.depth_m, g);
  r.k_bound = 2.0 * k;
  r.k_free = waves::wavenumber(2.0 * omega, spec.depth_m, g);
  const auto split = waves::split_second_harmonic(r.x, r.second, phase, r.k_bound, r.k_free);
  r.bound_m = split.bound_m;
  r.free_m = split.free_m;
  r.rms_residual_m = split.rms_residual_m;
  const double H = wm.stroke_m * waves::piston_height_over_stroke(k * spec.depth_m);
  const auto theory = waves::piston_second_order(spec.depth_m, T, H, g);
  r.theory_bound_m = theory.bound_second_harmonic_m;
  r.theory_free_first_order_m = theory.free_second_harmonic_m;
  return r;
}

}  // namespace flume
