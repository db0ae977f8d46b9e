#include "cli/threads.hpp"

#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

namespace cli {
namespace {
cpu_set_t affinity_mask() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof mask, &mask) != 0)
    for (int c = 0; c < omp_get_num_procs(); ++c) CPU_SET(c, &mask);
  return mask;
}

// Per CPU: {idle, total} jiffies so far (/proc/stat: "cpuN user nice system idle iowait ...").
std::map<int, std::pair<long long, long long>> cpu_times() {
  std::map<int, std::pair<long long, long long>> out;
  std::ifstream in("/proc/stat");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') continue;
    std::istringstream s(line.substr(3));
    int cpu = 0;
    s >> cpu;
    long long v = 0, total = 0, idle = 0;
    for (int field = 0; s >> v; ++field) {
      total += v;
      if (field == 3 || field == 4) idle += v;  // idle, iowait
    }
    out[cpu] = {idle, total};
  }
  return out;
}
}  // namespace

int cpus_available() {
  cpu_set_t mask = affinity_mask();
  return std::max(1, CPU_COUNT(&mask));
}

int cpus_idle() {
  cpu_set_t mask = affinity_mask();
  const auto before = cpu_times();
  if (before.empty()) return cpus_available();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto after = cpu_times();
  int idle = 0;
  for (const auto& [cpu, t] : after) {
    if (!CPU_ISSET(cpu, &mask) || !before.count(cpu)) continue;
    const long long d_idle = t.first - before.at(cpu).first, d_total = t.second - before.at(cpu).second;
    if (d_total <= 0 || 2 * d_idle >= d_total) ++idle;
  }
  return idle;
}

int usable_threads(int requested) {
  const int cpus = cpus_available();
  int threads = 0;
  if (requested > 0) {
    threads = std::min(requested, cpus);
    if (requested > cpus)
      std::cerr << "sphflume: warning: --threads " << requested << " is more than the " << cpus
                << " CPU(s) this process may use (its affinity mask); using " << cpus << "\n";
    if (threads > 1)
      if (const int idle = cpus_idle(); idle < threads)
        std::cerr << "sphflume: warning: " << cpus - idle << " of the " << cpus << " CPU(s) this process may use "
                  << (cpus - idle == 1 ? "is" : "are") << " busy with other work; " << threads
                  << " threads will wait on each other at every step (--threads " << std::max(1, idle)
                  << " or OMP_WAIT_POLICY=passive is faster then)\n";
  } else if (const char* env = std::getenv("OMP_NUM_THREADS"); env && *env) {
    threads = std::clamp(omp_get_max_threads(), 1, cpus);
    if (omp_get_max_threads() > cpus)
      std::cerr << "sphflume: warning: OMP_NUM_THREADS = " << omp_get_max_threads() << " is more than the " << cpus
                << " CPU(s) this process may use; using " << cpus << "\n";
  } else {
    threads = cpus > 1 ? std::max(1, cpus_idle()) : 1;
    if (threads < cpus)
      std::cerr << "sphflume: " << cpus - threads << " of the " << cpus << " CPU(s) this process may use "
                << (cpus - threads == 1 ? "is" : "are") << " busy with other work: using " << threads
                << " thread(s) (--threads N to choose)\n";
  }
  omp_set_num_threads(threads);
  return threads;
}

}  // namespace cli
