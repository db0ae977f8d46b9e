// The stability suite's short form: a few of `sphflume study stability`'s hard cases, shortened,
// with its contracts: the run finishes (no NaN/Inf, density within the health bound, no particle
// leaving the domain, no collapsing time step), no particle through a wall or out of the tank,
// density within 10 % (half the health stop), and the energy never rising where nothing works
// on the water. The full forms, with the dam break against its measurements, are the study's.
#define BOOST_TEST_MODULE stability_short
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "studies/study.hpp"

namespace {
// Run from the source tree: the scenes name their files relative to it.
struct AtSourceRoot {
  AtSourceRoot() { std::filesystem::current_path(SPHFLUME_SOURCE_DIR); }
};
BOOST_GLOBAL_FIXTURE(AtSourceRoot);

void check_contracts(const studies::CaseResult& r) {
  BOOST_TEST_CONTEXT(r.c.label) {
    BOOST_REQUIRE_MESSAGE(r.run.health.ok, r.run.health.detail);
    BOOST_TEST(r.run.max_wall_penetrations == 0);
    BOOST_TEST(r.particles_outside_tank == 0);
    BOOST_TEST(r.max_density_deviation < 0.10);
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(dam_break_and_hard_waves_stay_stable) {
  const std::vector<studies::Case> cases{
      {"dam break, thesis", {"scene.preset=\"thesis\""}, 0, "studies/stability/dambreak_front.toml"},
      {"steep wave H/L = 0.1, thesis", {"scene.preset=\"thesis\"", "scene.duration_s=4"}, 0, "studies/stability/steep_wave.toml"},
      {"fast paddle, thesis", {"scene.preset=\"thesis\"", "scene.duration_s=3.5"}, 0, "studies/stability/fast_paddle.toml"},
      {"250 x 5, modern", {"scene.preset=\"modern\"", "resolution.particles_per_depth=5", "scene.duration_s=4"}, 0,
       "studies/stability/case1.toml"},
  };
  const auto res = studies::run_sweep("", cases, 2);
  for (const auto& r : res) check_contracts(r);

  // The dam break: energy may only fall (by no more than 1 % of the potential energy the column
  // releases, the time integration's allowance).
  const auto& d = res[0];
  const auto& s = d.spec;
  const double area = (s.column_m->second - s.column_m->first) * s.depth_m;
  const double stake = s.density_kgpm3 * s.g_mps2() * area * 0.5 * (s.depth_m - area / s.length_m);
  double rise = 0;
  for (double e : d.energy) rise = std::max(rise, e - d.energy.front());
  BOOST_TEST(rise <= 0.01 * stake, "energy rose by " << rise << " J/m, stake " << stake << " J/m");
  BOOST_TEST(d.energy.back() < d.energy.front() - 0.3 * stake);  // and the column did collapse
  // Its front reached the far wall (x_max + dx/2 = 4a) before the end.
  BOOST_TEST(d.x_max.back() + 0.5 * s.spacing_m >= s.length_m - 1e-9);
}
