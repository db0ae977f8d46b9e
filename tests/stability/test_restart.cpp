// A run stopped at a checkpoint and resumed gives bit-identical gauges, energy, probes,
// frames and final state to the run that was never stopped, with every effect switched on,
// for both integrators; on 1 and 2 threads alike. Also: a damaged checkpoint (cut short, a
// byte flipped in its state or header) is refused by its checksum with a clear message, and `sphflume run` stopped by SIGTERM resumes from the command line.
#define BOOST_TEST_MODULE restart
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "flume/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/outputs.hpp"
#include "io/scene.hpp"

namespace fs = std::filesystem;

namespace {
const std::string scene_path = std::string(SPHFLUME_SOURCE_DIR) + "/tests/stability/scenes/every_effect.toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sets the stop flag after the n-th gauge sample, as SIGINT would at that moment.
struct StopAfter : io::RunWriter {
  StopAfter(const std::string& dir, const flume::Flume& f, int n, volatile std::sig_atomic_t* flag)
      : io::RunWriter(dir, f, false), left(n), stop(flag) {}
  void on_gauges(const flume::GaugeSample& s) override {
    io::RunWriter::on_gauges(s);
    if (--left == 0) *stop = 1;
  }
  int left;
  volatile std::sig_atomic_t* stop;
};

// The sphflume executable under test (ctest sets SPHFLUME_BIN).
std::string sphflume_bin() {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set (ctest sets it)");
  return bin;
}

// Starts `command` (a shell command line running `sphflume run`) in the background, sends it
// SIGTERM once `checkpoint` exists, and returns its exit code.
int stopped_at_first_checkpoint(const std::string& command, const fs::path& checkpoint) {
  const pid_t pid = fork();
  BOOST_REQUIRE(pid >= 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string fingerprint_of(const fs::path& dir) {
  const std::string s = slurp(dir / "summary.json");
  const auto k = s.find("\"state_fingerprint\"");
  return k == std::string::npos ? std::string() : s.substr(k, 40);
}

struct Outcome { std::string fingerprint, gauges, energy, probes, paddle; long steps; };

Outcome outcome(const fs::path& dir, const flume::Flume& f, const flume::RunResult& r) {
  return {io::state_fingerprint(f.solver().fluid()), slurp(dir / "gauges.csv"), slurp(dir / "energy.csv"),
          slurp(dir / "probes.csv"), slurp(dir / "paddle.csv"), r.steps};
}

Outcome uninterrupted(const fs::path& dir, const std::vector<std::string>& sets) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto spec = io::parse_scene(io::read_scene_text(scene_path), scene_path, sets);
  flume::Flume f(spec);
  io::RunWriter w(dir.string(), f, false);
  const auto r = flume::run(f, flume::schedule_of(spec), w);
  BOOST_REQUIRE(r.health.ok);
  w.finish();
  return outcome(dir, f, r);
}

Outcome stopped_and_resumed(const fs::path& dir, const std::vector<std::string>& sets, int stop_after, int threads) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string text = io::read_scene_text(scene_path);
  {
    const auto spec = io::parse_scene(text, scene_path, sets);
    flume::Flume f(spec);
    volatile std::sig_atomic_t stop = 0;
    StopAfter w(dir.string(), f, stop_after, &stop);
    w.set_checkpoint_header(io::header_of({scene_path, text, sets, {}, false, true, "", "", "", 0}));
    const auto r = flume::run(f, flume::schedule_of(spec), w, {}, &stop);
    BOOST_REQUIRE(r.interrupted);
    BOOST_REQUIRE(fs::exists(dir / "checkpoint.bin"));
  }
  omp_set_num_threads(threads);
  const io::Checkpoint c = io::read_checkpoint((dir / "checkpoint.bin").string());
  const io::RunInputs inputs = io::inputs_of(c.header);
  BOOST_TEST(inputs.overrides == sets);
  const auto spec = io::parse_scene(inputs.scene_text, scene_path, sets);
  flume::Flume f(spec);
  io::RunWriter w(dir.string(), f, false);
  flume::RunCursor cursor;
  io::restore_checkpoint(c, f, cursor, w);
  BOOST_TEST(f.solver().time() > 0.0);
  const auto r = flume::run(f, flume::schedule_of(spec), w, cursor);
  BOOST_REQUIRE(r.health.ok);
  w.finish();
  omp_set_num_threads(2);
  return outcome(dir, f, r);
}

void same(const Outcome& a, const Outcome& b) {
  BOOST_TEST(a.fingerprint == b.fingerprint);
  BOOST_TEST(a.steps == b.steps);
  BOOST_TEST((a.gauges == b.gauges));
  BOOST_TEST((a.energy == b.energy));
  BOOST_TEST((a.probes == b.probes));
  BOOST_TEST((a.paddle == b.paddle));
}
}  // namespace

