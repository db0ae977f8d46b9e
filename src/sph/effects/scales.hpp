// The flume's scales an effect may take its scene-dependent defaults from (resolve()), set by
// the flume builder: effects know nothing of scenes or tanks beyond these numbers.
#pragma once

namespace sph {

struct FlumeScales {
  double g_mps2 = 0;         // gravity's acceleration (also when the gravity effect is off)
  double depth_m = 0;        // still-water depth over the flat bed
  double still_level_m = 0;  // y of the still-water surface
  double spacing_m = 0;      // initial particle spacing dx
};

}  // namespace sph
