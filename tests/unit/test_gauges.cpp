// Gauges on still water read zero within dx/10; a raised water column reads its rise;
// velocity probes read zero in still water and the hydrostatic pressure.
#define BOOST_TEST_MODULE gauges
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "flume/flume.hpp"
#include "flume/gauges.hpp"
#include "io/scene.hpp"

namespace {
std::string still_scene(int rows, const std::string& arrangement, double ratio) {
  return "[scene]\nname = \"still\"\nduration_s = 1.0\nsettle_s = 0\n"
         "[fluid]\ndepth_m = 0.5\narrangement = \"" + arrangement + "\"\n"
         "[resolution]\nparticles_per_depth = " + std::to_string(rows) + "\nsmoothing_ratio = " + std::to_string(ratio) + "\n"
         "[tank]\nlength_m = 2.0\n"
         "[[gauge]]\nname = \"a\"\nx = 0.5\n[[gauge]]\nname = \"b\"\nx = 1.013\n[[gauge]]\nname = \"c\"\nx = 1.77\n"
         "[[probe]]\nname = \"p\"\nx_m = 1.0\ny_m = 0.2\n";
}
}  // namespace

BOOST_AUTO_TEST_CASE(still_water_reads_zero_within_a_tenth_of_dx) {
  for (int rows : {8, 10, 20})
    for (const char* arr : {"staggered", "square"})
      for (double ratio : {1.0, 1.2, 1.5}) {
        const auto spec = io::parse_scene(still_scene(rows, arr, ratio), "gauges.toml");
        const flume::Flume fl(spec);
        for (double eta : fl.gauge_elevations()) {
          BOOST_TEST_MESSAGE(rows << " rows, " << arr << ", h/dx " << ratio << ": eta / dx = " << eta / spec.spacing_m);
          BOOST_TEST(std::abs(eta) < spec.spacing_m / 10,
                     rows << " rows, " << arr << ", h/dx " << ratio << ": eta = " << eta << " m, dx = " << spec.spacing_m);
        }
        const auto v = fl.probe_readings();  // u, v, p
        BOOST_TEST(v[0] == 0.0);
        BOOST_TEST(v[1] == 0.0);
        // The lattice starts at hydrostatic density: the probe reads rho0 g (d - y) to 1 %.
        const double p_hydro = spec.density_kgpm3 * spec.g_mps2() * (spec.depth_m - 0.2);
        BOOST_TEST(std::abs(v[2] / p_hydro - 1.0) < 0.01, "p = " << v[2] << " Pa vs " << p_hydro);
      }
}

BOOST_AUTO_TEST_CASE(a_raised_surface_is_read_as_raised) {
  const auto spec = io::parse_scene(still_scene(10, "staggered", 1.2), "gauges.toml");
  const flume::Flume fl(spec);
  sph::FluidParticles f = fl.solver().fluid();
  const double rise = 0.37 * spec.spacing_m;
  for (std::size_t i = 0; i < f.size(); ++i) f.y[i] += rise;
  const auto s = flume::free_surface_elevation(f, spec.kernel, fl.smoothing_length(), spec.spacing_m, 1.0,
                                               0.0, spec.depth_m);
  BOOST_TEST(s.wet);
  BOOST_TEST(std::abs(s.elevation_m - rise) < spec.spacing_m / 10, "read " << s.elevation_m << " for " << rise);
  // A dry line reads the bed and says so.
  const auto dry = flume::free_surface_elevation(f, spec.kernel, fl.smoothing_length(), spec.spacing_m, 5.0, 0.0,
                                                 spec.depth_m);
  BOOST_TEST(!dry.wet);
}