BOOST_AUTO_TEST_CASE(resumed_runs_are_bit_identical) {
  const fs::path tmp = fs::temp_directory_path() / "sphflume_restart_test";
  for (const std::string integrator : {"leap_frog", "symplectic"}) {
    BOOST_TEST_CONTEXT("integrator " << integrator) {
      const std::vector<std::string> sets{"physics.integrator=\"" + integrator + "\""};
      omp_set_num_threads(2);
      const Outcome full = uninterrupted(tmp / "full", sets);
      BOOST_TEST(full.gauges.size() > 1000u);
      // Stopped in settling's wake (3rd sample), mid-run, and resumed on the other thread count.
      same(full, stopped_and_resumed(tmp / "a", sets, 3, 1));
      same(full, stopped_and_resumed(tmp / "b", sets, 31, 2));
      for (int k = 0; k < 3; ++k)
        BOOST_TEST((slurp(tmp / "full" / "frames" / ("frame_0000" + std::to_string(k) + ".vtu")) ==
                    slurp(tmp / "b" / "frames" / ("frame_0000" + std::to_string(k) + ".vtu"))));
    }
  }
  fs::remove_all(tmp);
}

// An absorbing paddle's state (its readings' history and its correction) is in the checkpoint:
// the resumed run moves the paddle, and so the water, bit for bit as the uninterrupted one.
BOOST_AUTO_TEST_CASE(an_absorbing_paddle_resumes_bit_identically) {
  const fs::path tmp = fs::temp_directory_path() / "sphflume_restart_absorbing_test";
  const std::vector<std::string> sets{"wavemaker.absorption=\"active\"", "resolution.particles_per_depth=10"};
  omp_set_num_threads(2);
  const Outcome full = uninterrupted(tmp / "full", sets);
  const Outcome resumed = stopped_and_resumed(tmp / "b", sets, 31, 1);
  same(full, resumed);
  BOOST_TEST(full.paddle.find("absorption_x") != std::string::npos);
  fs::remove_all(tmp);
}

