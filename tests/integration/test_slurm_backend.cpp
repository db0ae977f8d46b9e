// The Slurm backend against the local one, on a single-host cluster (tools/slurm-local.sh): a
// study's short form (smoothing-length --quick: five SPH runs and a reference-tank run) run
// locally and through Slurm gives the same verdict.json and the same run-cache entries, bit for
// bit but for wall times; one task, stopped mid-run with `scancel --signal=TERM`, checkpoints,
// requeues itself and resumes; a second driver started while the array runs attaches to it
// (submits nothing) and reaches the same verdict.
//
// Where Slurm cannot start (not root, the packages missing), the test is SKIPPED (exit 77, which
// ctest reports as skipped, not passed), saying why.
#define BOOST_TEST_MODULE slurm_backend
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {
const std::string source_dir = SPHFLUME_SOURCE_DIR;
const std::string sphflume = SPHFLUME_EXECUTABLE;
const std::string study = "smoothing-length";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
int sh(const std::string& command) {
  const int w = std::system(command.c_str());
  return WIFEXITED(w) ? WEXITSTATUS(w) : -1;
}
nlohmann::json without_wall_time(const fs::path& p) {
  auto j = nlohmann::json::parse(read(p));
  j.erase("wall_time_s");
  return j;
}
// A verdict without what the machine measured: the study's wall time, and the durations its
// findings quote ("..., 26 s"); its metrics and the rest of its findings stay as they are.
nlohmann::json verdict_without_times(const fs::path& p) {
  auto j = without_wall_time(p);
  // "26 s", "1.22e+03 s", "76.8 and 297 s"
  static const std::regex seconds("[0-9.]+(e[+-]?[0-9]+)?( and [0-9.]+(e[+-]?[0-9]+)?)? s\\b");
  for (auto& f : j["findings"]) f = std::regex_replace(f.get<std::string>(), seconds, "(time) s");
  return j;
}

// The local cluster, started for this test (and stopped after, if it was not running before).
struct LocalCluster {
  bool started_here = false;
  LocalCluster() {
    const std::string tool = source_dir + "/tools/slurm-local.sh";
    const std::string log = (fs::temp_directory_path() / "sphflume-slurm-start.log").string();
    const bool running = sh(tool + " status >/dev/null 2>&1") == 0;
    if (!running && sh(tool + " start >" + log + " 2>&1") != 0) {
      std::cout << "SKIPPED: Slurm cannot start on this machine, so the Slurm backend is not tested: "
                << read(log) << std::flush;
      std::exit(77);
    }
    started_here = !running;
    ::setenv("SLURM_CONF", "/tmp/sphflume-slurm/slurm.conf", 0);
    if (const char* dir = std::getenv("SPHFLUME_SLURM_DIR"))
      ::setenv("SLURM_CONF", (std::string(dir) + "/slurm.conf").c_str(), 1);
  }
  ~LocalCluster() {
    if (started_here) sh(source_dir + "/tools/slurm-local.sh stop >/dev/null 2>&1");
  }
};

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("sphflume_slurm_backend_" + std::to_string(::getpid()));
  Scratch() { fs::remove_all(dir); fs::create_directories(dir); }
  ~Scratch() {
    if (!std::getenv("SPHFLUME_KEEP_TEST_OUTPUT")) fs::remove_all(dir);
  }
};

std::string study_command(const fs::path& out, const fs::path& cache, const std::string& extra, const fs::path& log) {
  return "cd " + source_dir + " && " + sphflume + " study " + study + " --quick --out " + out.string() + " --cache " +
         cache.string() + " " + extra + " >" + log.string() + " 2>&1";
}
}  // namespace

