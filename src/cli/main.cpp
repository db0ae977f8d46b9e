// sphflume: a verification-driven 2-D SPH numerical wave flume.
#include <iostream>
#include <map>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "sphflume - 2-D weakly-compressible SPH numerical wave flume (thesis scheme: cubic spline,\n"
      "continuity, Tait EOS, Monaghan artificial viscosity, Lennard-Jones walls, leap-frog).\n\n"
      "Subcommands:\n"
      "  run SCENE.toml --out DIR   run a scene; writes summary.json, gauges.csv, energy.csv,\n"
      "                             frames/ (VTU + frames.pvd for ParaView), gauges.png, snapshot.png\n"
      "  reference SCENE.toml --out DIR   the same scene as fully nonlinear potential flow (the\n"
      "                             reference tank); writes gauges.csv as run does, surface.csv, summary.json\n"
      "  preview SCENE.toml --out FILE.png|pdf   draw the scene as built, to scale, before running it\n"
      "  theory dispersion|biesel|obstacle|stream-function   wave theory, linear and steady nonlinear, JSON\n"
      "  reflect GAUGES.csv ...     incident/reflected separation (Goda & Suzuki, Mansard & Funke)\n"
      "  study NAME [--quick]       a study of the thesis: sweep, analysis, figures, verdict.json\n"
      "  bench                      throughput of the solver and the cost of each effect\n"
      "  presets [--json]           the presets as data and the effects a scene can list\n"
      "  claims [--out FILE.tex]    the thesis's results against sphflume's, from the studies' verdicts\n\n"
      "Exit codes: 0 ok, 1 unexpected error, 2 bad scene or arguments (nothing written),\n"
      "3 the run went unstable (summary.json has status \"unstable\" and the diagnostic),\n"
      "4 a study ran but some of its metrics miss their tolerance (verdict.json says which).",
      "sphflume"};
  app.require_subcommand(1);
  std::map<CLI::App*, cli::Action> actions;
  auto add = [&](cli::Action (*f)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    cli::Action a = f(app);
    actions[app.get_subcommands({})[before]] = a;
  };
  add(cli::add_run_command);
  add(cli::add_reference_command);
  add(cli::add_preview_command);
  add(cli::add_theory_command);
  add(cli::add_reflect_command);
  add(cli::add_study_command);
  add(cli::add_bench_command);
  add(cli::add_presets_command);
  add(cli::add_claims_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : cli::exit_bad_input;
  }
  for (auto& [sub, action] : actions)
    if (sub->parsed()) {
      try {
        return action();
      } catch (const CLI::ParseError& e) {
        return sub->exit(e) == 0 ? 0 : cli::exit_bad_input;
      } catch (const std::exception& e) {
        std::cerr << "sphflume: error: " << e.what() << "\n";
        return cli::exit_error;
      }
    }
  return cli::exit_error;
}
