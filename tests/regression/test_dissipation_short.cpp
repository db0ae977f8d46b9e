// The dissipation study's short form: the standing wave of studies/dissipation/basin.toml
// (second mode, kh = 0.98, ten periods) at 10 particles per depth with the modern preset, and
// with a viscosity of 5e-3 m^2/s in each of the two viscous forms. Known answers: the
// frequency of linear theory (within 2 % at this resolution, the wave-decay study's celerity
// bound; measured +0.5 %); the rate a viscosity adds to the scheme's own is Lamb's 2 nu k^2
// for the Monaghan-Cleary form and half of it for Morris's (whose dissipation mu |grad v|^2 is
// half of 2 mu e:e in irrotational flow), each within 20 % of Lamb's rate (at this resolution
// the scheme's own rate, subtracted, is small against Lamb's but not exactly additive; the
// study checks 10 % at 20 per depth). The scheme's own damping (equivalent to 0.2 % per
// wavelength of a progressive wave, measured 2026-12-17, rate 0.00095 +- 0.00052 1/s) is
// bounded by the scheme's goal at 20 particles per depth, 1 % per wavelength, and must stay
// positive (a standing wave that grows gains energy from nowhere).
#define BOOST_TEST_MODULE dissipation_short
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "flume/simulation.hpp"
#include "flume/standing_wave.hpp"
#include "io/scene.hpp"

namespace {
struct Recorder : flume::RunObserver {
  int gauge = 0;
  std::vector<double> t, eta;
  void on_gauges(const flume::GaugeSample& s) override {
    t.push_back(s.t);
    eta.push_back(s.eta.at(gauge));
  }
};

flume::StandingWaveDamping damping_of(const std::vector<std::string>& sets) {
  std::vector<std::string> all{"resolution.particles_per_depth=10"};
  all.insert(all.end(), sets.begin(), sets.end());
  const auto spec = io::load_scene(SPHFLUME_SOURCE_DIR "/studies/dissipation/basin.toml", all);
  flume::Flume fl(spec);
  Recorder rec;
  rec.gauge = flume::antinode_gauge(spec);
  const auto res = flume::run(fl, flume::schedule_of(spec), rec);
  BOOST_REQUIRE_MESSAGE(res.health.ok, res.health.detail);
  BOOST_TEST(res.max_wall_penetrations == 0);
  auto d = flume::standing_wave_damping(spec, fl.sound_speed(), rec.t, rec.eta);
  BOOST_REQUIRE_MESSAGE(d.ok, d.reason);
  return d;
}

const std::string mc_effects =
    "physics.effects=[\"monaghan_cleary_viscosity\", \"delta_sph\", \"gravity\", \"dummy_particle_walls\"]";
}  // namespace

BOOST_AUTO_TEST_CASE(standing_wave_frequency_and_viscous_damping_against_linear_theory) {
  const auto own = damping_of({"scene.preset=\"modern\""});
  BOOST_TEST_MESSAGE("modern preset: rate " << own.fit.rate_per_s << " 1/s, frequency error "
                                            << own.frequency_error_percent << " %, equivalent decay "
                                            << own.equivalent_decay_percent_per_L << " %/L");
  BOOST_TEST(std::abs(own.frequency_error_percent) < 2.0);
  BOOST_TEST(own.fit.rate_per_s > 0.0);
  BOOST_TEST(own.equivalent_decay_percent_per_L < 1.0);

  const auto mc = damping_of({mc_effects, "physics.monaghan_cleary_viscosity.kinematic_viscosity_m2ps=5e-3"});
  const auto morris = damping_of({"scene.preset=\"modern\"", "physics.laminar_viscosity.kinematic_viscosity_m2ps=5e-3"});
  const double lamb = mc.theory.viscous_rate_per_s;
  BOOST_TEST(std::abs(lamb - 2 * 5e-3 * mc.theory.k * mc.theory.k) < 1e-12);
  const double mc_added = (mc.fit.rate_per_s - own.fit.rate_per_s) / lamb;
  const double morris_added = (morris.fit.rate_per_s - own.fit.rate_per_s) / lamb;
  BOOST_TEST_MESSAGE("added / Lamb: Monaghan-Cleary " << mc_added << ", Morris " << morris_added);
  BOOST_TEST(std::abs(mc_added - 1.0) < 0.2);
  BOOST_TEST(std::abs(morris_added - 0.5) < 0.2);
  BOOST_TEST(std::abs(mc.frequency_error_percent) < 2.0);
}

BOOST_AUTO_TEST_CASE(a_damped_oscillation_is_fitted_exactly) {
  // A synthetic record: the fit returns its rate and frequency to 1e-6.
  std::vector<double> t, eta;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(0.01 * i);
    eta.push_back(0.03 * std::exp(-0.02 * t.back()) * std::cos(3.9 * t.back() + 0.4) + 0.001);
  }
  const auto f = waves::fit_damped_oscillation(t, eta, 0.5, 20.0, 3.7);
  BOOST_REQUIRE(f.ok);
  BOOST_TEST(std::abs(f.rate_per_s - 0.02) < 1e-6);
  BOOST_TEST(std::abs(f.omega_rad_s - 3.9) < 1e-6);
  BOOST_TEST(std::abs(f.amplitude_m - 0.03 * std::exp(-0.02 * 0.5)) < 1e-8);
  BOOST_TEST(std::abs(f.offset_m - 0.001) < 1e-8);
}
