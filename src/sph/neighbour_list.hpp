// Verlet neighbour lists (Verlet 1967): for each query particle, the indices of the particles
// of a set (itself or another) within radius = interaction range + skin, gathered once from
// the cell grid in the grid's sorted order. The solver keeps a list for as many steps as no
// pair can have moved from outside the radius to inside the interaction range, i.e. while the
// relative displacement since the build is below the skin (Solver::update_neighbours), so a
// step runs over ~1.2x the true neighbours instead of the ~3x of the 3x3 block of cells.
//
// Rows are padded to a multiple of `pad` entries (repeating a real index), so the pair loops
// run whole SIMD vectors; the pair loops mask the padding by position (k < size(i)).
// The order of a row does not depend on the thread count, nor does anything computed from it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbour_grid.hpp"

namespace sph {

class NeighbourList {
 public:
  static constexpr std::uint32_t pad = 8;        // doubles in an AVX-512 vector
  static constexpr std::uint32_t max_row = 2048;  // more candidates: the fluid has collapsed

  // Rows of the nq query points (xq, yq) over the no points (xo, yo), which `grid` has binned
  // (their arrays in the grid's sorted order). same_set: query and other points are the same
  // array, and a point is not its own neighbour. Throws std::runtime_error when a row would
  // exceed max_row entries.
  void build(const NeighbourGrid& grid, const double* xq, const double* yq, std::size_t nq,
             const double* xo, const double* yo, double radius, bool same_set);

  std::size_t rows() const { return size_.size(); }
  // Row i: padded_size(i) indices from row(i); the first size(i) are real neighbours.
  const std::uint32_t* row(std::size_t i) const { return index_.data() + start_[i]; }
  std::uint32_t size(std::size_t i) const { return size_[i]; }
  std::uint32_t padded_size(std::size_t i) const { return start_[i + 1] - start_[i]; }
  std::size_t entries() const { return index_.size(); }
  std::size_t bytes() const {
    return (index_.capacity() + start_.capacity() + size_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  std::vector<std::uint32_t> start_{0};  // rows + 1 offsets into index_
  std::vector<std::uint32_t> size_;      // real entries per row
  std::vector<std::uint32_t> index_;
};

}  // namespace sph
