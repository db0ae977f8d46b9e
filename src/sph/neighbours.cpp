#include "sph/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/binary_io.hpp"

namespace sph {

Neighbours::Neighbours(const Box& d, double support, double skin, double wall_range, bool wall_fluid)
    : fluid_grid_(d.xmin, d.ymin, d.xmax, d.ymax, support + skin), support_(support), skin_(skin),
      wall_range_(wall_range), wall_fluid_lists_(wall_fluid) {
  // Wall cells as large as the widest wall interaction (the LJ cut-off or the kernel support) and the skin.
  if (has_wall_lists()) wall_grid_ = NeighbourGrid(d.xmin, d.ymin, d.xmax, d.ymax, wall_range_ + skin_);
}

void Neighbours::update(FluidParticles& f, WallParticles& w, bool walls_move, bool force) {
  const std::size_t n = f.size(), nw = w.size();
  const bool wall_lists = has_wall_lists();
  if (!force) {
    // A fluid pair closes by at most 2 d_f, a fluid-wall pair by d_f + d_w.
    double d2f = 0, d2w = 0;
#pragma omp parallel for schedule(static) reduction(max : d2f)
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = f.x[i] - x_ref_[i], dy = f.y[i] - y_ref_[i];
      d2f = std::max(d2f, dx * dx + dy * dy);
    }
    if (wall_lists && walls_move)
      for (std::size_t k = 0; k < nw; ++k) {
        const double dx = w.x[k] - wx_ref_[k], dy = w.y[k] - wy_ref_[k];
        d2w = std::max(d2w, dx * dx + dy * dy);
      }
    const double df = std::sqrt(d2f), dw = std::sqrt(d2w);
    if (2.0 * df < skin_ && (!wall_lists || df + dw < skin_)) return;
  }
  ++rebuilds_;
  fluid_grid_.sort(f.x.data(), f.y.data(), n, perm_);
  f.permute(perm_, scratch_, scratch_id_);
  x_ref_ = f.x;
  y_ref_ = f.y;
  if (wall_lists) {
    wall_grid_.sort(w.x.data(), w.y.data(), nw, perm_);
    w.permute(perm_, scratch_wall_, scratch_body_);
    wx_ref_ = w.x;
    wy_ref_ = w.y;
  }
  build_lists();
}

void Neighbours::build_lists() {
  const std::size_t n = x_ref_.size(), nw = wx_ref_.size();
  fluid_fluid_.build(fluid_grid_, x_ref_.data(), y_ref_.data(), n, x_ref_.data(), y_ref_.data(), support_ + skin_, true);
  if (has_wall_lists()) {
    fluid_wall_.build(wall_grid_, x_ref_.data(), y_ref_.data(), n, wx_ref_.data(), wy_ref_.data(), wall_range_ + skin_, false);
    if (wall_fluid_lists_)
      wall_fluid_.build(fluid_grid_, wx_ref_.data(), wy_ref_.data(), nw, x_ref_.data(), y_ref_.data(), support_ + skin_, false);
  }
}

std::size_t Neighbours::bytes() const {
  std::size_t b = fluid_fluid_.bytes() + fluid_wall_.bytes() + wall_fluid_.bytes();
  for (const auto* v : {&x_ref_, &y_ref_, &wx_ref_, &wy_ref_}) b += v->capacity() * sizeof(double);
  b += (scratch_.capacity()) * sizeof(double) + (scratch_id_.capacity() + perm_.capacity()) * 4;
  return b;
}

void Neighbours::save(std::ostream& out) const {
  for (const auto* v : {&x_ref_, &y_ref_, &wx_ref_, &wy_ref_}) binary::put(out, *v);
  binary::put(out, rebuilds_);
}

void Neighbours::load(std::istream& in, std::size_t n, std::size_t nw) {
  auto fixed = [&](std::vector<double>& v, std::size_t expect, const char* what) { binary::get_exactly(in, v, expect, what); };
  fixed(x_ref_, n, "list positions");
  fixed(y_ref_, n, "list positions");
  const std::size_t nr = has_wall_lists() ? nw : 0;
  fixed(wx_ref_, nr, "wall list positions");
  fixed(wy_ref_, nr, "wall list positions");
  binary::get(in, rebuilds_);
  // The particles are in the cell order of the last list build, so sorting the positions of
  // that build again gives the identity and the lists come out as they were.
  fluid_grid_.sort(x_ref_.data(), y_ref_.data(), n, perm_);
  for (std::size_t k = 0; k < n; ++k)
    if (perm_[k] != k) throw std::runtime_error("checkpoint: fluid particles are not in the order of their lists");
  if (has_wall_lists()) {
    wall_grid_.sort(wx_ref_.data(), wy_ref_.data(), nw, perm_);
    for (std::size_t k = 0; k < nw; ++k)
      if (perm_[k] != k) throw std::runtime_error("checkpoint: wall particles are not in the order of their lists");
  }
  build_lists();
}

}  // namespace sph
