// Malformed scenes fail with the file, the line and the key, and `sphflume run` then
// exits with code 2 and writes nothing.
#define BOOST_TEST_MODULE scene_errors
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/scene.hpp"

namespace {
const std::string good =
    "[scene]\n"                          // 1
    "name = \"t\"\n"                     // 2
    "duration_s = 1.0\n"                 // 3
    "[fluid]\n"                          // 4
    "depth_m = 0.5\n"                    // 5
    "[resolution]\n"                     // 6
    "particles_per_depth = 8\n"          // 7
    "[tank]\n"                           // 8
    "length_m = 3.0\n"                   // 9
    "[wavemaker]\n"                      // 10
    "type = \"piston\"\n"                // 11
    "period_s = 1.5\n"                   // 12
    "stroke_m = 0.05\n"                  // 13
    "[[gauge]]\n"                        // 14
    "name = \"g\"\n"                     // 15
    "x = \"0.5L\"\n"                     // 16
    "[physics]\n"                        // 17
    "effects = [\"artificial_viscosity\", \"gravity\", \"lennard_jones_wall\"]\n"  // 18
    "[physics.artificial_viscosity]\n"   // 19
    "alpha = 0.05\n";                    // 20

std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::istringstream in(text);
  std::string out, l;
  for (int n = 1; std::getline(in, l); ++n) out += (n == line ? with : l) + "\n";
  return out;
}

struct Case { const char* what; int line; const char* replacement; int expect_line; const char* key; };

