// The presets (src/io/presets.toml, compiled in): named defaults of a scene's physics.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace io {

// The presets file as written.
std::string_view presets_toml();
// The presets' names, in the file's order.
std::vector<std::string> preset_names();
// One preset's description and its table as TOML (for `sphflume presets`).
std::string preset_description(const std::string& name);
std::string preset_text(const std::string& name);

}  // namespace io
