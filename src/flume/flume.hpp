// A built flume: the solver with its particles, plus what the flume knows about its own
// geometry (bed, walls, obstacles, gauges) to measure the run.
#pragma once
#include <memory>
#include <vector>

#include "flume/active_absorption.hpp"
#include "flume/flume_spec.hpp"
#include "flume/gauges.hpp"
#include "flume/piston.hpp"
#include "sph/solver.hpp"

namespace flume {

// What a run records at one output time (flume::run hands these to its observer). When an output
// time falls inside a step, run() makes it by linear interpolation between the samples before
// and after the step (between_samples): the step is not shortened to land on it.
struct GaugeSample {
  double t = 0;                 // [s]
  std::vector<double> eta;      // per gauge, above its zero [m]
  std::vector<double> probes;   // u [m/s], v [m/s], p [Pa] per probe
  std::vector<double> runup;    // per run-up gauge, above its zero [m]
  double fluid_front_x = 0;     // the largest fluid x [m]
  // The paddle's displacement, velocity and acceleration (a piston), then its active
  // absorption's correction and the incoming wave it estimates [m] (with absorption).
  std::vector<double> paddle;
};
struct EnergySample {
  double t = 0;
  double kinetic = 0, potential = 0, elastic = 0;  // [J/m] (Flume::Energy)
  double max_speed_mps = 0;
  double wall_work_J = 0, wall_exchange_J = 0;     // sph::Solver's, per metre of width
  long wall_penetrations = 0;                      // (interpolated: the larger of the two)
  double total() const { return kinetic + potential + elastic; }
};
// The linear interpolation of a and b (a.t < b.t) at t.
GaugeSample between_samples(const GaugeSample& a, const GaugeSample& b, double t);
EnergySample between_samples(const EnergySample& a, const EnergySample& b, double t);

class Flume {
 public:
  explicit Flume(const FlumeSpec& spec);
  // The solver's paddle motion refers to this flume (its absorption's state): not copied or moved.
  Flume(const Flume&) = delete;
  Flume& operator=(const Flume&) = delete;

  const FlumeSpec& spec() const { return spec_; }
  sph::Solver& solver() { return *solver_; }
  const sph::Solver& solver() const { return *solver_; }
  double spacing() const { return spec_.spacing_m; }
  double smoothing_length() const { return spec_.smoothing_ratio * spec_.spacing_m; }
  double sound_speed() const { return solver_->config().eos.c0; }
  double bed_y(double x) const;            // bed surface height at x [m]
  double still_level() const { return spec_.depth_m; }
  double paddle_x(double t) const;         // face of the paddle's wall-particle line [m]
  // The paddle's displacement from rest, velocity and acceleration at t: its prescribed motion
  // plus the active absorption's correction (t at or after the last step).
  sph::RigidState paddle_motion(double t) const;
  // Fluid particles inside a wall, under the bed or behind the paddle or far wall.
  long wall_penetrations() const { return count_outside(true); }
  // Fluid particles behind the paddle or far wall or under the bed: water the tank has lost.
  long fluid_outside_tank() const { return count_outside(false); }
  double max_fluid_speed() const;  // [m/s]
  std::size_t fluid_count() const { return solver_->fluid().size(); }
  std::size_t wall_count() const { return solver_->walls().size(); }
  int wall_layers() const { return wall_layers_; }
  // Elevations at the gauges (above each gauge's zero) and velocity and pressure at the probes, now.
  std::vector<double> gauge_elevations() const;
  // Reads every gauge on the water as it is now, relative to the still-water level: the level
  // the water settled to (run() does this after settling). A gauge whose zero is "settled"
  // reads from there on, as a laboratory zeroes its gauges on the still water before the
  // paddle starts.
  void zero_gauges();
  // After each step of a run (flume::run): the active absorption reads its gauge (a no-op without
  // it); not ok when the absorbing paddle has gone beyond the travel the tank was built for.
  sph::Health after_step();
  const ActiveAbsorption* absorption() const { return absorption_.get(); }
  void save_absorption(std::ostream& out) const;  // a checkpoint's (nothing without absorption)
  void load_absorption(std::istream& in);
  // What gauge k subtracts from the surface's height above the still-water level: its settled
  // reading ("settled"), 0 ("still") or -depth ("none").
  double gauge_offset(std::size_t k) const;
  // Sets the scene's initial wave (spec.initial_wave) in the water as it is now; run() does
  // this at t = 0, after settling and zeroing the gauges.
  void start_initial_wave();
  // The settled readings (relative to the still-water level; empty without settling).
  const std::vector<double>& gauge_zeros() const { return gauge_zero_; }
  void set_gauge_zeros(std::vector<double> zeros) { gauge_zero_ = std::move(zeros); }  // a checkpoint's
  std::vector<double> probe_readings() const;  // u [m/s], v [m/s], p [Pa] per probe
  // Run-up now, per run-up gauge, above its zero [m]; what gauge k subtracts from the height
  // above the still-water level: its settled reading ("settled"; 0 where the line was dry at
  // rest), 0 ("still") or -depth ("none"); zero_gauges() takes the settled readings.
  std::vector<double> runup_heights() const;
  double runup_offset(std::size_t k) const;
  const std::vector<double>& runup_zeros() const { return runup_zero_; }
  void set_runup_zeros(std::vector<double> zeros) { runup_zero_ = std::move(zeros); }  // a checkpoint's
  // Energy per metre of flume width [J/m]: kinetic, potential (from y = 0) and the elastic
  // energy the weakly-compressible fluid stores by compression (Tait EOS).
  struct Energy { double kinetic, potential, elastic; double total() const { return kinetic + potential + elastic; } };
  Energy energy() const;
  // Every gauge, probe and run-up gauge, the fluid's front and the paddle, now.
  GaugeSample gauge_sample() const;
  EnergySample energy_sample() const;  // energy, largest speed, the walls' work, penetrations now

 private:
  long count_outside(bool with_obstacles) const;
  RunupSample runup_sample(const RunupSpec& r) const;  // above the still-water level
  double surface_elevation(double x) const;            // the free surface at x above the still-water level [m]
  double zero_offset(GaugeSpec::Zero zero, const std::vector<double>& settled, std::size_t k) const;
  FlumeSpec spec_;
  std::unique_ptr<PistonMotion> piston_;
  std::unique_ptr<ActiveAbsorption> absorption_;  // the paddle's active absorption, if the scene asks for it
  double absorption_zero_ = 0;                   // its gauge's reading after settling, above the still level [m]
  std::vector<std::vector<Point>> solid_lines_;  // obstacles' first wall-particle polygons
  int wall_layers_ = 1;             // wall-particle layers behind each solid surface
  std::vector<double> gauge_zero_;  // each gauge's reading after settling, above the still-water level [m]
  std::vector<double> runup_zero_;  // each run-up gauge's, likewise (0 where its line was dry)
  std::unique_ptr<sph::Solver> solver_;
};

bool point_in_polygon(const std::vector<Point>& poly, double x, double y);

}  // namespace flume
