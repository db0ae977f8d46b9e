// Second-order wave generation in the SPH flume (studies/wave-generation/quick.toml: d = 0.4 m,
// kh = 0.60, H = 0.04 m, modern preset, 10 per depth; two runs of about a minute each). The
// second harmonic along 6.5 m of gauges is split into its bound and free waves
// (flume::second_harmonic_along_flume). A first-order paddle's free harmonic and the bound one
// against second-order theory (Schaffer 1996; Stokes), within 10 %, the accuracy of the split with
// the SPH's own 3 % short-wave celerity error (measured on the full flume, 2026-12-19: free
// +1.3 %, bound +0.1 %). With `wavemaker.order = 2` the free harmonic must fall well below it:
// the goal is 10 % of the first-order value; measured 12.5 % on the full flume (docs/results.md
// says why), so this guards the correction at a fifth.
#define BOOST_TEST_MODULE second_order_short
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "flume/simulation.hpp"
#include "flume/wave_heights.hpp"
#include "io/scene.hpp"

namespace {
struct Recorder : flume::RunObserver {
  std::vector<double> t;
  std::vector<std::vector<double>> eta;
  void on_gauges(const flume::GaugeSample& s) override {
    t.push_back(s.t);
    eta.resize(s.eta.size());
    for (std::size_t k = 0; k < s.eta.size(); ++k) eta[k].push_back(s.eta[k]);
  }
};

flume::SecondHarmonicAlongFlume run_order(int order) {
  const auto spec = io::load_scene(SPHFLUME_SOURCE_DIR "/studies/wave-generation/quick.toml",
                                   {"wavemaker.order=" + std::to_string(order)});
  flume::Flume fl(spec);
  Recorder rec;
  const auto res = flume::run(fl, flume::schedule_of(spec), rec);
  BOOST_REQUIRE_MESSAGE(res.health.ok, res.health.detail);
  const auto s = flume::second_harmonic_along_flume(spec, rec.t, rec.eta, 11.0, 4);
  BOOST_TEST_MESSAGE("order " << order << ": first harmonic " << s.mean_first_m << " m; second: bound " << s.bound_m
                              << " m (Stokes " << s.theory_bound_m << "), free " << s.free_m << " m (first-order theory "
                              << s.theory_free_first_order_m << "), fit residual " << s.rms_residual_m << " m");
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(second_order_paddle_cancels_the_free_second_harmonic) {
  const auto first = run_order(1);
  BOOST_TEST(std::abs(first.mean_first_m / 0.02 - 1) < 0.05);
  BOOST_TEST(std::abs(first.free_m / first.theory_free_first_order_m - 1) < 0.10);
  BOOST_TEST(std::abs(first.bound_m / first.theory_bound_m - 1) < 0.10);
  const auto second = run_order(2);
  BOOST_TEST(std::abs(second.bound_m / second.theory_bound_m - 1) < 0.10);
  BOOST_TEST(second.free_m < 0.2 * first.free_m);
}
