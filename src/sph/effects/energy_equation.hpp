// Energy equation (thesis eq. for de/dt), for the specific internal energy:
//   de_i/dt = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) v_ij . grad_i W_ij,
// Pi_ij the pressure slots of the listed pair terms (the artificial viscosity). With the
// barotropic Tait EOS it feeds back into nothing; it is integrated and reported.
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>

#include "sph/effects/pair.hpp"
#include "sph/effects/state.hpp"
#include "sph/fluid_pair_pass.hpp"
#include "sph/neighbour_list.hpp"

namespace sph {

struct EnergyEquation {
  static constexpr std::string_view name = "energy";
  static constexpr std::string_view summary = "the energy equation, integrated and reported";
  static constexpr auto parameters() { return std::tuple{}; }
  std::string label() const { return std::string(name); }

  // Its state: the specific internal energy and its rate, one per fluid particle.
  template <class Fluid, class Walls>
  auto state_fields(Fluid& f, Walls&) const {
    return std::vector<StateField<StateVector<Fluid>>>{{"energy fields", &f.e, f.size()}, {"energy fields", &f.de, f.size()}};
  }

  // The pass: writes de[i].
  template <class Kernel, class... Terms>
  static void pass(const Kernel& W, const NeighbourList& list, std::size_t n, const RateInputs& in, double* de,
                   const Terms&... terms) {
    const double support2 = W.support() * W.support();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = in.x[i], yi = in.y[i], vxi = in.vx[i], vyi = in.vy[i];
      double sum = 0;
      const std::uint32_t* nb = list.row(i);
      for (std::uint32_t k = 0; k < list.size(i); ++k) {
        const std::uint32_t j = nb[k];
        const double rx = xi - in.x[j], ry = yi - in.y[j];
        const double r2 = rx * rx + ry * ry;
        if (r2 >= support2) continue;
        const double F = W.grad_over_r(std::sqrt(r2));
        const double vx = vxi - in.vx[j], vy = vyi - in.vy[j];
        const double vr = vx * rx + vy * ry;
        double coeff = in.p_over_rho2[i] + in.p_over_rho2[j];
        if (vr < 0.0) {
          if constexpr (any_pressure<Terms...>)
            coeff += pressure_coefficient_of<DirectDivision>(static_cast<std::uint32_t>(i), j, rx, ry, r2, F, vx, vy, vr,
                                                             in.rho[i], in.rho[j], in.c[i], in.c[j], r2 + in.eta2,
                                                             in.rho[j], in.rho[i] + in.rho[j], terms...);
        }
        sum += coeff * vr * F;
      }
      de[i] = 0.5 * in.mass * sum;
    }
  }
};

}  // namespace sph