const Case cases[] = {
    {"unknown key", 3, "duration_s = 1.0\ndurashun = 2", 4, "scene.durashun"},
    {"wrong type", 5, "depth_m = \"deep\"", 5, "fluid.depth_m"},
    {"negative size", 9, "length_m = -3.0", 9, "tank.length_m"},
    {"zero duration", 3, "duration_s = 0", 3, "scene.duration_s"},
    {"NaN", 5, "depth_m = nan", 5, "fluid.depth_m"},
    {"infinite", 13, "stroke_m = inf", 13, "wavemaker.stroke_m"},
    {"not an integer", 7, "particles_per_depth = 8.5", 7, "resolution.particles_per_depth"},
    {"unknown choice", 11, "type = \"flap\"", 11, "wavemaker.type"},
    {"gauge outside the tank", 16, "x = 3.5", 16, "gauge[0].x"},
    {"bad wavelength text", 16, "x = \"1.5 wavelengths\"", 16, "gauge[0].x"},
    {"unknown effect", 18, "effects = [\"artificial_viscosity\", \"gravity\", \"lennard_jones_wall\", \"magic\"]", 18, "physics.effects"},
    {"parameters of an unlisted effect", 18, "effects = [\"gravity\", \"lennard_jones_wall\"]", 19, "physics.artificial_viscosity"},
    {"stroke larger than the tank", 13, "stroke_m = 2.0", 10, "wavemaker.stroke_m"},
    {"missing trajectory file", 13, "trajectory_csv = \"does-not-exist.csv\"", 13, "wavemaker.trajectory_csv"},
    {"TOML syntax", 12, "period_s = = 1.5", 12, ""},
    {"unknown section", 20, "alpha = 0.05\n[absorbr]\ntype = \"none\"", 21, "absorbr"},
    {"huge particle count", 7, "particles_per_depth = 60000", 6, "resolution"},
    {"both resolutions", 7, "particles_per_depth = 8\nspacing_m = 0.05", 6, "resolution"},
    {"negative spacing", 7, "spacing_m = -0.05", 7, "resolution.spacing_m"},
    {"smoothing ratio out of range", 7, "particles_per_depth = 8\nsmoothing_ratio = 4.0", 8, "resolution.smoothing_ratio"},
    {"walls below the water", 9, "length_m = 3.0\nwall_height_m = 0.3", 10, "tank.wall_height_m"},
    {"bed x not increasing", 9, "length_m = 3.0\nbed_m = [[0.0, 0.0], [2.0, 0.1], [1.0, 0.2]]", 10, "tank.bed_m"},
    {"bed above the water", 9, "length_m = 3.0\nbed_m = [[0.0, 0.0], [3.0, 0.6]]", 10, "tank.bed_m"},
    {"bed point malformed", 9, "length_m = 3.0\nbed_m = [[0.0, 0.0], [3.0]]", 10, "tank.bed_m"},
    {"stroke and height", 13, "stroke_m = 0.05\nheight_m = 0.05", 10, "wavemaker"},
    {"negative period", 12, "period_s = -1.5", 12, "wavemaker.period_s"},
    {"duplicate gauge", 16, "x = 1.0\n[[gauge]]\nname = \"g\"\nx = 2.0", 18, "gauge[1].name"},
    {"gauge name with a comma", 15, "name = \"g,1\"", 15, "gauge[0].name"},
    {"gauge without x", 16, "", 14, "gauge[0].x"},
    {"unknown kernel", 18, "kernel = \"quintic\"\neffects = [\"artificial_viscosity\", \"gravity\", \"lennard_jones_wall\"]", 18, "physics.kernel"},
    {"unknown preset", 3, "duration_s = 1.0\npreset = \"newest\"", 4, "scene.preset"},
    {"bad wall slip", 18, "effects = [\"artificial_viscosity\", \"gravity\", \"dummy_particle_walls\"]\n[physics.dummy_particle_walls]\nslip = \"sticky\"", 20, "physics.dummy_particle_walls.slip"},
    {"wall parameters without the wall model", 20, "alpha = 0.05\n[physics.dummy_particle_walls]\nslip = \"free\"", 21, "physics.dummy_particle_walls"},
    {"no wall model", 18, "effects = [\"artificial_viscosity\", \"gravity\"]", 18, "physics.effects"},
    {"effect listed twice", 18, "effects = [\"gravity\", \"gravity\", \"lennard_jones_wall\", \"artificial_viscosity\"]", 18, "physics.effects"},
    {"two viscosities", 18, "effects = [\"artificial_viscosity\", \"laminar_viscosity\", \"gravity\", \"lennard_jones_wall\"]", 18, "physics.effects"},
    {"unknown integrator", 18, "integrator = \"rk4\"\neffects = [\"artificial_viscosity\", \"gravity\", \"lennard_jones_wall\"]", 18, "physics.integrator"},
    {"negative alpha", 20, "alpha = -0.1", 20, "physics.artificial_viscosity.alpha"},
    {"unknown key in an effect table", 20, "alpha = 0.05\ngamma = 2", 21, "physics.artificial_viscosity.gamma"},
    {"obstacle outside the tank", 16, "x = \"0.5L\"\n[[obstacle]]\nx_m = 2.8\nwidth_m = 0.5\nheight_m = 0.2", 17, "obstacle[0]"},
    {"overlapping obstacles", 16, "x = \"0.5L\"\n[[obstacle]]\nx_m = 1.0\nwidth_m = 0.5\nheight_m = 0.2\n[[obstacle]]\nx_m = 1.2\nwidth_m = 0.5\nheight_m = 0.2", 21, "obstacle[1]"},
    {"obstacle too narrow", 16, "x = \"0.5L\"\n[[obstacle]]\nx_m = 1.0\nwidth_m = 0.05\nheight_m = 0.2", 17, "obstacle[0]"},
    {"polygon with two points", 16, "x = \"0.5L\"\n[[obstacle]]\npolygon_m = [[1.0, 0.0], [1.5, 0.2]]", 18, "obstacle[0].polygon_m"},
    {"sponge longer than half the tank", 16, "x = \"0.5L\"\n[absorber]\ntype = \"sponge\"\nlength_m = 2.0", 19, "absorber.length_m"},
    {"unknown absorber type", 16, "x = \"0.5L\"\n[absorber]\ntype = \"beach\"", 18, "absorber.type"},
    {"probe outside the tank", 16, "x = \"0.5L\"\n[[probe]]\nx_m = 9.0\ny_m = 0.2", 18, "probe[0].x_m"},
    {"array of tables expected", 16, "x = \"0.5L\"\nprobe = 3", 17, "probe"},
    {"multisine with a stroke", 12, "signal = \"multisine\"\nrepeat_s = 20.0", 14, "wavemaker.stroke_m"},
    {"unknown signal", 12, "signal = \"chirp\"\nperiod_s = 1.5", 12, "wavemaker.signal"},
};

