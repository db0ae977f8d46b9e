// The short forms of study-validation, study-profiles and the sensitivity studies, as CI runs
// them. Physical bounds, each with the measured value it was set against:
//  - case 1 (linear, Ursell 4.7), modern preset, 10 per depth: first-harmonic height at L within
//    10 % of Biesel (measured -5.4 %), phase within 0.2 rad of k x (-0.05), NRMS within 0.25
//    (0.10); the free-surface profile over the steady flume has the dispersion relation's
//    wavelength within 3 %; against the potential-flow reference tank on the same scene, the
//    same bounds at every gauge (measured 2026-12-20: -0.8 / -1.7 / -2.8 %, -0.06 / -0.07 /
//    -0.09 rad, NRMS 0.10 / 0.09 / 0.10), and the tank itself within 3 % of Biesel at L
//    (its 1 L beach returns a few per cent; measured +0.8 %);
//  - case 2, thesis preset: refining 250 x 5 to 400 x 8 brings the height at L nearer Biesel
//    (convergence), and the coarse smoothing h = 0.8 dx at 250 x 5 stays stable.
#define BOOST_TEST_MODULE validation_short
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>

#include "flume/gauges.hpp"
#include "reference/reference_run.hpp"
#include "studies/wave_validation.hpp"
#include "waves/dispersion.hpp"

namespace {
struct InSource {
  InSource() { std::filesystem::current_path(SPHFLUME_SOURCE_DIR); }  // the base scenes' relative paths
};
}  // namespace

BOOST_FIXTURE_TEST_CASE(case1_modern_follows_linear_theory, InSource) {
  const auto L = waves::dispersion(0.8, 2.0, 9.81).wavelength_m;
  // One profile at t = 16 s, when the steady wave fills the flume up to the sponge (12.15 m).
  std::vector<double> x, eta;
  auto hook = [&](std::size_t, const flume::Flume& fl, int) {
    if (std::abs(fl.solver().time() - 16.0) > 1e-6) return;
    for (double xi = 0.25 * L; xi <= 12.15; xi += fl.spacing()) {
      x.push_back(xi);
      eta.push_back(flume::free_surface_elevation(fl.solver().fluid(), fl.spec().kernel, fl.smoothing_length(),
                                                  fl.spacing(), xi, fl.bed_y(xi), fl.still_level())
                        .elevation_m);
    }
  };
  studies::Case c{"case 1, modern, 10 per depth", {"scene.preset=\"modern\"", "resolution.particles_per_depth=10"}, 2.0};
  const auto res = studies::run_sweep(studies::thesis_case_scene(1), {c}, 1, hook);
  BOOST_REQUIRE(res[0].run.health.ok);
  const auto g = studies::compare_with_theory(res[0]);
  const auto* atL = studies::gauge_at(g, 1.0);
  BOOST_REQUIRE(atL && atL->ok);
  BOOST_TEST_MESSAGE("case 1 at L: H1/HB " << atL->H1_over_biesel << ", phase error " << atL->phase_error_rad << " rad, NRMS "
                                           << atL->nrms_linear);
  BOOST_TEST(std::abs(atL->H1_over_biesel - 1) <= 0.10);
  BOOST_TEST(std::abs(atL->phase_error_rad) <= 0.2);
  BOOST_TEST(atL->nrms_linear <= 0.25);
  BOOST_TEST(atL->periods >= 4);
  // Against the reference tank, every gauge.
  const auto tank = reference::run_reference(res[0].spec, reference::ReferenceOptions{});
  BOOST_REQUIRE_MESSAGE(tank.ok, tank.failure);
  for (const auto& c : studies::compare_with_theory(res[0], &tank)) {
    BOOST_REQUIRE(c.reference_ok);
    BOOST_TEST_MESSAGE("against the reference tank at " << c.gauge << ": H1 x " << c.H1_over_reference << ", phase "
                                                        << c.phase_vs_reference_rad << " rad, NRMS " << c.nrms_reference);
    BOOST_TEST(std::abs(c.H1_over_reference - 1) <= 0.10);
    BOOST_TEST(std::abs(c.phase_vs_reference_rad) <= 0.2);
    BOOST_TEST(c.nrms_reference <= 0.25);
  }
  const auto* tank_at_L = studies::gauge_at(studies::compare_with_theory(res[0].spec, tank), 1.0);
  BOOST_REQUIRE(tank_at_L && tank_at_L->ok);
  BOOST_TEST_MESSAGE("the reference tank at L: " << tank_at_L->H1_over_biesel << " x Biesel");
  BOOST_TEST(std::abs(tank_at_L->H1_over_biesel - 1) <= 0.03);
  // Wavelength: mean spacing of the profile's up-crossings.
  std::vector<double> ups;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (eta[i - 1] < 0 && eta[i] >= 0) ups.push_back(x[i - 1] + (x[i] - x[i - 1]) * -eta[i - 1] / (eta[i] - eta[i - 1]));
  BOOST_REQUIRE(ups.size() >= 2);
  const double L_sph = (ups.back() - ups.front()) / (ups.size() - 1);
  BOOST_TEST_MESSAGE("wavelength from the profile " << L_sph << " m, linear " << L << " m");
  BOOST_TEST(std::abs(L_sph / L - 1) <= 0.03);
}

