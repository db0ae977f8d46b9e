// The open-boundary studies' short form, as CI runs it: thesis case 1 in the study's
// flume (zone from 5.5 L, 1 L long) with the modern preset at 10 particles per depth, a plain
// wall against the sponge, run side by side (about two minutes on 2 cores). Physical bounds:
// a plain wall reflects nearly everything (decay-corrected Kr >= 0.7; 0.88 measured), the
// sponge at most 10 % (0.03 measured), the separation window holds at least four periods and
// the decay measured on the incident wave is that of the wave-decay study at this resolution
// (below 10 % per wavelength).
#define BOOST_TEST_MODULE open_boundary_short
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "studies/open_boundary.hpp"
#include "waves/dispersion.hpp"

BOOST_AUTO_TEST_CASE(plain_wall_reflects_and_sponge_absorbs) {
  std::filesystem::current_path(SPHFLUME_SOURCE_DIR);  // the base scene's relative paths
  const double L = waves::dispersion(0.8, 2.0, 9.81).wavelength_m;
  std::vector<studies::Case> cases;
  for (const studies::Absorber& a : {studies::Absorber{"plain wall", "none"}, studies::Absorber{"sponge", "sponge"}}) {
    studies::Case c{a.label, {"scene.preset=\"modern\"", "resolution.particles_per_depth=10"}};
    for (const auto& s : studies::absorber_sets(a, L)) c.overrides.push_back(s);
    cases.push_back(c);
  }
  const auto res = studies::run_sweep("studies/open-boundary/base.toml", cases, 2);
  const auto wall = studies::analyse_absorber(res[0]), sponge = studies::analyse_absorber(res[1]);
  BOOST_REQUIRE_MESSAGE(wall.ok, wall.why);
  BOOST_REQUIRE_MESSAGE(sponge.ok, sponge.why);
  BOOST_TEST_MESSAGE("plain wall: Kr " << wall.Kr << " (corrected " << wall.Kr_corrected << "), decay " << wall.decay_per_L
                                       << " %/L; sponge: Kr " << sponge.Kr << " (corrected " << sponge.Kr_corrected << ")");
  BOOST_TEST(wall.Kr_corrected >= 0.7);
  BOOST_TEST(wall.Kr_corrected <= 1.1);
  BOOST_TEST(sponge.Kr_corrected <= 0.10);
  BOOST_TEST(wall.t_to - wall.t_from >= 4 * 2.0 - 1e-9);
  BOOST_TEST(wall.decay_per_L < 10.0);
  BOOST_TEST(wall.decay_per_L > 0.0);
}
