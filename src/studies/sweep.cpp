// The sweep: a study's runs, run in-process (studies/sweep.hpp).
#include "studies/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "flume/calibration.hpp"
#include "flume/flume.hpp"
#include "io/checkpoint.hpp"
#include "io/outputs.hpp"
#include "io/scene.hpp"
#include "studies/run_cache.hpp"

namespace studies {

namespace {
struct Recorder : flume::RunObserver {
  CaseResult* r;
  std::size_t index;
  const FrameHook* hook;
  const std::atomic<int>* running;  // runs in progress in the sweep
  int cores;
  int threads = 0;
  Recorder(CaseResult* res, std::size_t k, const FrameHook* h, const std::atomic<int>* run, int c)
      : r(res), index(k), hook(h), running(run), cores(c) { share_cores(); }
  // This run's share of the cores, re-read as the sweep's other runs finish (on this run's thread).
  void share_cores() {
    const int t = std::max(1, cores / std::max(1, running->load()));
    if (t != threads) { omp_set_num_threads(t); threads = t; }
  }
  void on_progress(const flume::Flume&, double, double) override { share_cores(); }
  void on_frame(const flume::Flume& f, int frame) override {
    if (*hook) (*hook)(index, f, frame);
  }
  void on_gauges(const flume::GaugeSample& s) override {
    r->eta.resize(s.eta.size());
    r->t.push_back(s.t);
    for (std::size_t k = 0; k < s.eta.size(); ++k) r->eta[k].push_back(s.eta[k]);
    r->probe.resize(s.probes.size());
    for (std::size_t k = 0; k < s.probes.size(); ++k) r->probe[k].push_back(s.probes[k]);
    r->runup.resize(s.runup.size());
    for (std::size_t k = 0; k < s.runup.size(); ++k) r->runup[k].push_back(s.runup[k]);
    r->x_max.push_back(s.fluid_front_x);
  }
  void on_energy(const flume::EnergySample& e) override {
    r->energy_t.push_back(e.t);
    r->energy.push_back(e.total());
    r->wall_work.push_back(e.wall_work_J);
    r->wall_exchange.push_back(e.wall_exchange_J);
  }
};
}  // namespace

namespace {
// A run's steps, estimated before it runs: its settling and duration over the initial time-step bound.
double estimated_steps(const flume::FlumeSpec& spec, const flume::Flume& fl) {
  return (spec.duration_s + spec.settle_s) / std::max(fl.solver().time_step_bound().dt, 1e-12);
}

// A case repeated within a sweep gets the result of its first occurrence, under its own label.
void copy_repeated(std::vector<CaseResult>& out, const std::vector<std::size_t>& copy_of) {
  for (std::size_t k = 0; k < out.size(); ++k)
    if (copy_of[k] != k) {
      const Case c = out[k].c;
      out[k] = out[copy_of[k]];
      out[k].c = c;
    }
}
}  // namespace

std::vector<CaseResult> run_sweep(const std::string& base, const std::vector<Case>& cases, const SweepOptions& options,
                                  const FrameHook& on_frame) {
  const int jobs = options.jobs;
  std::vector<CaseResult> out(cases.size());
  std::vector<std::string> scene(cases.size()), cache_file(cases.size());
  std::vector<std::size_t> copy_of(cases.size());
  std::vector<bool> done(cases.size(), false);
  const bool caching = !options.run_cache.empty();
  std::map<std::string, std::size_t> first_with;
  // Parse every scene first: a bad override fails before any compute is spent.
  for (std::size_t k = 0; k < cases.size(); ++k) {
    out[k].c = cases[k];
    const std::string& file = cases[k].scene.empty() ? base : cases[k].scene;
    auto sets = cases[k].overrides;
    std::ostringstream frames;
    frames.precision(17);
    frames << "output.frame_interval_s=" << (on_frame ? cases[k].frame_interval_s : 0.0);
    sets.push_back(frames.str());
    out[k].spec = io::load_scene(file, sets);
    copy_of[k] = k;
    const bool hooked = on_frame && cases[k].frame_interval_s > 0;
    if (hooked) continue;
    scene[k] = io::canonical_scene(file, sets);
    if (scene[k].empty()) continue;
    const auto [it, fresh] = first_with.emplace(scene[k], k);
    if (!fresh) { copy_of[k] = it->second; done[k] = true; continue; }
    if (!caching) continue;
    cache_file[k] = cache_file_of(options.run_cache, scene[k]);
    if (read_cache_entry(cache_file[k], scene[k], out[k])) {
      done[k] = true;
      std::fprintf(stderr, "  %-40s %7zu particles %8ld steps %8.1f s  %s (cached: %s)\n", out[k].c.label.c_str(),
                   out[k].particles, out[k].run.steps, out[k].run.wall_time_s,
                   out[k].run.health.ok ? "ok" : "UNSTABLE", cache_file[k].c_str());
    }
  }
  if (options.plan) {
    for (std::size_t k = 0; k < cases.size(); ++k) {
      if (copy_of[k] != k) continue;
      PlannedRun p;
      p.label = out[k].c.label;
      p.solver = "SPH, " + (out[k].spec.preset.empty() ? std::string("custom") : out[k].spec.preset);
      p.cached = done[k];
      p.duration_s = out[k].spec.duration_s;
      if (done[k]) {
        p.size = out[k].particles;
        p.steps = static_cast<double>(out[k].run.steps + out[k].run.settle_steps);
        p.wall_time_s = out[k].run.wall_time_s;
      } else {
        const flume::Flume fl(out[k].spec);
        p.size = fl.fluid_count() + fl.wall_count();
        p.steps = estimated_steps(out[k].spec, fl);
        p.scene = scene[k];
        p.cache_file = cache_file[k];
        if (p.cache_file.empty()) p.scene.clear();  // no run cache: nothing a task could hand back
        out[k].run.health.ok = false;
        out[k].run.health.detail = "planned, not run";
      }
      p.particle_steps = static_cast<double>(p.size) * p.steps;
      options.plan->runs.push_back(p);
    }
    copy_repeated(out, copy_of);
    return out;
  }
  // Longest runs first (cost ~ particles x steps, steps from the initial time-step bound), so the
  // last runs to finish are short ones; and a run left alone takes the cores its finished
  // neighbours gave up (results do not depend on the thread count: determinism test).
  std::vector<std::size_t> order;
  std::vector<double> cost(cases.size(), 0.0);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (done[k]) continue;
    order.push_back(k);
    const flume::Flume fl(out[k].spec);
    cost[k] = static_cast<double>(fl.fluid_count() + fl.wall_count()) * estimated_steps(out[k].spec, fl);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  const int cores = std::max(1, jobs > 1 ? jobs : omp_get_max_threads());
  std::atomic<std::size_t> next{0};
  std::atomic<int> running{0};
  std::mutex print;
  auto worker = [&]() {
    for (std::size_t q = next++; q < order.size(); q = next++) {
      const std::size_t k = order[q];
      ++running;
      CaseResult& r = out[k];
      Recorder rec(&r, k, &on_frame, &running, cores);
      if (r.spec.wavemaker.target) {
        // A calibrated paddle (flume/calibration.hpp): its short runs first, on this run's cores.
        const flume::Calibration cal = flume::calibrate_stroke(r.spec);
        if (cal.failure.empty()) r.spec = flume::with_calibrated_stroke(r.spec, cal);
        else std::fprintf(stderr, "  warning: %s: %s; run with the scene's stroke\n", r.c.label.c_str(), cal.failure.c_str());
      }
      flume::Flume fl(r.spec);
      r.run = flume::run(fl, flume::schedule_of(r.spec), rec);
      --running;
      r.particles = fl.fluid_count() + fl.wall_count();
      r.max_density_deviation = fl.solver().max_density_deviation_seen();
      r.runup_settled = fl.runup_zeros();
      r.particles_outside_tank = fl.fluid_outside_tank();
      r.particle_steps = static_cast<double>(r.particles) * (r.run.steps + r.run.settle_steps);
      if (!cache_file[k].empty()) {
        try {
          std::filesystem::create_directories(options.run_cache);
          write_cache_entry(cache_file[k], r, scene[k]);
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(print);
          std::fprintf(stderr, "  warning: run not cached (%s)\n", e.what());
        }
      }
      std::lock_guard<std::mutex> lock(print);
      std::fprintf(stderr, "  %-40s %7zu particles %8ld steps %8.1f s  %s\n", r.c.label.c_str(), r.particles,
                   r.run.steps, r.run.wall_time_s, r.run.health.ok ? "ok" : ("UNSTABLE: " + r.run.health.detail).c_str());
    }
  };
  std::vector<std::thread> pool;
  const int workers = std::min<int>(std::max(1, jobs), static_cast<int>(std::max<std::size_t>(1, order.size())));
  for (int j = 0; j < workers; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  copy_repeated(out, copy_of);
  return out;
}

std::map<std::string, double> measured_rates(const std::string& run_cache) {
  std::map<std::string, std::pair<double, double>> sums;  // preset: particle-steps, seconds
  std::error_code ec;
  if (run_cache.empty() || !std::filesystem::is_directory(run_cache, ec)) return {};
  for (const auto& entry : std::filesystem::directory_iterator(run_cache, ec)) {
    if (entry.path().extension() != ".json") continue;
    try {
      std::ifstream in(entry.path());
      const auto j = nlohmann::json::parse(in);
      const double ps = j.at("particle_steps"), wall = j.at("wall_time_s");
      if (!(wall > 0)) continue;
      const std::string scene = j.at("scene");
      const std::string key = "preset = \"";
      const auto at = scene.find(key);
      const std::string preset = at == std::string::npos ? "custom" : scene.substr(at + key.size(), scene.find('"', at + key.size()) - at - key.size());
      for (const std::string& k : {preset, std::string()}) { sums[k].first += ps; sums[k].second += wall; }
    } catch (const std::exception&) {
      continue;  // not a cached run: ignored
    }
  }
  std::map<std::string, double> rates;
  for (const auto& [k, v] : sums) rates[k] = v.first / v.second;
  return rates;
}

reference::ReferenceRun run_reference_of_study(const flume::FlumeSpec& spec, const reference::ReferenceOptions& options,
                                               const SweepOptions& sweep, const std::string& label) {
  if (!sweep.plan) return reference::run_reference(spec, options);
  reference::ReferenceOptions only = options;
  only.plan_only = true;
  const auto planned = reference::run_reference(spec, only);
  PlannedRun p;
  p.label = label;
  p.solver = "reference tank";
  p.size = static_cast<std::size_t>((planned.cells + 1) * (planned.layers + 1));
  p.steps = static_cast<double>(planned.planned_steps);
  p.estimated_s = reference::estimated_wall_time_s(planned);
  sweep.plan->runs.push_back(p);
  return planned;
}

}  // namespace studies
