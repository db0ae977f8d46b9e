// The run loop's output sampling (flume/simulation.hpp): gauge and energy samples due inside a
// step are interpolated between its two ends, so the sampling intervals do not change the steps,
// and an interpolated sample is within the linear-interpolation error of the true value.
#define BOOST_TEST_MODULE output_sampling
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "flume/simulation.hpp"
#include "io/outputs.hpp"
#include "io/scene.hpp"

namespace {
// A short piston flume, its gauges and energy sampled every `gauge_s` / `energy_s`.
flume::FlumeSpec flume_sampled_every(double gauge_s, double energy_s) {
  const std::string scene =
      "[scene]\nname = \"sampling\"\nduration_s = 0.6\nsettle_s = 0.1\n[fluid]\ndepth_m = 0.3\n"
      "[resolution]\nparticles_per_depth = 8\n[tank]\nlength_m = 2.0\n"
      "[wavemaker]\ntype = \"piston\"\nperiod_s = 0.8\nstroke_m = 0.03\nramp_periods = 0.25\n"
      "[[gauge]]\nname = \"g\"\nx = 0.5\n[output]\ngauge_interval_s = " + std::to_string(gauge_s) +
      "\nenergy_interval_s = " + std::to_string(energy_s) + "\n";
  return io::parse_scene(scene, "sampling.toml");
}

struct Record : flume::RunObserver {
  std::vector<flume::GaugeSample> gauges;
  std::vector<flume::EnergySample> energy;
  void on_gauges(const flume::GaugeSample& s) override { gauges.push_back(s); }
  void on_energy(const flume::EnergySample& e) override { energy.push_back(e); }
};

struct Outcome {
  flume::RunResult result;
  Record record;
  std::string fingerprint;
};
Outcome run_sampled_every(double gauge_s, double energy_s) {
  const auto spec = flume_sampled_every(gauge_s, energy_s);
  flume::Flume fl(spec);
  Outcome o;
  o.result = flume::run(fl, flume::schedule_of(spec), o.record);
  o.fingerprint = io::state_fingerprint(fl.solver().fluid());
  return o;
}
}  // namespace

// Sampling ten times per step or once in ten steps: the same steps, to the bit.
BOOST_AUTO_TEST_CASE(sampling_intervals_do_not_change_the_steps) {
  const Outcome coarse = run_sampled_every(0.05, 0.1), fine = run_sampled_every(0.0002, 0.0003);
  BOOST_REQUIRE(coarse.result.health.ok);
  BOOST_REQUIRE(fine.result.health.ok);
  BOOST_TEST(coarse.result.steps == fine.result.steps);
  BOOST_TEST(coarse.fingerprint == fine.fingerprint);
  BOOST_TEST(fine.result.time_step.min_dt_s > 0.0002);  // the samples are finer than any step
  BOOST_TEST(fine.result.time_step.limited_by_output <= 2);  // only the landing on the end (two shorter steps at most)
  BOOST_TEST(fine.record.gauges.size() == 3001u);
  BOOST_TEST(fine.record.energy.size() == 2001u);
  for (std::size_t k = 0; k < fine.record.gauges.size(); ++k)
    BOOST_TEST_REQUIRE(std::abs(fine.record.gauges[k].t - 0.0002 * k) < 1e-9);
}

// The paddle's displacement at an interpolated sample against its prescribed motion at the
// sample's time: within (dt^2 / 8) max |a| of linear interpolation over one step.
BOOST_AUTO_TEST_CASE(interpolated_samples_are_within_the_interpolation_error) {
  const auto spec = flume_sampled_every(0.0002, 0.1);
  flume::Flume fl(spec);
  Record rec;
  const auto res = flume::run(fl, flume::schedule_of(spec), rec);
  BOOST_REQUIRE(res.health.ok);
  double a_max = 0, worst = 0;
  for (double t = 0; t <= spec.duration_s; t += 1e-4) a_max = std::max(a_max, std::abs(fl.paddle_motion(t).ax));
  const double bound = res.time_step.max_dt_s * res.time_step.max_dt_s / 8 * a_max;
  for (const auto& s : rec.gauges) {
    BOOST_REQUIRE(s.paddle.size() == 3u);
    const double err = std::abs(s.paddle[0] - fl.paddle_motion(s.t).dx);
    worst = std::max(worst, err);
    BOOST_TEST_REQUIRE(err <= bound * (1 + 1e-9) + 1e-15, "t = " << s.t);
  }
  BOOST_TEST_MESSAGE("paddle displacement: worst interpolation error " << worst << " m, bound " << bound << " m");
  BOOST_TEST(worst > 0.0);  // samples inside steps were interpolated, not taken at a step's end
}

BOOST_AUTO_TEST_CASE(between_samples_is_linear_in_every_field) {
  flume::GaugeSample a, b;
  a.t = 1; b.t = 3;
  a.eta = {0.0, 1.0}; b.eta = {2.0, -1.0};
  a.probes = {4.0}; b.probes = {8.0};
  a.fluid_front_x = 1; b.fluid_front_x = 2;
  const auto m = flume::between_samples(a, b, 1.5);
  BOOST_TEST(m.t == 1.5);
  BOOST_TEST(m.eta[0] == 0.5);
  BOOST_TEST(m.eta[1] == 0.5);
  BOOST_TEST(m.probes[0] == 5.0);
  BOOST_TEST(m.fluid_front_x == 1.25);
  flume::EnergySample e0, e1;
  e0.t = 0; e1.t = 1; e0.kinetic = 1; e1.kinetic = 3; e0.wall_penetrations = 2; e1.wall_penetrations = 0;
  const auto e = flume::between_samples(e0, e1, 0.25);
  BOOST_TEST(e.kinetic == 1.5);
  BOOST_TEST(e.wall_penetrations == 2);  // the larger: penetrations are counted, not interpolated
}
