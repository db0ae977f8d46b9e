// Scene files (TOML) -> FlumeSpec. Every key is checked: an unknown key, a wrong type, an
// out-of-range value or impossible geometry is a SceneError naming the file, line and key.
// The accepted keys, their units and defaults are listed in docs/scene-format.md.
#pragma once
#include <map>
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

// The files a scene reads besides itself (a paddle trajectory), by the path the scene
// resolves them to, with their bytes: parse_scene fills it as it reads them, and takes a
// file's bytes from it instead of the disk when they are there (a checkpoint's copy, so a
// resumed run reads exactly what the run it continues read, from any directory).
using SceneFiles = std::map<std::string, std::string>;

// overrides: "section.key=value" strings (TOML values), applied before validation.
flume::FlumeSpec load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
// The text of a scene file (SceneError if it cannot be read).
std::string read_scene_text(const std::string& path);
// The same from text in memory (path is used for messages and relative file names).
flume::FlumeSpec parse_scene(const std::string& text, const std::string& path,
                             const std::vector<std::string>& overrides = {}, SceneFiles* files = nullptr);

// What a run of the scene will cost, estimated before anything is built (scene/cost.cpp):
// particles (water, walls, structure) and steps (settling and the run, at the time step the
// Courant condition gives for c0, plus one per sampling instant; within 10 % for the demos).
struct RunCostEstimate {
  double particles = 0, steps = 0, time_step_s = 0, sound_speed_mps = 0, paddle_speed_mps = 0;
  double particle_steps() const { return particles * steps; }
};
RunCostEstimate estimate_run_cost(const flume::FlumeSpec& spec);

// The scene as the solver will see it: the file with the overrides applied, printed back as
// TOML with sorted keys and no comments, so two ways of writing the same scene give the same
// text (the key of the studies' run cache). Empty when the scene reads another file (a
// trajectory CSV), whose content the text would not capture. Throws SceneError as load_scene.
std::string canonical_scene(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace io
