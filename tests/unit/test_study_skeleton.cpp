// The study skeleton: a study registered in one place is listed, runs through the one runner,
// and gets every file of a study written for it (its CSV, its figure as PNG and PDF,
// section.tex with its title, label, figure and findings, verdict.json with the wall time the
// runner measured); a metric that misses makes the exit code 4; a name registered twice is
// refused. And the shipped studies: each has a summary, a unique report place, a row in
// studies/README.md and a section in the report's list.
#define BOOST_TEST_MODULE study_skeleton
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "studies/study.hpp"

namespace fs = std::filesystem;

using namespace studies;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool miss_a_metric = false;  // what the test study's one metric reports

// A study as a study file would write it: no runs (the skeleton is under test, not the solver).
void tiny_study(const StudyContext& ctx, StudyOutput& out) {
  out.verdict.metrics.push_back({"one plus one", 2.0, "arithmetic", 0.0, !miss_a_metric, ""});
  out.verdict.findings.push_back("a finding with 50 % & an underscore_");
  out.file("numbers.csv") << "x,y\n";
  io::Figure fig{"line", 400, 300, "", {}, {{"a line", "x", "y", {}, {}, {{"y = 2x", "lines"}}}}, "A line."};
  for (int i = 0; i < 5; ++i) {
    fig.panels[0].series[0].add(i, 2.0 * i);
    out.file("numbers.csv") << i << "," << 2 * i << "\n";
  }
  out.section_title = "A tiny study";
  out.section() << "Form " << form_name(ctx.form) << ".\n";
  out.figure(fig);
}

const bool registered = register_study({"tiny-test-study", "the skeleton's own test", tiny_study, 1000});

struct Dir {
  fs::path path = fs::temp_directory_path() / ("sphflume_skeleton_" + std::to_string(::getpid()));
  Dir() { fs::remove_all(path); fs::create_directories(path); }
  ~Dir() { fs::remove_all(path); }
};

}  // namespace

BOOST_AUTO_TEST_CASE(a_registered_study_gets_every_file_written) {
  BOOST_REQUIRE(registered);
  BOOST_REQUIRE(registry().count("tiny-test-study"));
  Dir d;
  miss_a_metric = false;
  BOOST_TEST(run_study("tiny-test-study", d.path.string(), Form::quick, SweepOptions{}) == 0);
  BOOST_TEST(read(d.path / "numbers.csv") == "x,y\n0,0\n1,2\n2,4\n3,6\n4,8\n");
  BOOST_TEST(fs::file_size(d.path / "line.png") > 0);
  BOOST_TEST(fs::file_size(d.path / "line.pdf") > 0);
  const std::string tex = read(d.path / "section.tex");
  BOOST_TEST(tex.find("\\section{A tiny study (quick form)}") != std::string::npos);
  BOOST_TEST(tex.find("\\label{sec:tiny-test-study}") != std::string::npos);
  BOOST_TEST(tex.find("Form quick.") != std::string::npos);
  BOOST_TEST(tex.find("{studies/tiny-test-study/line.pdf}") != std::string::npos);
  BOOST_TEST(tex.find("\\caption{A line.}") != std::string::npos);
  BOOST_TEST(tex.find("\\item a finding with 50 \\% \\& an underscore\\_") != std::string::npos);
  const auto v = nlohmann::json::parse(read(d.path / "verdict.json"));
  BOOST_TEST(v["study"] == "tiny-test-study");
  BOOST_TEST(v["form"] == "quick");
  BOOST_TEST(v["metrics"].size() == 1u);
  BOOST_TEST(v["metrics"][0]["pass"] == true);
  BOOST_TEST(v["wall_time_s"].get<double>() > 0.0);
}

BOOST_AUTO_TEST_CASE(a_missed_metric_gives_exit_code_4) {
  Dir d;
  miss_a_metric = true;
  BOOST_TEST(run_study("tiny-test-study", d.path.string(), Form::standard, SweepOptions{}) == 4);
  const auto v = nlohmann::json::parse(read(d.path / "verdict.json"));
  BOOST_TEST(v["metrics"][0]["pass"] == false);
  BOOST_TEST(read(d.path / "section.tex").find("\\section{A tiny study}") != std::string::npos);
  miss_a_metric = false;
}

