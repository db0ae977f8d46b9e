#include "waves/wavemaker.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "waves/dispersion.hpp"

namespace waves {

double piston_height_over_stroke(double kh) {
  if (!(kh > 0) || !std::isfinite(kh)) throw std::invalid_argument("biesel: kh must be positive");
  const double two = 2.0 * kh;
  if (two > 700) return 2.0;  // deep-water limit
  return 2.0 * (std::cosh(two) - 1.0) / (std::sinh(two) + two);
}

double flap_height_over_stroke(double kh) {
  if (!(kh > 0) || !std::isfinite(kh)) throw std::invalid_argument("biesel: kh must be positive");
  if (kh > 350) return 2.0 * (kh - 1.0) / kh;  // deep-water limit, sinh terms cancel
  return 4.0 * std::sinh(kh) / kh * (kh * std::sinh(kh) - std::cosh(kh) + 1.0) / (std::sinh(2 * kh) + 2 * kh);
}

std::vector<EvanescentMode> piston_evanescent_modes(double h, double T, int count, double g) {
  const double omega = 2.0 * std::numbers::pi / T;
  std::vector<EvanescentMode> out;
  for (double kap : evanescent_wavenumbers(omega, h, count, g)) {
    const double s = std::sin(kap * h);
    out.push_back({kap, 2.0 * s * s / (2.0 * kap * h + std::sin(2.0 * kap * h))});
  }
  return out;
}

double piston_near_field_extent(double h, double T, double fraction, double g) {
  const auto w = dispersion(h, T, g);
  const double half_H_over_S = 0.5 * piston_height_over_stroke(w.kh);
  const auto modes = piston_evanescent_modes(h, T, 200, g);
  auto near = [&](double x) {
    double s = 0;
    for (const auto& m : modes) s += m.amplitude_over_stroke * std::exp(-m.kappa * x);
    return s;
  };
  double lo = 0, hi = h;
  while (near(hi) > fraction * half_H_over_S) hi *= 2;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (near(mid) > fraction * half_H_over_S ? lo : hi) = mid;
  }
  return hi;
}

double stokes2_second_harmonic(double a, double k, double h) {
  const double kh = k * h, sh = std::sinh(kh);
  return 0.25 * k * a * a * std::cosh(kh) * (2.0 + std::cosh(2.0 * kh)) / (sh * sh * sh);
}

double stokes2_elevation(double a, double k, double h, double theta) {
  return a * std::cos(theta) + stokes2_second_harmonic(a, k, h) * std::cos(2.0 * theta);
}

double ursell_number(double H, double L, double h) { return H * L * L / (h * h * h); }

namespace {
using Complex = std::complex<double>;
// The integral of cosh(a (z + h)) cosh(b (z + h)) over -h < z < 0, for complex a and b.
Complex cosh_overlap(Complex a, Complex b, double h) {
  if (std::abs(a - b) < 1e-12 * (1.0 + std::abs(a))) return h / 2.0 + std::sinh(2.0 * a * h) / (4.0 * a);
  if (std::abs(b) == 0.0) return std::sinh(a * h) / a;
  return (a * std::sinh(a * h) * std::cosh(b * h) - b * std::cosh(a * h) * std::sinh(b * h)) / (a * a - b * b);
}
}  // namespace

