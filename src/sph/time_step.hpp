// The time-step rules (thesis, after Shao & Lo 2004, plus the force condition of Monaghan 1992):
//   dt = min(courant h / (c_max + v_max), viscous h^2 / nu, force sqrt(h / a_max), max_dt),
// c_max including the artificial viscosity's signal speed max_j |mu_ij|, nu the listed
// viscosity's (effective) kinematic viscosity.
#pragma once

namespace sph {

struct TimeStepControl {
  double courant = 0.25;   // Courant number [-]
  double viscous = 0.125;  // viscous diffusion number [-]
  double force = 0.25;     // force-condition coefficient [-]
  double max_dt_s = 1e-2;  // upper bound [s]
  double min_dt_s = 1e-9;  // a step below this is a collapse: the run stops as unstable [s]
};

struct TimeStepInfo {
  double dt = 0, courant = 0, viscous = 0, force = 0;  // the bound each condition gives [s]
};

// The bound from the rates at one level: h the smoothing length, c_max the largest sound plus
// signal speed, v_max the largest speed, a_max the largest acceleration, nu the kinematic
// viscosity (0: none).
TimeStepInfo time_step_bound(const TimeStepControl& rules, double h, double c_max, double v_max, double a_max,
                             double nu);

}  // namespace sph
