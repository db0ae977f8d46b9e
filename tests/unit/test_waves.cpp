// Wave theory: dispersion over the whole range, spot values, Biesel, harmonic analysis.
#define BOOST_TEST_MODULE waves
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"
#include "waves/wavemaker.hpp"

BOOST_AUTO_TEST_CASE(dispersion_spot_values_thesis_case_1) {
  const auto w = waves::dispersion(0.8, 2.0);
  BOOST_TEST(std::abs(w.kh - 1.036514) < 2e-6);
  BOOST_TEST(std::abs(w.wavelength_m - 4.849476) < 1e-5);
  BOOST_TEST(std::abs(w.group_celerity_mps - 1.854900) < 1e-5);
}

BOOST_AUTO_TEST_CASE(dispersion_residual_over_the_whole_range) {
  const double g = 9.81, d = 1.0;
  for (double x = -4; x <= 3.0001; x += 0.05) {  // omega^2 d / g from 1e-4 to 1e3
    const double omega = std::sqrt(std::pow(10.0, x) * g / d);
    const double k = waves::wavenumber(omega, d, g);
    const double res = std::abs(g * k * std::tanh(k * d) - omega * omega) / (omega * omega);
    BOOST_TEST(res < 1e-12, "omega^2 d/g = 1e" << x << ": residual " << res);
  }
  // Limits: shallow k -> omega / sqrt(g d), deep k -> omega^2 / g.
  const double ws = std::sqrt(1e-4 * g);
  BOOST_TEST(std::abs(waves::wavenumber(ws, d, g) / (ws / std::sqrt(g * d)) - 1) < 1e-4);
  const double wd = std::sqrt(1e3 * g);
  BOOST_TEST(std::abs(waves::wavenumber(wd, d, g) / (wd * wd / g) - 1) < 1e-12);
}

BOOST_AUTO_TEST_CASE(biesel_piston) {
  BOOST_TEST(std::abs(waves::piston_height_over_stroke(waves::dispersion(0.8, 2.0).kh) - 1.015056) < 1e-5);
  BOOST_TEST(std::abs(waves::piston_height_over_stroke(1e-3) / 1e-3 - 1) < 1e-5);  // shallow: H/S = kh
  BOOST_TEST(std::abs(waves::piston_height_over_stroke(50) - 2) < 1e-12);       // deep: H/S = 2
}

BOOST_AUTO_TEST_CASE(harmonic_analysis_recovers_a_synthetic_record) {
  const double T = 2.0, w = 2 * std::numbers::pi / T;
  std::vector<double> t, e;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(0.02 * k);
    e.push_back(0.003 + 0.05 * std::cos(w * t.back() - 0.4) + 0.007 * std::cos(2 * w * t.back() - 1.1));
  }
  const auto h = waves::harmonic_analysis(t, e, T, 3.0, 19.5, 3);
  BOOST_TEST(std::abs(h.mean - 0.003) < 1e-10);
  BOOST_TEST(std::abs(h.amplitude[0] - 0.05) < 1e-10);
  BOOST_TEST(std::abs(h.phase[0] - 0.4) < 1e-8);
  BOOST_TEST(std::abs(h.amplitude[1] - 0.007) < 1e-10);
  BOOST_TEST(std::abs(h.amplitude[2]) < 1e-10);
  BOOST_TEST(std::abs(h.t_to - 19.0) < 1e-12);  // cut to eight whole periods
  const auto z = waves::zero_up_crossing_heights(t, e, 3.0, 19.5);
  BOOST_TEST(z.heights.size() >= 6u);
  BOOST_TEST(std::abs(z.mean - 2 * 0.05) < 0.01);
}
