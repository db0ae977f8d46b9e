// Tait equation of state (Monaghan 1994; thesis eq. for p): p = B ((rho/rho0)^gamma - 1),
// B = c0^2 rho0 / gamma, gamma = 7. Local sound speed c = c0 (rho/rho0)^((gamma-1)/2).
#pragma once
#include <cmath>

namespace sph {

struct TaitEOS {
  double rho0 = 1000.0;  // reference density [kg/m^3]
  double c0 = 0.0;       // reference sound speed [m/s]
  static constexpr double gamma = 7.0;
  double B() const { return c0 * c0 * rho0 / gamma; }

  static double pow7(double s) { const double s2 = s * s, s3 = s2 * s; return s3 * s3 * s; }
  double pressure(double rho) const { return B() * (pow7(rho / rho0) - 1.0); }
  // c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1)
  double sound_speed(double rho) const {
    const double s = rho / rho0, s2 = s * s, s3 = s2 * s;
    return c0 * std::sqrt(s3 * s3);
  }
  double density(double p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }
  // Elastic energy per unit mass stored by compression from rho0 to rho:
  //   e(rho) = int_rho0^rho p/rho'^2 drho' = B/rho0 [(s^(gamma-1) - 1)/(gamma-1) + 1/s - 1], s = rho/rho0.
  double elastic_energy(double rho) const {
    const double s = rho / rho0, s2 = s * s, s6 = s2 * s2 * s2;
    return B() / rho0 * ((s6 - 1.0) / (gamma - 1.0) + 1.0 / s - 1.0);
  }
  // Hydrostatic density at depth below the free surface [m] (thesis initial condition).
  double hydrostatic_density(double depth_below_surface, double g) const {
    return density(rho0 * g * depth_below_surface);
  }
};

}  // namespace sph
