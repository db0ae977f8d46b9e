// Kernels: normalisation by quadrature, gradient consistency with W, and the discrete
// sums on a lattice (partition of unity, zero-order and first-order gradient consistency).
#define BOOST_TEST_MODULE kernels
#include <gsl/gsl_integration.h>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "sph/kernels.hpp"

namespace {
template <class K>
double integrate_2d(const K& W, double a, double b) {
  // Integral of 2 pi r W(r) over [a, b], 64-point Gauss-Legendre (exact for the spline pieces).
  gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(64);
  gsl_function f{[](double r, void* p) { return 2.0 * std::numbers::pi * r * static_cast<const K*>(p)->W(r); },
                 const_cast<K*>(&W)};
  const double v = gsl_integration_glfixed(&f, a, b, t);
  gsl_integration_glfixed_table_free(t);
  return v;
}

template <class K>
void check_gradient(const K& W) {
  const double h = W.h;
  for (double q = 0.05; q < K::support_ratio - 0.05; q += 0.0371) {
    const double r = q * h, e = 1e-6 * h;
    const double fd = (W.W(r + e) - W.W(r - e)) / (2 * e);
    const double an = W.grad_over_r(r) * r;
    BOOST_TEST(std::abs(an - fd) <= 1e-6 * std::abs(W.W(0)) / h, "q = " << q << ": dW/dr " << an << " vs FD " << fd);
  }
}

template <class K>
void check_lattice(const K& W, double dx) {
  // Interior particle at the origin of a square lattice of spacing dx.
  const int m = static_cast<int>(std::ceil(W.support() / dx)) + 1;
  double sumW = 0, gx = 0, gy = 0, xx = 0, xy = 0, yy = 0;
  const double V = dx * dx;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j) {
      const double rx = -i * dx, ry = -j * dx;  // r_i - r_j with r_i = 0
      const double r = std::hypot(rx, ry);
      if (r >= W.support()) continue;
      sumW += V * W.W(r);
      if (r == 0) continue;
      const double F = W.grad_over_r(r);
      gx += V * F * rx; gy += V * F * ry;
      // sum_j V_j (x_j - x_i) (x) grad_i W_ij ~ identity
      xx += V * (-rx) * F * rx; xy += V * (-rx) * F * ry; yy += V * (-ry) * F * ry;
    }
  BOOST_TEST(std::abs(sumW - 1.0) < 0.01, "partition of unity " << sumW);
  BOOST_TEST(std::abs(gx) < 1e-12); BOOST_TEST(std::abs(gy) < 1e-12);
  BOOST_TEST(std::abs(xx - 1.0) < 0.01, "first moment xx " << xx);
  BOOST_TEST(std::abs(yy - 1.0) < 0.01, "first moment yy " << yy);
  BOOST_TEST(std::abs(xy) < 1e-12);
}
}  // namespace

BOOST_AUTO_TEST_CASE(cubic_spline_integrates_to_one) {
  for (double h : {0.01, 0.096, 1.0}) {
    const sph::CubicSpline W(h);
    const double I = integrate_2d(W, 0, h) + integrate_2d(W, h, 2 * h);
    BOOST_TEST_MESSAGE("cubic spline, h = " << h << ": integral - 1 = " << I - 1.0);
    BOOST_TEST(std::abs(I - 1.0) < 1e-6, "h = " << h << ": integral " << I);
    BOOST_TEST(W.W(2 * h) == 0.0);
    BOOST_TEST(std::abs(W.W(0) - 10.0 / (7.0 * std::numbers::pi * h * h)) < 1e-12 / (h * h));
  }
}

BOOST_AUTO_TEST_CASE(gaussian_integrates_to_one) {
  for (double h : {0.01, 0.096, 1.0}) {
    const sph::Gaussian W(h);
    double I = 0;
    for (int k = 0; k < 6; ++k) I += integrate_2d(W, 0.5 * k * h, 0.5 * (k + 1) * h);
    BOOST_TEST_MESSAGE("gaussian, h = " << h << ": integral - 1 = " << I - 1.0);
    BOOST_TEST(std::abs(I - 1.0) < 1e-6, "h = " << h << ": integral " << I);
  }
}

BOOST_AUTO_TEST_CASE(wendland_c2_integrates_to_one) {
  for (double h : {0.01, 0.096, 1.0}) {
    const sph::WendlandC2 W(h);
    const double I = integrate_2d(W, 0, h) + integrate_2d(W, h, 2 * h);
    BOOST_TEST_MESSAGE("wendland C2, h = " << h << ": integral - 1 = " << I - 1.0);
    BOOST_TEST(std::abs(I - 1.0) < 1e-6, "h = " << h << ": integral " << I);
  }
}

BOOST_AUTO_TEST_CASE(gradients_are_the_derivative_of_W) {
  check_gradient(sph::CubicSpline(0.096));
  check_gradient(sph::Gaussian(0.096));
  check_gradient(sph::WendlandC2(0.096));
  // The branch-free forms used in the pair loop agree with the plain ones inside the support.
  const sph::CubicSpline C(0.096);
  const sph::WendlandC2 Wc(0.096);
  for (double q = 0.01; q < 2.0; q += 0.013) {
    BOOST_TEST(std::abs(C.grad_over_r_inside(q * 0.096) - C.grad_over_r(q * 0.096)) <= 1e-12 * std::abs(C.grad_over_r(q * 0.096)));
    BOOST_TEST(std::abs(Wc.grad_over_r_inside(q * 0.096) - Wc.grad_over_r(q * 0.096)) <= 1e-12 * std::abs(Wc.grad_over_r(q * 0.096)) + 1e-300);
  }
}

BOOST_AUTO_TEST_CASE(lattice_sums_are_consistent) {
  for (double ratio : {1.2, 1.5}) {
    const double dx = 0.08;
    check_lattice(sph::CubicSpline(ratio * dx), dx);
    check_lattice(sph::Gaussian(ratio * dx), dx);
  }
  // Wendland C2 is flatter: its lattice sums reach 1 % only from h/dx = 1.5 (at 1.2 its
  // first moment is 0.964); DualSPHysics uses h = 1.7 dx with it.
  for (double ratio : {1.5, 2.0}) check_lattice(sph::WendlandC2(ratio * 0.08), 0.08);
}
