#include "sph/neighbour_grid.hpp"

#include <stdexcept>

namespace sph {

NeighbourGrid::NeighbourGrid(double xmin, double ymin, double xmax, double ymax,
                             double cell_size)
    : xmin_(xmin), ymin_(ymin), cell_(cell_size), inv_cell_(1.0 / cell_size) {
  if (!(cell_size > 0) || !(xmax > xmin) || !(ymax > ymin))
    throw std::invalid_argument("NeighbourGrid: empty box or non-positive cell size");
  const double nxd = std::ceil((xmax - xmin) * inv_cell_), nyd = std::ceil((ymax - ymin) * inv_cell_);
  if (nxd * nyd > 2.0e8) throw std::invalid_argument("NeighbourGrid: more than 2e8 cells");
  nx_ = std::max(1, static_cast<int>(nxd));
  ny_ = std::max(1, static_cast<int>(nyd));
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

void NeighbourGrid::sort(const double* x, const double* y, std::size_t n,
                         std::vector<std::uint32_t>& perm) {
  const std::size_t ncells = cell_start_.size() - 1;
  cell_of_.resize(n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = static_cast<std::uint32_t>(cell_y(y[i])) * nx_ + cell_x(x[i]);
    cell_of_[i] = c;
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  count_.assign(cell_start_.begin(), cell_start_.end() - 1);
  perm.resize(n);
  for (std::size_t i = 0; i < n; ++i) perm[count_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace sph
