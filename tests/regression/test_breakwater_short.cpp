// The breakwater studies' short form, as CI runs it: the multisine over the crest
// d/h = 0.5, B/h = 1 and through the empty flume, modern preset at 10 particles per depth, run
// side by side (about a minute on 2 cores), analysed by frequency-domain Mansard & Funke at
// seven frequencies, 0.55 ... 1.15 Hz. Physical bounds:
//   - the empty flume reflects nothing: its measured Kr, at every frequency, is at most the
//     issue's Kr tolerance (0.05; measured 0.04 at most);
//   - the crest's Kr follows linear theory (Mei & Black 1969) within the 0.05 plus what
//     the absorber returns through the crest at this resolution (about 0.03, measured in the
//     empty flume behind the crest, 0.034 at most): 0.08 (measured 0.062 at 0.55 Hz);
//   - a fixed crest creates no energy: Kr^2 + Kt^2 <= 1 + 0.05 at every frequency;
//   - the crest reflects where theory says it does: Kr >= 0.15 at 0.55-0.75 Hz (theory 0.20-0.29).
#define BOOST_TEST_MODULE breakwater_short
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "studies/breakwater.hpp"

BOOST_AUTO_TEST_CASE(multisine_kr_follows_linear_theory) {
  std::filesystem::current_path(SPHFLUME_SOURCE_DIR);  // the base scene's relative paths
  const studies::Geometry crest{0.5, 1.0};
  const auto res = studies::run_sweep("studies/breakwater/base.toml",
                                      {studies::broadband_case(&crest, studies::coarse_resolution),
                                       studies::broadband_case(nullptr, studies::coarse_resolution)},
                                      2);
  const auto over = studies::analyse_broadband(res[0], &crest), empty = studies::analyse_broadband(res[1], nullptr);
  BOOST_REQUIRE_MESSAGE(over.ok, over.why);
  BOOST_REQUIRE_MESSAGE(empty.ok, empty.why);
  BOOST_REQUIRE(over.points.size() == 7u);
  BOOST_TEST(over.window_to_s - over.window_from_s == studies::multisine_repeat_s);
  for (std::size_t j = 0; j < over.points.size(); ++j) {
    const auto& p = over.points[j];
    const auto& e = empty.points[j];
    BOOST_TEST_MESSAGE(p.frequency_hz << " Hz: Kr " << p.Kr << " (theory " << p.Kr_theory << "), Kt " << p.Kt << " (theory "
                                      << p.Kt_theory << "); empty flume Kr " << e.Kr << ", absorber " << e.Kr_lee);
    BOOST_REQUIRE(p.ok);
    BOOST_REQUIRE(e.ok);
    BOOST_TEST(e.Kr <= 0.05);
    BOOST_TEST(std::abs(p.Kr - p.Kr_theory) <= 0.08);
    BOOST_TEST(p.Kr * p.Kr + p.Kt * p.Kt <= 1.05);
    if (p.frequency_hz < 0.8) BOOST_TEST(p.Kr >= 0.15);
  }
}
