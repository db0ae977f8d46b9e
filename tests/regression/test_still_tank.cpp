// A still-water tank with the thesis preset stays still for 5 s after the default settling:
// maximum fluid speed below 1 % of sqrt(g d) at every energy sample, pressure hydrostatic
// within 5 % below the top two layers (row means, against the depth below the surface the
// gauges read), no wall penetrations, mass conserved, gauges read still water.
// Resolution: the thesis's 10 particles per depth, 0.8 m deep, 4 m long (500 fluid particles).
#define BOOST_TEST_MODULE still_tank
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <map>

#include "flume/gauges.hpp"
#include "flume/simulation.hpp"
#include "io/scene.hpp"

namespace {
const char* scene = R"(
[scene]
name = "still tank"
duration_s = 5.0
[fluid]
depth_m = 0.8
[resolution]
particles_per_depth = 10
[tank]
length_m = 4.0
[[gauge]]
name = "a"
x = 1.0
[[gauge]]
name = "b"
x = 2.0
[[gauge]]
name = "c"
x = 3.0
[output]
frame_interval_s = 0
)";

struct Watch : flume::RunObserver {
  double max_speed = 0;
  double max_abs_eta = 0;
  void on_energy(const flume::Flume& f) override { max_speed = std::max(max_speed, f.max_fluid_speed()); }
  void on_gauges(const flume::Flume& f) override {
    for (double e : f.gauge_elevations()) max_abs_eta = std::max(max_abs_eta, std::abs(e));
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(still_water_stays_still_for_five_seconds) {
  const auto spec = io::parse_scene(scene, "still_tank.toml");
  flume::Flume fl(spec);
  Watch w;
  const auto res = flume::run(fl, flume::schedule_of(spec), w);
  BOOST_REQUIRE_MESSAGE(res.health.ok, res.health.detail);
  const double g = spec.g_mps2, d = spec.depth_m, dx = spec.spacing_m;
  const double limit = 0.01 * std::sqrt(g * d);
  BOOST_TEST_MESSAGE("max speed over 5 s " << w.max_speed << " m/s, limit " << limit);
  BOOST_TEST(w.max_speed < limit, "max speed " << w.max_speed << " m/s, limit " << limit);
  BOOST_TEST(res.max_wall_penetrations == 0);

  // Settling lowers the surface by the compression of the bottom layer into the
  // Lennard-Jones wall (below dx / 2); the gauges are then zeroed on the settled water and
  // must read still water within dx / 10 for the whole 5 s.
  double settled = 0;
  for (double z : fl.gauge_zeros()) settled += z / fl.gauge_zeros().size();
  BOOST_TEST_MESSAGE("settled surface " << settled << " m (dx = " << dx << "), max |eta| after zeroing " << w.max_abs_eta);
  BOOST_TEST(std::abs(settled) < 0.5 * dx);
  BOOST_TEST(w.max_abs_eta < 0.1 * dx);
  for (double z : fl.gauge_zeros()) BOOST_TEST(std::abs(z - settled) < 0.1 * dx, "gauge zeros disagree: " << z << " vs " << settled);
  const double surface = settled;

  // Hydrostatic pressure below the top two layers, read as a pressure sensor would: probes
  // (kernel-averaged, flume/gauges.hpp) on verticals at x = 1, 2, 3 m, every dx/2 from two
  // spacings below the settled surface down to one spacing above the bed.
  const double top = d + surface, rho0 = spec.density_kgpm3;
  int n = 0;
  for (double x : {1.0, 2.0, 3.0})
    for (double depth = 2 * dx; depth <= top - dx + 1e-9; depth += 0.5 * dx) {
      const auto p = flume::probe(fl.solver().fluid(), fl.solver().config().eos, spec.kernel, fl.smoothing_length(),
                                  x, top - depth);
      const double hydro = rho0 * g * depth, err = p.p / hydro - 1.0;
      BOOST_TEST_MESSAGE("x " << x << " depth " << depth << ": p / rho0 g depth - 1 = " << err);
      BOOST_TEST(std::abs(err) < 0.05, "x = " << x << " m, depth " << depth << " m: pressure off hydrostatic by "
                                                << 100 * err << " %");
      ++n;
    }
  BOOST_TEST(n >= 30);
}
