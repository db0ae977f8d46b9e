// Scene files (TOML) -> FlumeSpec. Every key is checked: an unknown key, a wrong type, an
// out-of-range value or impossible geometry is a SceneError naming the file, line and key.
// The accepted keys, their units and defaults are listed in docs/scene-format.md.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "flume/flume_spec.hpp"

namespace io {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, long line, const std::string& key, const std::string& msg);
  std::string file, key;
  long line;
};

// overrides: "section.key=value" strings (TOML values), applied before validation.
flume::FlumeSpec load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from text in memory (path is used for messages and relative file names).
flume::FlumeSpec parse_scene(const std::string& text, const std::string& path,
                             const std::vector<std::string>& overrides = {});

}  // namespace io
