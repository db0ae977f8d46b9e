// The one run loop: steps the solver to the end time, landing exactly on the sampling
// times of gauges, energy and frames, and hands each sample to an observer (the CLI writes
// files, tests keep numbers in memory). A failed health check stops the loop.
#pragma once
#include <string>

#include "flume/flume.hpp"

namespace flume {

struct RunSchedule {
  double duration_s = 0;
  double gauge_interval_s = 0.02;
  double energy_interval_s = 0.1;
  double frame_interval_s = 0;  // 0: no frames
  double settle_s = 0;          // damped settling before t = 0 (Solver::settle)
  double settle_timescale_s = 0.05;
};
RunSchedule schedule_of(const FlumeSpec& spec);

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_gauges(const Flume&) {}
  virtual void on_energy(const Flume&) {}
  virtual void on_frame(const Flume&, int /*index*/) {}
  virtual void on_progress(const Flume&, double /*fraction*/, double /*wall_s*/) {}
};

struct TimeStepStats {
  double min_dt_s = 0, max_dt_s = 0, mean_dt_s = 0;
  long limited_by_courant = 0, limited_by_viscous = 0, limited_by_force = 0, limited_by_output = 0;
};

struct RunResult {
  sph::Health health;
  double wall_time_s = 0;
  long steps = 0;
  long settle_steps = 0;
  long max_wall_penetrations = 0;
  double max_speed_mps = 0;        // largest fluid speed over the energy samples
  double final_max_speed_mps = 0;  // largest fluid speed at the end
  TimeStepStats time_step;
};

RunResult run(Flume& flume, const RunSchedule& schedule, RunObserver& observer);

}  // namespace flume
