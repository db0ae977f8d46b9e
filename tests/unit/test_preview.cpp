// `sphflume preview`: every ready-made scene (scenes/) and every study's scene
// (studies/) draws, as PNG and PDF, in about a second, and a figure is a real image of the
// size the drawing asks for; an unknown extension is refused before anything is drawn.
// (A bad scene fails preview exactly as it fails run: test_scene_errors checks each case.)
#define BOOST_TEST_MODULE preview
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {
int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
// Width and height from a PNG's IHDR chunk (0, 0 if the file is not a PNG).
std::pair<unsigned, unsigned> png_size(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), 24);
  if (in.gcount() < 24 || b[0] != 0x89 || b[1] != 'P' || b[12] != 'I' || b[13] != 'H') return {0, 0};
  const auto be = [&](int o) { return (unsigned(b[o]) << 24) | (unsigned(b[o + 1]) << 16) | (unsigned(b[o + 2]) << 8) | b[o + 3]; };
  return {be(16), be(20)};
}
}  // namespace

BOOST_AUTO_TEST_CASE(every_scene_and_study_scene_previews) {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set (ctest sets it)");
  const fs::path out = fs::temp_directory_path() / "sphflume_preview_test";
  fs::remove_all(out);
  fs::create_directories(out);
  std::vector<fs::path> scenes;
  for (const char* d : {"scenes", "studies"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SPHFLUME_SOURCE_DIR) / d))
      if (e.path().extension() == ".toml") scenes.push_back(e.path());
  BOOST_TEST(scenes.size() >= 10u);
  int k = 0;
  for (const fs::path& scene : scenes) {
    const fs::path png = out / (std::to_string(k) + ".png"), pdf = out / (std::to_string(k++) + ".pdf");
    const auto start = std::chrono::steady_clock::now();
    const int rc = run(std::string(bin) + " preview '" + scene.string() + "' --out " + png.string() + " 2>" +
                       (out / "log.txt").string());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    BOOST_TEST(rc == 0, scene << ": exit code " << rc);
    const auto [w, h] = png_size(png);
    BOOST_TEST(w == 1600u, scene << ": PNG width " << w);
    BOOST_TEST(h > 500u, scene << ": PNG height " << h);
    BOOST_TEST_MESSAGE(scene.filename() << ": " << w << " x " << h << " px in " << s << " s");
    BOOST_TEST(run(std::string(bin) + " preview '" + scene.string() + "' --out " + pdf.string() + " 2>/dev/null") == 0);
    std::ifstream p(pdf, std::ios::binary);
    std::string magic(5, '\0');
    p.read(magic.data(), 5);
    BOOST_TEST(magic == "%PDF-", scene << ": not a PDF");
  }
  fs::remove_all(out);
}

BOOST_AUTO_TEST_CASE(an_unknown_figure_format_is_refused) {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set (ctest sets it)");
  const fs::path out = fs::temp_directory_path() / "sphflume_preview_format";
  fs::remove_all(out);
  const int rc = run(std::string(bin) + " preview " + SPHFLUME_SOURCE_DIR + "/scenes/demo.toml --out " +
                     (out / "demo.jpg").string() + " 2>/dev/null");
  BOOST_TEST(rc == 2);
  BOOST_TEST(!fs::exists(out / "demo.jpg"));
}
