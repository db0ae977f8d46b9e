// `sphflume claims`: the report's table of thesis claims from the studies' verdicts. A claim
// whose study has not run says so; one whose metrics all pass meets; one with a failing metric
// misses and names it; the finding the claim names is quoted.
#define BOOST_TEST_MODULE claims
#include <boost/test/unit_test.hpp>

#include "support/run_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;


BOOST_AUTO_TEST_CASE(rows_follow_the_verdicts) {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set");
  const fs::path dir = fs::temp_directory_path() / "sphflume_test_claims";
  fs::remove_all(dir);
  fs::create_directories(dir / "studies" / "open-boundary-type");
  fs::create_directories(dir / "studies" / "smoothing-length");
  std::ofstream(dir / "claims.toml") << "[[claim]]\nthesis = \"vertical plates best\"\nstudy = \"open-boundary-type\"\n"
                                        "metrics = \"Kr (decay-corrected)\"\nfinding = \"thesis\"\n"
                                        "[[claim]]\nthesis = \"h = 1.2 dx best\"\nstudy = \"smoothing-length\"\nmetrics = \"height\"\n"
                                        "[[claim]]\nthesis = \"not yet\"\nstudy = \"wave-decay\"\nmetrics = \"decay\"\n";
  std::ofstream(dir / "studies" / "open-boundary-type" / "verdict.json")
      << R"({"study": "open-boundary-type", "form": "standard", "metrics": [
           {"name": "Kr (decay-corrected), sponge", "value": 0.029, "tolerance": 0.1, "pass": true, "unit": ""},
           {"name": "Kr (decay-corrected), vertical plates", "value": 0.53, "tolerance": 0.1, "pass": false, "unit": ""},
           {"name": "Kr (as measured), sponge", "value": 0.03, "tolerance": 0.1, "pass": true, "unit": ""}],
           "findings": ["the thesis's choice does not hold by 0.41"]})";
  std::ofstream(dir / "studies" / "smoothing-length" / "verdict.json")
      << R"({"study": "smoothing-length", "form": "standard", "metrics": [
           {"name": "height at 1.2 dx", "value": 1.0, "tolerance": 2.0, "pass": true, "unit": "%"}], "findings": []})";
  const std::string out = test_support::run_command(std::string(bin) + " claims --claims " + (dir / "claims.toml").string() + " --studies " +
                              (dir / "studies").string() + " --out " + (dir / "claims.tex").string());
  BOOST_TEST_MESSAGE(out);
  std::istringstream lines(out);
  std::string l1, l1b, l2, l2b, l3;
  std::getline(lines, l1); std::getline(lines, l1b); std::getline(lines, l2); std::getline(lines, l2b); std::getline(lines, l3);
  BOOST_TEST(l1.rfind("misses", 0) == 0);
  BOOST_TEST(l1b.find("1 of 2 metrics") != std::string::npos);  // the as-measured metric is not the claim's
  BOOST_TEST(l1b.find("vertical plates = 0.53") != std::string::npos);
  BOOST_TEST(l1b.find("does not hold by 0.41") != std::string::npos);
  BOOST_TEST(l2.rfind("meets", 0) == 0);
  BOOST_TEST(l3.rfind("not run", 0) == 0);
  std::ifstream tex(dir / "claims.tex");
  std::stringstream t;
  t << tex.rdbuf();
  BOOST_TEST(t.str().find("\\begin{longtable}") != std::string::npos);
  BOOST_TEST(t.str().find("\\textbf{misses}") != std::string::npos);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(a_comparison_is_judged_by_what_its_finding_says) {
  const char* bin = std::getenv("SPHFLUME_BIN");
  BOOST_REQUIRE_MESSAGE(bin, "SPHFLUME_BIN is not set");
  const fs::path dir = fs::temp_directory_path() / "sphflume_test_claims_judge";
  fs::remove_all(dir);
  // One study per wording; each verdict passes every metric, so only the finding decides.
  const std::vector<std::pair<std::string, std::string>> cases{
      {"holds", "modern: the thesis found A best: its conclusion holds here"},
      {"undecided", "modern: the thesis found A best: it reflects 0.02 more, within the reproducibility, so the data do not decide"},
      {"does not hold", "modern: the thesis found A best: 0.2 more, beyond the reproducibility: its conclusion does not hold here"},
      {"cannot judge", "modern: the thesis found A best: this form cannot judge it"},
      {"no verdict in the finding", "modern: the thesis found A best"}};
  std::ofstream claims(dir.string() + ".toml");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    std::ostringstream name;
    name << "s" << k;
    const std::string study = name.str();
    fs::create_directories(dir / study);
    claims << "[[claim]]\nthesis = \"A is best\"\nstudy = \"" << study << "\"\nmetrics = \"Kr\"\nfinding = \"modern:\"\n"
           << "judge = \"finding\"\n";
    std::ofstream(dir / study / "verdict.json")
        << R"({"study": ")" << study << R"(", "form": "standard", "metrics": [
             {"name": "Kr, A", "value": 0.05, "tolerance": 0.1, "pass": true, "unit": ""}],
             "findings": ["thesis: not this one", ")" << cases[k].second << R"("]})";
  }
  claims.close();
  const std::string out = test_support::run_command(std::string(bin) + " claims --claims " + dir.string() + ".toml --studies " + dir.string());
  BOOST_TEST_MESSAGE(out);
  std::istringstream lines(out);
  for (const auto& [verdict, finding] : cases) {
    std::string row, result;
    std::getline(lines, row);
    std::getline(lines, result);
    BOOST_TEST(row.rfind(verdict + " ", 0) == 0, "'" << row << "' should start with '" << verdict << "'");
    BOOST_TEST(result.find("1 of 1 metrics") != std::string::npos);
  }
  fs::remove_all(dir);
  fs::remove(dir.string() + ".toml");
}
