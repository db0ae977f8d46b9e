// A study's runs as a Slurm job array (studies/slurm_backend.hpp).
#include "studies/slurm_backend.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "io/atomic_file.hpp"
#include "studies/run_cache.hpp"

namespace studies {

namespace {
namespace fs = std::filesystem;

// A word for the shell, whatever it holds.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Shell {
  int status = -1;  // the command's exit code (-1: it did not run or died of a signal)
  std::string output;  // stdout and stderr
};
Shell shell(const std::string& command) {
  Shell r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) r.output.append(buffer, n);
  const int w = ::pclose(p);
  if (w != -1 && WIFEXITED(w)) r.status = WEXITSTATUS(w);
  return r;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t;
}
int read_count(const fs::path& file) {
  const std::string t = read_text(file);
  try { return t.empty() ? 0 : std::stoi(t); } catch (const std::exception&) { return 0; }
}
std::string tail(const fs::path& file, std::size_t lines) {
  const std::string t = read_text(file);
  std::size_t at = t.size(), seen = 0;
  while (at > 0 && seen <= lines) if (t[--at] == '\n') ++seen;
  return seen > lines ? t.substr(at + 1) : t;
}

// One run the study needs that the run cache lacks.
struct Task {
  std::string label, key, scene, cache_file;
  fs::path dir;
  double checkpoint_interval_s = 0;
  double particle_steps = 0;  // its estimated cost: the array lists the longest first
};

// squeue's view of some arrays: "JOBID_INDEX" -> state, for every task still known to it
// (pending, running, requeued, completing). A job squeue no longer knows has ended.
std::map<std::string, std::string> queue_states(const std::set<std::string>& arrays) {
  std::map<std::string, std::string> states;
  for (const auto& id : arrays) {
    const Shell q = shell("squeue -h -r -j " + quoted(id) + " -o '%i %T'");
    if (q.status != 0) continue;  // "Invalid job id": the array has ended and been purged
    std::istringstream lines(q.output);
    for (std::string task, state; lines >> task >> state;) states[task] = state;
  }
  return states;
}
std::string array_of(const std::string& job) { return job.substr(0, job.find('_')); }

std::string timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%dT%H%M%S", std::gmtime(&t));
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count() % 1000000;
  return std::string(text) + "-" + std::to_string(us);
}

// The batch script of one array: task i runs the i-th line of the task list ("key interval").
std::string batch_script(const std::string& study, std::size_t n, const fs::path& work, const fs::path& tasks,
                         const fs::path& run_cache, const SlurmOptions& o, const std::string& exe,
                         const std::string& stamp) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# sphflume study " << study << ": " << n << " runs, one a task (written by sphflume study --backend slurm)\n"
    << "#SBATCH --job-name=sphflume-" << study << "\n"
    << "#SBATCH --array=0-" << n - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
    << "#SBATCH --signal=USR1@" << static_cast<long>(o.warning_s) << "\n"
    << "#SBATCH --requeue\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << (work / "arrays" / (stamp + "_%a.out")).string() << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.account.empty()) s << "#SBATCH --account=" << o.account << "\n";
  if (!o.time_limit.empty()) s << "#SBATCH --time=" << o.time_limit << "\n";
  for (const auto& a : o.sbatch_args) s << "#SBATCH " << a << "\n";
  const std::string run = "srun --ntasks=1 --cpus-per-task=" + std::to_string(o.cpus_per_task) + " " + quoted(exe) +
                          " run";
  s << "set -u\n"
    << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << quoted(tasks.string()) << ")\n"
    << "key=${line%% *}\n"
    << "interval=${line#* }\n"
    << "dir=" << quoted(work.string()) << "/$key\n"
    << "exec >>\"$dir/log\" 2>&1\n"
    << "echo \"== task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} (job $SLURM_JOB_ID, restart ${SLURM_RESTART_COUNT:-0}) "
       "on $(hostname) at $(date -u +%Y-%m-%dT%H:%M:%SZ)\"\n"
    << "rm -f \"$dir/exit\"\n"
    << "if [ -f \"$dir/run/checkpoint.bin\" ]; then\n"
    << "  " << run << " --resume \"$dir/run\" --threads " << o.cpus_per_task << "\n"
    << "else\n"
    << "  " << run << " \"$dir/scene.toml\" --out \"$dir/run\" --no-figures --no-frames --threads " << o.cpus_per_task
    << " --checkpoint-interval \"$interval\" --record " << quoted(run_cache.string()) << "/\"$key\".json\n"
    << "fi\n"
    << "rc=$?\n"
    << "echo $rc >\"$dir/exit\"\n"
    << "case $rc in\n"
    << "  0|3) exit 0 ;;  # done; 3: the run went unstable, which is a result\n"
    << "  5) echo \"== interrupted (checkpoint written): requeued\"; scontrol requeue \"$SLURM_JOB_ID\" && exit 0; exit 5 ;;\n"
    << "  *) exit $rc ;;\n"
    << "esac\n";
  return s.str();
}

