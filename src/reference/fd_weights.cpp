#include "reference/fd_weights.hpp"

#include <algorithm>
#include <stdexcept>

namespace reference {

std::vector<std::vector<double>> fd_weights(double z, const std::vector<double>& x, int max_order) {
  const int n = static_cast<int>(x.size());
  if (n < 1 || max_order < 0) throw std::invalid_argument("fd_weights: no nodes");
  std::vector<std::vector<double>> c(max_order + 1, std::vector<double>(n, 0.0));
  // Fornberg's recursion (1988, Table 3 in his notation): c[m][k] built node by node.
  double c1 = 1.0, c4 = x[0] - z;
  c[0][0] = 1.0;
  for (int i = 1; i < n; ++i) {
    const int mn = std::min(i, max_order);
    double c2 = 1.0;
    const double c5 = c4;
    c4 = x[i] - z;
    for (int j = 0; j < i; ++j) {
      const double c3 = x[i] - x[j];
      c2 *= c3;
      if (j == i - 1) {
        for (int m = mn; m >= 1; --m) c[m][i] = c1 * (m * c[m - 1][i - 1] - c5 * c[m][i - 1]) / c2;
        c[0][i] = -c1 * c5 * c[0][i - 1] / c2;
      }
      for (int m = mn; m >= 1; --m) c[m][j] = (c4 * c[m][j] - m * c[m - 1][j]) / c3;
      c[0][j] = c4 * c[0][j] / c3;
    }
    c1 = c2;
  }
  return c;
}

}  // namespace reference
