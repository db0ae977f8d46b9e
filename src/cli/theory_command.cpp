#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "waves/dispersion.hpp"
#include "waves/wavemaker.hpp"

namespace cli {

namespace {
struct TheoryArgs {
  double depth = 0, period = 0, stroke = 0, height = 0;
};
}  // namespace

Action add_theory_command(CLI::App& app) {
  auto a = std::make_shared<TheoryArgs>();
  CLI::App* theory = app.add_subcommand("theory", "Linear wave theory; one JSON object on stdout (SI units)");
  theory->require_subcommand(1);
  CLI::App* disp = theory->add_subcommand("dispersion", "omega^2 = g k tanh(k d): k, kh, wavelength, celerity, group_celerity, omega2h_over_g");
  disp->add_option("--depth", a->depth, "Water depth d [m]")->required()->check(CLI::PositiveNumber);
  disp->add_option("--period", a->period, "Wave period T [s]")->required()->check(CLI::PositiveNumber);
  CLI::App* bies = theory->add_subcommand("biesel", "Piston wavemaker (Biesel): H/S from kh; give --stroke (returns H) or --height (returns the stroke)");
  bies->add_option("--depth", a->depth, "Water depth d [m]")->required()->check(CLI::PositiveNumber);
  bies->add_option("--period", a->period, "Wave period T [s]")->required()->check(CLI::PositiveNumber);
  auto* so = bies->add_option("--stroke", a->stroke, "Full paddle stroke S [m]")->check(CLI::PositiveNumber);
  auto* ho = bies->add_option("--height", a->height, "Target wave height H [m]")->check(CLI::PositiveNumber);
  so->excludes(ho);
  return [a, disp, bies, so, ho]() -> int {
    nlohmann::json j;
    const auto w = waves::dispersion(a->depth, a->period);
    if (disp->parsed()) {
      j = {{"depth", a->depth}, {"period", a->period}, {"omega", w.omega}, {"k", w.k}, {"kh", w.kh},
           {"wavelength", w.wavelength_m}, {"celerity", w.celerity_mps},
           {"group_celerity", w.group_celerity_mps}, {"omega2h_over_g", w.omega2h_over_g}};
    } else if (bies->parsed()) {
      if (so->count() == 0 && ho->count() == 0) {
        std::cerr << "sphflume theory biesel: give --stroke or --height\n";
        return exit_bad_input;
      }
      const double ratio = waves::piston_height_over_stroke(w.kh);
      const double S = so->count() ? a->stroke : a->height / ratio;
      j = {{"depth", a->depth}, {"period", a->period}, {"kh", w.kh}, {"wavelength", w.wavelength_m},
           {"H_over_S", ratio}, {"stroke", S}, {"H", ratio * S}};
    }
    std::cout << j.dump(2) << "\n";
    return exit_ok;
  };
}

}  // namespace cli
