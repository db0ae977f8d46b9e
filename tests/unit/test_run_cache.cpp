// The studies' run sweep: the run cache gives back bit for bit what the run gave, serves only
// the same scene of the same build, survives a damaged entry, and a case repeated within a
// sweep runs once. The canonical scene does not depend on how the scene was written.
#define BOOST_TEST_MODULE run_cache
#include <boost/test/unit_test.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/scene.hpp"
#include "studies/study.hpp"

namespace fs = std::filesystem;

namespace {
const char* scene = R"(# a short piston run
[scene]
name = "run cache"
duration_s = 0.6
settle_s = 0.1
[fluid]
depth_m = 0.2
[resolution]
particles_per_depth = 5
[tank]
length_m = 1.5
[wavemaker]
type = "piston"
period_s = 1.0
stroke_m = 0.02
[[gauge]]
name = "g"
x = 0.7
[output]
frame_interval_s = 0
)";

struct Dir {
  fs::path path;
  Dir() : path(fs::temp_directory_path() / ("sphflume_run_cache_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
    std::ofstream(path / "base.toml") << scene;
  }
  ~Dir() { fs::remove_all(path); }
  std::string base() const { return (path / "base.toml").string(); }
  std::string cache() const { return (path / "cache").string(); }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
std::size_t entries(const std::string& dir) {
  if (!fs::exists(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".json";
  return n;
}
}  // namespace

BOOST_AUTO_TEST_CASE(canonical_scene_ignores_comments_order_and_spelling) {
  Dir d;
  const std::string a = io::canonical_scene(d.base(), {"resolution.particles_per_depth=6", "wavemaker.stroke_m=0.020"});
  const std::string b = io::canonical_scene(d.base(), {"wavemaker.stroke_m=2e-2", "resolution.particles_per_depth=6"});
  BOOST_TEST(a == b);
  BOOST_TEST(a.find("a short piston run") == std::string::npos);  // no comments
  BOOST_TEST(a != io::canonical_scene(d.base(), {"resolution.particles_per_depth=7"}));
}

BOOST_AUTO_TEST_CASE(cached_runs_are_bit_identical_and_keyed_by_scene) {
  Dir d;
  const studies::SweepOptions opt{2, d.cache()};
  const std::vector<studies::Case> cases{{"five", {}}, {"six", {"resolution.particles_per_depth=6"}},
                                         {"five again", {"resolution.particles_per_depth=5"}}};
  const auto first = studies::run_sweep(d.base(), cases, opt);
  BOOST_REQUIRE(first.size() == 3u);
  BOOST_TEST(entries(d.cache()) == 2u);  // "five again" is "five": run once
  BOOST_TEST(same_bits(first[0].eta.at(0), first[2].eta.at(0)));
  BOOST_TEST(first[2].c.label == "five again");
  BOOST_TEST(!same_bits(first[0].eta.at(0), first[1].eta.at(0)));

  const auto second = studies::run_sweep(d.base(), cases, opt);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    BOOST_TEST(same_bits(first[k].t, second[k].t));
    BOOST_TEST(same_bits(first[k].eta.at(0), second[k].eta.at(0)));
    BOOST_TEST(first[k].run.steps == second[k].run.steps);
    BOOST_TEST(first[k].run.wall_time_s == second[k].run.wall_time_s);  // the original run's cost
    BOOST_TEST(first[k].particle_steps == second[k].particle_steps);
  }
  // A damaged entry is run again and rewritten.
  for (const auto& e : fs::directory_iterator(d.cache())) std::ofstream(e.path()) << "{ not json";
  const auto third = studies::run_sweep(d.base(), cases, opt);
  BOOST_TEST(same_bits(first[1].eta.at(0), third[1].eta.at(0)));
  BOOST_TEST(third[1].run.wall_time_s != first[1].run.wall_time_s);  // it ran again
  BOOST_TEST(entries(d.cache()) == 2u);
}

BOOST_AUTO_TEST_CASE(no_cache_directory_means_no_cache) {
  Dir d;
  const auto r = studies::run_sweep(d.base(), {{"five", {}}}, studies::SweepOptions{1, ""});
  BOOST_TEST(r.at(0).run.health.ok);
  BOOST_TEST(!fs::exists(d.cache()));
}
