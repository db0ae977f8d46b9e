#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "flume/simulation.hpp"
#include "io/outputs.hpp"
#include "io/plots.hpp"
#include "io/scene.hpp"

namespace cli {

namespace {
struct RunArgs {
  std::string scene, out;
  std::vector<std::string> sets;
  int threads = 0;
  bool figures = true, frames = true, check = false;
};
}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Run a scene and write its outputs");
  run->footer(
      "DIR receives:\n"
      "  summary.json  scene, status (\"ok\" or \"unstable\" with a failure record), effects,\n"
      "                particles {fluid, wall}, spacing_m, smoothing_length_m, sound_speed_mps\n"
      "                (and the rule that chose it), steps, simulated_time_s, wall_time_s,\n"
      "                particle_steps_per_s ((fluid + wall) x (steps + settling steps) / wall\n"
      "                time), threads,\n"
      "                max_density_deviation (max |rho/rho0 - 1|), wall_penetrations (fluid\n"
      "                particles inside a wall, under the bed or behind the paddle), gauges\n"
      "                [{name, x_m}], time_step statistics, wavemaker theory numbers\n"
      "  gauges.csv    t,<gauge>,...  free-surface elevation above still water [m]\n"
      "  energy.csv    t,kinetic,potential,total  [J per metre of flume width]\n"
      "  probes.csv    t,<probe>_u,<probe>_v  velocity [m/s] (if the scene has probes)\n"
      "  frames/       frame_NNNNN.vtu and frames.pvd (open in ParaView): position, velocity,\n"
      "                pressure, density, kind (0 fluid, 1 wall), every output.frame_interval_s\n"
      "  gauges.png/.pdf, snapshot.png/.pdf  figures (unless --no-figures)\n"
      "A bad scene writes nothing. Progress goes to stderr: a bar with ETA on a terminal,\n"
      "plain lines every 10 s otherwise.");
  run->add_option("scene", args->scene, "Scene file (TOML)")->required();
  run->add_option("--out", args->out, "Output directory")->required();
  run->add_option("--set", args->sets, "Override a scene value: section.key=value (repeatable)");
  run->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  run->add_flag("!--no-figures", args->figures, "Do not draw gauges.png and snapshot.png");
  run->add_flag("!--no-frames", args->frames, "Do not write VTU frames");
  run->add_flag("--check", args->check, "Only check the scene and build its particles; print the counts, write nothing");
  return [args]() -> int {
    flume::FlumeSpec spec;
    std::unique_ptr<flume::Flume> fl;
    try {
      spec = io::load_scene(args->scene, args->sets);
      if (!args->frames) spec.output.frame_interval_s = 0;
      fl = std::make_unique<flume::Flume>(spec);
    } catch (const io::SceneError& e) {
      std::cerr << "sphflume: bad scene: " << e.what() << "\n";
      return exit_bad_input;
    } catch (const std::invalid_argument& e) {
      std::cerr << "sphflume: bad scene: " << args->scene << ": " << e.what() << "\n";
      return exit_bad_input;
    }
    if (args->check) {
      std::cout << "scene ok: " << fl->fluid_count() << " fluid + " << fl->wall_count() << " wall particles, dx = "
                << spec.spacing_m << " m, h = " << fl->smoothing_length() << " m, c0 = " << fl->sound_speed() << " m/s\n";
      return exit_ok;
    }
    if (args->threads > 0) omp_set_num_threads(args->threads);
    const int threads = args->threads > 0 ? args->threads : omp_get_max_threads();
    std::filesystem::create_directories(args->out);
    io::RunWriter writer(args->out, *fl, isatty(STDERR_FILENO));
    std::cerr << "sphflume: " << spec.name << ": " << fl->fluid_count() << " fluid + " << fl->wall_count()
              << " wall particles, dx = " << spec.spacing_m << " m, h = " << fl->smoothing_length()
              << " m, c0 = " << fl->sound_speed() << " m/s, " << threads << " thread(s)\n";
    const flume::RunResult result = flume::run(*fl, flume::schedule_of(spec), writer);
    writer.finish();
    auto summary = io::summary_json(*fl, result, threads);
    if (spec.wavemaker.type == flume::WavemakerSpec::Type::Piston && !spec.gauges.empty())
      summary["wave_heights"] = io::wave_heights_json(spec, writer.gauge_t, writer.gauge_eta);
    if (args->figures && !writer.gauge_t.empty()) {
      try {
        if (!spec.gauges.empty()) io::plot_gauges(args->out, spec, writer.gauge_t, writer.gauge_eta);
        if (result.health.ok) io::plot_snapshot(args->out, *fl);
      } catch (const std::exception& e) {
        std::cerr << "sphflume: warning: figures not drawn: " << e.what() << "\n";
      }
    }
    io::write_text_atomically(args->out + "/summary.tex", io::summary_tex(summary));
    io::write_text_atomically(args->out + "/summary.json", summary.dump(2) + "\n");
    if (!result.health.ok) {
      std::cerr << "sphflume: UNSTABLE (" << result.health.quantity << "): " << result.health.detail << "\n";
      return exit_unstable;
    }
    if (summary.contains("wave_heights"))
      for (const auto& h : summary["wave_heights"])
        if (h.contains("height_m"))
          std::cerr << "sphflume: gauge " << h["gauge"].get<std::string>() << " (x = " << h["x_m"].get<double>()
                    << " m): steady wave height " << h["height_m"].get<double>() << " m = "
                    << h["height_over_biesel"].get<double>() << " x Biesel\n";
    std::cerr << "sphflume: done: " << result.steps << " steps in " << result.wall_time_s << " s ("
              << summary["particle_steps_per_s"].get<double>() << " particle-steps/s), max density deviation "
              << summary["max_density_deviation"].get<double>() << ", wall penetrations "
              << result.max_wall_penetrations << "\n";
    return exit_ok;
  };
}

}  // namespace cli
