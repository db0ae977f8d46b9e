// The wave-decay study: how fast regular waves lose height along a long flat
// flume, for the thesis preset and the modern preset, at three resolutions;
// what each costs. Base scenes: studies/wave-decay/base.toml (13 L, gauges 1L..10L) and
// quick.toml (7 L, gauges 1L..4L) for the quick and standard forms (the standard form is the
// 7 L flume at 10 and 14 per depth; the full form the 13 L flume at 10, 14 and 20).
#include <gnuplot-iostream.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "flume/wave_heights.hpp"
#include "io/outputs.hpp"
#include "io/plots.hpp"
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

void plot(const std::string& dir, const std::vector<CaseResult>& res, const std::vector<Decay>& dec, double L, double HB,
          std::size_t resolutions) {
  auto colours_of = [&](std::size_t k) { return colour(k / resolutions, k % resolutions, resolutions); };
  for (const char* ext : {"png", "pdf"}) {
    {
      Gnuplot gp;
      gp << io::figure_output(dir + "/amplitude", ext, 1200, 700);
      gp << "set title 'Wave height along the flume (first harmonic over the steady window)'\n";
      gp << "set xlabel 'x / L'\nset ylabel 'H / H_{Biesel}'\nset grid\nset key at graph 0.98, graph 0.42 right\nset yrange [0:1.05]\n";
      gp << "plot 1 with lines dt 2 lc rgb '#808080' title 'Biesel'";
      for (std::size_t k = 0; k < res.size(); ++k)
        if (dec[k].ok) gp << ", '-' with linespoints lw 2 pt 7 ps 0.6 lc rgb '" << colours_of(k) << "' title '" << res[k].c.label << "'";
      gp << "\n";
      for (std::size_t k = 0; k < res.size(); ++k) {
        if (!dec[k].ok) continue;
        std::vector<std::pair<double, double>> pts;
        for (std::size_t g = 0; g < dec[k].x.size(); ++g) pts.emplace_back(dec[k].x[g] / L, dec[k].H[g] / HB);
        gp.send1d(pts);
      }
    }
    {
      Gnuplot gp;
      gp << io::figure_output(dir + "/decay_cost", ext, 1000, 650);
      gp << "set title 'Decay per wavelength against the wall time of the run (one thread each, two runs at a time on 2 cores)'\n";
      gp << "set xlabel 'wall time [s]'\nset ylabel 'decay [% per wavelength]'\nset logscale xy\nset grid\nset key bottom left\n";
      gp << "plot 1 with lines dt 2 lc rgb '#808080' title 'goal: 1 % per wavelength'";
      for (std::size_t k = 0; k < res.size(); ++k)
        if (dec[k].ok) gp << ", '-' with points pt 7 ps 1.5 lc rgb '" << colours_of(k) << "' title '" << res[k].c.label << "'";
      gp << "\n";
      for (std::size_t k = 0; k < res.size(); ++k)
        if (dec[k].ok) gp.send1d(std::vector<std::pair<double, double>>{{res[k].run.wall_time_s, dec[k].decay_percent_per_L}});
    }
  }
}

}  // namespace

Verdict run_wave_decay(const std::string& dir, Form form, const SweepOptions& sweep) {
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
  auto res = run_sweep(base, cases, sweep);  // longest first, cores shared (run_sweep)
  std::vector<Decay> dec;
  for (const auto& r : res) dec.push_back(analyse(r));
  const auto& spec = res.front().spec;
  const auto w = waves::dispersion(spec.depth_m, spec.wavemaker.period_s, spec.g_mps2());
  const double HB = *spec.wavemaker.height_m;

  Verdict v;
  v.study = "wave-decay";
  v.form = form;
  io::AtomicTextFile csv(dir + "/heights.csv");
  csv.out() << "case,particles_per_depth,x_m,x_over_L,H_m,H_over_biesel\n";
  io::AtomicTextFile sum(dir + "/summary.csv");
  sum.out() << "case,status,particles,steps,wall_time_s,decay_percent_per_L,H1_over_biesel,celerity_error_percent\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    const auto& d = dec[k];
    v.particle_steps += r.particle_steps;
    for (std::size_t g = 0; g < d.x.size(); ++g)
      csv.out() << '"' << r.c.label << "\"," << r.spec.depth_m / r.spec.spacing_m << "," << d.x[g] << ","
                << d.x[g] / w.wavelength_m << "," << d.H[g] << "," << d.H[g] / HB << "\n";
    sum.out() << '"' << r.c.label << "\"," << (r.run.health.ok ? "ok" : "unstable") << "," << r.particles << ","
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
  csv.commit();
  sum.commit();
  plot(dir, res, dec, w.wavelength_m, HB, rows.size());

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
  std::ostringstream tex;
  tex.precision(3);
  tex << "% generated by sphflume study wave-decay; do not edit\n\\clearpage\n\\section{Wave decay along the flume"
      << (form == Form::full ? "" : form == Form::standard ? " (standard form)" : " (quick form)")
      << "}\n\\label{sec:wave-decay}\n"
      << "Regular waves with $kh = " << w.kh << "$, $H = " << HB << "$~m ($H/L = " << HB / w.wavelength_m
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
         "viscosity, Fourtakas density diffusion $\\delta = 0.1$, dummy-particle walls, square lattice).}\n\\end{table}\n"
      << "\\begin{figure}[htbp]\\centering\\includegraphics[width=0.85\\textwidth]{studies/wave-decay/amplitude.pdf}\n"
         "\\caption{Wave height along the flume against Biesel's.}\\end{figure}\n"
      << "\\begin{figure}[htbp]\\centering\\includegraphics[width=0.7\\textwidth]{studies/wave-decay/decay_cost.pdf}\n"
         "\\caption{What accuracy costs: decay per wavelength against wall time.}\\end{figure}\n"
      << findings_tex(v.findings);
  io::write_text_atomically(dir + "/section.tex", tex.str());
  return v;
}

}  // namespace studies
