// Wavemaker theory (Biesel 1951; Dean & Dalrymple 1991, sec. 6.3). No SPH in here.
#pragma once

namespace waves {

// Piston wavemaker: far-field height over full stroke,
//   H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh).
double piston_height_over_stroke(double kh);

}  // namespace waves