// Submits the tasks as one array; returns its job id.
std::string submit(const std::string& study, const std::vector<Task*>& tasks, const fs::path& work,
                   const fs::path& run_cache, const SlurmOptions& o, const std::string& exe) {
  const std::string stamp = timestamp();
  fs::create_directories(work / "arrays");
  const fs::path list = work / "arrays" / (stamp + ".tasks"), script = work / "arrays" / (stamp + ".sh");
  std::ostringstream lines;
  lines.precision(17);
  for (const Task* t : tasks) lines << t->key << " " << t->checkpoint_interval_s << "\n";
  io::write_text_atomically(list.string(), lines.str());
  io::write_text_atomically(script.string(), batch_script(study, tasks.size(), work, list, run_cache, o, exe, stamp));
  const Shell r = shell("sbatch --parsable " + quoted(script.string()));
  std::string id = r.output.substr(0, r.output.find_first_of(";\n"));
  if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch refused the array (" + script.string() + "): " + r.output);
  for (std::size_t i = 0; i < tasks.size(); ++i)
    io::write_text_atomically((tasks[i]->dir / "job").string(), id + "_" + std::to_string(i) + "\n");
  return id;
}

struct Counts {
  int pending = 0, running = 0, done = 0, ended = 0;
  bool operator!=(const Counts& o) const {
    return pending != o.pending || running != o.running || done != o.done || ended != o.ended;
  }
};
}  // namespace