BOOST_AUTO_TEST_CASE(a_name_registered_twice_is_refused) {
  BOOST_CHECK_THROW(register_study({"tiny-test-study", "again", tiny_study, 1001}), std::logic_error);
  BOOST_CHECK_THROW(run_study("no-such-study", "/nonexistent", Form::quick, SweepOptions{}), std::out_of_range);
}

BOOST_AUTO_TEST_CASE(every_shipped_study_is_described_and_in_the_report) {
  const std::string readme = read(fs::path(SPHFLUME_SOURCE_DIR) / "studies/README.md");
  const std::string sections = report_sections_tex("../out/studies");
  std::set<int> places;
  std::size_t shipped = 0;
  for (const auto& [name, d] : registry()) {
    if (name.rfind("tiny-", 0) == 0) continue;  // this test's own studies
    ++shipped;
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST(!d.summary.empty());
      BOOST_TEST(places.insert(d.report_order).second, "report_order " << d.report_order << " taken twice");
      BOOST_TEST(readme.find("| " + name + " |") != std::string::npos, "no row in studies/README.md");
      BOOST_TEST(sections.find("../out/studies/" + name + "/section.tex") != std::string::npos);
    }
  }
  BOOST_TEST(shipped >= 16u);
  // In report order: the wave decay before the open boundary before the stability suite.
  BOOST_TEST(sections.find("/wave-decay/") < sections.find("/open-boundary-type/"));
  BOOST_TEST(sections.find("/open-boundary-type/") < sections.find("/stability/"));
}

BOOST_AUTO_TEST_CASE(a_bare_percent_in_a_caption_is_escaped) {
  // A bare % would comment out "}\end{figure}" and stop the report's LaTeX.
  const auto tex = studies::figure_tex("s", "f", "loses 1 % per wavelength, 2~\\% already escaped");
  BOOST_TEST(tex.find("loses 1 \\% per wavelength, 2~\\% already escaped}\\end{figure}") != std::string::npos);
}

namespace {
// A study with runs: two cases of the demo scene (one repeated) and a reference-tank run.
std::string planned_detail;  // what the study's analysis saw of its planned run
void sweeping_study(const StudyContext& ctx, StudyOutput& out) {
  const std::string scene = std::string(SPHFLUME_SOURCE_DIR) + "/scenes/demo.toml";
  const std::vector<Case> cases{{"short", {"scene.duration_s=2"}}, {"short again", {"scene.duration_s=2"}}};
  const auto res = run_sweep(scene, cases, ctx.sweep);
  planned_detail = res[1].run.health.detail;
  const auto tank = run_reference_of_study(res[0].spec, reference::ReferenceOptions{}, ctx.sweep, "the tank");
  out.verdict.metrics.push_back({"tank", tank.ok ? 1.0 : 0.0, "", 1, tank.ok, ""});
}
const bool registered_sweeping = register_study({"tiny-sweeping-study", "the plan's own test", sweeping_study, 1001});
}  // namespace

BOOST_AUTO_TEST_CASE(a_plan_lists_the_runs_and_runs_nothing) {
  Dir d;
  const auto plan = plan_study("tiny-sweeping-study", Form::standard, SweepOptions{2, (d.path / "cache").string()});
  BOOST_TEST(plan.stopped.empty());
  BOOST_REQUIRE(plan.runs.size() == 2u);  // the repeated case once, and the tank
  BOOST_TEST(plan.runs[0].label == "short");
  BOOST_TEST(!plan.runs[0].cached);
  BOOST_TEST(plan.runs[0].size > 1000u);  // the demo's particles
  // 2 s at the demo's time step (about 2e-4 s): some thousands of steps
  BOOST_TEST(plan.runs[0].steps > 1000.0);
  BOOST_TEST(plan.runs[0].steps < 1e5);
  BOOST_TEST(plan.runs[1].solver == "reference tank");
  BOOST_TEST(plan.runs[1].estimated_s > 0);
  BOOST_TEST(planned_detail == "planned, not run");  // the copy of a planned run is planned too
  BOOST_TEST(!fs::exists(d.path / "cache"));         // nothing run, nothing cached
}
