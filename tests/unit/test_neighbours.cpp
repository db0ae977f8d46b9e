// The cell-linked list and the Verlet lists find exactly the pairs a brute-force search finds.
#define BOOST_TEST_MODULE neighbours
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <random>
#include <set>

#include "sph/neighbour_grid.hpp"
#include "sph/neighbour_list.hpp"

BOOST_AUTO_TEST_CASE(grid_equals_brute_force) {
  std::mt19937 rng(42);
  const double radius = 0.24;
  for (int trial = 0; trial < 3; ++trial) {
    std::uniform_real_distribution<double> ux(-0.5, 7.3), uy(-0.2, 1.9);
    const std::size_t n = 4000;
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
    // A few points outside the grid's box: clamped into border cells, still found.
    x[0] = -3.0; y[1] = 5.0;
    sph::NeighbourGrid grid(-0.4, -0.1, 7.2, 1.8, radius);
    std::vector<std::uint32_t> perm;
    grid.sort(x.data(), y.data(), n, perm);
    std::vector<double> xs(n), ys(n);
    for (std::size_t k = 0; k < n; ++k) { xs[k] = x[perm[k]]; ys[k] = y[perm[k]]; }
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) {
      std::set<std::uint32_t> by_grid, brute;
      grid.for_each_candidate_range(xs[i], ys[i], [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j)
          if (std::hypot(xs[i] - xs[j], ys[i] - ys[j]) < radius) by_grid.insert(perm[j]);
      });
      for (std::size_t j = 0; j < n; ++j)
        if (std::hypot(xs[i] - xs[j], ys[i] - ys[j]) < radius) brute.insert(perm[j]);
      BOOST_TEST((by_grid == brute), "particle " << perm[i] << ": grid " << by_grid.size() << " brute " << brute.size());
      pairs += brute.size();
    }
    BOOST_TEST(pairs > n);  // the test exercised real neighbourhoods
  }
}

BOOST_AUTO_TEST_CASE(sort_is_a_stable_permutation) {
  std::vector<double> x{0.5, 0.1, 0.5, 0.1}, y{0.1, 0.1, 0.1, 0.1};
  sph::NeighbourGrid grid(0, 0, 1, 1, 0.3);
  std::vector<std::uint32_t> perm;
  grid.sort(x.data(), y.data(), x.size(), perm);
  BOOST_TEST((perm == std::vector<std::uint32_t>{1, 3, 0, 2}));
}

// The Verlet list holds exactly the brute-force neighbours within its radius, in the grid's
// order, each row padded to a multiple of NeighbourList::pad with real indices.
BOOST_AUTO_TEST_CASE(verlet_list_equals_brute_force) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 3.0), uy(0.0, 1.0);
  const std::size_t n = 3000, nq = 500;
  const double radius = 0.11;
  std::vector<double> x(n), y(n), xq(nq), yq(nq);
  for (std::size_t i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
  for (std::size_t i = 0; i < nq; ++i) { xq[i] = ux(rng); yq[i] = uy(rng); }
  sph::NeighbourGrid grid(0, 0, 3, 1, radius);
  std::vector<std::uint32_t> perm;
  grid.sort(x.data(), y.data(), n, perm);
  std::vector<double> xs(n), ys(n);
  for (std::size_t k = 0; k < n; ++k) { xs[k] = x[perm[k]]; ys[k] = y[perm[k]]; }
  for (const bool same : {true, false}) {
    const double* qx = same ? xs.data() : xq.data();
    const double* qy = same ? ys.data() : yq.data();
    const std::size_t rows = same ? n : nq;
    sph::NeighbourList list;
    list.build(grid, qx, qy, rows, xs.data(), ys.data(), radius, same);
    BOOST_TEST(list.rows() == rows);
    std::size_t found = 0;
    for (std::size_t i = 0; i < rows; ++i) {
      std::vector<std::uint32_t> brute;
      for (std::uint32_t j = 0; j < n; ++j)
        if (!(same && j == i) && std::hypot(qx[i] - xs[j], qy[i] - ys[j]) < radius) brute.push_back(j);
      const std::uint32_t* r = list.row(i);
      std::vector<std::uint32_t> got(r, r + list.size(i));
      std::sort(got.begin(), got.end());
      BOOST_TEST((got == brute), "row " << i << ": list " << got.size() << " brute " << brute.size());
      BOOST_TEST(list.padded_size(i) % sph::NeighbourList::pad == 0u);
      BOOST_TEST(list.padded_size(i) >= list.size(i));
      BOOST_TEST(list.padded_size(i) < list.size(i) + sph::NeighbourList::pad);
      for (std::uint32_t k = list.size(i); k < list.padded_size(i); ++k) BOOST_TEST(r[k] < n);
      found += got.size();
    }
    BOOST_TEST(found > rows);  // real neighbourhoods were exercised
  }
}
