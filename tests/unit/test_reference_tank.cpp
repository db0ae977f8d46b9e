// The potential-flow reference tank (src/reference) against answers known independently of
// it: the linear dispersion relation, conservation of mass and energy, a steady
// stream-function wave (Fenton 1988), and the scenes it must refuse.
#define BOOST_TEST_MODULE reference_tank
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>

#include "io/scene.hpp"
#include "reference/potential_tank.hpp"
#include "reference/reference_run.hpp"
#include "waves/stream_function.hpp"

using reference::PotentialTank;
using reference::TankSetup;

namespace {
constexpr double g = 9.81;

// A closed basin with mode 1 of a standing wave started through the still level (Lamb 1932,
// sec. 227): phis = (a omega / (k tanh kd)) cos(k x).
struct StandingWave {
  double period = 0, max_energy_change = 0, max_volume_change = 0, energy0 = 0;
};
StandingWave standing_wave(double amplitude, int steps_per_period, int periods) {
  TankSetup s;
  s.length_m = 2.0;
  s.still_level_m = 0.5;
  s.cells = 64;
  s.layers = 12;
  PotentialTank tank(s);
  const double k = std::numbers::pi / s.length_m, d = s.still_level_m;
  const double omega = std::sqrt(g * k * std::tanh(k * d));
  const std::vector<double> x = tank.node_x();
  std::vector<double> phis(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) phis[i] = amplitude * omega / (k * std::tanh(k * d)) * std::cos(k * x[i]);
  tank.set_state(0.0, std::vector<double>(x.size(), 0.0), phis);
  StandingWave out;
  const double v0 = tank.volume();
  out.energy0 = tank.energy().total();
  const double dt = 2 * std::numbers::pi / omega / steps_per_period;
  double first = -1, last = -1;
  int downward = 0;
  for (int n = 0; n < periods * steps_per_period; ++n) {
    const double before = tank.elevation_at(0.0);
    tank.step(dt);
    const double now = tank.elevation_at(0.0);
    if (before > 0 && now <= 0) {  // the wall's elevation falling through zero: once a period
      const double at = tank.time() - dt * now / (now - before);
      if (first < 0) first = at;
      last = at;
      ++downward;
    }
    out.max_energy_change = std::max(out.max_energy_change, std::abs(tank.energy().total() / out.energy0 - 1));
    out.max_volume_change = std::max(out.max_volume_change, std::abs(tank.volume() / v0 - 1));
  }
  out.period = (last - first) / (downward - 1);
  return out;
}
}  // namespace

BOOST_AUTO_TEST_CASE(linear_standing_wave_keeps_the_dispersion_relation_mass_and_energy) {
  // kd = 0.785, a / d = 0.004: linear. Target: the dispersion relation's celerity (here L / T)
  // within 0.1 %, mass within 1e-6 and energy within 1e-4 over 10 periods.
  const StandingWave w = standing_wave(0.002, 60, 10);
  const double k = std::numbers::pi / 2.0;
  const double period = 2 * std::numbers::pi / std::sqrt(g * k * std::tanh(k * 0.5));
  BOOST_TEST_MESSAGE("linear standing wave: period " << w.period << " s against " << period << ", energy change "
                     << w.max_energy_change << ", volume change " << w.max_volume_change);
  BOOST_TEST(std::abs(w.period / period - 1) < 1e-3);
  BOOST_TEST(w.max_volume_change < 1e-6);
  BOOST_TEST(w.max_energy_change < 1e-4);
}

BOOST_AUTO_TEST_CASE(steep_standing_wave_conserves_mass_and_energy) {
  // a / d = 0.1 (ka = 0.08): the exact free-surface conditions at work, no dissipation to hide in.
  const StandingWave w = standing_wave(0.05, 80, 10);
  BOOST_TEST_MESSAGE("steep standing wave: energy change " << w.max_energy_change << ", volume change " << w.max_volume_change);
  BOOST_TEST(w.max_volume_change < 1e-6);
  BOOST_TEST(w.max_energy_change < 1e-4);
}

