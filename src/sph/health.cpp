#include "sph/health.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

namespace {
enum class Fault { none, non_finite, left_tank, density };
const char* fault_name(Fault q) {
  return q == Fault::non_finite ? "non-finite state" : q == Fault::left_tank ? "left the tank" : "density";
}
// What is wrong with particle i (the first failing test in this order); di its |rho/rho0 - 1|.
Fault fault_of(const FluidParticles& f, std::size_t i, double di, double bound, const Box& d) {
  if (!(std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.vx[i]) && std::isfinite(f.vy[i]) &&
        std::isfinite(di)))
    return Fault::non_finite;
  if (!(f.x[i] >= d.xmin && f.x[i] <= d.xmax && f.y[i] >= d.ymin && f.y[i] <= d.ymax)) return Fault::left_tank;
  if (di > bound) return Fault::density;
  return Fault::none;
}
}  // namespace

Health check_fluid_health(const FluidParticles& f, const PhysicsConfig& config, long step, double time_s,
                          double& max_deviation_seen) {
  const std::size_t n = f.size();
  const double rho0 = config.eos.rho0, bound = config.max_density_deviation;
  const Box& d = config.domain;
  double dev = 0;
  long bad = 0;
#pragma omp parallel for schedule(static) reduction(max : dev) reduction(+ : bad)
  for (std::size_t i = 0; i < n; ++i) {
    const double di = std::abs(f.rho[i] / rho0 - 1.0);
    if (fault_of(f, i, di, bound, d) != Fault::none) ++bad;
    else dev = std::max(dev, di);
  }
  max_deviation_seen = std::max(max_deviation_seen, dev);
  if (bad == 0) return Health{};
  // Name the failing particle with the smallest id, so the report is the same on any thread count.
  std::size_t worst = n;
  std::string what;
  for (std::size_t i = 0; i < n; ++i) {
    const Fault q = fault_of(f, i, std::abs(f.rho[i] / rho0 - 1.0), bound, d);
    if (q != Fault::none && (worst == n || f.id[i] < f.id[worst])) { worst = i; what = fault_name(q); }
  }
  Health h{false, what, "", step, time_s, f.id[worst], 0};
  std::ostringstream s;
  s << "particle " << f.id[worst] << " at (" << f.x[worst] << ", " << f.y[worst] << ") m";
  if (what == "density") {
    h.value = f.rho[worst] / rho0 - 1.0;
    s << " has density deviation " << h.value << " beyond the bound " << bound;
  } else if (what == "left the tank") {
    s << " left the domain [" << d.xmin << ", " << d.xmax << "] x [" << d.ymin << ", " << d.ymax << "] m";
  } else {
    s << " has a non-finite position, velocity or density";
  }
  s << "; " << bad << " particle(s) failed at step " << step << ", t = " << time_s << " s";
  h.detail = s.str();
  return h;
}

}  // namespace sph
