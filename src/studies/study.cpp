#include "studies/study.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>

#include "io/outputs.hpp"
#include "io/scene.hpp"

namespace studies {

const char* form_name(Form f) { return f == Form::quick ? "quick" : f == Form::full ? "full" : "standard"; }

nlohmann::json Verdict::to_json() const {
  nlohmann::json m = nlohmann::json::array();
  for (const auto& x : metrics)
    m.push_back({{"name", x.name}, {"value", x.value}, {"reference", x.reference}, {"tolerance", x.tolerance},
                 {"pass", x.pass}, {"unit", x.unit}});
  return {{"study", study}, {"form", form_name(form)}, {"quick", form == Form::quick}, {"wall_time_s", wall_time_s}, {"particle_steps", particle_steps},
          {"metrics", m}, {"findings", findings}};
}

namespace {
struct Recorder : flume::RunObserver {
  CaseResult* r;
  std::size_t index;
  const FrameHook* hook;
  Recorder(CaseResult* res, std::size_t k, const FrameHook* h) : r(res), index(k), hook(h) {}
  void on_frame(const flume::Flume& f, int frame) override {
    if (*hook) (*hook)(index, f, frame);
  }
  void on_gauges(const flume::Flume& f) override {
    const auto e = f.gauge_elevations();
    r->eta.resize(e.size());
    r->t.push_back(f.solver().time());
    for (std::size_t k = 0; k < e.size(); ++k) r->eta[k].push_back(e[k]);
  }
};
}  // namespace

std::vector<CaseResult> run_sweep(const std::string& base, const std::vector<Case>& cases, int jobs, const FrameHook& on_frame) {
  std::vector<CaseResult> out(cases.size());
  // Parse every scene first: a bad override fails before any compute is spent.
  for (std::size_t k = 0; k < cases.size(); ++k) {
    out[k].c = cases[k];
    auto sets = cases[k].overrides;
    std::ostringstream frames;
    frames.precision(17);
    frames << "output.frame_interval_s=" << (on_frame ? cases[k].frame_interval_s : 0.0);
    sets.push_back(frames.str());
    out[k].spec = io::load_scene(base, sets);
  }
  std::atomic<std::size_t> next{0};
  std::mutex print;
  const int threads_each = jobs > 1 ? 1 : omp_get_max_threads();
  auto worker = [&]() {
    omp_set_num_threads(threads_each);
    for (std::size_t k = next++; k < cases.size(); k = next++) {
      CaseResult& r = out[k];
      flume::Flume fl(r.spec);
      Recorder rec(&r, k, &on_frame);
      r.run = flume::run(fl, flume::schedule_of(r.spec), rec);
      r.particles = fl.fluid_count() + fl.wall_count();
      r.particle_steps = static_cast<double>(r.particles) * (r.run.steps + r.run.settle_steps);
      std::lock_guard<std::mutex> lock(print);
      std::fprintf(stderr, "  %-40s %7zu particles %8ld steps %8.1f s  %s\n", r.c.label.c_str(), r.particles,
                   r.run.steps, r.run.wall_time_s, r.run.health.ok ? "ok" : ("UNSTABLE: " + r.run.health.detail).c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return out;
}

int write_verdict(const std::string& dir, const Verdict& v) {
  io::write_text_atomically(dir + "/verdict.json", v.to_json().dump(2) + "\n");
  bool all = true;
  for (const auto& m : v.metrics) all = all && m.pass;
  std::fprintf(stderr, "%s: %zu metrics, %s; %.0f s\n", v.study.c_str(), v.metrics.size(),
               all ? "all pass" : "some miss (see verdict.json)", v.wall_time_s);
  for (const auto& m : v.metrics)
    std::fprintf(stderr, "  %-4s %-60s %10.4g %s (tolerance %g, %s)\n", m.pass ? "PASS" : "MISS", m.name.c_str(), m.value,
                 m.unit.c_str(), m.tolerance, m.reference.c_str());
  return all ? 0 : 4;
}

std::string tex_escape(const std::string& s) {
  std::string e;
  for (char ch : s) {
    if (ch == '%' || ch == '&' || ch == '#' || ch == '_') e += '\\';
    e += ch;
  }
  return e;
}

std::string findings_tex(const std::vector<std::string>& findings) {
  std::string t = "\\begin{itemize}\n";
  for (const auto& f : findings) t += "\\item " + tex_escape(f) + "\n";
  return t + "\\end{itemize}\n";
}

}  // namespace studies
