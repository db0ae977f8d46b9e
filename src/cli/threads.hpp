// How many threads a run may use: no more than the CPUs this process is allowed to run on,
// and by default no more than those of them that are idle when it starts.
#pragma once

namespace cli {

// The CPUs in this process's affinity mask (sched_getaffinity): what Slurm, taskset, cgroup
// cpusets and containers leave it, which may be fewer than the machine has.
int cpus_available();

// Of those, the ones that were idle at least half of a short sample (100 ms of /proc/stat):
// the others are busy with other work. All of them when /proc/stat cannot be read.
int cpus_idle();

// The threads for a run. `requested` > 0 (--threads): that many, capped at cpus_available()
// with a warning (more threads than CPUs only wait on each other: one step of the demo took
// 120 s with 1000 threads on 2 cores), and a warning when some of those CPUs are busy.
// `requested` = 0: OMP_NUM_THREADS if set, else the idle CPUs available (at least 1): an
// OpenMP thread that shares its core with another process makes every other thread wait at
// each of the step's barriers (docs/performance.md, "Threads on a busy machine": 2 threads
// with one core busy took 3 to 5 times as long as 1). Sets OpenMP's thread count, returns it.
int usable_threads(int requested);

}  // namespace cli
