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
  const std::string bin = test_support::sphflume_bin();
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
  const std::string out = test_support::run_command(bin + " claims --claims " + (dir / "claims.toml").string() + " --studies " +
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
  const std::string bin = test_support::sphflume_bin();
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
  const std::string out = test_support::run_command(bin + " claims --claims " + dir.string() + ".toml --studies " + dir.string());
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

// A claim's verdict is the production preset's, the other schemes' beside it. After the claims:
// every metric the production preset misses, beside what was measured about
// it (the misses file); a miss no entry covers says so; the thesis's and the fourtakas preset's
// misses are not listed; an entry whose metrics pass is not shown; a bad entry is refused with
// its file, line and key.
BOOST_AUTO_TEST_CASE(every_production_miss_is_listed_with_its_cause) {
  const std::string bin = test_support::sphflume_bin();
  const fs::path dir = fs::temp_directory_path() / "sphflume_test_claims_misses";
  fs::remove_all(dir);
  fs::create_directories(dir / "studies" / "wave-decay");
  std::ofstream(dir / "claims.toml") << "[[claim]]\nthesis = \"waves keep their height\"\nstudy = \"wave-decay\"\nmetrics = \"decay\"\n"
                                        "before = \"misses: 7 %/L (then)\"\n"
                                        "[[claim]]\nthesis = \"case 1\"\nstudy = \"validation\"\nmetrics = \"Biesel\"\n"
                                        "before = \"meets (2026-12-14)\"\n"
                                        "[[claim]]\nthesis = \"both parts\"\nstudy = \"wave-decay\"\nmetrics = [\"decay\", \"modern\"]\n";
  std::ofstream(dir / "studies" / "wave-decay" / "verdict.json")
      << R"({"study": "wave-decay", "form": "standard", "metrics": [
           {"name": "decay per wavelength, thesis preset, 10 per depth", "value": 50, "tolerance": 3, "pass": false, "unit": "%"},
           {"name": "decay per wavelength, fourtakas preset, 10 per depth", "value": 7, "tolerance": 3, "pass": false, "unit": "%"},
           {"name": "decay per wavelength, modern preset, 10 per depth", "value": 2, "tolerance": 3, "pass": true, "unit": "%"},
           {"name": "celerity error, modern preset, kh = 3", "value": -2.9, "tolerance": 2, "pass": false, "unit": "%"},
           {"name": "height at 1L / Biesel - 1, modern preset", "value": 4, "tolerance": 3, "pass": false, "unit": "%"}],
           "findings": []})";
  std::ofstream(dir / "misses.toml") << "[[miss]]\nstudy = \"wave-decay\"\nmetric = \"celerity error\"\nwhy = \"the kernel: h = 0.06 L\"\n"
                                        "tried = \"30 per depth: -0.67 %\"\n"
                                        "[[miss]]\nstudy = \"wave-decay\"\nmetric = \"decay per wavelength, modern\"\nwhy = \"stale\"\n";
  const std::string cmd = bin + " claims --claims " + (dir / "claims.toml").string() + " --studies " +
                          (dir / "studies").string() + " --misses " + (dir / "misses.toml").string() + " --out " +
                          (dir / "claims.tex").string();
  const std::string out = test_support::run_command(cmd);
  BOOST_TEST_MESSAGE(out);
  // The claim's verdict is the production preset's; the thesis's and the earlier preset's stand
  // beside it, measured where the study runs them (then `before` is not shown), else `before`.
  std::istringstream lines(out);
  std::string row, result, beside, row2, result2, beside2;
  std::getline(lines, row), std::getline(lines, result), std::getline(lines, beside);
  std::getline(lines, row2), std::getline(lines, result2), std::getline(lines, beside2);
  BOOST_TEST(row.rfind("meets", 0) == 0, row);
  BOOST_TEST(result.find("1 of 1 metrics within tolerance") != std::string::npos, result);
  BOOST_TEST(beside.find("beside: thesis preset: misses (0 of 1 metrics within tolerance); fourtakas preset: misses") !=
                 std::string::npos, beside);
  BOOST_TEST(beside.find("then") == std::string::npos, beside);
  BOOST_TEST(row2.rfind("not run", 0) == 0, row2);
  BOOST_TEST(beside2.find("beside: earlier production preset: meets (2026-12-14)") != std::string::npos, beside2);
  std::string row3, result3, after3;  // a list of parts: a metric must contain them all
  std::getline(lines, row3), std::getline(lines, result3), std::getline(lines, after3);
  BOOST_TEST(row3.rfind("meets", 0) == 0, row3);
  BOOST_TEST(result3.find("1 of 1 metrics within tolerance") != std::string::npos, result3);
  BOOST_TEST(after3.find("beside") == std::string::npos, after3);  // the thesis's decay metric lacks "modern"
  const std::string misses = out.substr(std::min(out.size(), out.find("What the production preset misses")));
  BOOST_TEST(misses.find("celerity error, modern preset, kh = 3 = -2.9 % (bound 2)") != std::string::npos);
  BOOST_TEST(misses.find("why: the kernel: h = 0.06 L Tried: 30 per depth: -0.67 %") != std::string::npos);
  BOOST_TEST(misses.find("height at 1L / Biesel - 1, modern preset = 4 % (bound 3)\n          why: no measured cause yet") !=
             std::string::npos);
  BOOST_TEST(misses.find("thesis preset") == std::string::npos);
  BOOST_TEST(misses.find("fourtakas") == std::string::npos);
  BOOST_TEST(misses.find("stale") == std::string::npos);  // its metric passes
  std::ifstream tex(dir / "claims.tex");
  std::stringstream t;
  t << tex.rdbuf();
  BOOST_TEST(t.str().find("What the production preset misses, and why") != std::string::npos);
  BOOST_TEST(t.str().find("\\textbf{no measured cause yet}") != std::string::npos);

  // A misspelt key is refused naming the file, its line and the key; the table is not rewritten.
  std::ofstream(dir / "misses.toml") << "[[miss]]\nstudy = \"wave-decay\"\nmetric = \"celerity error\"\nwhy = \"x\"\ntryed = \"y\"\n";
  const std::string before = t.str();
  const std::string refused = test_support::run_command(cmd + " 2>&1; echo \"exit $?\"");
  BOOST_TEST_MESSAGE(refused);
  BOOST_TEST(refused.find("misses.toml:5: key 'miss.tryed': unknown key") != std::string::npos);
  BOOST_TEST(refused.find("exit 2") != std::string::npos);
  std::ifstream again(dir / "claims.tex");
  std::stringstream after;
  after << again.rdbuf();
  BOOST_TEST(after.str() == before);
  fs::remove_all(dir);
}
