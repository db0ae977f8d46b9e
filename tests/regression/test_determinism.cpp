// Results do not depend on the number of threads: the same scene on 1 and 2 threads gives
// bit-identical gauges and final particle state (the pair loop is a gather in a fixed order,
// every reduction is order-free). Two scenes between them switch on every registered effect
// and both integrators: artificial viscosity, density diffusion, gravity, both wall models
// (no-slip dummy walls), the energy equation, the sponge and particle shifting with the
// leap-frog; laminar viscosity instead of the artificial one with the symplectic integrator.
#define BOOST_TEST_MODULE determinism
#include <omp.h>

#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "flume/simulation.hpp"
#include "io/scene.hpp"

namespace {
const char* scene = R"(
[scene]
name = "determinism"
duration_s = 1.5
settle_s = 0.3
[fluid]
depth_m = 0.4
[resolution]
particles_per_depth = 10
[tank]
length_m = 4.0
[wavemaker]
type = "piston"
period_s = 1.2
stroke_m = 0.06
ramp_periods = 1
[absorber]
type = "sponge"
length_m = 1.0
[[obstacle]]
x_m = 2.0
width_m = 0.4
height_m = 0.15
[[gauge]]
name = "a"
x = 1.0
[[gauge]]
name = "b"
x = 3.0
[physics]
kernel = "wendland_c2"
effects = ["artificial_viscosity", "density_diffusion", "gravity", "lennard_jones_wall", "dummy_particle_walls", "energy",
           "particle_shifting"]
[physics.dummy_particle_walls]
slip = "no_slip"
[output]
frame_interval_s = 0
)";

struct Record : flume::RunObserver {
  std::vector<double> eta;
  void on_gauges(const flume::GaugeSample& s) override {
    for (double e : s.eta) eta.push_back(e);
  }
};

struct Outcome {
  std::vector<double> eta, x, y, vx, vy, rho, e;
  long steps;
};

Outcome run_with(int threads, const std::vector<std::string>& overrides = {}) {
  omp_set_num_threads(threads);
  const auto spec = io::parse_scene(scene, "determinism.toml", overrides);
  flume::Flume fl(spec);
  Record rec;
  const auto res = flume::run(fl, flume::schedule_of(spec), rec);
  BOOST_REQUIRE(res.health.ok);
  const auto& f = fl.solver().fluid();
  Outcome o{rec.eta, {}, {}, {}, {}, {}, {}, res.steps};
  o.x.resize(f.size()); o.y.resize(f.size()); o.vx.resize(f.size()); o.vy.resize(f.size());
  o.rho.resize(f.size()); o.e.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {  // by particle id, whatever the cell order
    const auto k = f.id[i];
    o.x[k] = f.x[i]; o.y[k] = f.y[i]; o.vx[k] = f.vx[i]; o.vy[k] = f.vy[i]; o.rho[k] = f.rho[i];
    o.e[k] = f.e.empty() ? 0.0 : f.e[i];  // the energy equation's field, where it is listed
  }
  return o;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = a.size() == b.size() ? 0.0 : 1e300;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The other effects: laminar viscosity with the symplectic integrator.
const std::vector<std::string> laminar_symplectic{
    "physics.effects=[\"laminar_viscosity\", \"density_diffusion\", \"gravity\", \"dummy_particle_walls\", \"energy\"]",
    "physics.integrator=\"symplectic\""};

// The effects of the low-dissipation schemes: delta-SPH, the Riemann dissipation, delta-plus
// shifting (with the energy equation, whose array the comparison reads).
const std::vector<std::string> low_dissipation{
    "physics.effects=[\"laminar_viscosity\", \"riemann_dissipation\", \"delta_sph\", \"gravity\", "
    "\"dummy_particle_walls\", \"delta_plus_shifting\", \"energy\"]"};
const std::vector<std::string> gradient_correction{
    "physics.effects=[\"laminar_viscosity\", \"delta_sph\", \"kernel_gradient_correction\", \"gravity\", "
    "\"dummy_particle_walls\", \"lennard_jones_wall\"]",
    "physics.kernel_gradient_correction.form=\"reverse\""};

void expect_same(const Outcome& a, const Outcome& b) {
  BOOST_TEST(a.steps == b.steps);
  BOOST_TEST(same_bits(a.eta, b.eta));
  BOOST_TEST(same_bits(a.x, b.x));
  BOOST_TEST(same_bits(a.y, b.y));
  BOOST_TEST(same_bits(a.vx, b.vx));
  BOOST_TEST(same_bits(a.vy, b.vy));
  BOOST_TEST(same_bits(a.rho, b.rho));
  BOOST_TEST(same_bits(a.e, b.e));
}
}  // namespace

BOOST_AUTO_TEST_CASE(one_and_two_threads_agree_bit_for_bit) { expect_same(run_with(1), run_with(2)); }

BOOST_AUTO_TEST_CASE(one_and_two_threads_agree_with_laminar_viscosity_and_the_symplectic_integrator) {
  const Outcome a = run_with(1, laminar_symplectic), b = run_with(2, laminar_symplectic);
  expect_same(a, b);
  BOOST_TEST(a.steps > 0);
}

BOOST_AUTO_TEST_CASE(one_and_two_threads_agree_with_delta_sph_riemann_dissipation_and_delta_plus_shifting) {
  const Outcome a = run_with(1, low_dissipation), b = run_with(2, low_dissipation);
  expect_same(a, b);
  BOOST_TEST(a.steps > 0);
}

BOOST_AUTO_TEST_CASE(one_and_two_threads_agree_with_the_kernel_gradient_correction) {
  const Outcome a = run_with(1, gradient_correction), b = run_with(2, gradient_correction);
  expect_same(a, b);
  BOOST_TEST(a.steps > 0);
}

// The Verlet lists never miss a pair: with no skin the lists are rebuilt every step from the
// exact support; with the default skin they are kept for many steps. The entries beyond the
// support add exactly zero, so the two runs differ only by the order of the sums (rounding,
// ~1e-16 per step). A missed pair would show as a difference of order the wave itself.
BOOST_AUTO_TEST_CASE(verlet_lists_agree_with_lists_rebuilt_every_step) {
  const Outcome exact = run_with(1, {"physics.neighbour_skin=0"}), kept = run_with(1);
  BOOST_TEST(exact.steps == kept.steps);
  BOOST_TEST(max_difference(exact.eta, kept.eta) < 1e-9);   // m
  BOOST_TEST(max_difference(exact.x, kept.x) < 1e-9);       // m
  BOOST_TEST(max_difference(exact.y, kept.y) < 1e-9);
  BOOST_TEST(max_difference(exact.vx, kept.vx) < 1e-8);     // m/s
  BOOST_TEST(max_difference(exact.vy, kept.vy) < 1e-8);
  BOOST_TEST(max_difference(exact.rho, kept.rho) < 1e-6);   // kg/m^3, of 1000
}
