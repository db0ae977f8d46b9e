// The run's health, checked at t = 0 and after every step: a state that is not finite, a
// particle that left the tank, a density beyond the bound, or a collapsed time step stops the
// run with a diagnostic that names the particle (the same on any thread count).
#pragma once
#include <cstdint>
#include <string>

#include "sph/particles.hpp"
#include "sph/physics_config.hpp"

namespace sph {

struct Health {
  bool ok = true;
  std::string quantity;   // what failed: "non-finite state", "density", "left the tank", "time step", "neighbours"
  std::string detail;     // a sentence for the user
  long step = 0;
  double time_s = 0;
  std::int64_t particle = -1;  // particle id, or -1
  double value = 0;
};

// Checks every fluid particle; returns the failure (ok = false) or ok. max_deviation_seen grows
// to the largest |rho/rho0 - 1| among the particles that pass.
Health check_fluid_health(const FluidParticles& f, const PhysicsConfig& config, long step, double time_s,
                          double& max_deviation_seen);

}  // namespace sph
