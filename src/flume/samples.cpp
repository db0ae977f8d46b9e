// A run's records at one output time, and their interpolation between two steps (flume.hpp).
#include <algorithm>
#include <cassert>

#include "flume/flume.hpp"

namespace flume {

GaugeSample Flume::gauge_sample() const {
  GaugeSample s;
  s.t = solver_->time();
  s.eta = gauge_elevations();
  s.probes = probe_readings();
  s.runup = runup_heights();
  const auto& f = solver_->fluid();
  s.fluid_front_x = f.size() ? *std::max_element(f.x.begin(), f.x.end()) : 0.0;
  if (piston_) {
    const sph::RigidState m = paddle_motion(s.t);
    s.paddle = {m.dx, m.vx, m.ax};
    if (absorption_) {
      const sph::RigidState c = absorption_->correction(s.t);
      s.paddle.push_back(c.dx);
      s.paddle.push_back(absorption_->incoming_m());
    }
  }
  return s;
}

EnergySample Flume::energy_sample() const {
  const Energy e = energy();
  return {solver_->time(), e.kinetic, e.potential, e.elastic, max_fluid_speed(),
          solver_->wall_work(), solver_->wall_exchange(), wall_penetrations()};
}

namespace {
double lerp(double a, double b, double w) { return a + w * (b - a); }
std::vector<double> lerp(const std::vector<double>& a, const std::vector<double>& b, double w) {
  assert(a.size() == b.size());
  std::vector<double> out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) out[k] = lerp(a[k], b[k], w);
  return out;
}
}  // namespace

GaugeSample between_samples(const GaugeSample& a, const GaugeSample& b, double t) {
  const double w = (t - a.t) / (b.t - a.t);
  return {t, lerp(a.eta, b.eta, w), lerp(a.probes, b.probes, w), lerp(a.runup, b.runup, w),
          lerp(a.fluid_front_x, b.fluid_front_x, w), lerp(a.paddle, b.paddle, w)};
}

EnergySample between_samples(const EnergySample& a, const EnergySample& b, double t) {
  const double w = (t - a.t) / (b.t - a.t);
  return {t, lerp(a.kinetic, b.kinetic, w), lerp(a.potential, b.potential, w), lerp(a.elastic, b.elastic, w),
          lerp(a.max_speed_mps, b.max_speed_mps, w), lerp(a.wall_work_J, b.wall_work_J, w),
          lerp(a.wall_exchange_J, b.wall_exchange_J, w), std::max(a.wall_penetrations, b.wall_penetrations)};
}

}  // namespace flume