BOOST_AUTO_TEST_CASE(damaged_or_foreign_checkpoints_are_refused) {
  const fs::path tmp = fs::temp_directory_path() / "sphflume_restart_damaged";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  std::ofstream(tmp / "junk.bin") << "not a checkpoint";
  BOOST_CHECK_THROW(io::read_checkpoint((tmp / "junk.bin").string()), std::runtime_error);
  BOOST_CHECK_THROW(io::read_checkpoint((tmp / "absent.bin").string()), std::runtime_error);
  // A real checkpoint cut short: the header reads, the state does not.
  const std::string text = io::read_scene_text(scene_path);
  const auto spec = io::parse_scene(text, scene_path);
  {
    flume::Flume f(spec);
    volatile std::sig_atomic_t stop = 0;
    StopAfter w(tmp.string(), f, 2, &stop);
    w.set_checkpoint_header(io::header_of({scene_path, text, {}, {}, false, false, "", "", "", 0}));
    flume::run(f, flume::schedule_of(spec), w, {}, &stop);
  }
  // Cut short, one byte flipped in the state or in the header: each refused by its checksum
  // before anything is restored, with a message saying so.
  const std::string whole = slurp(tmp / "checkpoint.bin");
  const auto refused_as_damaged = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(tmp / name, std::ios::binary) << bytes;
    try {
      io::read_checkpoint((tmp / name).string());
    } catch (const std::runtime_error& e) {
      BOOST_TEST_MESSAGE(name << ": " << e.what());
      return std::string(e.what()).find("damaged checkpoint") != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused_as_damaged("cut.bin", whole.substr(0, whole.size() / 2)));
  for (const std::size_t at : {whole.size() / 3, whole.size() - 9}) {
    std::string flipped = whole;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x40);
    BOOST_TEST(refused_as_damaged("flipped.bin", flipped), "a flipped byte at " << at << " of " << whole.size());
  }
  const std::size_t in_header = whole.find("\"scene_file\"") + 3;  // a letter of the header's JSON
  std::string header_flipped = whole;
  header_flipped[in_header] = static_cast<char>(header_flipped[in_header] ^ 0x01);
  BOOST_TEST(refused_as_damaged("header.bin", header_flipped));
  flume::RunCursor cursor;
  // A checkpoint of a coarser scene does not fit this one.
  const io::Checkpoint other = io::read_checkpoint((tmp / "checkpoint.bin").string());
  flume::Flume finer(io::parse_scene(text, scene_path, {"resolution.particles_per_depth=9"}));
  io::RunWriter w2(tmp.string(), finer, false);
  BOOST_CHECK_THROW(io::restore_checkpoint(other, finer, cursor, w2), std::runtime_error);
  fs::remove_all(tmp);
}

