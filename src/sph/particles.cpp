#include "sph/particles.hpp"

namespace sph {

void FluidParticles::resize(std::size_t n, bool with_energy) {
  for (auto* v : {&x, &y, &vx, &vy, &rho, &ax, &ay, &drho, &p, &p_over_rho2, &c}) v->resize(n);
  e.resize(with_energy ? n : 0);
  de.resize(with_energy ? n : 0);
  id.resize(n);
}

void FluidParticles::permute(const std::vector<std::uint32_t>& perm, std::vector<double>& scratch,
                             std::vector<std::uint32_t>& scratch_id) {
  for (auto* v : {&x, &y, &vx, &vy, &rho, &ax, &ay, &drho, &e, &de})
    if (!v->empty()) apply_permutation(*v, perm, scratch);
  apply_permutation(id, perm, scratch_id);
}

void WallParticles::permute(const std::vector<std::uint32_t>& perm, std::vector<double>& scratch,
                            std::vector<std::uint16_t>& scratch_body) {
  for (auto* v : {&x0, &y0, &x, &y, &vx, &vy, &p, &rho, &p_over_rho2, &c, &vx_visc, &vy_visc})
    if (!v->empty()) apply_permutation(*v, perm, scratch);
  apply_permutation(body, perm, scratch_body);
}

}  // namespace sph
