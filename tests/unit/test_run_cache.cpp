// The studies' run sweep: the run cache gives back bit for bit what the run gave, serves only
// the same scene of the same build, survives a damaged entry, and a case repeated within a
// sweep runs once. The canonical scene does not depend on how the scene was written, and is
// its own canonical form. `sphflume run --record` (a Slurm task's run) writes the entry the
// sweep writes, bit for bit but for the wall time, also when stopped and resumed.
#define BOOST_TEST_MODULE run_cache
#include <boost/test/unit_test.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/scene.hpp"
#include "studies/run_cache.hpp"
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
[[probe]]
name = "p"
x_m = 0.7
y_m = 0.1
[[runup]]
name = "far_wall"
line_m = [[1.5, 0.05], [1.5, 0.28]]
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

namespace {
nlohmann::json entry_without_wall_time(const std::string& file) {
  std::ifstream in(file);
  auto j = nlohmann::json::parse(in);
  j.erase("wall_time_s");
  return j;
}
int sh(const std::string& command) {
  const int w = std::system(command.c_str());
  return WIFEXITED(w) ? WEXITSTATUS(w) : -1;
}
}  // namespace

BOOST_AUTO_TEST_CASE(canonical_scene_is_its_own_canonical_form) {
  Dir d;
  const std::string once = io::canonical_scene(d.base(), {"wavemaker.stroke_m=0.0213", "output.frame_interval_s=0"});
  std::ofstream(d.path / "canonical.toml") << once;
  BOOST_TEST(io::canonical_scene((d.path / "canonical.toml").string()) == once);
}

BOOST_AUTO_TEST_CASE(run_record_is_the_sweeps_entry_also_when_resumed) {
  Dir d;
  const studies::SweepOptions opt{1, d.cache()};
  const auto swept = studies::run_sweep(d.base(), {{"five", {}}}, opt);
  BOOST_REQUIRE(swept.at(0).run.health.ok);
  BOOST_REQUIRE(swept.at(0).probe.size() == 3u);  // u, v, p of the probe
  BOOST_REQUIRE(swept.at(0).runup.size() == 1u);   // the run-up gauge's series and its settled zero
  BOOST_REQUIRE(swept.at(0).runup.front().size() == swept.at(0).t.size());
  BOOST_REQUIRE(swept.at(0).runup_settled.size() == 1u);
  const std::string scene = io::canonical_scene(d.base(), {"output.frame_interval_s=0"});
  const std::string entry = studies::cache_file_of(d.cache(), scene);
  BOOST_REQUIRE(fs::exists(entry));
  const auto expected = entry_without_wall_time(entry);

  const std::string exe = SPHFLUME_EXECUTABLE;
  const std::string whole = (d.path / "whole.json").string();
  BOOST_REQUIRE_EQUAL(sh(exe + " run " + d.base() + " --set output.frame_interval_s=0 --out " + (d.path / "whole").string() +
                         " --no-figures --record " + whole + " >/dev/null 2>&1"), 0);
  BOOST_TEST(entry_without_wall_time(whole) == expected);

  // Stopped at its first checkpoint (SIGTERM), then resumed: the same entry.
  const fs::path dir = d.path / "stopped";
  const std::string resumed = (d.path / "resumed.json").string();
  const pid_t pid = fork();
  BOOST_REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string command = exe + " run " + d.base() + " --set output.frame_interval_s=0 --out " + dir.string() +
                                " --no-figures --checkpoint-interval 0.05 --record " + resumed + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir / "checkpoint.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGUSR1);  // a batch system's warning: checkpoint and stop
  int status = 0;
  waitpid(pid, &status, 0);
  BOOST_REQUIRE(WIFEXITED(status));
  BOOST_REQUIRE_EQUAL(WEXITSTATUS(status), 5);
  BOOST_TEST(!fs::exists(resumed));  // not before the run has ended
  BOOST_REQUIRE_EQUAL(sh(exe + " run --resume " + dir.string() + " >/dev/null 2>&1"), 0);
  BOOST_TEST(entry_without_wall_time(resumed) == expected);
}