BOOST_AUTO_TEST_CASE(the_cli_stops_on_sigterm_and_resumes) {
  const std::string bin = sphflume_bin();
  const fs::path tmp = fs::temp_directory_path() / "sphflume_restart_cli";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  auto sh = [&](const std::string& cmd) {
    const int rc = std::system((cmd + " >>" + (tmp / "log.txt").string() + " 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  // Started in the background; SIGTERM once its first scheduled checkpoint exists.
  const std::string out = (tmp / "stopped").string(), log = (tmp / "stopped.log").string();
  BOOST_TEST(stopped_at_first_checkpoint(std::string("exec ") + bin + " run " + scene_path + " --out " + out +
                                             " --no-figures --set scene.duration_s=4 2>" + log,
                                         tmp / "stopped" / "checkpoint.bin") == 5);  // interrupted, checkpoint written
  const std::string summary = slurp(tmp / "stopped" / "summary.json");
  BOOST_TEST(summary.find("\"interrupted\"") != std::string::npos);
  BOOST_TEST(summary.find("--resume") != std::string::npos);
  // --resume takes the scene and its overrides from the checkpoint and refuses others beside it.
  BOOST_TEST(sh(std::string(bin) + " run --resume " + (tmp / "stopped").string() + " --set scene.duration_s=1") == 2);
  BOOST_TEST(sh(std::string(bin) + " run --resume " + (tmp / "stopped").string() + " --threads 1") == 0);
  BOOST_TEST(!fs::exists(tmp / "stopped" / "checkpoint.bin"));  // removed when the run completes
  BOOST_REQUIRE(sh(std::string(bin) + " run " + scene_path + " --out " + (tmp / "full4").string() +
                   " --no-figures --set scene.duration_s=4") == 0);
  BOOST_TEST(!fingerprint_of(tmp / "full4").empty());
  BOOST_TEST(fingerprint_of(tmp / "full4") == fingerprint_of(tmp / "stopped"));
  BOOST_TEST((slurp(tmp / "full4" / "gauges.csv") == slurp(tmp / "stopped" / "gauges.csv")));
  BOOST_TEST((slurp(tmp / "full4" / "energy.csv") == slurp(tmp / "stopped" / "energy.csv")));
  fs::remove_all(tmp);
}

// A checkpoint carries the bytes of the paddle's trajectory file: `--resume` from another
// directory, after the scene's directory has been moved and its trajectory file edited,
// continues the run it stopped, bit for bit.
BOOST_AUTO_TEST_CASE(a_trajectory_run_resumes_from_anywhere_with_the_samples_it_started_with) {
  const std::string bin = sphflume_bin();
  const fs::path tmp = fs::temp_directory_path() / "sphflume_restart_trajectory";
  fs::remove_all(tmp);
  for (const char* d : {"a", "elsewhere", "ref"}) fs::create_directories(tmp / d);
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; };
  std::ostringstream record;
  record << "t,x\n";
  for (int k = 0; k <= 400; ++k) record << k * 0.01 << "," << 0.02 * std::sin(3.0 * k * 0.01) * std::min(1.0, k * 0.01) << "\n";
  const std::string scene =
      "[scene]\nname = \"trajectory\"\nduration_s = 3.0\nsettle_s = 0.2\n[fluid]\ndepth_m = 0.3\n"
      "[resolution]\nparticles_per_depth = 8\n[tank]\nlength_m = 3.0\n"
      "[wavemaker]\ntype = \"piston\"\ntrajectory_csv = \"paddle.csv\"\n"
      "[[gauge]]\nx = 1.0\n[output]\nframe_interval_s = 0\ncheckpoint_interval_s = 0.5\n";
  for (const char* d : {"a", "ref"}) { write(tmp / d / "scene.toml", scene); write(tmp / d / "paddle.csv", record.str()); }
  auto sh_in = [&](const fs::path& cwd, const std::string& cmd) {
    const int rc = std::system(("cd " + cwd.string() + " && " + cmd + " >>" + (tmp / "log.txt").string() + " 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  BOOST_REQUIRE(sh_in(tmp / "ref", std::string(bin) + " run scene.toml --out o --no-figures") == 0);
  BOOST_REQUIRE(stopped_at_first_checkpoint("cd " + (tmp / "a").string() + " && exec " + bin +
                                                " run scene.toml --out o --no-figures 2>/dev/null",
                                            tmp / "a" / "o" / "checkpoint.bin") == 5);
  // The scene's directory moves and its record is edited: neither may change the continuation.
  fs::rename(tmp / "a", tmp / "moved");
  write(tmp / "moved" / "paddle.csv", "t,x\n0,0\n1,0.05\n");
  BOOST_TEST(sh_in(tmp / "elsewhere", std::string(bin) + " run --resume ../moved/o") == 0);
  BOOST_TEST(!fingerprint_of(tmp / "ref" / "o").empty());
  BOOST_TEST(fingerprint_of(tmp / "moved" / "o") == fingerprint_of(tmp / "ref" / "o"));
  BOOST_TEST((slurp(tmp / "moved" / "o" / "gauges.csv") == slurp(tmp / "ref" / "o" / "gauges.csv")));
  fs::remove_all(tmp);
}

// Paths are bytes: a scene file and an output directory whose names are not valid UTF-8 run,
// checkpoint, stop and resume, and summary.json is valid JSON (the names shown with U+FFFD).
BOOST_AUTO_TEST_CASE(paths_that_are_not_utf8_run_and_resume) {
  const std::string bin = sphflume_bin();
  const fs::path tmp = fs::temp_directory_path() / "sphflume_restart_bytes\xff";
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const fs::path scene = tmp / "scene\xfe.toml", out = tmp / "out\xff\xfe";
  fs::copy_file(scene_path, scene);
  const std::string quoted_out = "'" + out.string() + "'";
  BOOST_REQUIRE(stopped_at_first_checkpoint(std::string("exec ") + bin + " run '" + scene.string() + "' --out " +
                                                quoted_out + " --no-figures --set scene.duration_s=3 2>/dev/null",
                                            out / "checkpoint.bin") == 5);
  const int rc = std::system((std::string(bin) + " run --resume " + quoted_out + " >/dev/null 2>&1").c_str());
  BOOST_TEST((WIFEXITED(rc) && WEXITSTATUS(rc) == 0));
  const std::string summary = slurp(out / "summary.json");
  BOOST_TEST(!fingerprint_of(out).empty());
  BOOST_TEST(nlohmann::json::accept(summary));  // valid JSON
  fs::remove_all(tmp);
}
