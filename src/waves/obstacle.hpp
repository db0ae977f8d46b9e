// Reflection and transmission of normally incident linear waves by a fixed impermeable
// rectangular obstacle on the bed (height d, full crest width B, water depth h), by
// eigenfunction-expansion matching (Mei & Black 1969; the problem Ijima & Sasaki 1971 solved).
// No SPH in here.
//
// The problem is split into its symmetric and antisymmetric parts about the obstacle's
// centre; each is a standing-wave problem on x > 0 whose reflection coefficient has modulus
// one. With N modes outside (the propagating mode and N - 1 evanescent ones) and M over the
// crest, the matching at x = B/2 (continuity of the potential over the gap, of the horizontal
// velocity over the gap, and no flow through the obstacle's face) is projected onto each
// region's own orthogonal modes (Galerkin), giving an N x N complex system (Eigen, LU).
// R = (R_s + R_a)/2, T = (R_s - R_a)/2, so |R|^2 + |T|^2 = 1 for any truncation.
#pragma once
#include "waves/dispersion.hpp"

namespace waves {

struct ObstacleResult {
  double Kr, Kt;         // |R|, |T|
  int modes_outside, modes_crest;
  double kh;             // k h of the incident wave
};

// modes: outside count N; the crest gets M = max(1, round(N (h - d) / h)) (in proportion to the
// depth there). modes = 1 is the single-mode (plane-wave) approximation.
ObstacleResult obstacle_reflection(double depth_m, double height_m, double width_m, double period_s,
                                   int modes = 300, double g = standard_gravity);

struct ObstacleConvergence {
  ObstacleResult at_n, at_half_n;
  double Kr_extrapolated;  // Richardson in 1/N from N/2 and N (first-order corner error)
  double Kr_change;        // |Kr(N) - Kr(N/2)|: an error estimate for Kr(N)
};
ObstacleConvergence obstacle_convergence(double depth_m, double height_m, double width_m, double period_s,
                                         int modes = 300, double g = standard_gravity);

}  // namespace waves
