// What a solver runs: the scheme's fixed parts (kernel, spacing, smoothing length, EOS,
// integrator, time-step rules) and the effects the scene listed, each with its parameters.
#pragma once
#include <string>
#include <vector>

#include "sph/effects.hpp"
#include "sph/eos.hpp"
#include "sph/kernels.hpp"
#include "sph/time_step.hpp"

namespace sph {

struct Box { double xmin, ymin, xmax, ymax; };

// The time integrators (integrators.cpp).
enum class Integrator { LeapFrog, Symplectic };
std::string integrator_name(Integrator i);

struct PhysicsConfig {
  KernelType kernel = KernelType::CubicSpline;
  double spacing_m = 0.0;           // initial particle spacing dx
  double smoothing_length_m = 0.0;  // h
  TaitEOS eos;
  EffectSet effects;                // the listed effects (effects.hpp); wall models need wall particles
  Integrator integrator = Integrator::LeapFrog;
  TimeStepControl time_step;
  // Verlet-list skin as a fraction of the kernel support: the lists are rebuilt when some pair
  // may have moved this far closer since the last build (neighbour_list.hpp).
  double neighbour_skin_ratio = 0.1;
  double max_density_deviation = 0.2;  // |rho/rho0 - 1| beyond this stops the run
  Box domain{};                     // a fluid particle outside it has left the tank

  template <class E> const std::optional<E>& effect() const { return effects.get<E>(); }
  template <class E> bool has() const { return effects.has<E>(); }
  double gravity() const { return has<Gravity>() ? effect<Gravity>()->g : 0.0; }
  // Names of what runs: the scheme itself, the kernel, then each listed effect, the integrator.
  std::vector<std::string> effect_names() const;
};

}  // namespace sph