// A multisine scene: lines 10-16 replace the regular wavemaker of `good`.
std::string multisine(const std::string& band) {
  std::string text = good;
  text.replace(text.find("x = \"0.5L\""), 10, "x = 1.0");  // no period for wavelengths
  text = replace_line(text, 12, "signal = \"multisine\"\nrepeat_s = 20.0\n" + band + "\nheight_m = 0.01");
  return replace_line(text, 16 + static_cast<int>(std::count(band.begin(), band.end(), '\n')), "");  // drop stroke_m
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_good_scene_parses) {
  const auto s = io::parse_scene(good, "good.toml");
  BOOST_TEST(s.gauges.size() == 1u);
  BOOST_TEST(s.spacing_m == 0.5 / 8);
  BOOST_TEST(s.av_alpha == 0.05);
}

BOOST_AUTO_TEST_CASE(each_malformed_scene_names_file_line_and_key) {
  for (const Case& c : cases) {
    const std::string text = replace_line(good, c.line, c.replacement);
    try {
      io::parse_scene(text, "bad.toml");
      BOOST_ERROR(c.what << ": accepted");
    } catch (const io::SceneError& e) {
      const std::string msg = e.what();
      BOOST_TEST(e.file == "bad.toml", c.what);
      BOOST_TEST(e.line == c.expect_line, c.what << ": line " << e.line << " in " << msg);
      BOOST_TEST(msg.find("bad.toml:" + std::to_string(c.expect_line) + ":") == 0u, c.what << ": " << msg);
      BOOST_TEST(msg.find(c.key) != std::string::npos, c.what << ": key " << c.key << " not in " << msg);
    }
  }
}

BOOST_AUTO_TEST_CASE(set_overrides_are_checked_too) {
  BOOST_CHECK_THROW(io::parse_scene(good, "x.toml", {"fluid.depth_m=-1"}), io::SceneError);
  BOOST_CHECK_THROW(io::parse_scene(good, "x.toml", {"fluid.colour=1"}), io::SceneError);
  BOOST_TEST(io::parse_scene(good, "x.toml", {"fluid.depth_m=0.6"}).depth_m == 0.6);
}

BOOST_AUTO_TEST_CASE(multisine_wavemaker) {
  const auto s = io::parse_scene(multisine("min_frequency_hz = 0.5\nmax_frequency_hz = 1.2"), "m.toml");
  BOOST_TEST(s.wavemaker.components.size() == 7u);  // odd n / 20 s in [0.5, 1.2] Hz
  BOOST_TEST(s.wavemaker.period_s == 0.0);
  BOOST_TEST(s.wavemaker.ramp_s == 4.0);  // two periods of the lowest frequency by default
  double strokes = 0;
  for (const auto& c : s.wavemaker.components) strokes += c.stroke_m;
  BOOST_TEST(std::abs(s.wavemaker.stroke_m - strokes) < 1e-15);
  // A band holding no odd multiple of 1/repeat_s is refused at its key.
  try {
    io::parse_scene(multisine("min_frequency_hz = 0.51\nmax_frequency_hz = 0.52"), "m.toml");
    BOOST_ERROR("an empty band was accepted");
  } catch (const io::SceneError& e) {
    BOOST_TEST(e.key == "wavemaker.max_frequency_hz");
    BOOST_TEST(e.line == 15);
  }
  BOOST_CHECK_THROW(io::parse_scene(multisine("min_frequency_hz = 0.9\nmax_frequency_hz = 0.5"), "m.toml"), io::SceneError);
}

