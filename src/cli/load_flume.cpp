#include "cli/load_flume.hpp"

#include <iostream>
#include <stdexcept>

#include "io/scene.hpp"

namespace cli {

std::optional<flume::FlumeSpec> load_spec(const std::string& path, const std::vector<std::string>& sets, std::string& text,
                                          io::SceneFiles* files) {
  try {
    if (text.empty()) text = io::read_scene_text(path);
    return io::parse_scene(text, path, sets, files);
  } catch (const io::SceneError& e) {
    std::cerr << "sphflume: bad scene: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "sphflume: bad scene: " << path << ": " << e.what() << "\n";
  }
  return std::nullopt;
}

std::unique_ptr<flume::Flume> load_flume(const std::string& path, const std::vector<std::string>& sets, std::string& text,
                                         io::SceneFiles* files, const std::function<void(flume::FlumeSpec&)>& adjust) {
  try {
    if (text.empty()) text = io::read_scene_text(path);
    flume::FlumeSpec spec = io::parse_scene(text, path, sets, files);
    if (adjust) adjust(spec);
    return std::make_unique<flume::Flume>(spec);
  } catch (const io::SceneError& e) {
    std::cerr << "sphflume: bad scene: " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "sphflume: bad scene: " << path << ": " << e.what() << "\n";
  }
  return nullptr;
}

}  // namespace cli
