#include "waves/wavemaker.hpp"

#include <cmath>
#include <stdexcept>

namespace waves {

double piston_height_over_stroke(double kh) {
  if (!(kh > 0) || !std::isfinite(kh)) throw std::invalid_argument("biesel: kh must be positive");
  const double two = 2.0 * kh;
  if (two > 700) return 2.0;  // deep-water limit
  return 2.0 * (std::cosh(two) - 1.0) / (std::sinh(two) + two);
}

}  // namespace waves