int run_studies_on_slurm(const std::vector<StudyToRun>& studies, Form form, const SweepOptions& sweep,
                         const SlurmOptions& o) {
  if (studies.empty()) return 0;
  const std::string name = studies.size() == 1 ? studies[0].name : std::to_string(studies.size()) + " studies";
  const std::string job_name = studies.size() == 1 ? studies[0].name : "studies";
  if (sweep.run_cache.empty())
    throw std::runtime_error("the Slurm backend hands runs back through the run cache: give --cache (not --no-cache)");
  if (shell("command -v sbatch && command -v squeue").status != 0)
    throw std::runtime_error("sbatch and squeue are not on PATH: is Slurm installed? (a cluster on this machine: "
                             "tools/slurm-local.sh install && tools/slurm-local.sh start)");
  const fs::path run_cache = fs::absolute(sweep.run_cache);
  const fs::path work = fs::absolute(o.work_dir.empty() ? (run_cache / "slurm") : fs::path(o.work_dir));
  const std::string exe = o.executable.empty() ? fs::read_symlink("/proc/self/exe").string() : fs::absolute(o.executable).string();
  fs::create_directories(work);
  SweepOptions cached = sweep;
  cached.run_cache = run_cache.string();
  for (int round = 1;; ++round) {
    // Every study's plan; a run two studies share (or one study twice) is one task.
    std::vector<Task> tasks;
    std::set<std::string> keys;
    std::vector<std::string> stopped;
    int in_driver = 0;
    for (const auto& study : studies) {
      const SweepPlan plan = plan_study(study.name, form, cached);
      if (!plan.stopped.empty()) stopped.push_back(study.name + ": " + plan.stopped);
      for (const auto& r : plan.runs) {
        if (r.cached) continue;
        if (r.in_driver()) { ++in_driver; continue; }
        Task t{r.label, cache_key_of(r.scene), r.scene, r.cache_file, {}, 0, r.particle_steps};
        if (!keys.insert(t.key).second) continue;
        t.dir = work / t.key;
        t.checkpoint_interval_s = o.checkpoint_interval_s > 0 ? o.checkpoint_interval_s : std::max(r.duration_s / 20, 1e-3);
        tasks.push_back(t);
      }
    }
    if (round == 1 && in_driver > 0)
      std::fprintf(stderr, "slurm: %s: %d runs run in this driver, not as tasks (the reference tank; runs whose "
                           "frames the study draws)\n", name.c_str(), in_driver);
    if (tasks.empty()) {
      for (const auto& why : stopped)
        std::fprintf(stderr, "slurm: the plan of %s stopped early; what it did not list runs in this driver\n", why.c_str());
      break;
    }
    // Attach to the tasks still queued or running (a second driver, or one started again);
    // submit the others, unless they have failed too often.
    std::set<std::string> arrays;
    for (auto& t : tasks) {
      fs::create_directories(t.dir);
      std::ifstream have(t.dir / "scene.toml");
      const std::string text{std::istreambuf_iterator<char>(have), std::istreambuf_iterator<char>()};
      if (text != t.scene) io::write_text_atomically((t.dir / "scene.toml").string(), t.scene);
      const std::string job = read_text(t.dir / "job");
      if (!job.empty()) arrays.insert(array_of(job));
    }
    auto states = queue_states(arrays);
    std::map<std::string, Task*> watched;  // JOBID_INDEX -> task
    std::vector<Task*> to_submit, gave_up;
    for (auto& t : tasks) {
      const std::string job = read_text(t.dir / "job");
      if (!job.empty() && states.count(job)) {
        watched[job] = &t;
        continue;
      }
      if (read_count(t.dir / "failures") > o.max_resubmits || read_count(t.dir / "interruptions") > o.max_interruptions)
        gave_up.push_back(&t);
      else
        to_submit.push_back(&t);
    }
    if (!gave_up.empty()) {
      for (const Task* t : gave_up)
        std::fprintf(stderr, "slurm: %s: run %s failed %d times (submitted at most %d); its log, %s, ends:\n%s\n",
                     name.c_str(), t->label.c_str(), read_count(t->dir / "failures"), 1 + o.max_resubmits,
                     (t->dir / "log").c_str(), tail(t->dir / "log", 15).c_str());
      std::fprintf(stderr, "slurm: %s: not analysed (%zu runs failed); fix and run the study again (the runs done "
                           "are in the run cache; remove %s/<key>/failures to try a run again)\n",
                   name.c_str(), gave_up.size(), work.c_str());
      return 1;
    }
    if (!watched.empty())
      std::fprintf(stderr, "slurm: %s: attached to %zu tasks already queued or running\n", name.c_str(), watched.size());
    if (!to_submit.empty()) {
      // Longest first, as the in-process sweep runs them: the last tasks to end are short ones.
      std::stable_sort(to_submit.begin(), to_submit.end(),
                       [](const Task* a, const Task* b) { return a->particle_steps > b->particle_steps; });
      const std::string id = submit(job_name, to_submit, work, run_cache, o, exe);
      for (std::size_t i = 0; i < to_submit.size(); ++i) watched[id + "_" + std::to_string(i)] = to_submit[i];
      arrays.insert(id);
      std::fprintf(stderr, "slurm: %s: submitted job array %s (%zu tasks, %d CPU%s each; work directory %s)\n",
                   name.c_str(), id.c_str(), to_submit.size(), o.cpus_per_task, o.cpus_per_task == 1 ? "" : "s",
                   work.c_str());
    }
    for (const auto& [job, t] : watched) arrays.insert(array_of(job));
    // Wait: every poll, squeue's states; a task it no longer lists has ended.
    const auto t0 = std::chrono::steady_clock::now();
    Counts last{-1, -1, -1, -1};
    double last_print = -1e9;
    std::set<std::string> done;  // ended with their entry read back (each read once)
    for (;;) {
      states = queue_states(arrays);
      Counts c;
      for (const auto& [job, t] : watched) {
        const auto it = states.find(job);
        if (it == states.end()) { ++c.ended; continue; }
        if (it->second == "RUNNING" || it->second == "COMPLETING") ++c.running;
        else ++c.pending;
      }
      for (const auto& [job, t] : watched) {
        if (states.count(job) || done.count(job)) continue;
        CaseResult entry;
        if (read_cache_entry(t->cache_file, t->scene, entry)) done.insert(job);
      }
      c.done = static_cast<int>(done.size());
      const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (c != last || waited - last_print >= 60) {
        std::fprintf(stderr, "slurm: %s: %d tasks pending, %d running, %d done, %d failed or interrupted (%.0f s)\n",
                     name.c_str(), c.pending, c.running, c.done, c.ended - c.done, waited);
        last = c;
        last_print = waited;
      }
      if (c.ended == static_cast<int>(watched.size())) break;
      std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_s));
    }
    // The tasks that ended without a run-cache entry: interrupted (resumed next round) or failed.
    for (const auto& [job, t] : watched) {
      CaseResult probe;
      if (read_cache_entry(t->cache_file, t->scene, probe)) continue;
      const std::string code = read_text(t->dir / "exit");
      const bool interrupted = code == "5" && fs::exists(t->dir / "run" / "checkpoint.bin");
      const fs::path counter = t->dir / (interrupted ? "interruptions" : "failures");
      io::write_text_atomically(counter.string(), std::to_string(read_count(counter) + 1) + "\n");
      std::fprintf(stderr, "slurm: %s: task %s (%s) %s; %s\n", name.c_str(), job.c_str(), t->label.c_str(),
                   interrupted ? "was interrupted after a checkpoint: it resumes"
                               : ("failed (exit " + (code.empty() ? std::string("unknown: killed?") : code) + ")").c_str(),
                   ("log " + (t->dir / "log").string()).c_str());
    }
  }
  std::fprintf(stderr, "slurm: %s: every task's run is in the run cache; the analysis runs here\n", name.c_str());
  int worst = 0;
  for (const auto& study : studies) {
    std::filesystem::create_directories(study.out_dir);
    const int rc = run_study(study.name, study.out_dir, form, cached);
    worst = rc == 1 || worst == 1 ? 1 : std::max(worst, rc);
  }
  return worst;
}

}  // namespace studies
