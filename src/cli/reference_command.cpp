// sphflume reference SCENE --out DIR: the scene solved as fully nonlinear potential flow
// (src/reference), written as `sphflume run` writes an SPH run, so every analysis reads both.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/load_flume.hpp"
#include "cli/run_files.hpp"
#include "io/atomic_file.hpp"
#include "io/outputs.hpp"
#include "io/plots.hpp"
#include "reference/reference_run.hpp"

namespace cli {

namespace {
constexpr const char* reference_label = "potential-flow reference";

struct ReferenceArgs {
  std::string scene, out, beside;
  std::vector<std::string> sets;
  reference::ReferenceOptions options;
  bool figures = true;
};

void write_files(const std::string& dir, const flume::FlumeSpec& spec, const reference::ReferenceRun& r) {
  std::vector<std::string> names;
  for (const auto& gauge : spec.gauges) names.push_back(gauge.name);
  io::write_gauge_table(dir + "/gauges.csv", names, r.gauge_t, r.gauge_eta);
  {
    io::AtomicFile e(dir + "/energy.csv");
    e.out() << "t,kinetic,potential,total,volume\n";
    for (const auto& s : r.energy)
      e.out() << s.t << "," << s.kinetic << "," << s.potential << "," << s.kinetic + s.potential << "," << s.volume << "\n";
    e.commit();
  }
  if (!spec.probes.empty()) {
    io::AtomicFile p(dir + "/probes.csv");
    p.out() << "t";
    for (const auto& probe : spec.probes) p.out() << "," << probe.name << "_u," << probe.name << "_v," << probe.name << "_p";
    p.out() << "\n";
    for (std::size_t k = 0; k < r.probe_t.size(); ++k) {
      p.out() << r.probe_t[k];
      for (std::size_t q = 0; q < spec.probes.size(); ++q)
        p.out() << "," << r.probe_u[q][k] << "," << r.probe_v[q][k] << "," << r.probe_p[q][k];
      p.out() << "\n";
    }
    p.commit();
  }
  {
    io::AtomicFile f(dir + "/surface.csv");
    f.out() << "t,x,eta\n";
    for (const auto& frame : r.frames)
      for (std::size_t i = 0; i < frame.x.size(); ++i) f.out() << frame.t << "," << frame.x[i] << "," << frame.eta[i] << "\n";
    f.commit();
  }
}

nlohmann::json summary_of(const flume::FlumeSpec& spec, const ReferenceArgs& args, const reference::ReferenceRun& r) {
  nlohmann::json j;
  j["scene"] = spec.name;
  j["label"] = reference_label;
  j["solver"] = "potential-flow reference: fully nonlinear, sigma-transformed finite differences (Engsig-Karup, "
                "Bingham & Lindberg 2009), moving piston, 4-stage Runge-Kutta";
  j["status"] = r.ok ? "ok" : "unstable";
  if (!r.ok) j["failure"] = {{"detail", r.failure}, {"time_s", r.failure_time_s}, {"x_m", r.failure_x_m}};
  j["grid"] = {{"cells", r.cells},
               {"layers", r.layers},
               {"order", r.order},
               {"dx_m", r.dx_m},
               {"dt_s", r.dt_s},
               {"points_per_wavelength", r.reference_wavelength_m / r.dx_m},
               {"steps_per_period", r.reference_period_s / r.dt_s},
               {"reference_wavelength_m", r.reference_wavelength_m},
               {"reference_period_s", r.reference_period_s},
               {"bed_smoothing_m", r.bed_smoothing_m},
               {"beach_strength_per_s", r.beach_strength_per_s}};
  j["steps"] = r.steps;
  j["simulated_time_s"] = r.steps * r.dt_s;
  j["wall_time_s"] = r.wall_time_s;
  j["max_slope"] = r.max_slope;
  j["volume_drift"] = r.volume_drift;
  if (!r.energy.empty())
    j["energy_J_per_m"] = {{"initial", r.energy.front().kinetic + r.energy.front().potential},
                           {"final", r.energy.back().kinetic + r.energy.back().potential}};
  j["gauges"] = nlohmann::json::array();
  for (const auto& g : spec.gauges) j["gauges"].push_back({{"name", g.name}, {"x_m", g.x_m}});
  if (spec.wavemaker.type == flume::WavemakerSpec::Type::Piston && !spec.gauges.empty() && r.ok)
    j["wave_heights"] = io::wave_heights_json(spec, r.gauge_t, r.gauge_eta);
  if (!args.beside.empty()) j["beside"] = {{"dir", args.beside}};
  return j;
}
}  // namespace

Action add_reference_command(CLI::App& app) {
  auto args = std::make_shared<ReferenceArgs>();
  CLI::App* cmd = app.add_subcommand("reference", "Solve a scene as fully nonlinear potential flow (the reference tank)");
  cmd->footer(
      "The scene's flume (piston with its signal, bed and obstacles resting on it, sponge, gauges, probes,\n"
      "standing initial wave) as inviscid, irrotational flow with the exact free-surface conditions:\n"
      "sigma-transformed finite differences (Engsig-Karup, Bingham & Lindberg 2009) on a grid that moves\n"
      "with the piston; the bed smoothed over two cells where it is not flat (a rectangle's corners\n"
      "rounded: the method needs a single-valued bed). Porous absorbers, dam breaks and obstacles\n"
      "that do not rest on the bed are refused. The grid follows the scene's shortest wave (see the options).\n"
      "DIR receives:\n"
      "  gauges.csv   t,<gauge>,...  elevation above still water [m], at output.gauge_interval_s, as `run`\n"
      "  probes.csv   t,<probe>_u,<probe>_v,<probe>_p  [m/s, Pa] (if the scene has probes)\n"
      "  energy.csv   t,kinetic,potential,total,volume  [J/m; potential from the still water; m^2]\n"
      "  surface.csv  t,x,eta  the surface on the grid, every output.frame_interval_s\n"
      "  summary.json status (\"ok\" or \"unstable\" with failure {detail, time_s, x_m}), label, solver,\n"
      "               grid {cells, layers, order, dx_m, dt_s, points_per_wavelength, steps_per_period, ...},\n"
      "               steps, wall_time_s, max_slope, volume_drift, gauges, wave_heights (as `run`)\n"
      "  gauges.png/.pdf  the gauge records against linear theory (and --beside's run)\n"
      "Exit codes: 0 done, 1 a file could not be written, 2 bad scene or a scene the tank cannot model,\n"
      "3 stopped (the wave broke or the surface steepened beyond --max-slope).");
  cmd->add_option("scene", args->scene, "Scene file (TOML)")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_option("--set", args->sets, "Override a scene value: section.key=value (repeatable)");
  cmd->add_option("--beside", args->beside, "Another run's output directory (same gauges), drawn beside in gauges.png");
  cmd->add_option("--points-per-wavelength", args->options.points_per_wavelength,
                  "Grid points per reference wavelength (default 40)")->check(CLI::Range(8.0, 1000.0));
  cmd->add_option("--cells", args->options.cells, "Grid intervals along the tank (overrides --points-per-wavelength)")
      ->check(CLI::Range(8, 200000));
  cmd->add_option("--layers", args->options.layers, "Grid intervals from bed to surface (default 12)")->check(CLI::Range(2, 200));
  cmd->add_option("--order", args->options.order, "Finite-difference order, even (default 4)")->check(CLI::IsMember({2, 4, 6, 8}));
  cmd->add_option("--steps-per-period", args->options.steps_per_period, "Time steps per reference period (default 60)")
      ->check(CLI::Range(8.0, 10000.0));
  cmd->add_option("--bed-smoothing", args->options.bed_smoothing_m,
                  "Half-width over which the bed is smoothed [m] (default: two cells where the bed is not flat)")
      ->check(CLI::Range(0.0, 1e3));
  cmd->add_option("--beach-strength", args->options.beach_strength_per_s,
                  "The sponge's damping rate nu_max [1/s] (default: c_g ln(50) / its length, 2 % back from the far wall)")
      ->check(CLI::Range(0.0, 1e4));
  cmd->add_option("--max-slope", args->options.max_slope, "Stop when the surface slope exceeds this (default 1)")
      ->check(CLI::Range(0.01, 100.0));
  cmd->add_flag("!--no-figures", args->figures, "Do not draw gauges.png");
  return [args]() -> int {
    std::string text;
    const auto spec = load_spec(args->scene, args->sets, text);
    if (!spec) return exit_bad_input;
    if (args->options.layers < args->options.order) {
      std::cerr << "sphflume reference: --layers " << args->options.layers << " is fewer than --order " << args->options.order << "\n";
      return exit_bad_input;
    }
    std::optional<Beside> beside;
    if (!args->beside.empty()) {
      try {
        beside = read_beside(args->beside, *spec);
      } catch (const std::exception& e) {
        std::cerr << "sphflume reference: --beside " << args->beside << ": " << e.what() << "\n";
        return exit_bad_input;
      }
    }
    if (const std::string why = output_directory_problem(args->out); !why.empty()) {
      std::cerr << "sphflume reference: --out " << args->out << ": " << why << "\n";
      return exit_bad_input;
    }
    const bool bar = isatty(STDERR_FILENO);
    reference::ReferenceRun run;
    try {
      run = reference::run_reference(*spec, args->options, [&](double fraction, double wall) {
        std::cerr << (bar ? "\r" : "") << "sphflume reference: " << static_cast<int>(100 * fraction) << " % after "
                  << static_cast<int>(wall) << " s" << (bar ? "" : "\n") << std::flush;
      });
    } catch (const reference::ReferenceSceneError& e) {
      std::cerr << "sphflume reference: " << args->scene << ": " << e.what() << "\n";
      return exit_bad_input;
    }
    if (bar) std::cerr << "\n";
    const nlohmann::json summary = summary_of(*spec, *args, run);
    try {
      write_files(args->out, *spec, run);
      io::write_text_atomically(args->out + "/summary.json", summary.dump(2) + "\n");
    } catch (const io::WriteError& e) {
      std::cerr << "sphflume reference: " << e.what() << "\n";
      return exit_error;
    }
    if (args->figures && !spec->gauges.empty() && !run.gauge_t.empty()) {
      try {
        io::plot_gauges(args->out, *spec, run.gauge_t, run.gauge_eta, reference_label, beside ? &beside->series : nullptr);
      } catch (const std::exception& e) {
        std::cerr << "sphflume: warning: figures not drawn: " << e.what() << "\n";
      }
    }
    std::cerr << "sphflume reference: " << spec->name << ": " << run.cells << " x " << run.layers << " grid (dx = " << run.dx_m
              << " m, order " << run.order << "), dt = " << run.dt_s << " s, " << run.steps << " steps in " << run.wall_time_s
              << " s; volume drift " << run.volume_drift << "\n";
    if (!run.ok) {
      std::cerr << "sphflume reference: STOPPED at t = " << run.failure_time_s << " s, x = " << run.failure_x_m
                << " m: " << run.failure << "; the records up to then are in " << args->out << "\n";
      return exit_unstable;
    }
    if (summary.contains("wave_heights"))
      for (const auto& h : summary["wave_heights"])
        if (h.contains("height_m"))
          std::cerr << "sphflume reference: gauge " << h["gauge"].get<std::string>() << " (x = " << h["x_m"].get<double>()
                    << " m): steady wave height " << h["height_m"].get<double>() << " m = "
                    << h["height_over_biesel"].get<double>() << " x Biesel\n";
    return exit_ok;
  };
}

}  // namespace cli
