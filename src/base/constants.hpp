// Physical constants shared by every layer (sph, waves, flume, studies): one definition each.
#pragma once

namespace base {

// Gravity's acceleration [m/s^2]: the thesis's value, used throughout sphflume (scenes may set
// physics.gravity.g_mps2()).
inline constexpr double standard_gravity = 9.81;

}  // namespace base
