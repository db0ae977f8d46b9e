// A scene solved by the potential-flow reference tank (reference/potential_tank.hpp): the same
// FlumeSpec the SPH flume is built from, turned into a tank (bed and resting obstacles as one
// smoothed bed, the piston's motion, the sponge as a numerical beach, the initial standing wave)
// and run over the scene's duration, sampled at the scene's gauge, energy and frame intervals.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "flume/flume_spec.hpp"

namespace reference {

// The tank's resolution. 0 means "from the scene": the reference wavelength is the scene's
// shortest linear wave (regular: its period; multisine: its shortest component; a standing
// wave: its own) at the smallest still depth along the tank, or 2 pi d (kh = 1) for a measured
// trajectory or no wavemaker.
struct ReferenceOptions {
  double points_per_wavelength = 40;  // grid points along x per reference wavelength (and >= 4 per depth)
  double steps_per_period = 60;       // Runge-Kutta steps per reference period (then fitted to the gauge interval)
  int layers = 12;                    // grid intervals from bed to surface
  int order = 4;                      // finite-difference order
  int cells = 0;                      // grid intervals along x (0: from points_per_wavelength)
  double bed_smoothing_m = -1;        // the bed's smoothing half-width (< 0: two cells where the bed is not flat)
  double max_slope = 1.0;             // the run stops when |d eta/dx| exceeds it (the wave breaks)
  double beach_strength_per_s = 0;    // the sponge's nu_max (0: from its length, reference_run.cpp)
  bool plan_only = false;             // build the grid and return, nothing run (ok false, "planned")
};

// Why a scene cannot be solved by the tank (a porous absorber, an obstacle off the bed, ...).
class ReferenceSceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReferenceRun {
  // The tank as built.
  int cells = 0, layers = 0, order = 0;
  double dx_m = 0, dt_s = 0, bed_smoothing_m = 0, reference_wavelength_m = 0, reference_period_s = 0;
  double beach_strength_per_s = 0;  // the numerical beach's nu_max (0: no sponge)
  // Samples: gauges (eta above still water, per gauge), probes (u, v, p per probe), energy.
  std::vector<double> gauge_t;
  std::vector<std::vector<double>> gauge_eta;
  std::vector<double> probe_t;
  std::vector<std::vector<double>> probe_u, probe_v, probe_p;
  struct EnergySample { double t, kinetic, potential, volume; };
  std::vector<EnergySample> energy;
  struct Frame { double t; std::vector<double> x, eta; };
  std::vector<Frame> frames;
  // How it ended.
  bool ok = true;
  std::string failure;        // why it stopped early
  double failure_time_s = 0, failure_x_m = 0;
  long steps = 0;
  long planned_steps = 0;     // duration / dt
  double wall_time_s = 0;
  double max_slope = 0;       // the steepest surface slope seen
  double volume_drift = 0;    // largest |V - V0| / V0 over the energy samples
};

// A run's estimated one-core wall time from its grid and steps: measured on this project's
// machine (2026-12-20) at 6.5-7e-6 s per node and step with 12 layers, the sparse LU's cost
// growing as layers^1.4 (24 layers: 1.8e-5).
double estimated_wall_time_s(const ReferenceRun& planned);

// Checks that the tank can model the scene (ReferenceSceneError if not) and runs it.
// progress(fraction, wall seconds) is called every few steps.
ReferenceRun run_reference(const flume::FlumeSpec& spec, const ReferenceOptions& options,
                           const std::function<void(double, double)>& progress = {});

}  // namespace reference
