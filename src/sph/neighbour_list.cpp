#include "sph/neighbour_list.hpp"

#include <stdexcept>
#include <string>

namespace sph {

void NeighbourList::build(const NeighbourGrid& grid, const double* xq, const double* yq, std::size_t nq,
                          const double* xo, const double* yo, double radius, bool same_set) {
  const double r2max = radius * radius;
  size_.assign(nq, 0);
  start_.assign(nq + 1, 0);
  // Pass 1: the real entries of each row.
  bool overflow = false;
#pragma omp parallel for schedule(static) reduction(|| : overflow)
  for (std::size_t i = 0; i < nq; ++i) {
    const double xi = xq[i], yi = yq[i];
    std::uint32_t m = 0;
    grid.for_each_candidate_range(xi, yi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j) {
        const double rx = xi - xo[j], ry = yi - yo[j];
        m += (rx * rx + ry * ry < r2max && !(same_set && j == i)) ? 1u : 0u;
      }
    });
    size_[i] = m;
    overflow = overflow || m > max_row;
  }
  if (overflow)
    throw std::runtime_error("neighbour list: a particle has more than " + std::to_string(max_row) +
                             " candidates (collapsed fluid)");
  for (std::size_t i = 0; i < nq; ++i) start_[i + 1] = start_[i] + (size_[i] + pad - 1) / pad * pad;
  index_.resize(start_[nq]);
  // Pass 2: fill, in the grid's order, and pad with the last real entry.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < nq; ++i) {
    const double xi = xq[i], yi = yq[i];
    std::uint32_t buf[max_row + 1];  // branch-free compress: every candidate is written, the count advances on a hit
    std::uint32_t m = 0;
    grid.for_each_candidate_range(xi, yi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t j = b; j < e; ++j) {
        const double rx = xi - xo[j], ry = yi - yo[j];
        buf[m] = j;
        m += (rx * rx + ry * ry < r2max && !(same_set && j == i)) ? 1u : 0u;
      }
    });
    std::uint32_t* out = index_.data() + start_[i];
    const std::uint32_t padded = start_[i + 1] - start_[i];
    for (std::uint32_t k = 0; k < m; ++k) out[k] = buf[k];
    for (std::uint32_t k = m; k < padded; ++k) out[k] = buf[m - 1];
  }
}

}  // namespace sph
