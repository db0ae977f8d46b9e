#include "waves/solitary.hpp"

#include <cmath>
#include <stdexcept>

namespace waves {

double SolitaryWave::kappa() const { return std::sqrt(3.0 * height_m / (4.0 * depth_m * depth_m * depth_m)); }
double SolitaryWave::celerity_first_order_mps() const { return std::sqrt(g * (depth_m + height_m)); }
double SolitaryWave::celerity_third_order_mps() const {
  const double e = height_m / depth_m;
  return std::sqrt(g * depth_m) * (1 + e / 2 - 3 * e * e / 20 + 3 * e * e * e / 56);
}
double SolitaryWave::elevation_m(double x) const {
  const double s = 1.0 / std::cosh(kappa() * x);
  return height_m * s * s;
}

PistonTrajectory goring_piston(const SolitaryWave& w, double dt, double phase) {
  const double e = w.height_m / w.depth_m;
  if (!(w.depth_m > 0) || !(e > 0) || e > 0.6)
    throw std::invalid_argument("a solitary wave needs depth > 0 and 0 < H/d <= 0.6 (the highest is about 0.78; first-order theory fails well before)");
  const double k = w.kappa(), c = w.celerity_first_order_mps(), d = w.depth_m;
  PistonTrajectory p;
  p.stroke_m = 2.0 * w.height_m / (k * d);
  // The crest passes the paddle at about t = (phase / kappa + S / 2) / c; the motion is over
  // when it is phase / kappa beyond the paddle's final position.
  const double end = (2.0 * phase / k + p.stroke_m) / c;
  if (!(dt > 0) || dt > 0.01 * end) throw std::invalid_argument("the time step must be positive and at most 1 % of the paddle's motion");
  auto speed = [&](double X, double t) {
    const double s = 1.0 / std::cosh(k * (c * t - X) - phase), eta = w.height_m * s * s;
    return c * eta / (d + eta);
  };
  double X = 0, t = 0;
  const long steps = static_cast<long>(std::ceil(end / dt));
  for (long n = 0; n <= steps; ++n) {
    t = n * dt;
    p.t_s.push_back(t);
    p.x_m.push_back(X);
    p.u_mps.push_back(speed(X, t));
    const double k1 = speed(X, t), k2 = speed(X + 0.5 * dt * k1, t + 0.5 * dt);
    const double k3 = speed(X + 0.5 * dt * k2, t + 0.5 * dt), k4 = speed(X + dt * k3, t + dt);
    X += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  p.duration_s = t;
  return p;
}

}  // namespace waves
