#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/outputs.hpp"
#include "studies/study.hpp"

namespace cli {

namespace {
struct StudyArgs {
  std::string name, out, cache = "out/cache/runs";
  std::string sections;
  bool quick = false, full = false, list = false, no_cache = false;
  int jobs = 2;
};
}  // namespace

Action add_study_command(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* s = app.add_subcommand("study", "Run a study of the thesis (a sweep of scenes, its analysis, figures, "
                                            "verdict.json and section.tex in --out); exit 0 all metrics pass, 4 some miss");
  s->add_option("name", a->name, "Study name (see --list)");
  s->add_option("--out", a->out, "Output directory (default out/studies/NAME)");
  auto* q = s->add_flag("--quick", a->quick, "The CI-sized form (shorter flume or fewer runs, coarser)");
  s->add_flag("--full", a->full, "The full form: adds the finest resolutions (hours)")->excludes(q);
  s->add_option("--jobs", a->jobs, "Runs in parallel (default 2); a run left alone takes the cores of finished ones")
      ->check(CLI::Range(1, 64));
  auto* nc = s->add_flag("--no-cache", a->no_cache, "Run every case, neither reading nor writing the run cache");
  s->add_option("--cache", a->cache, "Run cache directory: runs of this build already made by any study are read "
                                     "back, not run again (default out/cache/runs)")->excludes(nc);
  s->add_option("--sections", a->sections, "Write FILE: the report's LaTeX that inputs every registered study's "
                                           "section.tex in report order (make report does), and exit");
  s->add_flag("--list", a->list, "List the studies, one a line: name, then what it reproduces");
  return [a]() -> int {
    const auto& reg = studies::registry();
    if (!a->sections.empty()) {
      // The report is built from report/, so its LaTeX reaches the studies as ../out/studies.
      io::write_text_atomically(a->sections, studies::report_sections_tex("../out/studies"));
      return exit_ok;
    }
    if (a->list || a->name.empty()) {
      // One study a line: its name, then what it reproduces (the name is the first word).
      std::size_t width = 0;
      for (const auto& [name, study] : reg) width = std::max(width, name.size());
      for (const auto& [name, study] : reg)
        std::cout << name << std::string(width + 2 - name.size(), ' ') << study.summary << "\n";
      return a->list ? exit_ok : exit_bad_input;
    }
    const auto it = reg.find(a->name);
    if (it == reg.end()) {
      std::cerr << "sphflume study: no study named '" << a->name << "' (sphflume study --list)\n";
      return exit_bad_input;
    }
    const std::string out = a->out.empty() ? "out/studies/" + a->name : a->out;
    std::filesystem::create_directories(out);
    const studies::SweepOptions sweep{a->jobs, a->no_cache ? "" : a->cache};
    const studies::Form form = a->quick ? studies::Form::quick : a->full ? studies::Form::full : studies::Form::standard;
    return studies::run_study(a->name, out, form, sweep);
  };
}

}  // namespace cli
