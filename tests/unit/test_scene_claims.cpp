// Every shipped scene runs what its header says: each scenes/*.toml carries a line
//   # runs: preset=... kernel=... smoothing_ratio=... particles_per_depth=... effects=a,b,c
// and the scene as read (preset defaults and the scene's own keys together) must match it.
// Base scenes under studies/ are checked where they carry such a line.
#define BOOST_TEST_MODULE scene_claims
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "sph/kernels.hpp"

namespace fs = std::filesystem;

namespace {
std::map<std::string, std::string> claims_of(const fs::path& scene) {
  std::ifstream in(scene);
  std::map<std::string, std::string> claims;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# runs:", 0) != 0) continue;
    std::istringstream words(line.substr(7));
    for (std::string w; words >> w;) {
      const auto eq = w.find('=');
      if (eq != std::string::npos) claims[w.substr(0, eq)] = w.substr(eq + 1);
    }
  }
  return claims;
}

std::vector<std::string> listed_effects(const flume::FlumeSpec& s) {
  std::vector<std::string> names;
  s.effects.for_each([&](const auto& e) {
    if (e) names.emplace_back(std::decay_t<decltype(*e)>::name);
  });
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  std::sort(out.begin(), out.end());
  return out;
}

void check(const fs::path& scene, const std::map<std::string, std::string>& claims) {
  BOOST_TEST_CONTEXT(scene.string()) {
    const flume::FlumeSpec s = io::load_scene(scene.string());
    for (const auto& [key, value] : claims) {
      if (key == "preset") BOOST_TEST(s.preset == value);
      else if (key == "kernel") BOOST_TEST(sph::kernel_name(s.kernel) == value);
      else if (key == "smoothing_ratio") BOOST_TEST(std::abs(s.smoothing_ratio - std::stod(value)) < 1e-12);
      else if (key == "particles_per_depth") BOOST_TEST(std::lround(s.depth_m / s.spacing_m) == std::stol(value));
      else if (key == "effects") BOOST_TEST(listed_effects(s) == split(value), boost::test_tools::per_element());
      else BOOST_ERROR("unknown claim '" << key << "'");
    }
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(every_shipped_scene_runs_what_its_header_says) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SPHFLUME_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".toml") continue;
    const auto claims = claims_of(entry.path());
    BOOST_TEST(claims.size() >= 4u, entry.path().string() << " has no '# runs:' line with its preset, kernel, h and effects");
    check(entry.path(), claims);
    ++checked;
  }
  BOOST_TEST(checked >= 3);
}

BOOST_AUTO_TEST_CASE(study_base_scenes_run_what_their_headers_say) {
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(SPHFLUME_SOURCE_DIR) / "studies")) {
    if (entry.path().extension() != ".toml") continue;
    const auto claims = claims_of(entry.path());
    if (!claims.empty()) check(entry.path(), claims);
  }
}

BOOST_AUTO_TEST_CASE(a_false_claim_is_caught) {
  // The check itself: the thesis demo claimed to be the modern preset fails on every claim.
  const fs::path demo = fs::path(SPHFLUME_SOURCE_DIR) / "scenes" / "demo_thesis.toml";
  const flume::FlumeSpec s = io::load_scene(demo.string());
  BOOST_TEST(s.preset != "modern");
  BOOST_TEST(sph::kernel_name(s.kernel) != "wendland_c2");
  BOOST_TEST(std::abs(s.smoothing_ratio - 2.0) > 1e-12);
  BOOST_TEST(listed_effects(s) != split("laminar_viscosity,density_diffusion,gravity,dummy_particle_walls"));
}

BOOST_AUTO_TEST_CASE(a_preset_time_step_key_survives_the_scene_own_time_step_table) {
  // A preset's [physics.time_step] keys are defaults key by key: a scene that sets one key of
  // that table keeps the preset's others (modern's Courant number 0.25, docs/performance.md).
  const auto scene = [](const std::string& preset, const std::string& time_step) {
    return io::parse_scene("[scene]\nname = \"t\"\nduration_s = 1.0\npreset = \"" + preset +
                               "\"\n[fluid]\ndepth_m = 0.5\n[resolution]\nparticles_per_depth = 8\n[tank]\nlength_m = 4.0\n" +
                               time_step,
                           "test.toml");
  };
  BOOST_TEST(scene("modern", "").time_step.courant == 0.25);
  const flume::FlumeSpec own_max = scene("modern", "[physics.time_step]\nmax_dt_s = 0.005\n");
  BOOST_TEST(own_max.time_step.courant == 0.25);
  BOOST_TEST(own_max.time_step.max_dt_s == 0.005);
  BOOST_TEST(scene("modern", "[physics.time_step]\ncourant = 0.2\n").time_step.courant == 0.2);
  BOOST_TEST(scene("thesis", "[physics.time_step]\nmax_dt_s = 0.005\n").time_step.courant == 0.25);
  // It was measured for the preset's own effects: other effects take the default 0.25 (without
  // its delta-SPH diffusion the modern preset's water is unstable at 0.3), the same effects in
  // another order keep it.
  const std::string without_diffusion = "[physics]\neffects = [\"laminar_viscosity\", \"gravity\", \"dummy_particle_walls\"]\n";
  BOOST_TEST(scene("modern", without_diffusion).time_step.courant == 0.25);
  BOOST_TEST(scene("modern", without_diffusion + "[physics.time_step]\ncourant = 0.3\n").time_step.courant == 0.3);
  BOOST_TEST(scene("modern", "[physics]\neffects = [\"gravity\", \"laminar_viscosity\", \"delta_sph\", "
                             "\"lennard_jones_wall\", \"dummy_particle_walls\"]\n")
                 .time_step.courant == 0.25);
}
