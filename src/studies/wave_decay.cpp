// The wave-decay study: how fast regular waves lose height along a long flat
// flume, for the thesis preset and the modern preset, at three resolutions;
// what each costs. Base scenes: studies/wave-decay/base.toml (13 L, gauges 1L..10L) and
// quick.toml (7 L, gauges 1L..4L) for the quick and standard forms (the standard form is the
// 7 L flume at 10 and 14 per depth; the full form the 13 L flume at 10, 14 and 20).
#include <cmath>
#include <numbers>
#include <sstream>

#include "flume/wave_heights.hpp"
#include "studies/study.hpp"
#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"

namespace studies {
namespace {

struct Config { std::string label, short_label; std::vector<std::string> sets; };

const std::vector<Config> configs{
    {"thesis preset", "thesis", {"scene.preset=\"thesis\""}},
    {"modern preset", "modern", {"scene.preset=\"modern\""}},
};

using Decay = flume::WaveDecay;

Decay analyse(const CaseResult& r) {
  if (!r.run.health.ok) return {};
  return flume::wave_decay(r.spec, r.t, r.eta);
}

// Colour families per configuration (blues: thesis; reds: modern), darker = finer.
std::string colour(std::size_t config, std::size_t resolution, std::size_t resolutions) {
  static const char* family[2][3] = {{"#9fc3ff", "#4f8fef", "#1f4f9f"}, {"#ffb090", "#f07040", "#b03000"}};
  const std::size_t r = resolutions <= 1 ? 2 : resolution * 2 / (resolutions - 1);
  return family[config % 2][std::min<std::size_t>(r, 2)];
}

// The figures: height along the flume against Biesel's; decay against wall time.
void declare_figures(StudyOutput& out, const std::vector<CaseResult>& res, const std::vector<Decay>& dec, double L,
                     double HB, std::size_t resolutions) {
  auto colours_of = [&](std::size_t k) { return colour(k / resolutions, k % resolutions, resolutions); };
  io::Panel heights{"Wave height along the flume (first harmonic over the steady window)", "x / L", "H / H_{Biesel}",
                    {"set key at graph 0.98, graph 0.42 right", "set yrange [0:1.05]"}, {io::reference_curve("1", "Biesel")}};
  io::Panel cost{"Decay per wavelength against the wall time of the run (one thread each, two runs at a time on 2 cores)",
                 "wall time [s]", "decay [% per wavelength]", {"set logscale xy", "set yrange [0.5:100]", "set key top right"},
                 {io::reference_curve("1", "goal: 1 % per wavelength")}};
  for (std::size_t k = 0; k < res.size(); ++k) {
    if (!dec[k].ok) continue;
    io::Series h{res[k].c.label, "linespoints pt 7 ps 0.6 lc rgb '" + colours_of(k) + "'"};
    for (std::size_t g = 0; g < dec[k].x.size(); ++g) h.add(dec[k].x[g] / L, dec[k].H[g] / HB);
    heights.series.push_back(h);
    io::Series c{res[k].c.label, "points pt 7 ps 1.5 lc rgb '" + colours_of(k) + "'"};
    c.add(res[k].run.wall_time_s, dec[k].decay_percent_per_L);
    cost.series.push_back(c);
  }
  out.figure({"amplitude", 1200, 700, "", {}, {heights}, "Wave height along the flume against Biesel's."});
  out.figure({"decay_cost", 1000, 650, "", {}, {cost}, "What accuracy costs: decay per wavelength against wall time.", 0.7});
}


void run(const StudyContext& ctx, StudyOutput& out) {
  const Form form = ctx.form;
  const bool short_flume = form != Form::full;  // the quick and the standard form
  const std::string base = short_flume ? "studies/wave-decay/quick.toml" : "studies/wave-decay/base.toml";
  const std::vector<int> rows = short_flume ? std::vector<int>{10, 14} : std::vector<int>{10, 14, 20};
  std::vector<Case> cases;
  for (const Config& c : configs)
    for (int n : rows) {
      Case k{c.label + ", " + std::to_string(n) + " per depth", c.sets};
      k.overrides.push_back("resolution.particles_per_depth=" + std::to_string(n));
      cases.push_back(k);
    }
  auto res = run_sweep(base, cases, ctx.sweep);  // longest first, cores shared (run_sweep)
  std::vector<Decay> dec;
  for (const auto& r : res) dec.push_back(analyse(r));
  const auto& spec = res.front().spec;
  const auto w = waves::dispersion(spec.depth_m, spec.wavemaker.period_s, spec.g_mps2());
  const double HB = *spec.wavemaker.height_m;

  Verdict& v = out.verdict;
  std::ostream& csv = out.file("heights.csv");
  csv << "case,particles_per_depth,x_m,x_over_L,H_m,H_over_biesel\n";
  std::ostream& sum = out.file("summary.csv");
  sum << "case,status,particles,steps,wall_time_s,decay_percent_per_L,H1_over_biesel,celerity_error_percent\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    const auto& d = dec[k];
    v.particle_steps += r.particle_steps;
    for (std::size_t g = 0; g < d.x.size(); ++g)
      csv << '"' << r.c.label << "\"," << r.spec.depth_m / r.spec.spacing_m << "," << d.x[g] << ","
                << d.x[g] / w.wavelength_m << "," << d.H[g] << "," << d.H[g] / HB << "\n";
    sum << '"' << r.c.label << "\"," << (r.run.health.ok ? "ok" : "unstable") << "," << r.particles << ","
              << r.run.steps << "," << r.run.wall_time_s << "," << d.decay_percent_per_L << "," << d.H1_over_biesel << ","
              << d.celerity_error_percent << "\n";
    if (!r.run.health.ok) {
      v.metrics.push_back({"stable: " + r.c.label, 0, "the run finishes (" + r.run.health.detail + ")", 1, false, ""});
      continue;
    }
    v.metrics.push_back({"decay per wavelength, " + r.c.label, d.decay_percent_per_L, "goal: at most 1 % per wavelength",
                         1.0, d.ok && d.decay_percent_per_L <= 1.0, "%/L"});
    v.metrics.push_back({"height at 1L / Biesel - 1, " + r.c.label, 100 * (d.H1_over_biesel - 1),
                         "Biesel piston transfer function", 5.0, d.ok && std::abs(d.H1_over_biesel - 1) <= 0.05, "%"});
    v.metrics.push_back({"celerity error, " + r.c.label, d.celerity_error_percent, "linear dispersion relation", 2.0,
                         d.ok && std::abs(d.celerity_error_percent) <= 2.0, "%"});
  }