BOOST_AUTO_TEST_CASE(overrides_address_arrays_of_tables) {
  const std::string with_obstacle = good + "[[obstacle]]\nx_m = 1.0\nwidth_m = 0.5\nheight_m = 0.2\n";
  const auto s = io::parse_scene(with_obstacle, "o.toml", {"obstacle[0].width_m=0.3", "gauge[0].x=1.5"});
  BOOST_TEST_REQUIRE(s.obstacles.size() == 1u);
  BOOST_TEST(s.obstacles[0].polygon[1].x == 1.3);
  BOOST_TEST(s.gauges[0].x_m == 1.5);
  BOOST_TEST(io::parse_scene(with_obstacle, "o.toml", {"obstacle=[]"}).obstacles.empty());  // the empty flume
  BOOST_CHECK_THROW(io::parse_scene(with_obstacle, "o.toml", {"obstacle[1].width_m=0.3"}), io::SceneError);
  BOOST_CHECK_THROW(io::parse_scene(with_obstacle, "o.toml", {"obstacle[x].width_m=0.3"}), io::SceneError);
  // An inline table replaces a whole section.
  const auto r = io::parse_scene(good, "o.toml", {"wavemaker={type=\"piston\", period_s=2.0, stroke_m=0.1}"});
  BOOST_TEST(r.wavemaker.period_s == 2.0);
}

BOOST_AUTO_TEST_CASE(the_cli_writes_nothing_for_a_bad_scene) {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set (ctest sets it)");
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sphflume_bad_scene_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  {
    std::ofstream(dir / "out" / "summary.json") << "{\"previous\": true}\n";  // an earlier result
    std::ofstream(dir / "bad.toml") << replace_line(good, 3, "duration_s = 1.0\ndurashun = 2");
  }
  const std::string cmd = std::string(bin) + " run " + (dir / "bad.toml").string() + " --out " +
                          (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  BOOST_TEST(WIFEXITED(rc));
  BOOST_TEST(WEXITSTATUS(rc) == 2);
  std::ifstream log(dir / "log.txt");
  const std::string msg((std::istreambuf_iterator<char>(log)), {});
  BOOST_TEST(msg.find("bad.toml:4:") != std::string::npos, msg);
  BOOST_TEST(msg.find("scene.durashun") != std::string::npos, msg);
  std::ifstream prev(dir / "out" / "summary.json");
  const std::string kept((std::istreambuf_iterator<char>(prev)), {});
  BOOST_TEST(kept == "{\"previous\": true}\n");  // the earlier result is untouched
  BOOST_TEST(!fs::exists(dir / "out" / "gauges.csv"));
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(hostile_files_fail_cleanly) {
  BOOST_CHECK_THROW(io::parse_scene("", "empty.toml"), io::SceneError);
  BOOST_CHECK_THROW(io::parse_scene("scene = 3\n", "notatable.toml"), io::SceneError);
  std::string garbage;
  for (int i = 0; i < 4000; ++i) garbage += static_cast<char>((i * 7919) % 256);
  BOOST_CHECK_THROW(io::parse_scene(garbage, "garbage.toml"), io::SceneError);
  BOOST_CHECK_THROW(io::load_scene(std::filesystem::temp_directory_path().string()), io::SceneError);
  BOOST_CHECK_THROW(io::load_scene("/nonexistent/scene.toml"), io::SceneError);
  BOOST_CHECK_THROW(io::parse_scene(good, "x.toml", {"noequals"}), io::SceneError);
  BOOST_CHECK_THROW(io::parse_scene(good, "x.toml", {"fluid.depth_m.x=1"}), io::SceneError);
}
