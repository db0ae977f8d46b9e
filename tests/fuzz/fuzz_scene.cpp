// libFuzzer target for the scene reader (`make fuzz`): any byte string given as a scene file
// must either parse or fail with an io::SceneError; any other exception, a crash, a hang, a
// sanitizer report or unbounded memory is a bug. The first line of the input may carry one
// `--set` override (after "#set "), so the override grammar is fuzzed too.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("#set ", 0) == 0) {
    const auto end = text.find('\n');
    overrides.push_back(text.substr(5, end == std::string::npos ? std::string::npos : end - 5));
  }
  try {
    const flume::FlumeSpec s = io::parse_scene(text, "/nonexistent/fuzz.toml", overrides);
    (void)s;
  } catch (const io::SceneError&) {
    // the expected way to refuse a scene
  }
  return 0;
}
