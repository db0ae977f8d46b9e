#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "waves/dispersion.hpp"
#include "waves/obstacle.hpp"
#include "waves/wavemaker.hpp"

namespace cli {

namespace {
struct TheoryArgs {
  double depth = 0, period = 0, stroke = 0, height = 0, width = 0;
  int modes = 300;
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
  CLI::App* obs = theory->add_subcommand(
      "obstacle",
      "Reflection Kr and transmission Kt of a submerged impermeable rectangle on the bed (Mei & Black 1969 "
      "eigenfunction matching); also Kr at half the modes and a Richardson extrapolation");
  obs->add_option("--depth", a->depth, "Water depth h [m]")->required()->check(CLI::PositiveNumber);
  obs->add_option("--height", a->height, "Obstacle height d [m], below the depth")->required()->check(CLI::PositiveNumber);
  obs->add_option("--width", a->width, "Full crest width B [m]")->required()->check(CLI::PositiveNumber);
  obs->add_option("--period", a->period, "Wave period T [s]")->required()->check(CLI::PositiveNumber);
  obs->add_option("--modes", a->modes, "Modes outside (the crest gets them in proportion to its depth); default 300")
      ->check(CLI::Range(1, 5000));
  return [a, disp, bies, obs, so, ho]() -> int {
    if (obs->parsed()) {
      if (!(a->height < a->depth)) {
        std::cerr << "sphflume theory obstacle: --height must be below --depth\n";
        return exit_bad_input;
      }
      const auto c = waves::obstacle_convergence(a->depth, a->height, a->width, a->period, a->modes);
      const double g = 9.81, w = 2 * 3.141592653589793 / a->period;
      nlohmann::json j = {{"depth", a->depth}, {"height", a->height}, {"width", a->width}, {"period", a->period},
                          {"K", w * w * a->depth / g}, {"kh", c.at_n.kh}, {"Kr", c.at_n.Kr}, {"Kt", c.at_n.Kt},
                          {"modes", c.at_n.modes_outside}, {"modes_crest", c.at_n.modes_crest},
                          {"Kr_half_modes", c.at_half_n.Kr}, {"Kr_change_from_half_modes", c.Kr_change},
                          {"Kr_extrapolated", c.Kr_extrapolated}};
      std::cout << j.dump(2) << "\n";
      return exit_ok;
    }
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
