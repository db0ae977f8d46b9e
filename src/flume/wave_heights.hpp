// Wave height at a gauge over the steady part of a regular piston-wave record, compared
// with Biesel's linear theory. The steady window starts one period after the ramped front
// has passed (front at the group celerity) and ends when the wave reflected by the far wall
// can arrive, or at the end of the record.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "flume/flume_spec.hpp"

namespace flume {

struct SteadyWaveHeight {
  std::string gauge;
  double x_m;
  double t_from_s, t_to_s;     // window used (whole periods)
  int periods;
  double height_m;             // 2 x first-harmonic amplitude
  double crossing_height_m;    // mean zero-up-crossing height in the same window
  double biesel_height_m;
  double ratio;                // height / Biesel
};

// The steady window of a regular piston wave at gauge k: from one period after the ramped front
// has passed (front at the group celerity) to when the far wall's reflection can arrive.
struct SteadyWindow { double from_s, reflected_s; };
SteadyWindow steady_window(const FlumeSpec& spec, std::size_t gauge);

// Empty when the record holds no whole steady period at that gauge (reason says why).
std::optional<SteadyWaveHeight> steady_wave_height(const FlumeSpec& spec, std::size_t gauge,
                                                   const std::vector<double>& t,
                                                   const std::vector<double>& eta, std::string* reason = nullptr);

// Decay of a regular wave along a row of gauges: the steady first-harmonic height at each
// gauge fitted as H = H0 exp(-kappa x) (decay per wavelength 1 - exp(-kappa L)), the phase
// unwrapped along x and fitted as k x + const (celerity error omega/k_SPH against the
// dispersion relation), and the height at the gauge at x = 1 L against Biesel.
struct WaveDecay {
  std::vector<double> x, H, phase;  // per gauge with a steady window
  double decay_percent_per_L = 0, H1_over_biesel = 0, celerity_error_percent = 0;
  bool ok = false;                  // a regular piston wave, and at least three gauges could be analysed
};
WaveDecay wave_decay(const FlumeSpec& spec, const std::vector<double>& t, const std::vector<std::vector<double>>& eta);

// A regular wave's second harmonic along the gauges, split into the part bound to the first
// harmonic and the free wave a paddle sheds (waves::split_second_harmonic, with 2k and the
// free wavenumber at 2 omega from linear dispersion), each gauge's harmonics fitted over the
// same whole periods from t_from_s; beside it what second-order theory says of this paddle
// (waves::piston_second_order: the bound harmonic, and the free one of a first-order paddle).
struct SecondHarmonicAlongFlume {
  std::vector<double> x, first, second;  // per gauge: first- and second-harmonic amplitudes [m]
  double mean_first_m = 0;
  double k_bound = 0, k_free = 0;  // 2k and the free wavenumber at 2 omega [rad/m]
  double bound_m = 0, free_m = 0, rms_residual_m = 0;  // measured
  double theory_bound_m = 0, theory_free_first_order_m = 0;
};
SecondHarmonicAlongFlume second_harmonic_along_flume(const FlumeSpec& spec, const std::vector<double>& t,
                                                     const std::vector<std::vector<double>>& eta, double t_from_s,
                                                     int periods);

}  // namespace flume