BOOST_AUTO_TEST_CASE(a_runup_gauge_reads_the_waterline_on_a_slope_and_a_wall) {
  // Water laid on a lattice over a 1:5 slope, y >= x/5 + dx/2, up to a level on the rows'
  // boundaries: the run-up gauge along the slope reads that level above the still level (the
  // top row's top, to rounding), and so does one up a vertical wall; it follows the level up
  // and down; a line the water does not reach is dry.
  const double dx = 0.01, still = 0.2;
  for (double level : {0.25, 0.3, 0.35}) {
    sph::FluidParticles f;
    std::vector<double> x, y;
    for (int i = 0; i < 300; ++i)
      for (int j = 0; j < 60; ++j) {
        const double px = (i + 0.5) * dx, py = (j + 0.5) * dx;
        if (py >= px / 5 + 0.5 * dx && py <= level) x.push_back(px), y.push_back(py);
      }
    f.resize(x.size(), false);
    f.mass = 1000 * dx * dx;
    for (std::size_t k = 0; k < x.size(); ++k) f.x[k] = x[k], f.y[k] = y[k], f.rho[k] = 1000;
    const auto slope = flume::runup(f, 0.0, 0.0, 3.0, 0.6, 1.5 * dx, dx, still);
    const auto dry = flume::runup(f, 2.0, 0.4, 3.0, 0.6, 1.5 * dx, dx, still);
    const auto wall = flume::runup(f, 0.0, 0.0, 0.0, 0.6, 1.5 * dx, dx, still);  // the tank's end wall at x = 0
    BOOST_TEST_MESSAGE("level " << level << " m: slope reads " << slope.height_m + still << ", wall " << wall.height_m + still);
    BOOST_TEST(slope.wet);
    BOOST_TEST(std::abs(slope.height_m - (level - still)) <= 1e-9);
    BOOST_TEST(!dry.wet);
    BOOST_TEST(dry.height_m == 0.4 - still);
    BOOST_TEST(wall.wet);
    BOOST_TEST(std::abs(wall.height_m - (level - still)) <= 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(runup_gauges_read_from_their_zero) {
  // A still tank with a 1:4 beach and three run-up gauges on the same line, zeroed "settled",
  // "still" and "none": once the flume is zeroed the first reads 0, the second the reading on the
  // water above the still level (the shoreline at rest), the third that plus the depth; a line
  // above the water is dry at rest, so its settled zero is 0 and it reads the line's foot.
  const std::string gauges = R"(
[[runup]]
name = "settled"
line_m = [[1.2, 0.0], [1.96, 0.19]]
[[runup]]
name = "still"
line_m = [[1.2, 0.0], [1.96, 0.19]]
zero = "still"
[[runup]]
name = "none"
line_m = [[1.2, 0.0], [1.96, 0.19]]
zero = "none"
[[runup]]
name = "dry"
line_m = [[1.8, 0.15], [1.96, 0.19]]
)";
  flume::Flume fl(io::parse_scene("[scene]\nname = \"beach\"\nduration_s = 1.0\nsettle_s = 0\n[fluid]\ndepth_m = 0.1\n"
                                  "[resolution]\nparticles_per_depth = 10\n[tank]\nlength_m = 2.0\nwall_height_m = 0.25\n"
                                  "[[obstacle]]\nname = \"beach\"\npolygon_m = [[1.2, -0.02], [1.99, -0.02], [1.99, 0.1975], [1.2, 0.0]]\n" +
                                      gauges,
                                  "beach.toml"));
  fl.zero_gauges();
  const auto& zeros = fl.runup_zeros();
  BOOST_REQUIRE(zeros.size() == 4u);
  const double dx = fl.spacing();
  BOOST_TEST_MESSAGE("the shoreline at rest reads " << zeros[0] / dx << " dx above the still level");
  BOOST_TEST(std::abs(zeros[0]) <= dx);  // the still level, to within the lattice's own spacing
  BOOST_TEST(zeros[1] == zeros[0]);
  BOOST_TEST(zeros[3] == 0.0);           // dry at rest
  const auto R = fl.runup_heights();
  BOOST_TEST(R[0] == 0.0);
  BOOST_TEST(R[1] == zeros[0]);
  BOOST_TEST(std::abs(R[2] - (zeros[0] + 0.1)) <= 1e-15);
  BOOST_TEST(R[3] == 0.15 - 0.1);        // dry: the line's foot above the still level
}
