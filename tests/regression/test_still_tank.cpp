// A still-water tank with the thesis preset stays still for 5 s after the default settling:
// maximum fluid speed below 1 % of sqrt(g d) at every energy sample, pressure hydrostatic
// within 5 % below the depth the kernel support reaches (row means, against the depth below the surface the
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
  void on_energy(const flume::EnergySample& e) override { max_speed = std::max(max_speed, e.max_speed_mps); }
  void on_gauges(const flume::GaugeSample& s) override {
    for (double e : s.eta) max_abs_eta = std::max(max_abs_eta, std::abs(e));
  }
};
}  // namespace

// The checks of the header, for the scene under the given overrides; returns the settled surface.
static double check_still_tank(flume::Flume& fl) {
  const auto& spec = fl.spec();
  Watch w;
  const auto res = flume::run(fl, flume::schedule_of(spec), w);
  BOOST_REQUIRE_MESSAGE(res.health.ok, res.health.detail);
  const double g = spec.g_mps2(), d = spec.depth_m, dx = spec.spacing_m;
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
  // (kernel-averaged, flume/gauges.hpp) on verticals at x = 1, 2, 3 m, every dx/2 from where
  // the probe's kernel support is no longer cut by the settled surface (and at least two
  // spacings below it) down to one spacing above the bed.
  const double support = sph::kernel_support_ratio(spec.kernel) * fl.smoothing_length();
  const double first = 0.5 * dx * std::ceil(std::max(2 * dx, support) / (0.5 * dx) - 1e-9);
  const double top = d + surface, rho0 = spec.density_kgpm3;
  int n = 0;
  for (double x : {1.0, 2.0, 3.0})
    for (double depth = first; depth <= top - dx + 1e-9; depth += 0.5 * dx) {
      const auto p = flume::probe(fl.solver().fluid(), fl.solver().config().eos, spec.kernel, fl.smoothing_length(),
                                  x, top - depth);
      const double hydro = rho0 * g * depth, err = p.p / hydro - 1.0;
      BOOST_TEST_MESSAGE("x " << x << " depth " << depth << ": p / rho0 g depth - 1 = " << err);
      BOOST_TEST(std::abs(err) < 0.05, "x = " << x << " m, depth " << depth << " m: pressure off hydrostatic by "
                                                << 100 * err << " %");
      ++n;
    }
  BOOST_TEST(n >= 3 * 8);  // 9 depths a vertical with a support of 5 dx (modern), 11 with 4 dx
  return surface;
}

BOOST_AUTO_TEST_CASE(still_water_stays_still_for_five_seconds) {
  flume::Flume fl(io::parse_scene(scene, "still_tank.toml"));
  check_still_tank(fl);
}

// The modern preset (dummy-particle walls with a Lennard-Jones backstop, Wendland C2,
// delta-SPH, laminar viscosity):
// the same checks, and the wall particles' extrapolated pressure (Adami et al. 2012) is
// hydrostatic within 5 % wherever the fluid's kernel support is not cut by the free surface:
// every wall particle some fluid reaches (closer to the solid surface than the support minus
// dx/2), on the bed away from the end walls and on the end walls deeper than the support.
BOOST_AUTO_TEST_CASE(modern_preset_still_tank_and_hydrostatic_wall_pressure) {
  const auto spec = io::parse_scene(scene, "still_tank.toml", {"scene.preset=\"modern\""});
  BOOST_REQUIRE(spec.has<sph::DummyParticleWalls>());
  // Its Lennard-Jones backstop reaches less than the spacing the water rests from the walls'
  // first layer: at rest the dummy walls alone hold the water.
  if (const auto& lj = spec.effects.get<sph::LennardJonesWall>()) BOOST_REQUIRE(lj->cutoff_ratio < 1.0);
  flume::Flume fl(spec);
  BOOST_TEST(fl.wall_layers() >= 3);
  const double surface = check_still_tank(fl);
  const auto& w = fl.solver().walls();
  const double top = spec.depth_m + surface, rho0 = spec.density_kgpm3, g = spec.g_mps2(), L = spec.length_m;
  // A layer at exactly the reach (the fifth, 4.5 dx behind the surface with support 5 dx)
  // sees the first fluid row at the support's edge, where the kernel weight is zero up to
  // rounding: the quarter-spacing margin keeps it out whatever the rounding (no FMA, say).
  const double dx = spec.spacing_m,
               reach = sph::kernel_support_ratio(spec.kernel) * fl.smoothing_length() - 0.5 * dx - 0.25 * dx;
  int bed = 0, ends = 0;
  double worst = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double x = w.x[k], y = w.y[k], depth = top - y;
    const bool on_bed = y < 0 && -y < reach && x > 0.5 && x < L - 0.5;
    const bool on_end = ((x < 0 && -x < reach) || (x > L && x - L < reach)) && y > 0 &&
                        depth > reach + 0.5 * dx;
    if (!on_bed && !on_end) continue;
    const double err = w.p[k] / (rho0 * g * depth) - 1.0;
    worst = std::max(worst, std::abs(err));
    BOOST_TEST(std::abs(err) < 0.05, "wall particle at (" << x << ", " << y << "): pressure off hydrostatic by "
                                                          << 100 * err << " %");
    (on_bed ? bed : ends) += 1;
  }
  BOOST_TEST_MESSAGE("wall pressure: worst departure from hydrostatic " << 100 * worst << " % over " << bed
                                                                        << " bed and " << ends << " end-wall particles");
  BOOST_TEST(bed >= 3 * 30);
  BOOST_TEST(ends >= 2 * 3 * 4);
}
