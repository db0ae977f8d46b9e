// A study's runs on a Slurm cluster (`sphflume study NAME --backend slurm`). The study is planned
// (plan_study: nothing runs), the runs the run cache lacks are submitted as one job array (one
// task a run: `sphflume run` on the run's canonical scene, `--record` writing its run-cache entry
// into the shared run cache), the driver waits on squeue, and then the study runs as it does
// locally: every task's run is read back from the cache, bit for bit what the in-process sweep
// would have made (studies/run_cache.hpp), so its verdict is the same.
//
// On disk, under the work directory (default <run cache>/slurm, on the shared filesystem):
//   <key>/scene.toml   the run's canonical scene (<key>: its run-cache key, which names the task)
//   <key>/job          the array task running it (JOBID_INDEX): a second driver attaches to it
//   <key>/run/         the task's `sphflume run --out` (checkpoint.bin while it runs, summary.json)
//   <key>/log          the task's output, every attempt appended
//   <key>/exit         the exit code of its last attempt; <key>/failures, <key>/interruptions
//   arrays/<stamp>.sh  the array's batch script; arrays/<stamp>.tasks its task list
// Tasks are preemptible: they checkpoint every checkpoint_interval_s of simulated time, are
// submitted with --signal=USR1@warning_s (sphflume run checkpoints and exits 5 on USR1 and TERM)
// and --requeue; a task interrupted so requeues itself, and a requeued or resubmitted task
// resumes from its checkpoint (`sphflume run --resume`, bit-identical). A task that fails
// (exit other than 0, 3 unstable, 5 interrupted; or killed without a word) is resubmitted up to
// max_resubmits times, then reported with its log, and the study is not analysed.
#pragma once
#include <string>
#include <vector>

#include "studies/study.hpp"

namespace studies {

struct SlurmOptions {
  std::string partition, account;
  std::string time_limit;         // sbatch --time (HH:MM:SS, D-HH:MM:SS); empty: the partition's default
  int cpus_per_task = 1;          // the threads of each run (results do not depend on them)
  std::vector<std::string> sbatch_args;  // more sbatch options, each as one argument ("--qos=long")
  std::string executable;         // the sphflume the tasks run; empty: this one (it must be on the shared filesystem)
  std::string work_dir;           // empty: <run cache>/slurm
  double poll_s = 10;             // seconds between squeue polls
  int max_resubmits = 2;          // a failed task is submitted at most 1 + this many times
  int max_interruptions = 50;     // interruptions (time limit, preemption) a task may have
  double warning_s = 120;         // Slurm's USR1 this long before the time limit
  double checkpoint_interval_s = 0;  // simulated seconds; 0: a twentieth of each run's simulated time
};

// One study to run: its name and output directory.
struct StudyToRun {
  std::string name, out_dir;
};
// The studies' runs through Slurm, as one job array (a run two studies share is one task), then
// each study's analysis in the order given (run_study). Returns the worst of their exit codes
// (0 all pass, 4 some miss), or 1 when a task failed beyond its resubmissions (its log is
// named; nothing is analysed). Throws std::runtime_error when Slurm cannot be used (no sbatch,
// a submission refused) or the sweep has no run cache.
int run_studies_on_slurm(const std::vector<StudyToRun>& studies, Form form, const SweepOptions& sweep,
                         const SlurmOptions& slurm);

}  // namespace studies
