// `sphflume bench` as a user runs it on a scene of their own: the throughput table and
// out/bench's JSON, and the effect table on a scene that lists delta-SPH, where the density
// diffusions (exclusive with it) are reported as not applicable instead of ending the bench.
// Functional only: the figures are measurements, never checked against a time.
#define BOOST_TEST_MODULE bench
#include <boost/test/unit_test.hpp>

#include "support/run_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {
std::string bench(const fs::path& json, const std::string& options) {
  const std::string bin = test_support::sphflume_bin();
  return test_support::run_command("cd " SPHFLUME_SOURCE_DIR " && " + bin + " bench --scene scenes/demo.toml --rows 4 --threads 1 " +
             "--repeats 1 --seconds 0.02 --no-schemes --json " + json.string() + " " + options + " 2>&1");
}
}  // namespace

BOOST_AUTO_TEST_CASE(throughput_only) {
  const fs::path json = fs::temp_directory_path() / "sphflume_test_bench" / "throughput.json";
  fs::remove_all(json.parent_path());
  const std::string out = bench(json, "--no-effects");
  BOOST_TEST(out.find("Cost of each optional effect") == std::string::npos);
  const auto j = nlohmann::json::parse(std::ifstream(json));
  BOOST_REQUIRE_EQUAL(j["throughput"].size(), 1u);
  BOOST_TEST(j["throughput"][0]["particle_steps_per_s"].get<double>() > 0);
  BOOST_TEST(!j.contains("effects"));
}

BOOST_AUTO_TEST_CASE(effects_the_scene_cannot_take_are_named) {
  const fs::path json = fs::temp_directory_path() / "sphflume_test_bench" / "effects.json";
  fs::remove_all(json.parent_path());
  const std::string out = bench(json, "");
  BOOST_TEST(out.find("with density diffusion (fourtakas)") != std::string::npos);
  BOOST_TEST(out.find("not applicable to this scene") != std::string::npos);
  const auto j = nlohmann::json::parse(std::ifstream(json));
  int not_applicable = 0, measured = 0;
  for (const auto& e : j["effects"]) {
    if (e.contains("not_applicable")) {
      ++not_applicable;
      BOOST_TEST(e["not_applicable"].get<std::string>().find("exclusive") != std::string::npos);
    } else {
      ++measured;
      BOOST_TEST(e["ms_per_step"].get<double>() > 0);
    }
  }
  BOOST_TEST(not_applicable == 2);  // the two density diffusions beside delta_sph
  BOOST_TEST(measured >= 10);
  BOOST_TEST(j["effects"][0]["variant"].get<std::string>() == "the scene as measured (baseline)");
}
