// The paddle's work on the water (Solver::wall_work), against physics: a paddle pushed slowly
// 5 cm into still water (tests/stability/scenes/slow_push.toml) does the work that raises the
// water's potential energy, rho g (L' h'^2 - L h^2) / 2 with L' h' = L h (quasi-static; what the
// viscosity takes is small). For both presets: the work within 10 % of that, and the energy the
// water gains within 10 % of the work and not above it (the stability suite's energy audit in
// its simplest case); the modern preset misses the latter (below).
#define BOOST_TEST_MODULE paddle_work
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "flume/simulation.hpp"
#include "io/scene.hpp"

namespace {
struct Energy : flume::RunObserver {
  double e0 = NAN, e1 = NAN;
  void on_energy(const flume::Flume& f) override {
    const double e = f.energy().total();
    if (std::isnan(e0)) e0 = e;
    e1 = e;
  }
};
}  // namespace

namespace {
const double rho = 1000, g = 9.81, h = 0.3, L = 1.5, push = 0.05;
const double L1 = L - push, h1 = h * L / L1;
const double expected = 0.5 * rho * g * (L1 * h1 * h1 - L * h * h);  // 22.8 J/m

struct Outcome { double work, gained; };
Outcome push_with(const char* preset) {
  const std::string scene = std::string(SPHFLUME_SOURCE_DIR) + "/tests/stability/scenes/slow_push.toml";
  const auto spec = io::load_scene(scene, {std::string("scene.preset=\"") + preset + "\""});
  flume::Flume fl(spec);
  Energy e;
  const auto r = flume::run(fl, flume::schedule_of(spec), e);
  BOOST_REQUIRE(r.health.ok);
  const Outcome o{fl.solver().wall_work(), e.e1 - e.e0};
  BOOST_TEST_MESSAGE(preset << ": work " << o.work << " J/m, expected " << expected << ", energy gained " << o.gained);
  return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(thesis_preset_push) {
  const Outcome o = push_with("thesis");  // session 6: work 24.0 J/m, gained 22.6
  BOOST_TEST(std::abs(o.work / expected - 1.0) < 0.10, "work " << o.work << " J/m against " << expected);
  BOOST_TEST(std::abs(o.gained / o.work - 1.0) < 0.10, "energy gained " << o.gained << " J/m, work " << o.work);
  BOOST_TEST(o.gained <= o.work);  // the water cannot gain more than the paddle gave
}

// The modern preset's water gains 15 % more energy than the paddle does work (session 6: work
// 21.3 J/m, gained 24.5, 7 % above what the raised water can hold): the dummy-particle walls
// (Adami et al. 2012, pressure extrapolated to the wall particles) are not energy-conserving
// in discrete form. A known miss, kept visible: the two energy checks are expected to fail
// until that is fixed (README, "Stability").
BOOST_AUTO_TEST_CASE(modern_preset_push, *boost::unit_test::expected_failures(2)) {
  const Outcome o = push_with("modern");
  BOOST_TEST(std::abs(o.work / expected - 1.0) < 0.10, "work " << o.work << " J/m against " << expected);
  BOOST_TEST(std::abs(o.gained / o.work - 1.0) < 0.10, "energy gained " << o.gained << " J/m, work " << o.work);
  BOOST_TEST(o.gained <= o.work);
}
