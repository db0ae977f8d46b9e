// study-shallow-water: few particles per depth. Where the local depth holds few particles (a
// bar's crest, a beach) a wave's celerity and the still level are the first things to go; the
// target is the celerity within 1 % and the still level within 0.05 dx at 8 particles per depth.
// The flat shallow flume of studies/shallow-water/flat.toml (d = 0.2 m, kh = 0.42), modern
// preset at 8 per depth (the target) and 12 (convergence; the full form adds 16): the celerity
// from the first harmonic's phase along the gauges (flume::wave_decay) against the potential-flow
// reference tank on the same scene (which carries the wave's own amplitude dispersion) and
// against linear theory; the still level from the same flume with no wavemaker, the mean
// elevation at every gauge over the last second of 6 s, in spacings.
#include <cmath>
#include <sstream>

#include "flume/wave_heights.hpp"
#include "studies/study.hpp"

namespace studies {
namespace {

constexpr double celerity_tol_percent = 1.0, level_tol_dx = 0.05, still_duration_s = 6.0;
const char* const scene = "studies/shallow-water/flat.toml";

void run(const StudyContext& ctx, StudyOutput& out) {
  std::vector<int> rows{8};
  if (ctx.form != Form::quick) rows.push_back(12);
  if (ctx.form == Form::full) rows.push_back(16);
  std::vector<Case> cases;
  for (int n : rows) {
    const std::string res = "resolution.particles_per_depth=" + std::to_string(n);
    cases.push_back({"waves, " + std::to_string(n) + " per depth", {res}});
    // Still water: the same flume, no wavemaker (the sponge's rate given, as it has no omega).
    cases.push_back({"still, " + std::to_string(n) + " per depth",
                     {res, "wavemaker={type=\"none\"}", "absorber.strength_per_s=5.7",
                      "scene.duration_s=" + std::to_string(still_duration_s)}});
  }
  const auto res = run_sweep(scene, cases, ctx.sweep);
  const auto tank = run_reference_of_study(res.front().spec, reference::ReferenceOptions{}, ctx.sweep, "reference tank");
  if (ctx.sweep.plan) return;

  Verdict& v = out.verdict;
  std::ostream& csv = out.file("shallow_water.csv");
  csv << "run,particles_per_depth,celerity_vs_linear_percent,celerity_vs_tank_percent,decay_percent_per_L,"
         "largest_still_level_dx,wall_time_s\n";
  double tank_error = NAN;
  if (tank.ok) {
    const auto d = flume::wave_decay(res.front().spec, tank.gauge_t, tank.gauge_eta);
    if (d.ok) tank_error = d.celerity_error_percent;
    csv << "reference tank,," << tank_error << ",0," << d.decay_percent_per_L << ",," << tank.wall_time_s << "\n";
  } else {
    v.metrics.push_back({"reference tank runs", 0, "it stopped: " + tank.failure, 1, false, ""});
  }
  io::Panel level{"Still water: the mean elevation at each gauge over the last second, in spacings", "x [m]",
                  "mean {/Symbol h} / dx", {"set key top right", "set yrange [-0.1:0.1]"},
                  {io::reference_curve(fixed(level_tol_dx, 2), "+0.05 dx"), io::reference_curve(fixed(-level_tol_dx, 2), "-0.05 dx")}};
  std::ostringstream table;
  table.precision(3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& wave = res[2 * i];
    const auto& still = res[2 * i + 1];
    const std::string at = ", " + std::to_string(rows[i]) + " per depth";
    v.particle_steps += wave.particle_steps + still.particle_steps;
    for (const auto* r : {&wave, &still})
      if (!r->run.health.ok) v.metrics.push_back({"stable: " + r->c.label, 0, "the run finishes (" + r->run.health.detail + ")", 1, false, ""});
    // The celerity.
    const auto d = wave.run.health.ok ? flume::wave_decay(wave.spec, wave.t, wave.eta) : flume::WaveDecay{};
    const double vs_tank = 100 * ((1 + d.celerity_error_percent / 100) / (1 + tank_error / 100) - 1);
    if (d.ok && std::isfinite(tank_error))
      v.metrics.push_back({"celerity / the reference tank's - 1" + at, vs_tank, "potential-flow reference tank, same scene",
                           celerity_tol_percent, std::abs(vs_tank) <= celerity_tol_percent, "%"});
    // The still level: the largest |mean elevation| over the last second at any gauge.
    double worst = NAN;
    if (still.run.health.ok && !still.t.empty()) {
      worst = 0;
      const double dx = still.spec.spacing_m;
      io::Series s{std::to_string(rows[i]) + " per depth", "linespoints pt 7"};
      for (std::size_t g = 0; g < still.eta.size(); ++g) {
        double sum = 0;
        int n = 0;
        for (std::size_t k = 0; k < still.t.size(); ++k)
          if (still.t[k] >= still.t.back() - 1.0) { sum += still.eta[g][k]; ++n; }
        const double mean = n ? sum / n : 0.0;
        worst = std::max(worst, std::abs(mean) / dx);
        s.add(still.spec.gauges[g].x_m, mean / dx);
      }
      level.series.push_back(s);
      v.metrics.push_back({"still level after " + fixed(still_duration_s, 0) + " s, largest |mean| at a gauge" + at, worst,
                           "the still water's own level", level_tol_dx, worst <= level_tol_dx, "dx"});
    }
    csv << '"' << wave.c.label << "\"," << rows[i] << "," << d.celerity_error_percent << "," << vs_tank << ","
        << d.decay_percent_per_L << "," << worst << "," << wave.run.wall_time_s << "\n";
    table << rows[i] << " & " << d.celerity_error_percent << " & " << vs_tank << " & " << d.decay_percent_per_L << " & "
          << worst << " & " << std::lround(wave.run.wall_time_s) << "\\\\\n";
    std::ostringstream f;
    f.precision(3);
    f << rows[i] << " per depth: celerity " << d.celerity_error_percent << " % from linear theory, " << vs_tank
      << " % from the reference tank (itself " << tank_error << " % from linear: the wave's amplitude dispersion); decay "
      << d.decay_percent_per_L << " % per wavelength; the still level within " << worst << " dx after "
      << still_duration_s << " s (" << std::lround(wave.run.wall_time_s) << " + " << std::lround(still.run.wall_time_s) << " s)";
    v.findings.push_back(f.str());
  }

  out.section_title = "Shallow water: few particles per depth";
  out.section() << "A flat flume 0.2~m deep at 8 particles per depth (12 for convergence), a piston wave of $T = 2.2$~s "
                   "($kh = 0.42$, $H/d = 0.05$), gauges from 2 to 10~m, a 5~m sponge: the celerity from the first "
                   "harmonic's phase along the gauges against the potential-flow reference tank on the same scene (within "
                   "1\\,\\%), and the still level of the same flume without a wavemaker (within 0.05 spacings after 6~s).\n"
                << "\\begin{table}[htbp]\\centering\\small\n\\begin{tabular}{rrrrrr}\\toprule\n"
                   "per depth & celerity vs linear [\\%] & vs the tank [\\%] & decay [\\%/$L$] & still level [dx] & wall [s]\\\\\\midrule\n"
                << table.str() << "\\bottomrule\\end{tabular}\n\\caption{Celerity, decay and still level in shallow water.}\\end{table}\n";
  out.figure({"still_level", 1000, 500, "", {}, {level}, "The still level at the gauges after 6~s, in spacings."});
}

const bool registered = register_study(
    {"shallow-water", "few particles per depth: a shallow wave's celerity against the reference tank, and the still level", run, 12});

}  // namespace
}  // namespace studies
