// Both integrators are second order: a particle resting in the Lennard-Jones well of a wall
// particle under gravity (a smooth conservative oscillator) keeps its energy with an error
// that falls four-fold when the step is halved. Bouncing in and out of the wall's reach the
// force has a kink at r0 (continuous, derivative not), and there the measured order drops
// (position Verlet: ratio 2.2 for a halved step); what must hold there is that the error
// stays bounded over many bounces (no drift).
#define BOOST_TEST_MODULE integrators
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "sph/solver.hpp"

namespace {
constexpr double g = 9.81, D = 10.0, r0 = 0.05;

double lj_potential(double r) {  // per unit mass: int_r^r0 of the LJ force
  if (r >= r0) return 0.0;
  const double s2 = (r0 / r) * (r0 / r);
  return D * ((s2 * s2 - 1.0) / 4.0 - (s2 - 1.0) / 2.0);
}

double max_energy_error(sph::Integrator integ, double dt, double duration, double x0 = 0.003, double y0 = 0.12,
                        double vx0 = 0.02, bool must_bounce = true) {
  sph::FluidParticles f;
  f.resize(1, false);
  f.mass = 1.0;
  f.x[0] = x0; f.y[0] = y0; f.vx[0] = vx0; f.vy[0] = 0; f.rho[0] = 1000; f.id[0] = 0;
  sph::WallParticles w;
  for (int k = -50; k <= 50; ++k) w.add(0.02 * k, 0.0, 0);
  sph::PhysicsConfig cfg;
  cfg.spacing_m = 0.05;
  cfg.smoothing_length_m = 0.06;
  cfg.eos.c0 = 1.0;
  cfg.effects.set(sph::Gravity{g});
  cfg.effects.set(sph::LennardJonesWall{D, r0});
  cfg.integrator = integ;
  cfg.domain = {-2, -1, 2, 2};
  sph::Solver s(cfg, f, w, {});
  auto energy = [&]() {
    const auto& p = s.fluid();
    double e = 0.5 * (p.vx[0] * p.vx[0] + p.vy[0] * p.vy[0]) + g * p.y[0];
    for (std::size_t k = 0; k < s.walls().size(); ++k)
      e += lj_potential(std::hypot(p.x[0] - s.walls().x[k], p.y[0] - s.walls().y[k]));
    return e;
  };
  const double e0 = energy();
  double worst = 0, lowest = 1e9;
  while (s.time() < duration - 1e-12) {
    BOOST_REQUIRE(s.step(dt).ok);
    worst = std::max(worst, std::abs(energy() - e0));
    lowest = std::min(lowest, s.fluid().y[0]);
  }
  if (must_bounce) BOOST_TEST(lowest < r0);  // it did bounce on the wall
  return worst;
}
}  // namespace

BOOST_AUTO_TEST_CASE(second_order_in_a_smooth_well) {
  // Resting on the wall particle below it, inside r0 all the time: a smooth oscillator.
  for (auto integ : {sph::Integrator::LeapFrog, sph::Integrator::Symplectic}) {
    const double e1 = max_energy_error(integ, 2e-4, 1.0, 0.0, 0.048, 0.0, false);
    const double e2 = max_energy_error(integ, 1e-4, 1.0, 0.0, 0.048, 0.0, false);
    const char* name = integ == sph::Integrator::LeapFrog ? "leap-frog" : "symplectic";
    BOOST_TEST_MESSAGE(name << " (smooth): " << e1 << ", " << e2 << ", ratio " << e1 / e2);
    BOOST_TEST(e1 / e2 > 3.5, name);
    BOOST_TEST(e1 / e2 < 4.5, name);
  }
}

BOOST_AUTO_TEST_CASE(bounded_energy_error_through_bounces) {
  for (auto integ : {sph::Integrator::LeapFrog, sph::Integrator::Symplectic}) {
    const double e1 = max_energy_error(integ, 2e-4, 1.0), e2 = max_energy_error(integ, 1e-4, 1.0);
    const char* name = integ == sph::Integrator::LeapFrog ? "leap-frog" : "symplectic";
    BOOST_TEST_MESSAGE(name << ": max energy error " << e1 << " (dt 2e-4), " << e2 << " (dt 1e-4), ratio " << e1 / e2);
    BOOST_TEST(e2 < e1, name << ": halving the step must reduce the error");
    // Bounded over many bounces: four times longer, the error does not grow four-fold.
    const double e_long = max_energy_error(integ, 2e-4, 4.0);
    BOOST_TEST(e_long < 2.0 * e1, name << ": error over 4 s " << e_long << " vs 1 s " << e1);
  }
}
