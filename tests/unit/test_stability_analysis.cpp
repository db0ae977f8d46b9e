// The stability suite's comparisons on records whose answer is known: the energy audit on a
// synthetic energy and work history, the dam-break front against the measured points it was
// made from (and the same front delayed), the impact peak inside and outside a band.
#define BOOST_TEST_MODULE stability_analysis
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "studies/stability_analysis.hpp"

using namespace studies;

BOOST_AUTO_TEST_CASE(energy_audit) {
  // The water gains what the paddle gives, and once 0.3 J/m more (at i = 2).
  const std::vector<double> E{10.0, 11.0, 12.3, 13.0}, W{0.0, 1.0, 2.0, 3.0};
  BOOST_TEST(energy_gained_beyond_work(E, W) == 0.3, boost::test_tools::tolerance(1e-12));
  // Losing energy is never an excess.
  BOOST_TEST(energy_gained_beyond_work({10.0, 9.0, 8.0}, {0.0, 0.5, 1.0}) == 0.0);
  // After t = 1 the energy falls to 5, rises to 6.5, falls: the rise is 1.5; before t = 1 it does not count.
  const std::vector<double> t{0.0, 0.5, 1.0, 1.5, 2.0, 2.5}, e{0.0, 9.0, 7.0, 5.0, 6.5, 4.0};
  BOOST_TEST(energy_rise_after(t, e, 1.0) == 1.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(energy_rise_after(t, e, 0.0) == 9.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(dam_break_front) {
  // A front that is exactly the measured points (linear in between) meets them with no error;
  // the same front 0.1 early (leading, as the SPH fronts do) misses, and the release delay that
  // brings it back is found: 0.1.
  const Series mm{{0.5, 1.1}, {1.0, 1.5}, {1.5, 2.1}, {2.0, 2.8}, {2.5, 3.6}, {3.0, 4.2}};
  std::vector<double> T, Z;
  for (const auto& [t, z] : mm) { T.push_back(t); Z.push_back(z); }
  T.insert(T.begin(), 0.0);
  Z.insert(Z.begin(), 1.0);
  const FrontComparison exact = compare_front(T, Z, mm, mm, mm);
  BOOST_TEST(exact.worst == 0.0);
  BOOST_TEST(exact.worst_ko == 0.0);
  BOOST_TEST(exact.best_T0 == 0.0);
  std::vector<double> Tearly = T;
  for (double& t : Tearly) t -= 0.1;  // the front reaches each Z 0.1 early
  const FrontComparison early = compare_front(Tearly, Z, mm, mm, mm);
  BOOST_TEST(early.worst > 0.05);
  BOOST_TEST(std::abs(early.best_T0 - 0.1) < 1e-9);
  BOOST_TEST(early.best_shifted < 1e-12);
  // Points at or beyond the impact (Z >= 3.9) are not compared.
  BOOST_TEST(exact.points.find("4.2") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(impact_peak_against_a_band) {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0}, p{0.0, 0.5, 2.5, 1.0};
  const PeakComparison above = compare_peak(t, p, 1.77, 2.03);
  BOOST_TEST(above.peak == 2.5);
  BOOST_TEST(above.peak_at == 2.0);
  BOOST_TEST(!above.inside);
  BOOST_TEST(above.miss == 0.47, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(compare_peak(t, {0.0, 1.9, 1.0, 0.2}, 1.77, 2.03).inside);
  BOOST_TEST(compare_peak(t, {0.0, 1.0, 0.5, 0.2}, 1.77, 2.03).miss == 0.77, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(first_above(t, p, 0.2) == 1.0);
  BOOST_TEST(std::isnan(first_above(t, p, 3.0)));
}
