// Reading, parsing and building a scene, shared by `run` and `preview` so that both accept and
// refuse exactly the same scenes with the same messages.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flume/flume.hpp"
#include "io/scene.hpp"

namespace cli {

// Parses `text` (read from `path` when empty) with the --set overrides, lets `adjust` change
// the spec, and builds the flume. `files`, if given, collects the other files the scene reads
// and supplies them from its copies (io::SceneFiles). On bad input prints "sphflume: bad scene: FILE:LINE: key
// 'K': ..." to stderr and returns nullptr (the caller exits with exit_bad_input).
// The scene's spec only, read with the same checks and messages (nullopt after printing them).
std::optional<flume::FlumeSpec> load_spec(const std::string& path, const std::vector<std::string>& sets, std::string& text,
                                          io::SceneFiles* files = nullptr);

std::unique_ptr<flume::Flume> load_flume(const std::string& path, const std::vector<std::string>& sets, std::string& text,
                                         io::SceneFiles* files = nullptr,
                                         const std::function<void(flume::FlumeSpec&)>& adjust = {});

}  // namespace cli
