// The potential-flow reference tank as a wave flume (a piston, scenes read as `sphflume
// reference` reads them) against answers known independently of it: Biesel's transfer
// function in the linear limit, second-order wavemaker theory (Stokes's bound harmonic,
// Schaffer's free one, and the second-order paddle that cancels it), a solitary wave's speed (Grimshaw 1971 / Fenton 1972), and its own
// convergence (halving the grid and the time step).
#define BOOST_TEST_MODULE reference_flume
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <map>
#include <numbers>

#include "flume/wave_heights.hpp"
#include "io/outputs.hpp"
#include "io/scene.hpp"
#include "reference/potential_tank.hpp"
#include "reference/reference_run.hpp"

namespace {
flume::FlumeSpec scene_file(const std::string& relative, const std::vector<std::string>& sets = {}) {
  return io::load_scene(std::string(SPHFLUME_SOURCE_DIR) + "/" + relative, sets);
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_gentle_piston_wave_has_biesel_height) {
  // kh = 1.08, H/d = 0.01: linear. Target: within 0.5 % of Biesel at 2 and 3 wavelengths.
  const flume::FlumeSpec s = io::parse_scene(
      "[scene]\nname = \"linear\"\nduration_s = 20.0\n[fluid]\ndepth_m = 0.5\n[resolution]\nparticles_per_depth = 10\n"
      "[tank]\nlength_m = 24.0\nwall_height_m = 0.8\n"
      "[wavemaker]\ntype = \"piston\"\nperiod_s = 1.5\nheight_m = 0.005\nramp_periods = 2\n"
      "[absorber]\ntype = \"sponge\"\nlength_m = 8.0\nstrength_per_s = 4.0\n"
      "[[gauge]]\nname = \"2L\"\nx = \"2L\"\n[[gauge]]\nname = \"3L\"\nx = \"3L\"\n"
      "[output]\ngauge_interval_s = 0.025\n",
      "linear.toml");
  const auto run = reference::run_reference(s, {});
  BOOST_REQUIRE(run.ok);
  const auto heights = io::wave_heights_json(s, run.gauge_t, run.gauge_eta);
  for (const auto& h : heights) {
    BOOST_TEST_MESSAGE("gauge " << h["gauge"] << ": " << h["height_over_biesel"] << " x Biesel");
    BOOST_TEST(std::abs(h["height_over_biesel"].get<double>() - 1) < 0.005);
  }
  // (the sponge damps the surface itself, so volume is not a conserved quantity here)
}

namespace {
// studies/wave-generation's piston (kh = 0.6) at H/d = 0.025, in a 24 m tank with a 12 m
// sponge so that the window 17-26 s holds the steady wave at all 17 gauges (1-9 m) without its
// reflection: the second harmonic along them split into bound and free waves. Run once per order.
const flume::SecondHarmonicAlongFlume& gentle_second_harmonic(int order) {
  static std::map<int, flume::SecondHarmonicAlongFlume> done;
  if (!done.count(order)) {
    const flume::FlumeSpec s = scene_file("studies/wave-generation/base.toml",
                                          {"wavemaker.height_m=0.01", "scene.duration_s=26", "tank.length_m=24",
                                           "absorber.length_m=12", "wavemaker.order=" + std::to_string(order)});
    reference::ReferenceOptions opt;
    opt.points_per_wavelength = 80;  // 40 per free second-harmonic wavelength
    const auto run = reference::run_reference(s, opt);
    BOOST_REQUIRE(run.ok);
    const auto r = flume::second_harmonic_along_flume(s, run.gauge_t, run.gauge_eta, 17.0, 4);
    BOOST_TEST_MESSAGE("gentle piston wave, order " << order << ": first " << r.mean_first_m << " m, bound " << r.bound_m
                       << " m (Stokes " << r.theory_bound_m << "), free " << r.free_m << " m (first-order paddle: theory "
                       << r.theory_free_first_order_m << "), fit residual " << r.rms_residual_m << " m; " << run.cells
                       << " cells, " << run.wall_time_s << " s");
    done[order] = r;
  }
  return done[order];
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_first_order_pistons_second_harmonics_follow_second_order_theory) {
  // Stokes's bound harmonic and Schaffer's free one (waves::piston_second_order, with the
  // near field's evanescent modes) within 5 %; the second harmonic is bound + free waves, the
  // free one at the linear dispersion relation's wavenumber for 2 omega: the two-wave fit leaves
  // less than 5 % of the free amplitude.
  const auto& r = gentle_second_harmonic(1);
  BOOST_TEST(std::abs(r.bound_m / r.theory_bound_m - 1) < 0.05);
  BOOST_TEST(std::abs(r.free_m / r.theory_free_first_order_m - 1) < 0.05);
  BOOST_TEST(r.rms_residual_m < 0.05 * r.free_m);
}

BOOST_AUTO_TEST_CASE(a_second_order_piston_makes_almost_no_free_second_harmonic) {
  // `wavemaker.order = 2`: the paddle's X2 sin(2 omega t) cancels the free harmonic. Goal: below
  // 10 % of the first-order paddle's.
  const double first_order = gentle_second_harmonic(1).free_m;
  const auto& r = gentle_second_harmonic(2);
  BOOST_TEST(r.free_m < 0.10 * first_order);
  BOOST_TEST(std::abs(r.bound_m / r.theory_bound_m - 1) < 0.05);
}

namespace {
// Goring's (1978) piston for a solitary wave of height H on depth d: the paddle moves with the
// depth-mean velocity of the wave at its face, dX/dt = c eta / (d + eta), eta(x, t) = H sech^2(
// kappa (c t - x) - 3.8), kappa = sqrt(3 H / 4 d^3), c = sqrt(g (d + H)). Tabulated by RK4 at 1 ms.
struct GoringPaddle {
  std::vector<double> x;
  double d, H, c, kappa, step = 1e-3;
  double eta_at(double X, double t) const {
    const double s = 1.0 / std::cosh(kappa * (c * t - X) - 3.8);
    return H * s * s;
  }
  double speed(double X, double t) const { const double e = eta_at(X, t); return c * e / (d + e); }
  GoringPaddle(double depth, double height, double duration, double g)
      : d(depth), H(height), c(std::sqrt(g * (depth + height))), kappa(std::sqrt(3 * height / (4 * depth * depth * depth))) {
    x.push_back(0.0);
    for (double t = 0; t < duration; t += step) {
      const double X = x.back();
      const double k1 = speed(X, t), k2 = speed(X + 0.5 * step * k1, t + 0.5 * step);
      const double k3 = speed(X + 0.5 * step * k2, t + 0.5 * step), k4 = speed(X + step * k3, t + step);
      x.push_back(X + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
    }
  }
  reference::PaddleState operator()(double t) const {
    const double at = std::clamp(t / step, 0.0, static_cast<double>(x.size() - 2));
    const std::size_t k = static_cast<std::size_t>(at);
    const double X = x[k] + (at - k) * (x[k + 1] - x[k]);
    const double u = speed(X, t), h = 1e-4;
    return {X, u, (speed(X + h * u, t + h) - speed(X - h * u, t - h)) / (2 * h)};
  }
};

// The crest's passing at a gauge: time and height from a parabola through the highest sample
// and its neighbours.
std::pair<double, double> crest(const std::vector<double>& t, const std::vector<double>& eta) {
  const std::size_t m = static_cast<std::size_t>(std::max_element(eta.begin() + 1, eta.end() - 1) - eta.begin());
  const double a = eta[m - 1], b = eta[m], c = eta[m + 1];
  const double shift = 0.5 * (a - c) / (a - 2 * b + c);
  return {t[m] + shift * (t[m + 1] - t[m]), b - 0.25 * (a - c) * shift};
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_solitary_wave_travels_at_its_theoretical_speed) {
  // Generated by Goring's piston (H/d = 0.2 on 0.5 m), timed over 20 depths between gauges 16
  // and 36 depths from the paddle; against the solitary wave's speed for the height it has
  // there, c / sqrt(g d) = 1 + e/2 - 3 e^2/20 + 3 e^3/56 (Grimshaw 1971; the first terms of
  // Fenton's 1972 ninth-order series; the next term is 1e-4 here). Target: within 0.5 %.
  const double g = 9.81, d = 0.5, H = 0.1;
  const GoringPaddle paddle(d, H, 14.0, g);
  reference::TankSetup s;
  s.length_m = 40.0;
  s.still_level_m = d;
  s.g_mps2 = g;
  s.paddle = [&paddle](double t) { return paddle(t); };
  s.cells = 400;
  s.layers = 12;
  reference::PotentialTank tank(s);
  const double x1 = 16 * d, x2 = 36 * d, dt = 0.01;
  std::vector<double> t, e1, e2;
  while (tank.time() < 13.0) {
    tank.step(dt);
    t.push_back(tank.time());
    e1.push_back(tank.elevation_at(x1));
    e2.push_back(tank.elevation_at(x2));
  }
  const auto [t1, h1] = crest(t, e1);
  const auto [t2, h2] = crest(t, e2);
  const double measured = (x2 - x1) / (t2 - t1);
  const double eps = 0.5 * (h1 + h2) / d;
  const double theory = std::sqrt(g * d) * (1 + eps / 2 - 3 * eps * eps / 20 + 3 * eps * eps * eps / 56);
  BOOST_TEST_MESSAGE("solitary wave: crest " << h1 << " / " << h2 << " m at the gauges, speed " << measured << " m/s against "
                     << theory << " (" << 100 * (measured / theory - 1) << " %)");
  BOOST_TEST(std::abs(measured / theory - 1) < 0.005);
  BOOST_TEST(std::abs(h2 / h1 - 1) < 0.02);  // steady: no dissipation, little left to shed
}

BOOST_AUTO_TEST_CASE(halving_the_grid_and_the_time_step_changes_the_gauges_little) {
  // Validation case 1 (scenes/demo.toml, H/d = 0.13) over 8 s, its flume cut to 16 m (nothing
  // comes back from the far wall to 2 L by then): the gauges at L, 1.5 L, 2 L with the default
  // grid against twice the points, layers and steps. Target: within 1 % of the wave height at
  // every sample.
  const flume::FlumeSpec s = scene_file("scenes/demo.toml", {"scene.duration_s=8.0", "tank.length_m=16.0"});
  reference::ReferenceOptions coarse, fine;
  fine.points_per_wavelength = 2 * coarse.points_per_wavelength;
  fine.steps_per_period = 2 * coarse.steps_per_period;
  fine.layers = 2 * coarse.layers;
  const auto a = reference::run_reference(s, coarse), b = reference::run_reference(s, fine);
  BOOST_REQUIRE(a.ok && b.ok);
  BOOST_REQUIRE(a.gauge_t.size() == b.gauge_t.size());
  const double H = 0.1015;  // Biesel's height for the stroke
  for (std::size_t g = 0; g < s.gauges.size(); ++g) {
    double worst = 0;
    for (std::size_t k = 0; k < a.gauge_t.size(); ++k) worst = std::max(worst, std::abs(a.gauge_eta[g][k] - b.gauge_eta[g][k]));
    BOOST_TEST_MESSAGE("gauge " << s.gauges[g].name << ": largest change " << worst / H << " of H (" << a.cells << " -> "
                       << b.cells << " cells, dt " << a.dt_s << " -> " << b.dt_s << " s)");
    BOOST_TEST(worst < 0.01 * H);
  }
}