PistonSecondOrder piston_second_order(double depth_m, double period_s, double height_m, double g, int modes) {
  if (!(height_m > 0) || !std::isfinite(height_m)) throw std::invalid_argument("second-order wavemaker: the height must be positive");
  if (modes < 0) throw std::invalid_argument("second-order wavemaker: the number of evanescent modes must be >= 0");
  const double h = depth_m, omega = 2.0 * std::numbers::pi / period_s;
  const double k = wavenumber(omega, h, g), k2 = wavenumber(2.0 * omega, h, g);
  const double kh = k * h, sh = std::sinh(kh), m1 = piston_height_over_stroke(kh);
  PistonSecondOrder r;
  r.kh = kh;
  r.k2h = k2 * h;
  r.modes = modes;
  r.bound_second_harmonic_m = stokes2_second_harmonic(0.5 * height_m, k, h);
  r.madsen_second_order_amplitude_m = height_m * height_m / (32.0 * h) * (3.0 * std::cosh(kh) / (sh * sh * sh) - 2.0 / m1);
  r.madsen_free_second_harmonic_m = piston_height_over_stroke(r.k2h) * r.madsen_second_order_amplitude_m;
  // First order (complex amplitudes of e^(i omega t)): X1 = Re(Xc e^(i omega t)), Xc = -i S/2, and
  // phi1 = Re(sum_n a_n cosh(k_n (z + h)) e^(i (omega t - k_n x))), a_n from phi1_x = dX1/dt at
  // x = 0 projected on each mode: a_n = -omega Xc sinh(k_n h) / (k_n^2 N_n).
  const Complex i(0.0, 1.0);
  std::vector<Complex> kn{Complex(k, 0.0)};
  for (double kappa : evanescent_wavenumbers(omega, h, modes, g)) kn.push_back(Complex(0.0, -kappa));
  const Complex Xc = -i * (0.5 * height_m / m1);
  std::vector<Complex> a(kn.size()), C(kn.size()), S(kn.size());  // C, S: cosh(k_n h), sinh(k_n h)
  for (std::size_t n = 0; n < kn.size(); ++n) {
    C[n] = std::cosh(kn[n] * h);
    S[n] = std::sinh(kn[n] * h);
    a[n] = -omega * Xc * S[n] / (kn[n] * kn[n] * cosh_overlap(kn[n], kn[n], h));
  }
  // Second order at 2 omega. The paddle: phi2_x(0, z) = 2 i omega X2c - (1/2) Xc phi1_xx(0, z).
  // The surface: g phi2_z + phi2_tt = -d/dt |grad phi1|^2 + (1/g) phi1_t d/dz (phi1_tt + g phi1_z);
  // the pair (m, n)'s part of the right side, with C = cosh(k h), S = sinh(k h),
  //   F_mn = i omega a_m a_n [k_m k_n (C_m C_n - S_m S_n) + (k_n^2 C_m / C_n + k_m^2 C_n / C_m) / 4],
  // is answered by the bound wave B_mn cosh(K (z + h)) e^(-i K x), K = k_m + k_n,
  //   B_mn = F_mn / (g K sinh(K h) - 4 omega^2 cosh(K h)).
  // The free propagating wave c0 cosh(k2 (z + h)) e^(-i k2 x) takes what is left of the paddle
  // condition, projected on cosh(k2 (z + h)).
  Complex rest = 0.0;  // the projection of -phi1-terms and the bound waves' x-velocity, less X2's
  for (std::size_t n = 0; n < kn.size(); ++n) rest += 0.5 * Xc * kn[n] * kn[n] * a[n] * cosh_overlap(k2, kn[n], h);
  for (std::size_t m = 0; m < kn.size(); ++m)
    for (std::size_t n = 0; n < kn.size(); ++n) {
      const Complex F = i * omega * a[m] * a[n] *
                        (kn[m] * kn[n] * (C[m] * C[n] - S[m] * S[n]) + 0.25 * (kn[n] * kn[n] * C[m] / C[n] + kn[m] * kn[m] * C[n] / C[m]));
      const Complex K = kn[m] + kn[n];
      const Complex B = F / (g * K * std::sinh(K * h) - 4.0 * omega * omega * std::cosh(K * h));
      rest += i * K * B * cosh_overlap(k2, K, h);
    }
  // c0 (-i k2 N2) = 2 i omega X2c sinh(k2 h)/k2 + rest; X2c cancels c0.
  const Complex X2c = -rest / (2.0 * i * omega * std::sinh(k2 * h) / k2);
  r.second_order_amplitude_m = -X2c.imag();  // Re(X2c e^(2 i omega t)) = Re X2c cos - Im X2c sin
  r.second_order_quadrature_m = X2c.real();
  r.free_second_harmonic_m = piston_height_over_stroke(r.k2h) * std::abs(X2c);
  return r;
}

std::vector<int> multisine_orders(double repeat_s, double f_min, double f_max) {
  const int n_lo = static_cast<int>(std::ceil(f_min * repeat_s - 1e-9)), n_hi = static_cast<int>(std::floor(f_max * repeat_s + 1e-9));
  std::vector<int> orders;
  for (int n = std::max(1, n_lo); n <= n_hi; ++n)
    if (n % 2 == 1) orders.push_back(n);
  return orders;
}

std::vector<MultisineComponent> piston_multisine(double h, double repeat_s, double f_min, double f_max,
                                                 double height_m, double g) {
  if (!(repeat_s > 0) || !(f_min > 0) || !(f_max >= f_min) || !(height_m > 0))
    throw std::invalid_argument("multisine: repeat_s, the band and the height must be positive");
  const std::vector<int> orders = multisine_orders(repeat_s, f_min, f_max);
  if (orders.empty()) throw std::invalid_argument("multisine: no odd multiple of 1/repeat_s lies in the band");
  const double N = static_cast<double>(orders.size()), pi = std::numbers::pi;
  std::vector<MultisineComponent> out;
  for (std::size_t j = 0; j < orders.size(); ++j) {
    const double f = orders[j] / repeat_s, kh = dispersion(h, 1.0 / f, g).kh;
    const double jj = static_cast<double>(j + 1);
    out.push_back({f, height_m / piston_height_over_stroke(kh), -pi * jj * (jj - 1.0) / N, height_m});
  }
  return out;
}

}  // namespace waves
