#include "flume/piston.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gsl/gsl_spline.h>

namespace flume {

struct PistonMotion::Spline {
  gsl_spline* s;
  Spline(const std::vector<double>& t, const std::vector<double>& x) : s(gsl_spline_alloc(gsl_interp_cspline, t.size())) {
    gsl_spline_init(s, t.data(), x.data(), t.size());
  }
  ~Spline() { gsl_spline_free(s); }
  Spline(const Spline&) = delete;
  Spline& operator=(const Spline&) = delete;
  double x(double t) const { return gsl_spline_eval(s, t, nullptr); }
  double v(double t) const { return gsl_spline_eval_deriv(s, t, nullptr); }
  double a(double t) const { return gsl_spline_eval_deriv2(s, t, nullptr); }
};

PistonMotion::PistonMotion(const WavemakerSpec& s)
    : half_stroke_(0.5 * s.stroke_m),
      omega_(s.period_s > 0 ? 2.0 * std::numbers::pi / s.period_s : 0.0),
      ramp_s_(s.ramp_periods * s.period_s), second_(s.second_order_amplitude_m), t_(s.trajectory_t), x_(s.trajectory_x) {
  if (t_.size() >= 3 && s.trajectory_interpolation == WavemakerSpec::Interpolation::Cubic) {
    spline_ = std::make_shared<const Spline>(t_, x_);
  }
  if (s.signal == WavemakerSpec::Signal::Multisine) {
    ramp_s_ = s.ramp_s;
    for (const auto& c : s.components) sines_.push_back({0.5 * c.stroke_m, 2.0 * std::numbers::pi / c.period_s, c.phase_rad});
  }
}

sph::RigidState PistonMotion::operator()(double t) const {
  sph::RigidState r;
  if (!t_.empty()) {
    // Held at the record's ends.
    if (t <= t_.front()) { r.dx = x_.front(); return r; }
    if (t >= t_.back()) { r.dx = x_.back(); return r; }
    if (spline_) {
      r.dx = spline_->x(t);
      r.vx = spline_->v(t);
      r.ax = spline_->a(t);
      return r;
    }
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - t_.begin());
    const double slope = (x_[k] - x_[k - 1]) / (t_[k] - t_[k - 1]);
    r.dx = x_[k - 1] + slope * (t - t_[k - 1]);
    r.vx = slope;  // piecewise-linear record: the acceleration is zero between samples
    return r;
  }
  // Ramp w(t) = (1 - cos(pi t / t_r)) / 2 for t < t_r: X and dX/dt start from zero.
  double w = 1.0, dw = 0.0, ddw = 0.0;
  if (ramp_s_ > 0 && t < ramp_s_) {
    const double k = std::numbers::pi / ramp_s_;
    w = 0.5 * (1.0 - std::cos(k * t));
    dw = 0.5 * k * std::sin(k * t);
    ddw = 0.5 * k * k * std::cos(k * t);
  }
  if (!sines_.empty()) {
    double x = 0, v = 0, a = 0;
    for (const Sine& q : sines_) {
      const double s = std::sin(q.omega * t + q.phase), c = std::cos(q.omega * t + q.phase);
      x += q.half_stroke * s;
      v += q.half_stroke * q.omega * c;
      a -= q.half_stroke * q.omega * q.omega * s;
    }
    r.dx = x * w;
    r.vx = v * w + x * dw;
    r.ax = a * w + 2.0 * v * dw + x * ddw;
    return r;
  }
  const double s = std::sin(omega_ * t), c = std::cos(omega_ * t);
  r.dx = half_stroke_ * s * w;
  r.vx = half_stroke_ * (omega_ * c * w + s * dw);
  r.ax = half_stroke_ * (-omega_ * omega_ * s * w + 2.0 * omega_ * c * dw + s * ddw);
  if (second_ != 0) {  // X2 sin(2 omega t), under the same ramp (second-order wavemaker theory, waves::piston_second_order)
    const double w2 = 2.0 * omega_, s2 = std::sin(w2 * t), c2 = std::cos(w2 * t);
    r.dx += second_ * s2 * w;
    r.vx += second_ * (w2 * c2 * w + s2 * dw);
    r.ax += second_ * (-w2 * w2 * s2 * w + 2.0 * w2 * c2 * dw + s2 * ddw);
  }
  return r;
}

double PistonMotion::max_speed_mps() const {
  if (!t_.empty()) {
    double m = 0;
    if (spline_) {
      // On each interval the spline's acceleration is linear: |dX/dt| is largest at a sample or
      // where the acceleration changes sign.
      const Spline& sp = *spline_;
      for (std::size_t k = 0; k < t_.size(); ++k) {
        m = std::max(m, std::abs(sp.v(t_[k])));
        if (k + 1 == t_.size()) break;
        const double a0 = sp.a(t_[k]), a1 = sp.a(t_[k + 1]);
        if ((a0 < 0) != (a1 < 0) && a0 != a1) {
          const double tz = t_[k] + (t_[k + 1] - t_[k]) * a0 / (a0 - a1);
          m = std::max(m, std::abs(sp.v(std::clamp(tz, t_[k], t_[k + 1]))));
        }
      }
      return m;
    }
    for (std::size_t k = 1; k < t_.size(); ++k)
      m = std::max(m, std::abs((x_[k] - x_[k - 1]) / (t_[k] - t_[k - 1])));
    return m;
  }
  if (!sines_.empty()) {
    double m = 0, x = 0;
    for (const Sine& q : sines_) { m += q.half_stroke * q.omega; x += q.half_stroke; }
    return m + x * (ramp_s_ > 0 ? 0.5 * std::numbers::pi / ramp_s_ : 0.0);
  }
  // |dX/dt| <= S/2 (omega + pi/(2 t_r)) bounds the ramped motion too.
  const double ramp_rate = ramp_s_ > 0 ? 0.5 * std::numbers::pi / ramp_s_ : 0.0;
  return half_stroke_ * (omega_ + ramp_rate) + std::abs(second_) * (2.0 * omega_ + ramp_rate);
}

}  // namespace flume
