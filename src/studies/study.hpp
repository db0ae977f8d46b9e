// The study skeleton. A study is one file under src/studies/ that registers itself
// (register_study: its name, a line saying what it reproduces, and its run function). Its run
// function runs its sweep (studies/sweep.hpp) in the form asked for, analyses each run and
// declares what it found into a StudyOutput: metrics (value, reference, tolerance, pass) and
// findings, CSV tables, figures (io::Figure) and the body of its report section. The one
// runner, run_study, times it and writes everything under out/studies/<name>/ (studies/README.md):
// the CSV files, the figures (PNG + PDF), section.tex and verdict.json, each atomically.
#pragma once
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/figure.hpp"
#include "io/tex.hpp"
#include "studies/sweep.hpp"

namespace studies {

struct Metric {
  std::string name;
  double value;
  std::string reference;  // what it is compared with
  double tolerance;       // the bound it must meet
  bool pass;
  std::string unit;
};

// The form a study runs in: quick (CI-sized, `--quick`), standard (what `make studies` runs:
// the thesis's resolutions and one finer production resolution) or full (adds the finest
// resolutions: `--full`, `make studies FULL=1`).
enum class Form { quick, standard, full };
const char* form_name(Form f);

struct Verdict {
  std::string study;
  double wall_time_s = 0;
  double particle_steps = 0;
  std::vector<Metric> metrics;
  std::vector<std::string> findings;
  Form form = Form::standard;
  nlohmann::json to_json() const;
};

// Where and how a study runs.
struct StudyContext {
  std::string dir;  // its output directory (files a study writes itself, such as frames, go here)
  Form form = Form::standard;
  SweepOptions sweep;
};

// What a study declares; the runner writes it.
class StudyOutput {
 public:
  StudyOutput(const std::string& study, Form form);

  Verdict verdict;  // study and form set; the study adds metrics, findings and particle_steps

  // The report section: the runner writes "\section{title}\label{sec:<study>}", then the
  // body, then the findings as a list. The body is LaTeX, three significant digits by default.
  std::string section_title;
  std::ostream& section() { return section_; }

  // A text file of the study's directory (a CSV table, runs.json; name relative to the
  // directory), written by the runner. Asking for the same name again continues the file.
  std::ostream& file(const std::string& name);

  // A figure, drawn by the runner. With a caption it is also placed in the section's body here,
  // as studies/<study>/<stem>.pdf at the figure's report_width.
  void figure(io::Figure f);
  // A scene as built (`make previews` draws out/previews/<name>.pdf), placed in the body here
  // when it has been drawn.
  void preview(const std::string& name, const std::string& caption);

  // The runner's view.
  const std::vector<std::pair<std::string, std::unique_ptr<std::ostringstream>>>& files() const { return files_; }
  const std::vector<io::Figure>& figures() const { return figures_; }
  std::string section_tex() const;  // the whole section.tex

 private:
  std::ostringstream section_;
  std::vector<std::pair<std::string, std::unique_ptr<std::ostringstream>>> files_;
  std::vector<io::Figure> figures_;
};

using StudyFn = void (*)(const StudyContext&, StudyOutput&);

struct StudyDefinition {
  std::string name;     // its folder under out/studies/ and its make target (make study-<name>)
  std::string summary;  // one line: what it reproduces (sphflume study --list)
  StudyFn run;
  int report_order;     // where its section goes in the report (the thesis's order: lower first)
};

// Adds a study to the registry; a study file calls it once, at namespace scope:
//   const bool registered = register_study({"wave-decay", "...", run});
// Throws std::logic_error for a name registered twice.
bool register_study(const StudyDefinition& definition);
const std::map<std::string, StudyDefinition>& registry();

// The report's study part: for every registered study in report order, its section.tex
// (under studies_dir, as the report's LaTeX reaches it) where it has run.
std::string report_sections_tex(const std::string& studies_dir);

// The one runner: runs the registered study `name` into out_dir in the given form, times it
// (the verdict's wall_time_s is set here, nowhere else), writes its files and verdict.json, and
// returns the process exit code: 0 when every metric passes, 4 when some miss (the study ran;
// its verdict says what missed). Throws std::out_of_range for an unknown name.
int run_study(const std::string& name, const std::string& out_dir, Form form, const SweepOptions& sweep);

// `sphflume study NAME --plan`: the study's function run with a plan in its sweep options, so
// that nothing is run and nothing written (its files go nowhere, a scratch directory is removed);
// returns the runs it would start (studies/sweep.hpp, SweepPlan). Throws std::out_of_range for
// an unknown name.
SweepPlan plan_study(const std::string& name, Form form, const SweepOptions& sweep);

// LaTeX for the sections: any text, escaped (io/tex.hpp).
using io::tex_escape;
// v with `digits` digits after the point (for reference texts and figure curves).
std::string fixed(double v, int digits);
// A figure of the report: \includegraphics of studies/<study>/<stem>.pdf with its caption.
std::string figure_tex(const std::string& study, const std::string& stem, const std::string& caption, double width = 0.85);

}  // namespace studies
