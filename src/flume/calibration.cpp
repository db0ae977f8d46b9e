#include "flume/calibration.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "flume/simulation.hpp"
#include "flume/wave_heights.hpp"
#include "waves/wavemaker.hpp"

namespace flume {

namespace {
// The target gauge's record of a calibration run.
struct GaugeRecord : RunObserver {
  std::size_t gauge;
  std::vector<double> t, eta;
  explicit GaugeRecord(std::size_t g) : gauge(g) {}
  void on_gauges(const GaugeSample& s) override {
    t.push_back(s.t);
    eta.push_back(s.eta[gauge]);
  }
};
}  // namespace

FlumeSpec with_calibrated_stroke(FlumeSpec spec, const Calibration& c) {
  auto& w = spec.wavemaker;
  w.stroke_m = c.stroke_m;
  if (w.order == 2)
    w.second_order_amplitude_m = waves::piston_second_order(spec.depth_m, w.period_s, w.target->height_m).second_order_amplitude_m;
  return spec;
}

Calibration calibrate_stroke(const FlumeSpec& spec, const std::function<void(const std::string&)>& log) {
  const auto& target = *spec.wavemaker.target;
  Calibration cal;
  cal.stroke_m = spec.wavemaker.stroke_m;
  // The run's length: the steady window's start plus three periods, or the reflection's return.
  const auto [from, reflected] = steady_window(spec, target.gauge_index);
  const double T = spec.wavemaker.period_s;
  FlumeSpec short_run = spec;
  short_run.duration_s = std::min(from + 3 * T, reflected) + 1e-6;
  short_run.output.frame_interval_s = 0;
  short_run.output.checkpoint_interval_s = 0;
  short_run.output.energy_interval_s = 0;
  for (int k = 0; k < calibration_max_runs; ++k) {
    FlumeSpec s = with_calibrated_stroke(short_run, cal);
    const auto start = std::chrono::steady_clock::now();
    Flume fl(s);
    GaugeRecord record(target.gauge_index);
    const RunResult r = run(fl, schedule_of(s), record);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.health.ok) {
      cal.failure = "calibration run " + std::to_string(k + 1) + " went unstable: " + r.health.detail;
      return cal;
    }
    std::string why;
    const auto h = steady_wave_height(s, target.gauge_index, record.t, record.eta, &why);
    if (!h) {
      cal.failure = "calibration run " + std::to_string(k + 1) + ": " + why;
      return cal;
    }
    cal.runs.push_back({cal.stroke_m, h->height_m, wall});
    const double ratio = h->height_m / target.height_m;
    if (log) {
      std::ostringstream line;
      line.precision(5);
      line << "calibration run " << k + 1 << ": stroke " << cal.stroke_m << " m gives H = " << h->height_m << " m at "
           << target.gauge << " (" << 100 * (ratio - 1) << " % from the target " << target.height_m << " m; " << s.duration_s
           << " s simulated in " << wall << " s)";
      log(line.str());
    }
    if (std::abs(ratio - 1) <= calibration_tolerance) {
      cal.converged = true;
      return cal;
    }
    cal.stroke_m /= ratio;  // the transfer H/S taken as the one just measured
  }
  return cal;
}

}  // namespace flume
