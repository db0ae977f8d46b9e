// A study's runs: a sweep of scenes run in-process (independent runs in parallel, one thread
// each; the cores of finished runs go to those still running), with the run cache.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flume/flume_spec.hpp"
#include "flume/simulation.hpp"
#include "reference/reference_run.hpp"

namespace studies {

// One run of a sweep: a label and the --set overrides applied to the base scene.
struct Case {
  std::string label;
  std::vector<std::string> overrides;
  double frame_interval_s = 0;  // > 0: the sweep's frame hook sees the flume at these times
  std::string scene = {};       // this case's base scene; empty: the sweep's
};

struct CaseResult {
  Case c;
  flume::FlumeSpec spec;
  flume::RunResult run;
  std::vector<double> t;                 // gauge times
  std::vector<std::vector<double>> eta;  // per gauge
  std::vector<std::vector<double>> probe;  // per probe reading (u, v, p of each probe), at the gauge times
  std::vector<std::vector<double>> runup;  // per run-up gauge, above its zero, at the gauge times [m]
  std::vector<double> runup_settled;       // per run-up gauge, its reading on the settled water above the still level [m]
  std::vector<double> x_max;             // the fluid's largest x at the gauge times (a dam break's front) [m]
  std::vector<double> energy_t, energy;  // total energy (kinetic + potential + elastic) at the energy times [J/m]
  std::vector<double> wall_work;         // the paddle's work on the water since t = 0, at the same times [J/m]
  std::vector<double> wall_exchange;     // the dummy walls' pressure exchange since t = 0 (Solver::wall_exchange) [J/m]
  double max_density_deviation = 0;      // max |rho/rho0 - 1| over the run
  long particles_outside_tank = 0;       // fluid particles outside the tank at the end (left it, or lost)
  std::size_t particles = 0;             // fluid + wall
  double particle_steps = 0;
};

// A study's runs as planned, not run (`sphflume study --plan`). With a plan in its options a
// sweep runs nothing: it lists every run it would start, returns those the run cache holds as
// they are and every other one as planned (health not ok, detail "planned, not run"), so the
// study's analysis goes on to its next sweep and lists those too. The study's reference-tank
// runs (run_reference_of_study) are listed the same way.
struct PlannedRun {
  std::string label;
  std::string solver;       // "SPH, <preset>" or "reference tank"
  std::size_t size = 0;     // particles (SPH) or grid nodes (reference tank)
  double steps = 0;         // cached: as run; else estimated (duration / the initial time-step bound)
  bool cached = false;
  double wall_time_s = 0;   // cached: as measured; else 0
  double particle_steps = 0;
  double estimated_s = 0;   // the reference tank's one-core estimate from its grid (SPH: 0, the rate decides)
  // Where it would run on a batch system (studies/slurm_backend.hpp): an SPH run the run cache
  // can key (scene: its canonical scene, cache_file: its entry) runs as a task; the others (the
  // reference tank, runs whose frames a study draws, scenes reading a trajectory) in the driver.
  std::string scene, cache_file;
  double duration_s = 0;    // simulated time after settling (checkpoints come in it)
  bool in_driver() const { return scene.empty(); }
};
struct SweepPlan {
  std::vector<PlannedRun> runs;
  std::string stopped;  // the study's analysis stopped here (its later runs are not listed)
};

// The SPH's measured cost on this machine: particle-steps per wall second of every run in the
// run cache, per preset (the scene's [scene] preset), and over all ("" key). A run of a sweep
// has one core while others run, so this is close to a per-core rate.
std::map<std::string, double> measured_rates(const std::string& run_cache);
// Without any: 1.5e6 particle-steps per second, the modern preset's in the studies of
// 2026-12-20 on this project's machine (0.7-3e6 run by run, two at a time on 2 cores).
constexpr double default_particle_steps_per_s = 1.5e6;

struct SweepOptions {
  int jobs = 2;           // concurrent runs; the cores of finished runs go to those still running
  std::string run_cache;  // directory of cached runs (out/cache/runs); empty: no cache
  SweepPlan* plan = nullptr;  // not null: plan, do not run (above)
};

// Runs every case of the sweep, longest first, `jobs` at a time, printing one line per finished
// run. A run that goes unstable is returned with its health. `on_frame(case_index, flume,
// frame_index)` is called at every frame of a case with a frame interval; it runs on the case's
// worker thread, so it must only touch that case's data.
//
// The run cache: a run without frames is stored in run_cache under a hash of the solver's
// identity (its sources, compiler and flags: cmake/solver_identity.cmake) and of the canonical
// scene (io::canonical_scene), and a later sweep asking for the same scene of the same solver
// reads it back instead of running it (bit for bit the same records; its
// wall time is that of the original run). A case repeated within a sweep runs once.
using FrameHook = std::function<void(std::size_t, const flume::Flume&, int)>;
std::vector<CaseResult> run_sweep(const std::string& base_scene, const std::vector<Case>& cases,
                                  const SweepOptions& options, const FrameHook& on_frame = {});
// A reference-tank run of a study (src/reference): run, or listed in options.plan and returned
// as planned (ok false, failure "planned, not run").
reference::ReferenceRun run_reference_of_study(const flume::FlumeSpec& spec, const reference::ReferenceOptions& options,
                                               const SweepOptions& sweep, const std::string& label);

inline std::vector<CaseResult> run_sweep(const std::string& base_scene, const std::vector<Case>& cases, int jobs,
                                         const FrameHook& on_frame = {}) {
  return run_sweep(base_scene, cases, SweepOptions{jobs, ""}, on_frame);
}

}  // namespace studies
