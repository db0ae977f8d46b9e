// The renormalisation (correction) matrix of Bonet & Lok (1999) and Randles & Libersky (1996):
//   M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij  over fluid and wall neighbours,  L_i = M_i^-1,
// with which sum_j V_j (f_j - f_i) L_i grad_i W_ij is the exact gradient of any linear f. Where
// the kernel is cut (the free surface) M_i loses up to half of its normal part (its smaller
// eigenvalue, 1 inside the fluid, falls to about 0.5); where a particle has less than half a
// kernel's worth of neighbours (Shepard sum S_i below 0.5: a splash, a corner) L_i fades to the
// identity, L_i = w M_i^-1 + (1 - w) I with w = clamp((S_i - 0.25) / 0.25, 0, 1), so a nearly
// singular M_i is never inverted (sphflume's choice). Accumulated per particle inside the pass
// that uses it (delta_sph's density gradient, delta_plus_shifting's surface detection).
#pragma once
#include <algorithm>
#include <cmath>

namespace sph {

// A symmetric 2x2 matrix (the kernel gradient is radial, so M_i is symmetric).
struct Symmetric2 {
  double xx = 0, xy = 0, yy = 0;
  // (ax, ay) = this (x, y)
  void apply(double x, double y, double& ax, double& ay) const {
    ax = xx * x + xy * y;
    ay = xy * x + yy * y;
  }
};

class Renormalisation {
 public:
  // Starts with particle i's own Shepard term V_i W(0).
  explicit Renormalisation(double self_shepard) : S_(self_shepard) {}
  // From sums a vectorised pass accumulated itself: M_i and the Shepard sum S_i (with the
  // self term).
  Renormalisation(const Symmetric2& M, double shepard) : M_(M), S_(shepard) {}
  // Neighbour j at r_ij = x_i - x_j, with volume V_j, grad_i W_ij = F r_ij and W_ij.
  void add(double rx, double ry, double V, double F, double W) {
    // (x_j - x_i) (x) grad_i W_ij = -F r_ij (x) r_ij
    M_.xx -= V * F * rx * rx;
    M_.xy -= V * F * rx * ry;
    M_.yy -= V * F * ry * ry;
    S_ += V * W;
  }
  const Symmetric2& M() const { return M_; }
  // The smaller eigenvalue of M_i.
  double smallest_eigenvalue() const {
    const double mean = 0.5 * (M_.xx + M_.yy);
    return mean - std::sqrt(0.25 * (M_.xx - M_.yy) * (M_.xx - M_.yy) + M_.xy * M_.xy);
  }
  // L_i, faded to the identity below half a kernel's worth of neighbours.
  Symmetric2 L() const {
    const double w = std::clamp((S_ - 0.25) / 0.25, 0.0, 1.0);
    const double det = M_.xx * M_.yy - M_.xy * M_.xy;
    if (!(w > 0.0) || !(det > 1e-12)) return {1.0, 0.0, 1.0};
    const double inv = 1.0 / det;  // M^-1 = [Myy, -Mxy; -Mxy, Mxx] / det
    return {w * M_.yy * inv + (1 - w), -w * M_.xy * inv, w * M_.xx * inv + (1 - w)};
  }

 private:
  Symmetric2 M_;
  double S_;
};

}  // namespace sph