BOOST_AUTO_TEST_CASE(stream_function_wave_keeps_its_shape_over_ten_wavelengths) {
  // A steady nonlinear wave (H/d = 0.2, kd about 1, 31 % of the highest) in a periodic tank one
  // wavelength long: after 10 periods it has travelled 10 wavelengths and must be where it
  // started, within 1 % of its height everywhere (celerity and shape together).
  const double d = 1.0, H = 0.2, T = 2.5;
  const waves::StreamFunctionWave wave(d, T, H);
  BOOST_REQUIRE(std::abs(wave.eulerian_current_mps()) < 1e-9);
  TankSetup s;
  s.length_m = wave.wavelength_m();
  s.still_level_m = d;
  s.periodic = true;
  s.cells = 64;
  s.layers = 12;
  PotentialTank tank(s);
  // With no Eulerian current the fixed frame's potential is periodic:
  // phi = sum_j B_j cosh(j k z) / cosh(j k d) sin(j k (x - c t)), z from the bed.
  const double k = wave.wavenumber();
  const std::vector<double> B = wave.stream_coefficients_m2ps();
  const std::vector<double> x = tank.node_x();
  std::vector<double> eta(x.size()), phis(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    eta[i] = wave.elevation_m(x[i], 0.0);
    for (std::size_t j = 0; j < B.size(); ++j) {
      const double jk = (j + 1) * k;
      phis[i] += B[j] * std::cosh(jk * (d + eta[i])) / std::cosh(jk * d) * std::sin(jk * x[i]);
    }
  }
  tank.set_state(0.0, eta, phis);
  const int steps = 80;
  for (int n = 0; n < 10 * steps; ++n) tank.step(T / steps);
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(tank.eta()[i] - eta[i]));
  BOOST_TEST_MESSAGE("stream-function wave after 10 periods: largest change " << worst / H << " of H (c = "
                     << wave.celerity_mps() << " m/s, L = " << wave.wavelength_m() << " m)");
  BOOST_TEST(worst < 0.01 * H);
}

namespace {
flume::FlumeSpec scene(const std::string& extra) {
  return io::parse_scene(
      "[scene]\nname = \"t\"\nduration_s = 4.0\n[fluid]\ndepth_m = 0.5\n[resolution]\nparticles_per_depth = 10\n"
      "[tank]\nlength_m = 10.0\nwall_height_m = 0.8\n" + extra,
      "test.toml");
}
}  // namespace

BOOST_AUTO_TEST_CASE(scenes_it_cannot_model_are_refused_with_the_reason) {
  reference::ReferenceOptions opt;
  auto refused = [&](const flume::FlumeSpec& s, const std::string& why) {
    try {
      reference::run_reference(s, opt);
    } catch (const reference::ReferenceSceneError& e) {
      BOOST_TEST_MESSAGE("refused: " << e.what());
      return std::string(e.what()).find(why) != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused(scene("[absorber]\ntype = \"vertical_plates\"\nlength_m = 2.0\n"), "vertical_plates"));
  BOOST_TEST(refused(scene("[[obstacle]]\nname = \"float\"\npolygon_m = [[4.0, 0.2], [5.0, 0.2], [5.0, 0.3], [4.0, 0.3]]\n"),
                     "does not rest on the bed"));
  BOOST_TEST(refused(scene("[[obstacle]]\nname = \"island\"\nx_m = 4.0\nwidth_m = 1.0\nheight_m = 0.6\n"),
                     "reaches the still surface"));
}

BOOST_AUTO_TEST_CASE(a_submerged_rectangle_becomes_a_smoothed_bed) {
  // The rectangle rests on the bed: its crest is part of the bed, corners rounded over two cells.
  flume::FlumeSpec s = scene("[[obstacle]]\nname = \"bar\"\nx_m = 4.0\nwidth_m = 1.0\nheight_m = 0.3\n");
  s.duration_s = 0.2;
  reference::ReferenceOptions opt;
  opt.cells = 200;
  const auto run = reference::run_reference(s, opt);
  BOOST_TEST(run.ok);
  BOOST_TEST(run.bed_smoothing_m == 2 * 10.0 / 200, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(run.volume_drift < 1e-9);  // nothing moves: still water stays still
}
