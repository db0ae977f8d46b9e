#include "flume/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace flume {
namespace {
// A periodic sampling clock on integer counts, so times do not drift: k * interval.
struct Clock {
  double interval;
  long k = 0;
  bool active() const { return interval > 0; }
  double next() const { return active() ? k * interval : std::numeric_limits<double>::infinity(); }
};
}  // namespace

RunSchedule schedule_of(const FlumeSpec& spec) {
  return {spec.duration_s, spec.output.gauge_interval_s, spec.output.energy_interval_s,
          spec.output.frame_interval_s, spec.settle_s, spec.settle_timescale_s};
}

RunResult run(Flume& flume, const RunSchedule& sched, RunObserver& obs) {
  using wall_clock = std::chrono::steady_clock;
  const auto start = wall_clock::now();
  auto& solver = flume.solver();
  RunResult res;
  Clock gauges{sched.gauge_interval_s}, energy{sched.energy_interval_s}, frames{sched.frame_interval_s};
  int frame_index = 0;
  const double T = sched.duration_s;
  const double eps = 1e-9 * std::max(1.0, T);
  res.time_step.min_dt_s = std::numeric_limits<double>::infinity();
  double dt_sum = 0;
  auto fire = [&](double t) {
    if (gauges.active() && t >= gauges.next() - eps) { obs.on_gauges(flume); ++gauges.k; }
    if (energy.active() && t >= energy.next() - eps) {
      obs.on_energy(flume);
      res.max_wall_penetrations = std::max(res.max_wall_penetrations, flume.wall_penetrations());
      res.max_speed_mps = std::max(res.max_speed_mps, flume.max_fluid_speed());
      ++energy.k;
    }
    if (frames.active() && t >= frames.next() - eps) { obs.on_frame(flume, frame_index++); ++frames.k; }
  };
  if (sched.settle_s > 0) {
    solver.settle(sched.settle_s, sched.settle_timescale_s);
    res.settle_steps = solver.settle_steps();
    if (solver.health().ok) flume.zero_gauges();
  }
  if (solver.health().ok) fire(solver.time());
  double last_progress = 0;
  while (solver.health().ok && solver.time() < T - eps) {
    const double target = std::min({T, gauges.next(), energy.next(), frames.next()});
    const double limit = target - solver.time();
    const sph::Health& h = solver.step(limit);
    if (!h.ok) break;
    const sph::TimeStepInfo& dt = solver.last_time_step();
    auto& s = res.time_step;
    s.min_dt_s = std::min(s.min_dt_s, dt.dt);
    s.max_dt_s = std::max(s.max_dt_s, dt.dt);
    dt_sum += dt.dt;
    if (dt.dt < std::min({dt.courant, dt.viscous, dt.force})) ++s.limited_by_output;
    else if (dt.dt == dt.force) ++s.limited_by_force;
    else if (dt.dt == dt.viscous) ++s.limited_by_viscous;
    else ++s.limited_by_courant;
    fire(solver.time());
    const double wall = std::chrono::duration<double>(wall_clock::now() - start).count();
    if (wall - last_progress >= 0.5) {
      obs.on_progress(flume, solver.time() / T, wall);
      last_progress = wall;
    }
  }
  res.health = solver.health();
  res.steps = solver.steps();
  res.time_step.mean_dt_s = res.steps > 0 ? dt_sum / res.steps : 0;
  res.max_wall_penetrations = std::max(res.max_wall_penetrations, flume.wall_penetrations());
  res.final_max_speed_mps = flume.max_fluid_speed();
  res.max_speed_mps = std::max(res.max_speed_mps, res.final_max_speed_mps);
  res.wall_time_s = std::chrono::duration<double>(wall_clock::now() - start).count();
  obs.on_progress(flume, solver.time() / T, res.wall_time_s);
  return res;
}

}  // namespace flume
