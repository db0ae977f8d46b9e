// Neighbour upkeep: the cell grids, the Verlet lists (fluid->fluid, fluid->wall, wall->fluid)
// and when to rebuild them. The particles are re-sorted by cell at each rebuild (better cache
// use); a rebuild happens when the displacement since the last build could bring a pair from
// beyond the list radius into the interaction range (neighbour_list.hpp).
#pragma once
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "sph/neighbour_grid.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"
#include "sph/physics_config.hpp"

namespace sph {

class Neighbours {
 public:
  Neighbours() = default;
  // support: the kernel support; wall_range: the widest wall interaction (0: no wall lists);
  // wall_fluid: also the wall->fluid lists (dummy-particle walls).
  Neighbours(const Box& domain, double support, double skin, double wall_range, bool wall_fluid);

  // Rebuilds (re-sorting the particles) if needed, or always with force.
  void update(FluidParticles& f, WallParticles& w, bool walls_move, bool force = false);

  const NeighbourList& fluid_fluid() const { return fluid_fluid_; }
  const NeighbourList& fluid_wall() const { return fluid_wall_; }
  const NeighbourList& wall_fluid() const { return wall_fluid_; }
  bool has_wall_lists() const { return wall_range_ > 0; }
  long rebuilds() const { return rebuilds_; }
  std::size_t bytes() const;

  // Checkpoints: the positions the lists were built from and the rebuild count. load() checks
  // that the particles are in the order of those lists and rebuilds the lists as they were.
  void save(std::ostream& out) const;
  void load(std::istream& in, std::size_t n_fluid, std::size_t n_wall);

 private:
  void build_lists();
  NeighbourGrid fluid_grid_, wall_grid_;
  NeighbourList fluid_fluid_, fluid_wall_, wall_fluid_;
  double support_ = 0, skin_ = 0, wall_range_ = 0;
  bool wall_fluid_lists_ = false;
  std::vector<double> x_ref_, y_ref_, wx_ref_, wy_ref_;  // positions at the last list build
  long rebuilds_ = 0;
  std::vector<std::uint32_t> perm_;
  std::vector<double> scratch_, scratch_wall_;  // separate, so neither is resized every step
  std::vector<std::uint32_t> scratch_id_;
  std::vector<std::uint16_t> scratch_body_;
};

}  // namespace sph
