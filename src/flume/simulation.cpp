#include "flume/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace flume {
namespace {
// A periodic sampling clock on integer counts, so times do not drift: k * interval.
struct Clock {
  double interval;
  long& k;
  bool active() const { return interval > 0; }
  double next() const { return active() ? k * interval : std::numeric_limits<double>::infinity(); }
};
}  // namespace

RunSchedule schedule_of(const FlumeSpec& spec) {
  return {spec.duration_s, spec.output.gauge_interval_s, spec.output.energy_interval_s,
          spec.output.frame_interval_s, spec.settle_s, spec.settle_timescale_s,
          spec.output.checkpoint_interval_s};
}

RunResult run(Flume& flume, const RunSchedule& sched, RunObserver& obs, RunCursor cur,
              const volatile std::sig_atomic_t* stop) {
  using wall_clock = std::chrono::steady_clock;
  const auto start = wall_clock::now();
  const double wall_before = cur.wall_time_s;
  auto wall_s = [&] { return wall_before + std::chrono::duration<double>(wall_clock::now() - start).count(); };
  auto& solver = flume.solver();
  RunResult res;
  Clock gauges{sched.gauge_interval_s, cur.gauge_k}, energy{sched.energy_interval_s, cur.energy_k},
      frames{sched.frame_interval_s, cur.frame_k}, checkpoints{sched.checkpoint_interval_s, cur.checkpoint_k};
  const double T = sched.duration_s;
  const double eps = 1e-9 * std::max(1.0, T);
  // The gauge and energy samples at the solver's time, taken once (the samples at a step's end
  // serve the outputs due then and, if needed, the next step's start).
  GaugeSample gauge_before, gauge_now;
  EnergySample energy_before, energy_now;
  gauge_now.t = energy_now.t = std::numeric_limits<double>::quiet_NaN();
  auto gauge_sample_now = [&]() -> const GaugeSample& {
    if (!(gauge_now.t == solver.time())) gauge_now = flume.gauge_sample();
    return gauge_now;
  };
  auto energy_sample_now = [&]() -> const EnergySample& {
    if (!(energy_now.t == solver.time())) energy_now = flume.energy_sample();
    return energy_now;
  };
  auto record_energy = [&](const EnergySample& e) {
    cur.max_wall_penetrations = std::max(cur.max_wall_penetrations, e.wall_penetrations);
    cur.max_speed_mps = std::max(cur.max_speed_mps, e.max_speed_mps);
    obs.on_energy(e);
    ++energy.k;
  };
  // The outputs due at the solver's time t (within eps).
  auto fire = [&](double t) {
    if (gauges.active() && t >= gauges.next() - eps) { obs.on_gauges(gauge_sample_now()); ++gauges.k; }
    if (energy.active() && t >= energy.next() - eps) record_energy(energy_sample_now());
    if (frames.active() && t >= frames.next() - eps) { obs.on_frame(flume, static_cast<int>(frames.k)); ++frames.k; }
  };
  // The gauge and energy outputs due inside the step just taken, before its end t1 - eps: linear
  // interpolation between the samples at its start and its end, so that the step was not cut to
  // land on them.
  auto interpolate_inside = [&]([[maybe_unused]] double t0, double t1) {
    while (gauges.active() && gauges.next() < t1 - eps) {
      assert(gauge_before.t == t0);
      obs.on_gauges(between_samples(gauge_before, gauge_sample_now(), gauges.next()));
      ++gauges.k;
    }
    while (energy.active() && energy.next() < t1 - eps) {
      assert(energy_before.t == t0);
      record_energy(between_samples(energy_before, energy_sample_now(), energy.next()));
    }
  };
  auto checkpoint = [&] {
    cur.wall_time_s = wall_s();
    obs.on_checkpoint(flume, cur);
  };
  if (!cur.settled) {
    cur.time_step.min_dt_s = std::numeric_limits<double>::infinity();
    if (sched.settle_s > 0) {
      solver.settle(sched.settle_s, sched.settle_timescale_s, stop);
      res.while_settling = !solver.health().ok;
      if (stop && *stop && solver.health().ok) {
        // Stopped before the water settled: there is no run to continue yet, so no checkpoint.
        res.interrupted = res.while_settling = true;
        res.health = solver.health();
        res.settle_steps = solver.steps();
        res.wall_time_s = wall_s();
        return res;
      }
      if (solver.health().ok) flume.zero_gauges();
    }
    if (solver.health().ok) flume.start_initial_wave();
    if (solver.health().ok) fire(solver.time());
    cur.settled = true;
  }
  double last_progress = 0;
  while (solver.health().ok && solver.time() < T - eps) {
    // Steps end exactly on the run's end and on every frame (a frame is the particles as they
    // are). Two steps share what is left before one when it is less than two steps, so that
    // no sliver of a step is left.
    const double t0 = solver.time();
    const double landing = std::min(T, frames.next()) - t0;
    const double bound = solver.time_step_bound().dt;
    const double step = bound < landing && landing < 2 * bound ? 0.5 * landing : std::min(bound, landing);
    const double t1 = t0 + step;
    if (gauges.active() && gauges.next() < t1 - eps) gauge_before = gauge_sample_now();
    if (energy.active() && energy.next() < t1 - eps) energy_before = energy_sample_now();
    const sph::Health& h = solver.step(step);
    if (!h.ok) break;
    if (sph::Health fh = flume.after_step(); !fh.ok) {
      solver.stop_unhealthy(std::move(fh));
      break;
    }
    interpolate_inside(t0, solver.time());
    const sph::TimeStepInfo& dt = solver.last_time_step();
    auto& ts = cur.time_step;
    ts.min_dt_s = std::min(ts.min_dt_s, dt.dt);
    ts.max_dt_s = std::max(ts.max_dt_s, dt.dt);
    cur.dt_sum += dt.dt;
    if (dt.dt < std::min({dt.courant, dt.viscous, dt.force})) ++ts.limited_by_output;
    else if (dt.dt == dt.force) ++ts.limited_by_force;
    else if (dt.dt == dt.viscous) ++ts.limited_by_viscous;
    else ++ts.limited_by_courant;
    fire(solver.time());
    if (obs.must_stop()) {
      res.stopped_by_observer = true;
      break;
    }
    if (stop && *stop) {
      checkpoint();
      res.interrupted = true;
      break;
    }
    if (checkpoints.active() && solver.time() >= checkpoints.next() - eps && solver.time() < T - eps) {
      while (checkpoints.next() <= solver.time() + eps) ++checkpoints.k;
      checkpoint();
    }
    const double wall = wall_s();
    if (wall - last_progress >= 0.5) {
      obs.on_progress(flume, solver.time() / T, wall);
      last_progress = wall;
    }
  }
  if (!solver.health().ok) obs.on_failure(flume);
  res.health = solver.health();
  res.steps = solver.steps();
  res.settle_steps = solver.settle_steps();
  res.time_step = cur.time_step;
  if (res.steps == 0) res.time_step.min_dt_s = 0;
  res.time_step.mean_dt_s = res.steps > 0 ? cur.dt_sum / res.steps : 0;
  res.max_wall_penetrations = std::max(cur.max_wall_penetrations, flume.wall_penetrations());
  res.final_max_speed_mps = flume.max_fluid_speed();
  res.max_speed_mps = std::max(cur.max_speed_mps, res.final_max_speed_mps);
  res.wall_time_s = wall_s();
  obs.on_progress(flume, solver.time() / T, res.wall_time_s);
  return res;
}

}  // namespace flume
