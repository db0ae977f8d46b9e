#include "waves/reflection.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"

namespace waves {
namespace {
using cd = std::complex<double>;

// Distance of s (in wavelengths) from the nearest multiple of 1/2.
double off_half(double s) {
  const double r = std::fmod(std::abs(s), 0.5);
  return std::min(r, 0.5 - r);
}
}  // namespace

ReflectionResult separate_reflection(const std::vector<double>& t, const std::vector<std::vector<double>>& rec,
                                     const std::vector<double>& x, double T, double depth, double t_from, double t_to,
                                     ReflectionMethod method, double g) {
  const std::size_t P = rec.size();
  if (P != x.size()) throw std::invalid_argument("reflect: as many positions as gauges are needed");
  if (method == ReflectionMethod::GodaSuzuki && P != 2) throw std::invalid_argument("reflect: goda needs exactly two gauges");
  if (method == ReflectionMethod::MansardFunke && P != 3)
    throw std::invalid_argument("reflect: mansard-funke needs exactly three gauges");
  const auto w = dispersion(depth, T, g);
  const double L = w.wavelength_m, k = w.k;
  ReflectionResult r;
  // Placement rules.
  bool any_good_pair = false;
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t q = p + 1; q < P; ++q) {
      const double s = (x[q] - x[p]) / L;
      if (off_half(s) >= 0.05) any_good_pair = true;
    }
  if (!any_good_pair) {
    std::ostringstream m;
    m.precision(4);
    m << "reflect: singular gauge spacing: every spacing is within 0.05 L of a multiple of L/2 (L = " << L << " m)";
    throw std::invalid_argument(m.str());
  }
  if (method == ReflectionMethod::GodaSuzuki) {
    const double s = std::abs(x[1] - x[0]) / L;
    if (off_half(s) < 0.05) {
      std::ostringstream m;
      m.precision(4);
      m << "reflect: gauge spacing " << s << " L is within 0.05 L of a multiple of L/2 (L = " << L
        << " m); Goda & Suzuki need 0.05 < dx/L < 0.45";
      throw std::invalid_argument(m.str());
    }
  } else {
    const double x12 = std::abs(x[1] - x[0]) / L, x13 = std::abs(x[2] - x[0]) / L;
    if (std::abs(x12 - 0.1) > 0.05) r.warnings.push_back("x12 is not near L/10 (Mansard & Funke's recommendation)");
    if (x13 <= 1.0 / 6 || x13 >= 1.0 / 3) r.warnings.push_back("x13 is outside (L/6, L/3) (Mansard & Funke)");
    if (std::abs(x13 - 0.2) < 0.01 || std::abs(x13 - 0.3) < 0.01)
      r.warnings.push_back("x13 is near L/5 or 3L/10, which Mansard & Funke exclude");
  }
  // First-harmonic complex amplitude at each gauge: eta = c cos(wt) + s sin(wt) = Re((c + i s) e^(-i w t)).
  std::vector<cd> B;
  for (std::size_t p = 0; p < P; ++p) {
    const auto h = harmonic_analysis(t, rec[p], T, t_from, t_to, 3);
    // harmonic_analysis gives a cos(wt - phi) = a cos(phi) cos(wt) + a sin(phi) sin(wt).
    B.emplace_back(h.amplitude[0] * std::cos(h.phase[0]), h.amplitude[0] * std::sin(h.phase[0]));
    r.t_from = h.t_from;
    r.t_to = h.t_to;
  }
  Eigen::MatrixXcd A(P, 2);
  Eigen::VectorXcd b(P);
  for (std::size_t p = 0; p < P; ++p) {
    A(p, 0) = std::exp(cd(0, k * x[p]));
    A(p, 1) = std::exp(cd(0, -k * x[p]));
    b(p) = B[p];
  }
  const Eigen::Vector2cd a = A.colPivHouseholderQr().solve(b);
  r.incident_amplitude = std::abs(a(0));
  r.reflected_amplitude = std::abs(a(1));
  r.Kr = r.reflected_amplitude / r.incident_amplitude;
  r.reflected_phase = std::arg(a(1) / a(0));
  r.residual = std::sqrt((A * a - b).squaredNorm() / P);
  r.method = method == ReflectionMethod::GodaSuzuki ? "goda" : "mansard-funke";
  return r;
}

}  // namespace waves
