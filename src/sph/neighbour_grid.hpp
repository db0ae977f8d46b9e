// Cell-linked list with particles sorted by cell (O(N) counting sort), so that the
// candidates of a query are three contiguous index ranges (one per row of cells).
// Points outside the grid's box are clamped into its border cells: they are still found,
// and the solver's health check reports them as having left the tank.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

class NeighbourGrid {
 public:
  NeighbourGrid() = default;
  NeighbourGrid(double xmin, double ymin, double xmax, double ymax, double cell_size);

  // Bins n points; writes into perm the stable order by cell (new k <- old perm[k]).
  // The caller must then reorder its arrays by perm before querying.
  void sort(const double* x, const double* y, std::size_t n, std::vector<std::uint32_t>& perm);

  // Calls fn(begin, end) for each of the (up to) three contiguous ranges of sorted indices
  // whose cells touch the 3x3 block around (x, y).
  template <class Fn>
  void for_each_candidate_range(double x, double y, Fn&& fn) const {
    const int cx = cell_x(x), cy = cell_y(y);
    const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, nx_ - 1);
    for (int row = std::max(cy - 1, 0); row <= std::min(cy + 1, ny_ - 1); ++row) {
      const std::size_t base = static_cast<std::size_t>(row) * nx_;
      const std::uint32_t b = cell_start_[base + x0], e = cell_start_[base + x1 + 1];
      if (b < e) fn(b, e);
    }
  }

  double cell_size() const { return cell_; }
  std::size_t cell_count() const { return cell_start_.size() - 1; }

 private:
  int cell_x(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - xmin_) * inv_cell_)), 0, nx_ - 1);
  }
  int cell_y(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - ymin_) * inv_cell_)), 0, ny_ - 1);
  }
  double xmin_ = 0, ymin_ = 0, cell_ = 1, inv_cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> cell_start_{0, 0};  // size ncells + 1
  std::vector<std::uint32_t> cell_of_;           // scratch: cell of each point
  std::vector<std::uint32_t> count_;             // scratch: fill cursor per cell
};

}  // namespace sph
