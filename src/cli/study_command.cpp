#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/outputs.hpp"
#include "studies/slurm_backend.hpp"
#include "studies/study.hpp"

namespace cli {

namespace {
struct StudyArgs {
  std::string name, out, cache = "out/cache/runs";
  std::string sections;
  bool quick = false, full = false, list = false, no_cache = false, plan = false;
  int jobs = 2;
  std::string backend = "local";
  studies::SlurmOptions slurm;
};
// The plan of one study, printed: its runs, cached or not, and what the uncached ones cost
// (SPH: particle-steps over the measured rate of their preset; the tank: from its grid).
// Returns the estimated core-seconds still to run.
double print_plan(const std::string& name, studies::Form form, const studies::SweepPlan& plan,
                  const std::map<std::string, double>& rates) {
  double to_run = 0, cached_s = 0;
  int cached = 0;
  std::printf("%s (%s form): %zu runs\n", name.c_str(), studies::form_name(form), plan.runs.size());
  std::printf("  %-58s %-16s %10s %10s %8s %9s  %s\n", "run", "solver", "size", "steps", "cached", "core-h",
              "on a cluster");
  for (const auto& r : plan.runs) {
    double seconds = r.wall_time_s;
    if (!r.cached) {
      if (r.estimated_s > 0) {
        seconds = r.estimated_s;
      } else {
        const std::string preset = r.solver.rfind("SPH, ", 0) == 0 ? r.solver.substr(5) : "";
        const auto it = rates.count(preset) ? rates.find(preset) : rates.find("");
        seconds = r.particle_steps / (it != rates.end() ? it->second : studies::default_particle_steps_per_s);
      }
      to_run += seconds;
    } else {
      ++cached;
      cached_s += seconds;
    }
    std::printf("  %-58s %-16s %10zu %10.3g %8s %9.3f  %s\n", r.label.substr(0, 58).c_str(), r.solver.substr(0, 16).c_str(),
                r.size, r.steps, r.cached ? "yes" : "no", seconds / 3600,
                r.cached ? "-" : r.in_driver() ? "driver" : "array task");
  }
  std::printf("  to run: %.2f core-hours (%zu runs); in the run cache: %d runs (%.2f core-hours when they ran)\n",
              to_run / 3600, plan.runs.size() - cached, cached, cached_s / 3600);
  if (!plan.stopped.empty())
    std::printf("  the plan stopped early (runs after this are not listed): %s\n", plan.stopped.c_str());
  return to_run;
}
}  // namespace

Action add_study_command(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* s = app.add_subcommand("study", "Run a study of the thesis (a sweep of scenes, its analysis, figures, "
                                            "verdict.json and section.tex in --out); exit 0 all metrics pass, 4 some miss");
  s->add_option("name", a->name, "Study name (see --list); all: every study (with --plan, or --backend slurm: one "
                                 "job array for all their runs, each study's output under --out, default out/studies)");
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
  s->add_flag("--plan", a->plan,
              "Run nothing: list the runs the study (or `all`) would start, which the run cache already holds, "
              "and the core-hours of the rest (SPH: particle-steps over the rate measured in the run cache for "
              "their preset; the reference tank: from its grid)");
  s->add_option("--backend", a->backend,
                 "Where the runs run: local (default; in this process, --jobs at a time) or slurm (the runs the run "
                 "cache lacks as one Slurm job array, one task a run writing into the run cache, which must be on a "
                 "filesystem the nodes share; this process waits, then analyses as locally)")
      ->check(CLI::IsMember({"local", "slurm"}));
  s->add_option("--partition", a->slurm.partition, "Slurm: the partition (sbatch --partition)");
  s->add_option("--account", a->slurm.account, "Slurm: the account (sbatch --account)");
  s->add_option("--time", a->slurm.time_limit, "Slurm: each task's time limit, HH:MM:SS or D-HH:MM:SS (sbatch --time); "
                                               "a task stopped by it resumes from its checkpoint when requeued");
  s->add_option("--cpus-per-task", a->slurm.cpus_per_task, "Slurm: CPUs (threads) of each run (default 1)")
      ->check(CLI::Range(1, 1024));
  s->add_option("--sbatch-arg", a->slurm.sbatch_args, "Slurm: another sbatch option, as one argument "
                                                      "(--sbatch-arg=--qos=long; repeatable)")
      ->allow_extra_args(false);
  s->add_option("--poll", a->slurm.poll_s, "Slurm: seconds between squeue polls (default 10)")->check(CLI::Range(0.1, 3600.0));
  s->add_option("--max-resubmits", a->slurm.max_resubmits, "Slurm: a failed task is submitted again at most this "
                                                           "many times (default 2), then reported with its log")
      ->check(CLI::Range(0, 100));
  s->add_option("--checkpoint-interval", a->slurm.checkpoint_interval_s,
                "Slurm: simulated seconds between a task's checkpoints (default: a twentieth of its run)")
      ->check(CLI::PositiveNumber);
  s->footer(
      "Exit codes: 0 every metric passes, 4 some miss, 1 an error (with --backend slurm: a task failed\n"
      "beyond its resubmissions; its log is named), 2 bad arguments.\n"
      "--backend slurm: a second invocation while the array runs attaches to it; a driver stopped and\n"
      "started again picks up where it was. Tasks checkpoint, get USR1 before their time limit\n"
      "(sbatch --signal), requeue themselves and resume bit for bit. The reference tank's runs and runs\n"
      "whose frames a study draws run in the driver (--plan says which). See README, \"On a cluster\".");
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
    const studies::Form form = a->quick ? studies::Form::quick : a->full ? studies::Form::full : studies::Form::standard;
    if (a->plan) {
      const studies::SweepOptions sweep{a->jobs, a->no_cache ? "" : a->cache};
      const auto rates = studies::measured_rates(sweep.run_cache);
      std::vector<std::string> names;
      if (a->name == "all")
        for (const auto& [name, study] : reg) names.push_back(name);
      else if (reg.count(a->name))
        names.push_back(a->name);
      else {
        std::cerr << "sphflume study: no study named '" << a->name << "' (sphflume study --list; --plan also takes all)\n";
        return exit_bad_input;
      }
      double total = 0;
      for (const auto& n : names) total += print_plan(n, form, studies::plan_study(n, form, sweep), rates);
      const auto all = rates.find("");
      std::printf("rate: %s\n", all == rates.end() ? "no runs in the run cache; the default" : "measured in the run cache");
      for (const auto& [preset, rate] : rates)
        if (!preset.empty()) std::printf("  %-10s %.3g particle-steps per second\n", preset.c_str(), rate);
      if (names.size() > 1) std::printf("all: %.2f core-hours to run\n", total / 3600);
      return exit_ok;
    }
    const studies::SweepOptions sweep{a->jobs, a->no_cache ? "" : a->cache};
    // The Slurm backend: the study, or every study (accuracy-cost last: it reads the others'
    // runs.json) under --out (default out/studies).
    std::vector<studies::StudyToRun> on_slurm;
    if (a->backend == "slurm" && a->name == "all") {
      const std::string root = a->out.empty() ? "out/studies" : a->out;
      for (const auto& [name, study] : reg)
        if (name != "accuracy-cost") on_slurm.push_back({name, root + "/" + name});
      if (reg.count("accuracy-cost")) on_slurm.push_back({"accuracy-cost", root + "/accuracy-cost"});
    }
    if (on_slurm.empty()) {
      if (!reg.count(a->name)) {
        std::cerr << "sphflume study: no study named '" << a->name << "' (sphflume study --list)\n";
        return exit_bad_input;
      }
      const std::string out = a->out.empty() ? "out/studies/" + a->name : a->out;
      std::filesystem::create_directories(out);
      if (a->backend != "slurm") return studies::run_study(a->name, out, form, sweep);
      on_slurm.push_back({a->name, out});
    }
    try {
      return studies::run_studies_on_slurm(on_slurm, form, sweep, a->slurm);
    } catch (const std::runtime_error& e) {
      std::cerr << "sphflume study --backend slurm: " << e.what() << "\n";
      return exit_error;
    }
  };
}

}  // namespace cli