BOOST_FIXTURE_TEST_CASE(case2_thesis_converges_and_coarse_smoothing_is_stable, InSource) {
  const std::vector<studies::Case> cases{
      {"400 x 8", {"scene.preset=\"thesis\"", "resolution.particles_per_depth=8"}},
      {"250 x 5", {"scene.preset=\"thesis\"", "resolution.particles_per_depth=5"}},
      {"250 x 5, h = 0.8 dx", {"scene.preset=\"thesis\"", "resolution.particles_per_depth=5", "resolution.smoothing_ratio=0.8"}}};
  const auto res = studies::run_sweep(studies::thesis_case_scene(2), cases, 2);
  std::vector<double> err;
  for (const auto& r : res) {
    BOOST_REQUIRE_MESSAGE(r.run.health.ok, r.c.label << ": " << r.run.health.detail);
    BOOST_TEST(r.run.max_wall_penetrations == 0);
    const auto rec = studies::record_of("test", r, studies::compare_with_theory(r));
    BOOST_TEST_MESSAGE(r.c.label << ": height error at L " << 100 * rec.H1_error_L << " %");
    err.push_back(rec.H1_error_L);
  }
  BOOST_TEST(err[0] < err[1]);
}

BOOST_AUTO_TEST_CASE(run_record_round_trips_through_json) {
  studies::RunRecord r;
  r.study = "particle-count";
  r.label = "thesis preset, 500 x 10";
  r.preset = "thesis";
  r.thesis_case = 2;
  r.rows = 10;
  r.columns = 500;
  r.h_over_dx = 1.2;
  r.particles = 6000;
  r.steps = 12345;
  r.particle_steps = 7.4e7;
  r.wall_time_s = 99.5;
  r.stable = true;
  r.H1_over_biesel_L = 0.877;
  r.H1_error_L = 0.123;
  r.nrms_L = 0.3;
  const auto back = studies::RunRecord::from_json(r.to_json());
  BOOST_TEST(back.label == r.label);
  BOOST_TEST(back.rows == 10);
  BOOST_TEST(back.H1_error_L == 0.123);
  BOOST_TEST(back.H1_over_biesel_L == 0.877);
  BOOST_TEST(back.particles == 6000u);
  BOOST_TEST(std::isnan(back.H1_over_reference_L));  // none: written as null, read back as NaN
  r.H1_over_reference_L = 1.07;
  r.nrms_reference_L = 0.2;
  BOOST_TEST(studies::RunRecord::from_json(r.to_json()).H1_over_reference_L == 1.07);
  BOOST_TEST(studies::RunRecord::from_json(r.to_json()).nrms_reference_L == 0.2);
  BOOST_CHECK_THROW(studies::RunRecord::from_json(nlohmann::json{{"study", "x"}}), nlohmann::json::exception);
}