  // Findings: the cheapest run of each configuration that meets the goal, or the best it got.
  for (const Config& c : configs) {
    double best = 1e9, cost = 0;
    std::string which;
    for (std::size_t k = 0; k < res.size(); ++k)
      if (res[k].c.label.rfind(c.label, 0) == 0 && dec[k].ok && dec[k].decay_percent_per_L < best) {
        best = dec[k].decay_percent_per_L;
        cost = res[k].run.wall_time_s;
        which = res[k].c.label;
      }
    std::ostringstream f;
    f.precision(3);
    if (which.empty()) f << c.label << ": no run could be analysed";
    else f << c.label << ": best decay " << best << " % per wavelength (" << which << ", " << cost << " s)"
           << (best <= 1.0 ? ", meeting the 1 % goal" : ", short of the 1 % goal");
    v.findings.push_back(f.str());
  }

  // The report's section.
  out.section_title = std::string("Wave decay along the flume") + (form == Form::standard ? " (standard form)" : "");
  std::ostream& tex = out.section();
  tex << "Regular waves with $kh = " << w.kh << "$, $H = " << HB << "$~m ($H/L = " << HB / w.wavelength_m
      << "$) travel along a flat flume with a sponge at its end; the first-harmonic height is measured every "
         "half wavelength over the steady part of the record and fitted as $H_0 e^{-\\kappa x}$. "
      << (short_flume ? "This form runs a 7-wavelength flume with gauges up to 4$L$; \\texttt{make study-wave-decay FULL=1} "
                        "runs the full one (13 wavelengths, gauges up to 10$L$, also 20 per depth).\n"
                      : "\n")
      << "\\begin{table}[htbp]\\centering\\small\n\\begin{tabular}{lrrrr}\\toprule\n"
         "case & decay [\\%/$L$] & $H(L)/H_B$ & celerity err.\\ [\\%] & wall time [s] \\\\\\midrule\n";
  for (std::size_t k = 0; k < res.size(); ++k)
    tex << configs[k / rows.size()].short_label << ", " << rows[k % rows.size()] << " per depth & " << dec[k].decay_percent_per_L << " & " << dec[k].H1_over_biesel << " & " << dec[k].celerity_error_percent
        << " & " << std::lround(res[k].run.wall_time_s) << " \\\\\n";
  tex << "\\bottomrule\\end{tabular}\n\\caption{Wave decay, height at one wavelength and celerity error for each "
         "configuration and resolution (particles per depth). Thesis: the thesis preset (cubic spline, $h = 1.2\\,\\Delta x$, "
         "$\\alpha = 0.1$, Lennard-Jones walls); modern: the modern preset (Wendland C2, $h = 2\\,\\Delta x$, laminar "
         "viscosity, Fourtakas density diffusion $\\delta = 0.1$, dummy-particle walls, square lattice).}\n\\end{table}\n";
  declare_figures(out, res, dec, w.wavelength_m, HB, rows.size());
  out.preview("wave-decay", "The wave-decay study's base scene as built: gauges every half wavelength.");
}

const bool registered = register_study(
    {"wave-decay", "how fast each preset's waves lose height along a long flat flume, and what it costs", run, 10});

}  // namespace

}  // namespace studies
