// Outputs that survive a disk that fills up or refuses a file. Every file is written whole
// (AtomicFile): a failed write leaves the previous file as it was and no .part behind. A run
// whose frame cannot be written stops with exit 1 and a message naming the file, and keeps
// its time series and summary. The failures are real ones: a file-size limit
// (RLIMIT_FSIZE, with SIGXFSZ ignored, as `ulimit -f` sets it) and, where this process may
// mount one, a small tmpfs that fills up part-way through a run.
#define BOOST_TEST_MODULE write_failure
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace {
const std::string demo = std::string(SPHFLUME_SOURCE_DIR) + "/scenes/demo.toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command line; its exit code.
int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string bin() {
  const char* b = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(b, "SPHFLUME_BIN is not set (ctest sets it)");
  return b;
}

// Files under dir whose names end in .part or .tmp: what a failed write must not leave.
int stray_files(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".part" || e.path().extension() == ".tmp") ++n;
  return n;
}

// A short demo run with frames every 0.1 s: 5,000 particles make each frame about 590 kB,
// the time series a few kB.
std::string demo_run(const fs::path& out, const std::string& extra = "") {
  return bin() + " run " + demo + " --out " + out.string() +
         " --no-figures --threads 1 --set scene.duration_s=0.6 --set scene.settle_s=0"
         " --set output.frame_interval_s=0.1 " + extra;
}

// Every frame frames.pvd lists exists and is a whole VTU file.
void check_frames_index(const fs::path& frames) {
  const std::string pvd = slurp(frames / "frames.pvd");
  BOOST_TEST(pvd.find("</VTKFile>") != std::string::npos);
  const std::regex entry("file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it) {
    const std::string vtu = slurp(frames / (*it)[1].str());
    BOOST_TEST(vtu.find("</VTKFile>") != std::string::npos, (*it)[1].str() << " is whole");
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_failed_write_keeps_the_previous_file) {
  const fs::path dir = fs::temp_directory_path() / "sphflume_write_failure_unit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "table.csv";
  io::write_text_atomically(file.string(), "t,x\n0,1\n");
  // A file-size limit of 64 kB for this process, SIGXFSZ ignored: a larger write fails with EFBIG.
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  BOOST_REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string what;
  try {
    io::write_text_atomically(file.string(), std::string(1 << 20, 'x'));
  } catch (const io::WriteError& e) {
    what = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  BOOST_TEST_MESSAGE(what);
  BOOST_TEST(what.find("cannot write " + file.string()) != std::string::npos);
  BOOST_TEST(slurp(file) == "t,x\n0,1\n");  // the previous complete file
  BOOST_TEST(stray_files(dir) == 0);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(a_frame_that_cannot_be_written_stops_the_run_and_keeps_the_series) {
  const fs::path dir = fs::temp_directory_path() / "sphflume_write_failure_fsize";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "o";
  // 200 kB per file: the time series fit, a frame does not.
  const int rc = sh("bash -c \"trap '' XFSZ; ulimit -f 200; exec " + demo_run(out) + "\" 2>" + (dir / "log").string());
  const std::string log = slurp(dir / "log");
  BOOST_TEST_MESSAGE(log);
  BOOST_TEST(rc == 1);
  BOOST_TEST(log.find("cannot write " + (out / "frames" / "frame_00000.vtu").string()) != std::string::npos);
  BOOST_TEST(log.find("File too large") != std::string::npos);
  BOOST_TEST(slurp(out / "gauges.csv").rfind("t,L,1.5L,2L\n", 0) == 0);
  BOOST_TEST(slurp(out / "energy.csv").rfind("t,kinetic", 0) == 0);
  const std::string summary = slurp(out / "summary.json");
  BOOST_TEST(summary.find("\"status\": \"write_failed\"") != std::string::npos);
  BOOST_TEST(stray_files(dir) == 0);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(a_disk_that_fills_part_way_leaves_complete_files) {
  const fs::path dir = fs::temp_directory_path() / "sphflume_write_failure_tmpfs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 1.5 MB: two frames fit, the third does not.
  if (mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1500k") != 0) {
    BOOST_TEST_MESSAGE("skipped: this process may not mount a tmpfs (" << std::strerror(errno)
                                                                       << "); the file-size case above covers the writer");
    fs::remove_all(dir);
    return;
  }
  const fs::path out = dir / "o";
  const int rc = sh(demo_run(out) + " 2>" + (fs::temp_directory_path() / "sphflume_tmpfs.log").string());
  const std::string log = slurp(fs::temp_directory_path() / "sphflume_tmpfs.log");
  BOOST_TEST_MESSAGE(log);
  BOOST_TEST(rc == 1);
  BOOST_TEST(log.find("No space left on device") != std::string::npos);
  check_frames_index(out / "frames");
  BOOST_TEST(slurp(out / "frames" / "frames.pvd").find("frame_00001.vtu") != std::string::npos);
  // The gauges up to where the run stopped (t = 0.2 s at 0.02 s a sample: 11 rows and the header).
  std::istringstream gauges(slurp(out / "gauges.csv"));
  int rows = 0;
  for (std::string line; std::getline(gauges, line);) ++rows;
  BOOST_TEST(rows == 12);
  BOOST_TEST(slurp(out / "summary.json").find("write_failed") != std::string::npos);
  BOOST_TEST(stray_files(dir) == 0);
  umount(dir.c_str());
  fs::remove_all(dir);
}
