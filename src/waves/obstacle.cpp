#include "waves/obstacle.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "waves/dispersion.hpp"

namespace waves {
namespace {

using cd = std::complex<double>;

// Vertical modes of a region of depth D: wavenumbers k_0 (real) and i kappa_n, and the norms
// of cosh(k (z + D)) over [-D, 0].
struct Modes {
  double depth;
  std::vector<cd> k;     // k_0, i kappa_1, ...
  std::vector<double> norm;  // sqrt(int cosh^2)
};

Modes vertical_modes(double omega, double D, int count, double g) {
  Modes m{D, {}, {}};
  const double k0 = wavenumber(omega, D, g);
  m.k.emplace_back(k0, 0.0);
  m.norm.push_back(std::sqrt(0.5 * (D + std::sinh(2 * k0 * D) / (2 * k0))));
  for (double kap : evanescent_wavenumbers(omega, D, count - 1, g)) {
    m.k.emplace_back(0.0, kap);
    m.norm.push_back(std::sqrt(0.5 * (D + std::sin(2 * kap * D) / (2 * kap))));
  }
  return m;
}

// int_{-h1}^{0} cosh(a (z + h1)) cosh(c (z + h)) dz for complex a, c (h1 < h).
cd overlap(cd a, double h1, cd c, double h) {
  auto piece = [&](cd s, cd shift) -> cd {  // int_{-h1}^0 cosh(s z + shift) dz
    if (std::abs(s) * h1 < 1e-6) {
      const cd mid = shift - s * (0.5 * h1);
      return h1 * std::cosh(mid);  // error O((s h1)^2)
    }
    return (std::sinh(shift) - std::sinh(shift - s * h1)) / s;
  };
  return 0.5 * (piece(a + c, a * h1 + c * h) + piece(a - c, a * h1 - c * h));
}

// Reflection coefficient (modulus one) of the half problem, symmetric (true) or antisymmetric.
cd half_problem(const Modes& out, const Modes& in, double b, const Eigen::MatrixXcd& C, bool symmetric) {
  const int N = static_cast<int>(out.k.size()), M = static_cast<int>(in.k.size());
  // f_m = d/dx of the crest mode's x-dependence at x = b, normalised to one there.
  Eigen::VectorXcd f(M);
  for (int m = 0; m < M; ++m) {
    const cd q = in.k[m];
    f(m) = symmetric ? -q * std::tan(q * b) : q / std::tan(q * b);
  }
  // Unknowns a_n (outgoing amplitudes), incoming propagating mode of amplitude one:
  //   (i K - C^T F C) a = (C^T F C + i k_0) e_0.
  const Eigen::MatrixXcd CtFC = C.transpose() * f.asDiagonal() * C;
  Eigen::MatrixXcd A = -CtFC;
  for (int n = 0; n < N; ++n) A(n, n) += cd(0, 1) * out.k[n];
  Eigen::VectorXcd rhs = CtFC.col(0);
  rhs(0) += cd(0, 1) * out.k[0];
  const Eigen::VectorXcd a = A.partialPivLu().solve(rhs);
  return a(0);
}

}  // namespace

ObstacleResult obstacle_reflection(double h, double d, double B, double T, int modes, double g) {
  if (!(h > 0) || !(d > 0) || !(d < h) || !(B > 0) || !(T > 0) || modes < 1)
    throw std::invalid_argument("obstacle: need depth > height > 0, width > 0, period > 0, modes >= 1");
  const double omega = 2 * std::numbers::pi / T, h1 = h - d, b = 0.5 * B;
  const int N = modes, M = std::max(1, static_cast<int>(std::lround(modes * h1 / h)));
  const Modes out = vertical_modes(omega, h, N, g), in = vertical_modes(omega, h1, M, g);
  // C(m, n) = int over the gap of Y_m Z_n, both normalised.
  Eigen::MatrixXcd C(M, N);
  for (int m = 0; m < M; ++m)
    for (int n = 0; n < N; ++n)
      C(m, n) = overlap(in.k[m], h1, out.k[n], h) / (in.norm[m] * out.norm[n]);
  const cd Rs = half_problem(out, in, b, C, true), Ra = half_problem(out, in, b, C, false);
  ObstacleResult r;
  r.Kr = std::abs(0.5 * (Rs + Ra));
  r.Kt = std::abs(0.5 * (Rs - Ra));
  r.modes_outside = N;
  r.modes_crest = M;
  r.kh = out.k[0].real() * h;
  return r;
}

ObstacleConvergence obstacle_convergence(double h, double d, double B, double T, int modes, double g) {
  ObstacleConvergence c;
  c.at_n = obstacle_reflection(h, d, B, T, modes, g);
  c.at_half_n = obstacle_reflection(h, d, B, T, std::max(1, modes / 2), g);
  const double n1 = c.at_half_n.modes_outside, n2 = c.at_n.modes_outside;
  c.Kr_change = std::abs(c.at_n.Kr - c.at_half_n.Kr);
  c.Kr_extrapolated = n2 > n1 ? (n2 * c.at_n.Kr - n1 * c.at_half_n.Kr) / (n2 - n1) : c.at_n.Kr;
  return c;
}

}  // namespace waves
