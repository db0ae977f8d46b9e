// The paddle's work on the water (Solver::wall_work), against physics: a paddle pushed slowly
// 5 cm into still water (tests/stability/scenes/slow_push.toml) does the work that raises the
// water's potential energy, rho g (L' h'^2 - L h^2) / 2 with L' h' = L h (quasi-static; what the
// viscosity takes is small). For both presets: the work within 10 % of that, and the energy the
// water gains within 10 % of the work and not above it (the stability suite's energy audit in
// its simplest case); the modern preset misses the last, and closes its balance once the dummy
// walls' pressure exchange (Solver::wall_exchange) is booked beside the work (below).
#define BOOST_TEST_MODULE paddle_work
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "flume/simulation.hpp"
#include "io/scene.hpp"

namespace {
struct Energy : flume::RunObserver {
  double e0 = NAN, e1 = NAN;
  void on_energy(const flume::EnergySample& s) override {
    const double e = s.total();
    if (std::isnan(e0)) e0 = e;
    e1 = e;
  }
};
}  // namespace

namespace {
const double rho = 1000, g = 9.81, h = 0.3, L = 1.5, push = 0.05;
const double L1 = L - push, h1 = h * L / L1;
const double expected = 0.5 * rho * g * (L1 * h1 * h1 - L * h * h);  // 22.8 J/m

struct Outcome { double work, gained, exchange; };
Outcome push_with(const char* preset) {
  const std::string scene = std::string(SPHFLUME_SOURCE_DIR) + "/tests/stability/scenes/slow_push.toml";
  const auto spec = io::load_scene(scene, {std::string("scene.preset=\"") + preset + "\""});
  flume::Flume fl(spec);
  Energy e;
  const auto r = flume::run(fl, flume::schedule_of(spec), e);
  BOOST_REQUIRE(r.health.ok);
  const Outcome o{fl.solver().wall_work(), e.e1 - e.e0, fl.solver().wall_exchange()};
  BOOST_TEST_MESSAGE(preset << ": work " << o.work << " J/m, expected " << expected << ", energy gained " << o.gained
                            << ", the dummy walls' pressure exchange " << o.exchange);
  return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(thesis_preset_push) {
  const Outcome o = push_with("thesis");  // measured 2026-12-14: work 24.0 J/m, gained 22.6
  BOOST_TEST(std::abs(o.work / expected - 1.0) < 0.10, "work " << o.work << " J/m against " << expected);
  BOOST_TEST(std::abs(o.gained / o.work - 1.0) < 0.10, "energy gained " << o.gained << " J/m, work " << o.work);
  BOOST_TEST(o.gained <= o.work);  // the water cannot gain more than the paddle gave
  BOOST_TEST(o.exchange == 0.0);    // its Lennard-Jones walls have no pressure to exchange
}

// The modern preset: the dummy walls' measured work falls short of the quasi-static 22.8 J/m
// (measured 2026-12-17: 20.9 J/m at 10 particles per depth, 8 % low: the pressure force on the
// paddle is low where the kernel support is cut by the free surface), while the water gains
// 21.7 J/m, 5 % below what the raised water holds. So the gain is within 10 % of the physics
// and of the measured work, but above the measured work by 4 % of it: a shortfall of the
// work's measurement, not energy from nowhere. (The earlier production preset, fourtakas, gained
// 24.5 J/m for 21.3 J/m of work, 7 % above what the raised water can hold, its density
// diffusion lifting still water's centre of mass.) A known miss at the test's resolution, kept
// visible: exactly the check gained <= work is expected to fail (docs/results.md, "Stability").
// What the water gains beyond the work is the dummy walls' pressure exchange: 1.16 J/m
// (measured 2026-12-17), so gained <= work + exchange, 1.5 % below it (what the scheme and the
// viscosity take in the push).
// The modern preset's push, run once for the cases below.
const Outcome& modern_push() {
  static const Outcome o = push_with("modern");
  return o;
}

// Its work is checked on its own, so a regression there cannot hide among the expected failures.
BOOST_AUTO_TEST_CASE(modern_preset_push_work) {
  const Outcome& o = modern_push();
  BOOST_TEST(std::abs(o.work / expected - 1.0) < 0.10, "work " << o.work << " J/m against " << expected);
  BOOST_TEST(std::abs(o.gained / expected - 1.0) < 0.10, "energy gained " << o.gained << " J/m against " << expected);
  BOOST_TEST(std::abs(o.gained / o.work - 1.0) < 0.10, "energy gained " << o.gained << " J/m, work " << o.work);
}

// The known miss: exactly this check fails (Boost reports an error if it passes, which is the
// signal that the walls' work is measured right and this case should become a plain one).
BOOST_AUTO_TEST_CASE(modern_preset_push_energy, *boost::unit_test::expected_failures(1)) {
  const Outcome& o = modern_push();
  BOOST_TEST(o.gained <= o.work, "energy gained " << o.gained << " J/m, work " << o.work);
}

// The balance with both sources, E - E0 = W + Q - dissipation: nothing comes from nowhere, and
// what the push dissipates is a small part (the same 10 % as above) of what went in.
BOOST_AUTO_TEST_CASE(modern_preset_push_balance) {
  const Outcome& o = modern_push();
  const double sources = o.work + o.exchange;
  BOOST_TEST(o.exchange > 0.0, "the dummy walls' pressure exchange " << o.exchange << " J/m");
  BOOST_TEST(o.gained <= sources, "energy gained " << o.gained << " J/m, work + exchange " << sources);
  BOOST_TEST(o.gained / sources > 0.9, "energy gained " << o.gained << " J/m, work + exchange " << sources);
}

// With nothing doing work, the modern preset without its density diffusion keeps the still
// tank's energy (change +0.013 J/m over 6 s, measured 2026-12-17); with its delta-SPH diffusion
// the energy may only fall (the water settles: -1.62 J/m), never rise: the fourtakas preset's
// diffusion gained 1.19 J/m here.
BOOST_AUTO_TEST_CASE(modern_preset_still_water_gains_no_energy) {
  const std::string scene = std::string(SPHFLUME_SOURCE_DIR) + "/tests/stability/scenes/still_water.toml";
  const auto gained = [&](std::vector<std::string> overrides) {
    overrides.insert(overrides.begin(), "scene.preset=\"modern\"");
    const auto spec = io::load_scene(scene, overrides);
    flume::Flume fl(spec);
    Energy e;
    const auto r = flume::run(fl, flume::schedule_of(spec), e);
    BOOST_REQUIRE(r.health.ok);
    return e.e1 - e.e0;
  };
  const double without = gained({"physics.effects=[\"laminar_viscosity\", \"gravity\", \"dummy_particle_walls\"]"});
  const double with = gained({});
  BOOST_TEST_MESSAGE("modern, still water over 6 s: energy change " << without << " J/m without density diffusion, "
                                                                    << with << " J/m with it");
  BOOST_TEST(std::abs(without) < 0.02, "still water's energy changed by " << without << " J/m without density diffusion");
  BOOST_TEST(with < 0.02, "still water gained " << with << " J/m with the density diffusion");
}
