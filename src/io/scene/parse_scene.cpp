// parse_scene: the sections of a scene file in the order each needs the one before.
#include "io/scene/reader.hpp"

namespace io {

SceneError::SceneError(const std::string& f, long l, const std::string& k, const std::string& m)
    // Line 0: the file as a whole, or a value that came from a --set override (no line of its own).
    : std::runtime_error(l > 0 ? f + ":" + std::to_string(l) + ": " + (k.empty() ? "" : "key '" + k + "': ") + m
                         : f + ": " + (k.empty() ? "" : "key '" + k + "' (from --set): ") + m),
      file(f), key(k), line(l) {}

flume::FlumeSpec parse_scene(const std::string& text, const std::string& file,
                             const std::vector<std::string>& overrides, SceneFiles* files) {
  toml::table root = scene::parse_toml(text, file);
  for (const auto& ov : overrides) scene::apply_override(root, ov, file);
  flume::FlumeSpec s;
  s.source = file;
  scene::Reader top(root, "", file, 1);
  scene::Context c{file, top, std::nullopt};
  c.files = files;
  scene::read_scene_section(c, s);
  scene::apply_preset(root, s.preset);  // the preset's defaults under the scene's own keys
  scene::read_fluid(c, s);
  scene::read_resolution(c, s);
  scene::read_wavemaker(c, s);
  scene::read_tank(c, s);
  scene::read_absorber(c, s);
  scene::read_initial_wave(c, s);
  scene::read_obstacles(c, s);
  scene::read_gauges_and_probes(c, s);
  scene::resolve_wavemaker_target(c, s);
  scene::read_physics(c, s);
  scene::read_output(c, s);
  top.finish();
  scene::check_cost(c, s);
  return s;
}

flume::FlumeSpec load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_scene_text(path), path, overrides);
}

}  // namespace io
