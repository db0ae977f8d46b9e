// Tait equation of state: round trip, sound speed, hydrostatic density, elastic energy.
#define BOOST_TEST_MODULE eos
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "sph/eos.hpp"

BOOST_AUTO_TEST_CASE(round_trip_and_derivatives) {
  sph::TaitEOS eos{1000.0, 28.0};
  BOOST_TEST(std::abs(eos.B() - 28.0 * 28.0 * 1000.0 / 7.0) < 1e-9);
  for (double rho : {950.0, 999.0, 1000.0, 1003.7, 1050.0}) {
    const double p = eos.pressure(rho);
    BOOST_TEST(std::abs(eos.density(p) - rho) < 1e-9 * rho);
    const double e = 1e-4;
    const double c2 = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
    BOOST_TEST(std::abs(std::sqrt(c2) - eos.sound_speed(rho)) < 1e-6 * eos.c0);
    const double de = (eos.elastic_energy(rho + e) - eos.elastic_energy(rho - e)) / (2 * e);
    BOOST_TEST(std::abs(de - p / (rho * rho)) < 1e-6 * (std::abs(p) / (rho * rho) + 1e-3));
  }
  BOOST_TEST(eos.pressure(1000.0) == 0.0);
  BOOST_TEST(eos.elastic_energy(1000.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(hydrostatic_density_gives_hydrostatic_pressure) {
  sph::TaitEOS eos{1000.0, 28.0};
  for (double depth : {0.0, 0.1, 0.8}) {
    const double rho = eos.hydrostatic_density(depth, 9.81);
    BOOST_TEST(std::abs(eos.pressure(rho) - 1000.0 * 9.81 * depth) < 1e-8);
  }
}
