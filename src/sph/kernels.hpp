// Smoothing kernels in 2-D. Each kernel gives W(r), and grad_over_r(r) = (dW/dr)/r so that
// grad_i W_ij = grad_over_r(r_ij) * (x_i - x_j). Both are evaluated for r < support().
// The *_inside forms drop the branches for 0 < r < support, so the pair loops vectorise.
#pragma once
#include <cmath>
#include <type_traits>
#include <numbers>
#include <string>
#include <string_view>

namespace sph {

// Cubic B-spline, Monaghan & Lattanzio (1985); thesis eq. for W with sigma = 10/(7 pi h^2),
// support 2h.
struct CubicSpline {
  static constexpr std::string_view name = "cubic_spline";
  static constexpr double support_ratio = 2.0;
  double h, inv_h, sigma, grad_factor;
  explicit CubicSpline(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(10.0 / (7.0 * std::numbers::pi * h_ * h_)),
        grad_factor(sigma / (h_ * h_)) {}
  double support() const { return support_ratio * h; }
  double W(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) { const double t = 2.0 - q; return 0.25 * sigma * t * t * t; }
    return 0.0;
  }
  // dW/dr / r: for q < 1, sigma/h^2 (-3 + 9/4 q); for 1 <= q < 2, -3/4 sigma/h^2 (2-q)^2 / q.
  double grad_over_r(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return grad_factor * (-3.0 + 2.25 * q);
    if (q < 2.0) { const double t = 2.0 - q; return -0.75 * grad_factor * t * t / q; }
    return 0.0;
  }
  // The same for 0 < r < support, without branches, so the pair loop vectorises.
  double grad_over_r_inside(double r) const {
    const double q = r * inv_h, t = 2.0 - q;
    const double inner = grad_factor * (-3.0 + 2.25 * q);
    const double outer = -0.75 * grad_factor * t * t / q;
    return q < 1.0 ? inner : outer;
  }
  double W_inside(double r) const {
    const double q = r * inv_h, t = 2.0 - q;
    return q < 1.0 ? sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q) : 0.25 * sigma * t * t * t;
  }
};

// Gaussian kernel W = exp(-q^2) / (pi h^2), truncated at q = 3 and renormalised over the
// truncated disc so it integrates to one (Monaghan 1992; the thesis shows it beside the spline).
struct Gaussian {
  static constexpr std::string_view name = "gaussian";
  static constexpr double support_ratio = 3.0;
  double h, inv_h2, sigma;
  explicit Gaussian(double h_)
      : h(h_), inv_h2(1.0 / (h_ * h_)),
        sigma(1.0 / (std::numbers::pi * h_ * h_ * (1.0 - std::exp(-9.0)))) {}
  double support() const { return support_ratio * h; }
  double W(double r) const { return r < support() ? sigma * std::exp(-r * r * inv_h2) : 0.0; }
  double grad_over_r(double r) const {
    return r < support() ? -2.0 * sigma * inv_h2 * std::exp(-r * r * inv_h2) : 0.0;
  }
  double grad_over_r_inside(double r) const { return -2.0 * sigma * inv_h2 * std::exp(-r * r * inv_h2); }
  double W_inside(double r) const { return sigma * std::exp(-r * r * inv_h2); }
};

// Wendland C2 kernel in 2-D (Wendland 1995; Dehnen & Aly 2012): W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1)
// for q < 2. Positive Fourier transform, so no pairing instability at large h/dx.
struct WendlandC2 {
  static constexpr std::string_view name = "wendland_c2";
  static constexpr double support_ratio = 2.0;
  double h, inv_h, sigma, grad_factor;
  explicit WendlandC2(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(7.0 / (4.0 * std::numbers::pi * h_ * h_)), grad_factor(-5.0 * sigma / (h_ * h_)) {}
  double support() const { return support_ratio * h; }
  double W(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q, t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }
  // dW/dr / r = -5 sigma / h^2 (1 - q/2)^3
  double grad_over_r(double r) const { return r * inv_h < 2.0 ? grad_over_r_inside(r) : 0.0; }
  double grad_over_r_inside(double r) const {
    const double t = 1.0 - 0.5 * r * inv_h;
    return grad_factor * t * t * t;
  }
  double W_inside(double r) const {
    const double q = r * inv_h, t = 1.0 - 0.5 * q, t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }
};

// The kernel a scene chose, and the one place where that choice becomes a type: fn is called
// with the kernel object of smoothing length h, so each pass is compiled once per kernel.
enum class KernelType { CubicSpline, Gaussian, WendlandC2 };

template <class Fn>
decltype(auto) with_kernel(KernelType k, double h, Fn&& fn) {
  switch (k) {
    case KernelType::Gaussian: return fn(Gaussian(h));
    case KernelType::WendlandC2: return fn(WendlandC2(h));
    case KernelType::CubicSpline: break;
  }
  return fn(CubicSpline(h));
}
inline std::string kernel_name(KernelType k) {
  return with_kernel(k, 1.0, [](const auto& W) { return std::string(W.name); });
}
inline double kernel_support_ratio(KernelType k) {
  return with_kernel(k, 1.0, [](const auto& W) { return std::decay_t<decltype(W)>::support_ratio; });
}

}  // namespace sph
