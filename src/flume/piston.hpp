// Piston wavemaker motion: X(t) = (S/2) sin(omega t) times a smooth ramp, a multisine
// sum_j (S_j/2) sin(omega_j t + phi_j) times the same ramp, or a measured displacement record
// interpolated by a natural cubic spline (GSL's cspline: X, dX/dt and d2X/dt2 continuous, the
// second derivative zero at the record's ends) or linearly (thesis sec. II, piston wavemaker).
// Outside the record the paddle rests at the record's end positions.
#pragma once
#include <memory>
#include <vector>

#include "flume/flume_spec.hpp"
#include "sph/solver.hpp"

namespace flume {

class PistonMotion {
 public:
  explicit PistonMotion(const WavemakerSpec& spec);
  // Displacement from rest [m] and velocity [m/s] at time t.
  sph::RigidState operator()(double t) const;
  double max_speed_mps() const;  // largest |dX/dt|, for the sound-speed rule

 private:
  double half_stroke_ = 0, omega_ = 0, ramp_s_ = 0;
  double second_ = 0;          // X2 of a second-order regular signal
  struct Sine { double half_stroke, omega, phase; };
  std::vector<Sine> sines_;    // multisine components, if any
  std::vector<double> t_, x_;  // trajectory record, if any
  struct Spline;                        // the record's cubic spline (piston.cpp; GSL, evaluated without an accelerator)
  std::shared_ptr<const Spline> spline_;
};

}  // namespace flume
