// The solitary wave and the piston that makes it (Goring 1978). No SPH in here.
//   First order (Boussinesq 1872; Goring's form): eta(x, t) = H sech^2(kappa (x - c t)),
//   kappa = sqrt(3 H / (4 d^3)), c = sqrt(g (d + H)).
//   Third-order speed (Grimshaw 1971; the first terms of Fenton's 1972 ninth-order series):
//   c / sqrt(g d) = 1 + e/2 - 3 e^2/20 + 3 e^3/56, e = H/d.
// Goring's piston moves with the wave's depth-mean velocity at its face,
//   dX/dt = c eta(X, t) / (d + eta(X, t)),  eta(X, t) = H sech^2(kappa (c t - X) - phase),
// which carries the wave's excess volume 2 H d / (kappa d) = S d: the stroke is S = 2 H / (kappa d)
// = sqrt(16 H d / 3). The phase (3.8: eta at the paddle at t = 0 is 0.2 % of H) sets how far
// behind the paddle the crest starts; the motion ends, to the same 0.2 %, when the crest is as
// far in front.
#pragma once
#include <vector>

#include "waves/dispersion.hpp"

namespace waves {

struct SolitaryWave {
  double depth_m, height_m, g = standard_gravity;
  double kappa() const;                       // [1/m]
  double celerity_first_order_mps() const;    // sqrt(g (d + H))
  double celerity_third_order_mps() const;    // Grimshaw 1971
  double elevation_m(double x_from_crest_m) const;  // first order
};

struct PistonTrajectory {
  std::vector<double> t_s, x_m, u_mps;  // the paddle's position and velocity, from rest at x = 0
  double stroke_m = 0, duration_s = 0;
};

// Goring's (1978) piston for a solitary wave, integrated by RK4 at dt until the crest is `phase`
// / kappa in front of the paddle (then the paddle rests). Throws std::invalid_argument for
// H/d outside (0, 0.6] or a dt that does not resolve the motion (more than 1 % of its duration).
PistonTrajectory goring_piston(const SolitaryWave& wave, double dt_s, double phase = 3.8);

}  // namespace waves
