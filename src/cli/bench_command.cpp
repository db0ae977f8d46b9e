// `sphflume bench`: throughput of the solver on the demo scene at two sizes and thread
// counts, and the cost of each optional effect. Each figure is the best of several timed
// repetitions after a warm-up, so other load on the machine inflates it as little as possible.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "flume/flume.hpp"
#include "io/outputs.hpp"
#include "io/scene.hpp"
#include "sph/effects.hpp"

namespace cli {

namespace {
struct BenchArgs {
  std::string scene = "scenes/demo_thesis.toml";
  std::vector<std::string> sets;  // --set overrides of the measured scene
  std::string json_out = "out/bench/bench.json";
  std::vector<int> rows{10, 32};
  std::vector<int> threads{1, 2};
  int repeats = 3;
  bool schemes = true;
  bool effects = true;
  double seconds = 1.5;  // wall time per repetition, roughly
};

struct Measure { double steps_per_s, particle_steps_per_s, pairs_per_s, bytes_per_particle; std::size_t particles; };

// A variant of the measured scene: a scene with overrides (empty scene: --scene with its --set),
// and a change to its spec.
struct Variant {
  std::function<void(flume::FlumeSpec&)> change;
  std::string scene = {};
  std::vector<std::string> sets = {};
};

int write_json(const BenchArgs& a, const nlohmann::json& out) {
  std::filesystem::create_directories(std::filesystem::path(a.json_out).parent_path());
  io::write_text_atomically(a.json_out, out.dump(2) + "\n");
  std::printf("\nwritten %s\n", a.json_out.c_str());
  return exit_ok;
}

// The scene a variant measures, at `rows` particles per depth.
flume::FlumeSpec variant_spec(const BenchArgs& a, int rows, const Variant& variant) {
  std::vector<std::string> sets = variant.scene.empty() ? a.sets : variant.sets;
  sets.push_back("resolution.particles_per_depth=" + std::to_string(rows));
  flume::FlumeSpec spec = io::load_scene(variant.scene.empty() ? a.scene : variant.scene, sets);
  if (variant.change) variant.change(spec);
  return spec;
}

// Why the solver would refuse a variant's effects (exclusive or incompatible ones), or "".
std::string refusal(const flume::FlumeSpec& spec) {
  const std::vector<std::string> listed = sph::listed_names(spec.effects);
  if (std::string why = sph::exclusive_conflict(listed); !why.empty()) return why;
  return sph::incompatible_conflict(listed);
}

Measure measure(const BenchArgs& a, int rows, int threads, const Variant& variant = {}, int repeats = 0) {
  const flume::FlumeSpec spec = variant_spec(a, rows, variant);
  omp_set_num_threads(threads);
  Measure best{0, 0, 0, 0, 0};
  for (int r = 0; r < (repeats > 0 ? repeats : a.repeats); ++r) {
    flume::Flume fl(spec);  // a fresh start each time: same state, same work
    auto& s = fl.solver();
    for (int k = 0; k < 20; ++k) s.step();  // warm-up: caches, page faults, first sort
    const auto t0 = std::chrono::steady_clock::now();
    long steps = 0;
    double pairs = 0, elapsed = 0;
    while (elapsed < a.seconds || steps < 10) {
      s.step();
      pairs += static_cast<double>(s.last_pair_count());
      ++steps;
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (!s.health().ok) throw std::runtime_error("bench run went unstable: " + s.health().detail);
    const std::size_t n = fl.fluid_count() + fl.wall_count();
    const double sps = steps / elapsed;
    if (sps > best.steps_per_s)
      best = {sps, sps * n, pairs / elapsed, static_cast<double>(s.bytes_allocated()) / n, n};
  }
  return best;
}
// The settings closest to DualSPHysics 5.4's on the demo flume (its Wendland kernel at
// h = 1.2 sqrt(2) dp = 1.697 dx, artificial viscosity 0.01, Fourtakas diffusion, symplectic,
// coefsound 20: c0 = 20 sqrt(g d)); sphflume's walls are dummy particles (Adami 2012) where
// DualSPHysics's are dynamic boundary particles. `sphflume bench --scene scenes/demo.toml`
// with these as --set measures the same.
const std::vector<std::string> matched_sets{
    "resolution.smoothing_ratio=1.697",
    "physics.effects=[\"artificial_viscosity\", \"density_diffusion\", \"gravity\", \"dummy_particle_walls\"]",
    "physics.artificial_viscosity.alpha=0.01", "physics.integrator=\"symplectic\"", "physics.mach_factor=20"};

nlohmann::json measure_json(int rows, int threads, const Measure& m) {
  return {{"rows", rows}, {"particles", m.particles}, {"threads", threads},
          {"particle_steps_per_s", m.particle_steps_per_s}, {"pairs_per_s", m.pairs_per_s},
          {"bytes_per_particle", m.bytes_per_particle}, {"steps_per_s", m.steps_per_s}};
}
}  // namespace

Action add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* b = app.add_subcommand("bench", "Throughput (particle-steps/s, pairs/s, bytes/particle) and the cost of each effect");
  b->add_option("--scene", a->scene, "Scene to measure (default scenes/demo_thesis.toml, the thesis scheme)");
  b->add_option("--set", a->sets, "Override a value of --scene: section.key=value (repeatable)");
  b->add_flag("!--no-schemes", a->schemes, "Leave out the schemes side by side (thesis, modern, fourtakas, matched)");
  b->add_flag("!--no-effects", a->effects, "Leave out the cost of each optional effect (throughput only)");
  b->add_option("--rows", a->rows, "Particles per depth to measure (default 10 32: about 5,000 and 50,000 water particles)");
  b->add_option("--threads", a->threads, "Thread counts (default 1 2)");
  b->add_option("--repeats", a->repeats, "Repetitions per figure; the best is kept")->check(CLI::Range(1, 100));
  b->add_option("--seconds", a->seconds, "Wall time per repetition [s]")->check(CLI::PositiveNumber);
  b->add_option("--json", a->json_out, "Where to write the figures as JSON");
  return [a]() -> int {
    nlohmann::json out;
    out["scene"] = a->scene;
    out["sets"] = a->sets;
    out["throughput"] = nlohmann::json::array();
    std::printf("sphflume bench: %s%s, best of %d x %.1f s\n\n", a->scene.c_str(),
                a->scene == BenchArgs{}.scene && a->sets.empty() ? " (the thesis scheme)" : "", a->repeats, a->seconds);
    std::printf("%10s %8s %16s %16s %14s %10s\n", "particles", "threads", "particle-steps/s", "pairs/s", "bytes/particle", "steps/s");
    for (int rows : a->rows)
      for (int th : a->threads) {
        const Measure m = measure(*a, rows, th);
        std::printf("%10zu %8d %16.3e %16.3e %14.0f %10.1f\n", m.particles, th, m.particle_steps_per_s, m.pairs_per_s,
                    m.bytes_per_particle, m.steps_per_s);
        out["throughput"].push_back(measure_json(rows, th, m));
      }
    // The schemes side by side on the demo flume (the thesis's on scenes/demo_thesis.toml, the
    // same flume), at every size and thread count, repetitions interleaved across them.
    if (a->schemes) {
      struct Scheme { const char* name; std::string scene; std::vector<std::string> sets; };
      const std::vector<Scheme> schemes{{"thesis", "scenes/demo_thesis.toml", {}},
                                        {"modern", "scenes/demo.toml", {}},
                                        {"fourtakas", "scenes/demo.toml", {"scene.preset=\"fourtakas\""}},
                                        {"matched", "scenes/demo.toml", matched_sets}};
      std::printf("\nThe schemes on the demo flume (matched: the settings closest to DualSPHysics's, --scene "
                  "scenes/demo.toml");
      for (const auto& m : matched_sets) std::printf(" --set '%s'", m.c_str());
      std::printf(")\n%-10s %10s %8s %16s %16s %14s %10s\n", "scheme", "particles", "threads", "particle-steps/s", "pairs/s",
                  "bytes/particle", "steps/s");
      out["schemes"] = nlohmann::json::array();
      for (int rows : a->rows)
        for (int th : a->threads) {
          std::vector<Measure> best(schemes.size(), Measure{0, 0, 0, 0, 0});
          for (int r = 0; r < a->repeats; ++r)
            for (std::size_t k = 0; k < schemes.size(); ++k) {
              const Measure m = measure(*a, rows, th, {{}, schemes[k].scene, schemes[k].sets}, 1);
              if (m.steps_per_s > best[k].steps_per_s) best[k] = m;
            }
          for (std::size_t k = 0; k < schemes.size(); ++k) {
            const Measure& m = best[k];
            std::printf("%-10s %10zu %8d %16.3e %16.3e %14.0f %10.1f\n", schemes[k].name, m.particles, th,
                        m.particle_steps_per_s, m.pairs_per_s, m.bytes_per_particle, m.steps_per_s);
            auto j = measure_json(rows, th, m);
            j["name"] = schemes[k].name;
            j["scene"] = schemes[k].scene;
            j["sets"] = schemes[k].sets;
            out["schemes"].push_back(j);
          }
        }
    }
    if (!a->effects) return write_json(*a, out);
    // Cost of each optional effect, at the first size and the largest thread count.
    const int rows = a->rows.front(), th = a->threads.back();
    struct Named { const char* name; Variant variant; };
    const std::vector<Named> variants{
        {"the scene as measured (baseline)", {{}}},
        {"without artificial_viscosity", {[](flume::FlumeSpec& s) { s.effects.reset<sph::ArtificialViscosity>(); }}},
        {"with energy equation", {[](flume::FlumeSpec& s) { s.effects.set(sph::EnergyEquation{}); }}},
        {"without gravity", {[](flume::FlumeSpec& s) { s.effects.reset<sph::Gravity>(); }}},
        {"gaussian kernel instead of cubic spline", {[](flume::FlumeSpec& s) { s.kernel = sph::KernelType::Gaussian; }}},
        {"wendland_c2 kernel instead of cubic spline", {[](flume::FlumeSpec& s) { s.kernel = sph::KernelType::WendlandC2; }}},
        {"laminar instead of artificial viscosity", {[](flume::FlumeSpec& s) { s.effects.reset<sph::ArtificialViscosity>(); s.effects.set(sph::LaminarViscosity{}); }}},
        {"with density diffusion (fourtakas)", {[](flume::FlumeSpec& s) { s.effects.set(sph::DensityDiffusion{}); }}},
        {"with density diffusion (molteni_colagrossi)", {[](flume::FlumeSpec& s) { s.effects.set(sph::DensityDiffusion{.variant = sph::DensityDiffusion::Variant::MolteniColagrossi}); }}},
        {"symplectic integrator instead of leap-frog", {[](flume::FlumeSpec& s) { s.integrator = sph::Integrator::Symplectic; }}},
        {"dummy-particle walls (Adami 2012) instead of Lennard-Jones", {[](flume::FlumeSpec& s) { s.effects.reset<sph::LennardJonesWall>(); s.effects.set(sph::DummyParticleWalls{}); }}},
        {"with delta-SPH (renormalised gradient)", {[](flume::FlumeSpec& s) { s.effects.set(sph::DeltaSph{}); }}},
        {"with the Riemann dissipation instead of artificial viscosity", {[](flume::FlumeSpec& s) { s.effects.reset<sph::ArtificialViscosity>(); s.effects.set(sph::RiemannDissipation{}); }}},
        {"with delta-plus particle shifting", {[](flume::FlumeSpec& s) { s.effects.set(sph::DeltaPlusShifting{}); }}},
        {"modern preset", {{}, "scenes/demo.toml", {"scene.preset=\"modern\""}}},
        {"fourtakas preset (the production preset until 2026-12-17)", {{}, "scenes/demo.toml", {"scene.preset=\"fourtakas\""}}},
        {"with a sponge layer over the last 5 m", {[](flume::FlumeSpec& s) { s.absorber = {flume::AbsorberSpec::Type::Sponge, 5.0, 6.28}; }}},
    };
    std::printf("\nCost of each optional effect (%d particles per depth, %d threads): time per step relative to the baseline\n", rows, th);
    out["effects"] = nlohmann::json::array();
    // Repetitions interleaved across the variants (A B C ... A B C ...), the best of each kept,
    // so a slow spell of the machine does not land on one variant alone.
    // A variant the measured scene cannot take (an effect exclusive with one it lists, e.g.
    // density diffusion beside delta-SPH) is reported as such, with the solver's reason.
    std::vector<double> best(variants.size(), 0.0);
    std::vector<std::string> not_applicable(variants.size());
    for (std::size_t k = 1; k < variants.size(); ++k) not_applicable[k] = refusal(variant_spec(*a, rows, variants[k].variant));
    for (int r = 0; r < a->repeats; ++r)
      for (std::size_t k = 0; k < variants.size(); ++k)
        if (not_applicable[k].empty()) best[k] = std::max(best[k], measure(*a, rows, th, variants[k].variant, 1).steps_per_s);
    const double base = 1.0 / best[0];
    for (std::size_t k = 0; k < variants.size(); ++k) {
      const auto& v = variants[k];
      if (!not_applicable[k].empty()) {
        std::printf("  %-46s not applicable to this scene: %s\n", v.name, not_applicable[k].c_str());
        out["effects"].push_back({{"variant", v.name}, {"not_applicable", not_applicable[k]}});
        continue;
      }
      const double t_step = 1.0 / best[k];
      std::printf("  %-46s %9.3f ms/step  %+6.1f %%\n", v.name, 1e3 * t_step, 100.0 * (t_step / base - 1.0));
      out["effects"].push_back({{"variant", v.name}, {"ms_per_step", 1e3 * t_step}, {"relative_cost", t_step / base - 1.0}});
    }
    return write_json(*a, out);
  };
}

}  // namespace cli
