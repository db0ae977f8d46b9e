#include "sph/time_step.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

TimeStepInfo time_step_bound(const TimeStepControl& ts, double h, double c_max, double v_max, double a_max, double nu) {
  TimeStepInfo info;
  info.courant = ts.courant * h / (c_max + v_max);
  info.viscous = nu > 0 ? ts.viscous * h * h / nu : ts.max_dt_s;
  info.force = a_max > 0 ? ts.force * std::sqrt(h / a_max) : ts.max_dt_s;
  info.dt = std::min({info.courant, info.viscous, info.force, ts.max_dt_s});
  return info;
}

}  // namespace sph
