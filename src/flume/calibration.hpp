// Wavemaker calibration, as a laboratory calibrates its paddle: the stroke of a regular piston
// wave that gives a target height at a gauge ([wavemaker] target), found by short runs of the
// scene itself (same particles, scheme and settling), each until the gauge has held three
// steady periods (or as many as come before the far wall's reflection: flume::steady_wave_height's
// window). The first run takes the scene's stroke (or Biesel's for the target height); each next
// stroke is the last one scaled by target / measured, Biesel's linear transfer corrected by the
// measurement, until the height is within 0.5 % of the target or after four runs.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "flume/flume_spec.hpp"

namespace flume {

struct CalibrationRun {
  double stroke_m = 0, height_m = 0;  // the stroke run and the steady height it gave at the gauge
  double wall_time_s = 0;
};

struct Calibration {
  std::vector<CalibrationRun> runs;
  double stroke_m = 0;     // the stroke to run (the last run's, scaled once more unless within tolerance)
  bool converged = false;  // the last run's height within 0.5 % of the target
  std::string failure;     // non-empty: a calibration run went unstable or had no steady window (stroke_m is the scene's)
};

constexpr double calibration_tolerance = 0.005;
constexpr int calibration_max_runs = 4;

// Runs the calibration of spec (which must have wavemaker.target); log receives one line per run.
Calibration calibrate_stroke(const FlumeSpec& spec, const std::function<void(const std::string&)>& log = {});

// spec with the calibrated stroke (and the second-order paddle's X2 for the target height).
FlumeSpec with_calibrated_stroke(FlumeSpec spec, const Calibration& c);

}  // namespace flume
