// VTK XML unstructured-grid frames (ParaView), raw appended binary, plus the .pvd index.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "sph/particles.hpp"
#include "sph/eos.hpp"

namespace io {

// Writes fluid (kind 0) and wall (kind 1) particles with position, velocity, pressure,
// density and kind. Written to a temporary name and renamed, so a file is whole or absent.
void write_vtu(const std::string& path, const sph::FluidParticles& f, const sph::WallParticles& w,
               const sph::TaitEOS& eos);
// frames: (time, file name relative to the .pvd) in order.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace io
