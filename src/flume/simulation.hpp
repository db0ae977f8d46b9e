// The one run loop: steps the solver to the end time, landing exactly on the end and on every
// frame, and hands each sample to an observer (the CLI writes files, tests keep numbers in
// memory). Gauge and energy samples due inside a step are interpolated linearly between the
// step's two ends (flume::between_samples): the Courant step is not cut for them, and their
// error is at most that of linear interpolation over one step, (dt^2 / 8) |d2 eta / dt2|: at n
// steps a wave period, pi^2 / (4 n^2) of the wave's height (7e-6 on the demo, 600 steps a period). A failed health check stops the loop; so does a stop
// request (SIGINT/SIGTERM in the CLI), after a checkpoint. Checkpoints do not change the
// steps: a run with them, without them, or resumed from one takes the same steps.
#pragma once
#include <csignal>
#include <string>

#include "flume/flume.hpp"

namespace flume {

// When a run samples and settles; made from a scene by schedule_of (the defaults are the
// scene format's, FlumeSpec and OutputSpec).
struct RunSchedule {
  double duration_s;
  double gauge_interval_s, energy_interval_s;
  double frame_interval_s;       // 0: no frames
  double settle_s;               // damped settling before t = 0 (Solver::settle)
  double settle_timescale_s;
  double checkpoint_interval_s;  // simulated time between checkpoints; 0: none
};
RunSchedule schedule_of(const FlumeSpec& spec);

struct TimeStepStats {
  double min_dt_s = 0, max_dt_s = 0, mean_dt_s = 0;
  long limited_by_courant = 0, limited_by_viscous = 0, limited_by_force = 0, limited_by_output = 0;
};

// Where a run stands between two steps: the sampling clocks and the statistics so far. A
// checkpoint stores it beside the solver's state, so a resumed run samples at the same times
// and reports the same statistics as one that was never stopped.
struct RunCursor {
  bool settled = false;        // settling done and the t = 0 samples taken
  long gauge_k = 0, energy_k = 0, frame_k = 0, checkpoint_k = 1;  // samples taken (frame_k: the next frame's number)
  double dt_sum = 0;
  TimeStepStats time_step;     // so far (its mean is dt_sum / steps, set at the end)
  long max_wall_penetrations = 0;
  double max_speed_mps = 0;
  double wall_time_s = 0;      // spent before the current process (resumed runs)
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_gauges(const GaugeSample&) {}
  virtual void on_energy(const EnergySample&) {}
  virtual void on_frame(const Flume&, int /*index*/) {}
  virtual void on_progress(const Flume&, double /*fraction*/, double /*wall_s*/) {}
  // A checkpoint is due (by the schedule, or because a stop was requested).
  virtual void on_checkpoint(const Flume&, const RunCursor&) {}
  // The health check failed; the solver still holds the last good fluid state.
  virtual void on_failure(const Flume&) {}
  // The observer cannot keep what the run makes (a file could not be written): the run stops
  // after this step, without a checkpoint (the last one, if any, stays as it was).
  virtual bool must_stop() const { return false; }
};

struct RunResult {
  sph::Health health;
  bool interrupted = false;   // stopped on request, after a checkpoint (none while settling)
  bool stopped_by_observer = false;  // stopped because the observer must_stop(): no checkpoint
  bool while_settling = false;  // the stop or the failure came while the water settled
  double wall_time_s = 0;
  long steps = 0;
  long settle_steps = 0;
  long max_wall_penetrations = 0;
  double max_speed_mps = 0;        // largest fluid speed over the energy samples
  double final_max_speed_mps = 0;  // largest fluid speed at the end
  TimeStepStats time_step;
};

// cursor: where to start (a default cursor starts from the beginning, with settling; a
// checkpoint's cursor continues it). stop: polled after every step; non-zero stops the run
// after a checkpoint.
RunResult run(Flume& flume, const RunSchedule& schedule, RunObserver& observer, RunCursor cursor = {},
              const volatile std::sig_atomic_t* stop = nullptr);

}  // namespace flume
