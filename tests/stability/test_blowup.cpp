// Failing well: every kind of blow-up the health check knows (non-finite state, density out
// of bound, a particle leaving the domain, a collapsing time step) stops the run in the step
// it happens, names the step, time, particle and quantity, and keeps the last good state; the
// CLI then writes summary.json with status "unstable", frames/last_good.vtu and exits with 3.
#define BOOST_TEST_MODULE blowup
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sph/solver.hpp"

namespace fs = std::filesystem;

namespace {
// A still block of water, 20 x 10 particles, no walls, gravity off: nothing happens unless
// the test plants a fault.
struct Block {
  sph::FluidParticles f;
  sph::PhysicsConfig cfg;
  Block() {
    const double dx = 0.02;
    const int nx = 20, ny = 10;
    f.resize(nx * ny, false);
    f.mass = 1000.0 * dx * dx;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const auto k = static_cast<std::size_t>(i * ny + j);
        f.x[k] = (i + 0.5) * dx; f.y[k] = (j + 0.5) * dx;
        f.vx[k] = f.vy[k] = 0; f.rho[k] = 1000.0; f.id[k] = static_cast<std::uint32_t>(k);
      }
    cfg.kernel = sph::KernelType::CubicSpline;
    cfg.spacing_m = dx;
    cfg.smoothing_length_m = 1.2 * dx;
    cfg.eos.c0 = 10.0;
    cfg.effects.set(sph::ArtificialViscosity{0.1, 0.0});
    cfg.domain = {-0.1, -0.1, 0.5, 0.3};
  }
  // Steps until the health check fails (or max_steps); returns the solver's final health.
  sph::Health run(int max_steps, long* steps_done = nullptr) {
    sph::Solver s(cfg, f, sph::WallParticles{}, {});
    for (int k = 0; k < max_steps && s.health().ok; ++k) s.step();
    if (steps_done) *steps_done = s.steps();
    if (!s.health().ok && s.health().step > 0) {
      // The last good state is the one before the failing step: finite, inside, in bound.
      const auto& g = s.last_good_fluid();
      BOOST_TEST(g.size() == f.size());
      bool finite = true;
      for (std::size_t i = 0; i < g.size(); ++i) finite = finite && std::isfinite(g.x[i]) && std::isfinite(g.vx[i]);
      BOOST_TEST(finite);
      BOOST_TEST(s.last_good_time() <= s.health().time_s);
    }
    return s.health();
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(a_still_block_stays_healthy) {
  Block b;
  BOOST_TEST(b.run(50).ok);
}

BOOST_AUTO_TEST_CASE(a_non_finite_state_is_refused_before_the_first_step) {
  Block b;
  b.f.vx[37] = std::numeric_limits<double>::quiet_NaN();
  long steps = 0;
  const sph::Health h = b.run(50, &steps);
  BOOST_TEST(!h.ok);
  BOOST_TEST(h.quantity == "non-finite state");
  BOOST_TEST(h.step == 0);  // the check at t = 0
  BOOST_TEST(steps == 0);
  BOOST_TEST(h.particle == 37);
  BOOST_TEST(h.detail.find("step 0") != std::string::npos, h.detail);
}

BOOST_AUTO_TEST_CASE(an_overflowing_velocity_collapses_the_time_step) {
  Block b;
  b.f.vx[37] = 1e200;  // v^2 overflows: the Courant bound becomes 0
  const sph::Health h = b.run(50);
  BOOST_TEST(!h.ok);
  BOOST_TEST(h.quantity == "time step");
}

BOOST_AUTO_TEST_CASE(a_particle_leaving_the_domain_is_named) {
  Block b;
  b.f.x[199] = 0.49;  // at the domain's right edge, moving out
  b.f.vx[199] = 3.0;
  const sph::Health h = b.run(200);
  BOOST_TEST(!h.ok);
  BOOST_TEST(h.quantity == "left the tank");
  BOOST_TEST(h.particle == 199);
  BOOST_TEST(h.detail.find("left the domain") != std::string::npos, h.detail);
}

BOOST_AUTO_TEST_CASE(a_density_beyond_the_bound_stops_the_run) {
  Block b;
  // A particle moving into its neighbours at 3 m/s, with the bound set at 1 %: in bound at
  // t = 0, beyond it within a few steps.
  b.cfg.max_density_deviation = 0.01;
  b.f.vx[105] = 3.0;
  long steps = 0;
  const sph::Health h = b.run(200, &steps);
  BOOST_TEST(!h.ok);
  BOOST_TEST(h.quantity == "density");
  BOOST_TEST(h.step >= 1);
  BOOST_TEST(h.step == steps);  // stopped in the step it happened
  BOOST_TEST(std::abs(h.value) > 0.01);
}

BOOST_AUTO_TEST_CASE(a_collapsing_time_step_stops_the_run) {
  Block b;
  b.cfg.time_step.min_dt_s = 1e-2;  // above the Courant bound 0.25 h / c0 = 6e-4 s
  const sph::Health h = b.run(5);
  BOOST_TEST(!h.ok);
  BOOST_TEST(h.quantity == "time step");
  BOOST_TEST(h.step == 0);  // refused before it is taken
}

BOOST_AUTO_TEST_CASE(the_cli_reports_an_unstable_run) {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set (ctest sets it)");
  const fs::path tmp = fs::temp_directory_path() / "sphflume_blowup_cli";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  // A dam break with a sound speed far too low for its 2 m/s surge: the column at rest is
  // 15 % compressed at the bed (g d / c0^2), the surge takes it beyond the 20 % bound.
  std::ofstream(tmp / "slow_sound.toml") << R"([scene]
name = "sound speed too low"
duration_s = 1.0
settle_s = 0
[fluid]
depth_m = 0.3
column_m = [0.0, 0.15]
[resolution]
particles_per_depth = 15
[tank]
length_m = 0.6
[physics]
sound_speed_mps = 4.5
[output]
frame_interval_s = 0.1
)";
  const std::string cmd = std::string(bin) + " run " + (tmp / "slow_sound.toml").string() + " --out " +
                          (tmp / "out").string() + " --no-figures > " + (tmp / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  BOOST_REQUIRE(WIFEXITED(rc));
  BOOST_TEST(WEXITSTATUS(rc) == 3);
  std::ifstream in(tmp / "out" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  BOOST_TEST(j.at("status").get<std::string>() == "unstable");
  const auto& fail = j.at("failure");
  BOOST_TEST(fail.at("quantity").get<std::string>() == "density");
  BOOST_TEST(fail.at("step").get<long>() > 0);
  BOOST_TEST(fail.at("time_s").get<double>() < 0.5);
  BOOST_TEST(fail.at("particle").get<long>() >= 0);
  BOOST_TEST(fs::exists(tmp / "out" / "frames" / "last_good.vtu"));
  BOOST_TEST(fs::exists(tmp / "out" / "gauges.csv"));
  BOOST_TEST(fs::exists(tmp / "out" / "energy.csv"));
  std::ifstream log(tmp / "log.txt");
  std::stringstream msg;
  msg << log.rdbuf();
  BOOST_TEST(msg.str().find("UNSTABLE (density)") != std::string::npos, msg.str());
  BOOST_TEST(msg.str().find("last_good.vtu") != std::string::npos, msg.str());
  fs::remove_all(tmp);
}
