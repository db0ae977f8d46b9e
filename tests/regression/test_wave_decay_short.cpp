// The wave-decay study's short form, as CI runs it: the quick scene of
// studies/wave-decay (kh = 1, H/L = 0.02, gauges every half wavelength from 1 L to 4 L, a
// sponge at the end) with the modern preset at 10 particles per depth (about a minute on
// 2 cores). Bounds: the scheme's goals at this resolution, decay at most 3 % per wavelength
// (measured 1.97 % on 2026-12-17; the fourtakas preset 6.7 %, the thesis preset 50 %), height
// at 1 L within 3 % of Biesel (measured 1.012), celerity within 1 % of the dispersion relation
// (+0.5 %), and a monotone fall of height along the flume (no growing noise). The sponge over
// the last 6.3 m damps the wave entering it: over the last four periods the rms elevation
// 0.5 m before the far wall is below a fifth of that at its entrance.
#define BOOST_TEST_MODULE wave_decay_short
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "flume/gauges.hpp"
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
// rms about the mean over t >= t0.
double rms_after(const std::vector<double>& t, const std::vector<double>& v, double t0) {
  double s = 0, s2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) { s += v[i]; s2 += v[i] * v[i]; ++n; }
  return n > 1 ? std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n))) : 0.0;
}
}  // namespace

BOOST_AUTO_TEST_CASE(modern_preset_wave_meets_the_scheme_goals_at_ten_per_depth) {
  const auto spec = io::load_scene(SPHFLUME_SOURCE_DIR "/studies/wave-decay/quick.toml",
                                   {"scene.preset=\"modern\"", "resolution.particles_per_depth=10"});
  // Two more gauges, raw elevations at the sponge's entrance and 0.5 m before the end wall.
  auto with_sponge_gauges = spec;
  for (double x : {spec.length_m - spec.absorber.length_m, spec.length_m - 0.5}) {
    flume::GaugeSpec g;
    g.name = "sponge";
    g.x_m = x;
    g.zero = flume::GaugeSpec::Zero::Still;
    with_sponge_gauges.gauges.push_back(g);
  }
  flume::Flume fl(with_sponge_gauges);
  Recorder rec;
  const auto res = flume::run(fl, flume::schedule_of(with_sponge_gauges), rec);
  BOOST_REQUIRE(rec.eta.size() == spec.gauges.size() + 2);
  const std::vector<double> sponge_in = rec.eta[spec.gauges.size()], sponge_end = rec.eta[spec.gauges.size() + 1];
  rec.eta.resize(spec.gauges.size());
  BOOST_REQUIRE_MESSAGE(res.health.ok, res.health.detail);
  BOOST_TEST(res.max_wall_penetrations == 0);
  const auto d = flume::wave_decay(spec, rec.t, rec.eta);
  BOOST_REQUIRE(d.ok);
  BOOST_REQUIRE(d.x.size() == spec.gauges.size());
  BOOST_TEST_MESSAGE("decay " << d.decay_percent_per_L << " %/L, H(1L)/Biesel " << d.H1_over_biesel
                              << ", celerity error " << d.celerity_error_percent << " %");
  BOOST_TEST(d.decay_percent_per_L <= 3.0);
  BOOST_TEST(d.decay_percent_per_L > 0.0);
  BOOST_TEST(std::abs(d.H1_over_biesel - 1.0) <= 0.03);
  BOOST_TEST(std::abs(d.celerity_error_percent) <= 1.0);
  for (std::size_t k = 1; k < d.H.size(); ++k) BOOST_TEST(d.H[k] < d.H[k - 1] * 1.01, "height grows at x = " << d.x[k]);
  const double t0 = spec.duration_s - 4 * spec.wavemaker.period_s;
  const double in = rms_after(rec.t, sponge_in, t0), end = rms_after(rec.t, sponge_end, t0);
  BOOST_TEST_MESSAGE("sponge: rms elevation " << in << " m at its entrance, " << end << " m 0.5 m before the wall");
  BOOST_TEST(in > 0.2 * 0.0628 / std::sqrt(8.0));  // the wave has arrived (rms of a sine of H/2 is H / sqrt 8)
  BOOST_TEST(end < 0.2 * in);
}