BOOST_AUTO_TEST_CASE(slurm_backend_gives_the_local_verdict_and_records) {
  LocalCluster cluster;
  Scratch s;
  const fs::path local = s.dir / "local", local_cache = s.dir / "local-cache";
  const fs::path slurm = s.dir / "slurm", slurm_cache = s.dir / "slurm-cache", second = s.dir / "slurm-second";
  const fs::path work = slurm_cache / "slurm";

  const int local_rc = sh(study_command(local, local_cache, "--jobs 2", s.dir / "local.log"));
  BOOST_TEST_INFO(read(s.dir / "local.log"));
  BOOST_REQUIRE(local_rc == 0 || local_rc == 4);

  // The driver; checkpoints every simulated second so a task can be caught between two.
  const std::string slurm_args = "--backend slurm --poll 0.5 --checkpoint-interval 1";
  auto driver = std::async(std::launch::async, [&] {
    return sh(study_command(slurm, slurm_cache, slurm_args, s.dir / "slurm.log"));
  });
  // Wait for a running task with a checkpoint, and stop it once as a preemption would: it must
  // checkpoint, requeue itself and resume.
  std::string stopped_key, stopped_job;
  const auto t0 = std::chrono::steady_clock::now();
  while (stopped_key.empty() && std::chrono::steady_clock::now() - t0 < std::chrono::minutes(10) &&
         driver.wait_for(std::chrono::milliseconds(200)) != std::future_status::ready) {
    if (!fs::exists(work)) continue;
    for (const auto& e : fs::directory_iterator(work)) {
      if (!fs::exists(e.path() / "run" / "checkpoint.bin") || fs::exists(e.path() / "exit")) continue;
      std::string job = read(e.path() / "job");
      while (!job.empty() && job.back() == '\n') job.pop_back();
      if (job.empty()) continue;
      stopped_key = e.path().filename().string();
      stopped_job = job;
      sh("scancel --signal=TERM " + job);  // once: its answer can be an error though the signal went
      break;
    }
  }
  BOOST_TEST_INFO("a task to stop: " << (stopped_key.empty() ? "none found" : stopped_job));
  BOOST_CHECK(!stopped_key.empty());
  // A second driver while the array runs attaches to it.
  const int second_rc = sh(study_command(second, slurm_cache, slurm_args, s.dir / "second.log"));
  const int slurm_rc = driver.get();
  BOOST_TEST_INFO(read(s.dir / "slurm.log"));
  BOOST_REQUIRE_EQUAL(slurm_rc, local_rc);
  BOOST_TEST_INFO(read(s.dir / "second.log"));
  BOOST_CHECK_EQUAL(second_rc, local_rc);
  const std::string second_log = read(s.dir / "second.log");
  BOOST_CHECK(second_log.find("submitted job array") == std::string::npos);

  // The stopped task: interrupted once, resumed from its checkpoint.
  if (!stopped_key.empty()) {
    const std::string task_log = read(work / stopped_key / "log");
    BOOST_TEST_INFO(task_log);
    BOOST_CHECK(task_log.find("interrupted (checkpoint written): requeued") != std::string::npos);
    BOOST_CHECK(task_log.find("resumed at t = ") != std::string::npos);
  }

  // The same verdict, and the same record of every run.
  BOOST_CHECK(verdict_without_times(slurm / "verdict.json") == verdict_without_times(local / "verdict.json"));
  BOOST_CHECK(verdict_without_times(second / "verdict.json") == verdict_without_times(local / "verdict.json"));
  std::set<std::string> local_entries, slurm_entries;
  for (const auto& e : fs::directory_iterator(local_cache))
    if (e.path().extension() == ".json") local_entries.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(slurm_cache))
    if (e.path().extension() == ".json") slurm_entries.insert(e.path().filename().string());
  BOOST_CHECK_EQUAL(local_entries.size(), 5u);
  BOOST_CHECK(local_entries == slurm_entries);
  for (const auto& name : local_entries) {
    if (!slurm_entries.count(name)) continue;
    BOOST_TEST_INFO("run-cache entry " << name);
    BOOST_CHECK(without_wall_time(local_cache / name) == without_wall_time(slurm_cache / name));
  }
}
