// Finite-difference weights on an arbitrary grid (Fornberg 1988, "Generation of finite
// difference formulas on arbitrarily spaced grids", Math. Comp. 51): the weights c_k such that
// f^(m)(z) ~ sum_k c_k f(x_k) for every derivative order m up to max_order, exact for
// polynomials of degree nodes.size() - 1.
#pragma once
#include <vector>

namespace reference {

// weights[m][k]: the weight of node k in the m-th derivative at z, m = 0..max_order.
std::vector<std::vector<double>> fd_weights(double z, const std::vector<double>& nodes, int max_order);

}  // namespace reference
