// The sensitivity studies (thesis sec. III.1), on thesis case 2
// (studies/validation/case2.toml: d = 0.4 m, T = 4.1 s, stroke 0.34 m, 20 m tank):
//   smoothing-length: h/dx = 0.8, 1.0, 1.2 (the thesis's) and 1.5, 2.0, thesis preset, 500 x 10;
//   particle-count:   250 x 5, 400 x 8, 500 x 10 (the thesis's), 750 x 15 and (full form)
//                     1000 x 20 with the thesis preset; the modern preset at 500 x 10 and (full)
//                     750 x 15, 1000 x 20.
// Metrics as study-validation's for case 2: first-harmonic height, phase and NRMS at L against
// the potential-flow reference tank on the same scene (Ursell 107: linear theory does not
// apply; Biesel's height is reported beside it), plus wall time and particle-steps; runs.json
// feeds study-accuracy-cost.
#include <algorithm>
#include <functional>
#include <cmath>
#include <sstream>

#include "io/scene.hpp"
#include "studies/study.hpp"
#include "studies/wave_validation.hpp"

namespace studies {

namespace {

struct Variant { std::string label, preset; int rows; double h_over_dx; };  // h_over_dx 0: the preset's

// How far the height error at L of one configuration moves under a rounding-level change of the
// computation (the builds before and after the Verlet lists differ only in the order of the
// sums): by at most 0.3 percentage points at h >= 1.2 dx and in the particle-count runs, but
// by 1 point at h = 0.8 dx and 6 points at h = 1.0 dx, where a particle has 8 to 12 neighbours
// and the lattice's motion is irregular. Gaps below 1 point are not evidence.
constexpr double height_reproducibility_points = 1.0;

Case case_of(const Variant& v) {
  Case c{v.label, {"scene.preset=\"" + v.preset + "\"", "resolution.particles_per_depth=" + std::to_string(v.rows)}};
  // The preset's own ratio is left to the preset, so the run is the same scene as the other
  // studies' runs at that resolution (and the run cache serves it).
  const double preset_ratio = io::load_scene(thesis_case_scene(2), c.overrides).smoothing_ratio;
  if (v.h_over_dx > 0 && v.h_over_dx != preset_ratio) {
    std::ostringstream s;
    s << "resolution.smoothing_ratio=" << v.h_over_dx;
    c.overrides.push_back(s.str());
  }
  return c;
}

struct SweepOutcome {
  CaseReference reference;  // the tank on case 2's scene (its convergence: study-validation)
  std::vector<GaugeComparison> reference_cmp;  // the tank against theory
  std::vector<CaseResult> res;
  std::vector<std::vector<GaugeComparison>> cmp;
  std::vector<RunRecord> records;
};

SweepOutcome run_variants(const std::string& study, const std::vector<Variant>& vs, const SweepOptions& sweep) {
  std::vector<Case> cases;
  for (const Variant& v : vs) cases.push_back(case_of(v));
  SweepOutcome o;
  o.res = run_sweep(thesis_case_scene(2), cases, sweep);  // longest first, cores shared (run_sweep)
  o.reference = reference_of_case(o.res.front().spec, false, sweep);
  o.reference_cmp = compare_with_theory(o.res.front().spec, o.reference.run);
  for (const auto& r : o.res) {
    o.cmp.push_back(compare_with_theory(r, o.reference.run.ok ? &o.reference.run : nullptr));
    o.records.push_back(record_of(study, r, o.cmp.back()));
  }
  return o;
}

// |H1 / H1_ref - 1| at L of a record: against the reference tank (NaN without one).
double reference_error(const RunRecord& r) { return std::abs(r.H1_over_reference_L - 1); }

// Metrics of one run: stability, and at L the height, phase and NRMS against the reference tank.
void add_metrics(Verdict& v, const CaseResult& r, const std::vector<GaugeComparison>& g, const CaseReference& ref) {
  v.particle_steps += r.particle_steps;
  if (!r.run.health.ok) {
    v.metrics.push_back({"stable: " + r.c.label, 0, "the run finishes (" + r.run.health.detail + ")", 1, false, ""});
    return;
  }
  v.metrics.push_back({"stable: " + r.c.label, 1, "no NaN, no particle through a wall, density within bounds", 1, true, ""});
  const auto* c = gauge_at(g, 1.0);
  if (!c || !c->ok) return;
  if (!c->reference_ok) {
    v.metrics.push_back({"comparison with the reference tank at L, " + r.c.label, 0,
                         ref.run.ok ? "no reference record over the window" : ref.failure(), 1, false, ""});
    return;
  }
  v.metrics.push_back({"first-harmonic height / the reference tank's - 1 at L, " + r.c.label, 100 * (c->H1_over_reference - 1),
                       "potential-flow reference tank, same scene and window", 10, std::abs(c->H1_over_reference - 1) <= 0.10, "%"});
  v.metrics.push_back({"first-harmonic phase against the reference tank at L, " + r.c.label, c->phase_vs_reference_rad,
                       "potential-flow reference tank", 0.2, std::abs(c->phase_vs_reference_rad) <= 0.2, "rad"});
  v.metrics.push_back({"normalised RMS difference from the reference tank at L, " + r.c.label, c->nrms_reference,
                       "potential-flow reference tank over the steady window", 0.25, c->nrms_reference <= 0.25, ""});
}

std::string table_tex(const SweepOutcome& o, const std::string& first_column) {
  std::ostringstream t;
  t.precision(3);
  t << "\\begin{table}[htbp]\\centering\\scriptsize\\setlength{\\tabcolsep}{3pt}\n\\begin{tabular}{lrrrrrrrrr}\\toprule\n"
    << first_column
    << " & $H_1/H_B$ at $0.5L$ & at $L$ & at $1.5L$ & $H_1/H_{1,\\mathrm{ref}}$ at $L$ & phase [rad] & NRMS & particles & "
       "particle-steps & wall [s]\\\\\\midrule\n";
  if (o.reference.run.ok) {
    t << "reference tank & ";
    for (double x : {0.5, 1.0, 1.5}) {
      const auto* c = gauge_at(o.reference_cmp, x);
      t << (c && c->ok ? c->H1_over_biesel : NAN) << " & ";
    }
    t << "1 & 0 & 0 & " << o.reference.run.cells << " x " << o.reference.run.layers << " cells & & "
      << std::lround(o.reference.run.wall_time_s) << "\\\\\n";
  }
  for (std::size_t k = 0; k < o.res.size(); ++k) {
    const auto& r = o.res[k];
    t << tex_escape(r.c.label) << " & ";
    if (!r.run.health.ok) {
      t << "\\multicolumn{6}{c}{unstable: " << tex_escape(r.run.health.detail.substr(0, 60)) << "}";
    } else {
      for (double x : {0.5, 1.0, 1.5}) {
        const auto* c = gauge_at(o.cmp[k], x);
        t << (c && c->ok ? c->H1_over_biesel : NAN) << " & ";
      }
      const auto* c = gauge_at(o.cmp[k], 1.0);
      const bool ref = c && c->reference_ok;
      t << (ref ? c->H1_over_reference : NAN) << " & " << (ref ? c->phase_vs_reference_rad : NAN) << " & "
        << (ref ? c->nrms_reference : NAN);
    }
    t << " & " << r.particles << " & " << r.particle_steps << " & " << std::lround(r.run.wall_time_s) << "\\\\\n";
  }
  t << "\\bottomrule\\end{tabular}\n";
  return t.str();
}

// The report section of a sensitivity study: intro, table, the heights figure (findings follow).
void declare_section(StudyOutput& out, const std::string& title, const std::string& intro, const SweepOutcome& o,
                     const std::string& first_column, io::Figure heights) {
  out.section_title = title;
  out.section() << intro << "\n" << table_tex(o, first_column)
                << "\\caption{First-harmonic height against Biesel at the three gauges; height, phase and NRMS at $L$ against "
                   "the potential-flow reference tank; cost.}"
                   "\\end{table}\n";
  heights.report_width = 0.8;
  out.figure(std::move(heights));
}

// Height at each gauge (and at L) against the swept parameter.
io::Figure heights_figure(const std::string& title, const std::string& xlabel, const SweepOutcome& o, const std::vector<double>& xs,
                          const std::vector<std::string>& series_of, bool logx, const std::string& caption) {
  std::vector<std::string> series;
  for (const auto& s : series_of)
    if (std::find(series.begin(), series.end(), s) == series.end()) series.push_back(s);
  std::ostringstream range;
  range << "set xrange [" << *std::min_element(xs.begin(), xs.end()) * (logx ? 0.8 : 1.0) - (logx ? 0.0 : 0.1) << ":"
        << *std::max_element(xs.begin(), xs.end()) * (logx ? 1.25 : 1.0) + (logx ? 0.0 : 0.1) << "]";
  io::Panel p{title, xlabel, "H_1 / H_{Biesel}",
              {"set key bottom right", "set yrange [0:1.2]", range.str(),
               "set object 1 rect from graph 0, first 0.9 to graph 1, first 1.1 fc rgb '#40a040' fs transparent solid 0.12 noborder"},
              {io::reference_curve("1", "Biesel (band: 10 %)")}};
  if (logx) p.settings.push_back("set logscale x");
  // The reference tank's height at each gauge, a level line in that gauge's dash.
  for (std::size_t gi = 0; gi < o.reference_cmp.size() && gi < 3; ++gi)
    if (o.reference_cmp[gi].ok)
      p.curves.push_back(fixed(o.reference_cmp[gi].H1_over_biesel, 4) + " with lines lw 1.5 dt " + std::to_string(gi + 1) +
                         " lc rgb '#8a2be2' title " + io::gnuplot_quoted("reference tank, gauge " + o.reference_cmp[gi].gauge));
  for (std::size_t si = 0; si < series.size(); ++si)
    for (std::size_t gi = 0; gi < 3; ++gi) {
      io::Series pts;
      for (std::size_t k = 0; k < o.res.size(); ++k) {
        if (series_of[k] != series[si] || gi >= o.cmp[k].size()) continue;
        pts.title = series[si] + ", gauge " + o.cmp[k][gi].gauge;
        if (o.cmp[k][gi].ok) pts.add(xs[k], o.cmp[k][gi].H1_over_biesel);
      }
      if (pts.rows.empty()) continue;
      pts.with = "linespoints lw 2 pt " + std::to_string(5 + 2 * gi) + " ps 1.2 dt " + std::to_string(gi + 1) + " lc rgb '" +
                 io::house_colour(si) + "'";
      p.series.push_back(pts);
    }
  return {"heights", 1100, 650, "", {}, {p}, caption};
}

void declare_tables(StudyOutput& out, const SweepOutcome& o) {
  for (std::size_t k = 0; k < o.res.size(); ++k) add_metrics(out.verdict, o.res[k], o.cmp[k], o.reference);
  write_runs(out, o.records);
  std::ostream& csv = out.file("comparison.csv");
  csv << "run,gauge,x_over_L,periods,H1_over_biesel,phase_error_rad,a2_m,nrms_linear,H1_over_reference,phase_vs_reference_rad,"
         "nrms_reference\n";
  auto row = [&](const std::string& label, const GaugeComparison& c) {
    csv << '"' << label << "\"," << c.gauge << "," << c.x_over_L << "," << c.periods << "," << c.H1_over_biesel << ","
        << c.phase_error_rad << "," << c.a2_m << "," << c.nrms_linear << ",";
    if (c.reference_ok) csv << c.H1_over_reference << "," << c.phase_vs_reference_rad << "," << c.nrms_reference;
    else csv << ",,";
    csv << "\n";
  };
  for (const auto& c : o.reference_cmp) row("reference tank", c);
  for (std::size_t k = 0; k < o.res.size(); ++k)
    for (const auto& c : o.cmp[k]) row(o.res[k].c.label, c);
}

// The run of `o` whose height at L is nearest the reference tank's, among stable ones.
std::size_t best_run(const SweepOutcome& o, const std::function<bool(std::size_t)>& among) {
  std::size_t best = o.res.size();
  for (std::size_t k = 0; k < o.res.size(); ++k)
    if (among(k) && o.records[k].stable && std::isfinite(reference_error(o.records[k])) &&
        (best == o.res.size() || reference_error(o.records[k]) < reference_error(o.records[best])))
      best = k;
  return best;
}

void run_smoothing_length(const StudyContext& ctx, StudyOutput& out) {
  const int rows = ctx.form == Form::quick ? 5 : 10;
  std::vector<Variant> vs;
  for (double h : {0.8, 1.0, 1.2, 1.5, 2.0}) {
    std::ostringstream l;
    l << "thesis preset, h = " << h << " dx";  // the preset in the label: the metrics say whose scheme they judge
    vs.push_back({l.str(), "thesis", rows, h});
  }
  const auto o = run_variants("smoothing-length", vs, ctx.sweep);
  declare_tables(out, o);
  Verdict& v = out.verdict;
  std::vector<double> xs;
  for (const auto& x : vs) xs.push_back(x.h_over_dx);
  std::ostringstream title;
  title << "Thesis case 2, thesis preset, " << 50 * rows << " x " << rows << ": first-harmonic height against h / dx";

  const std::size_t b = best_run(o, [](std::size_t) { return true; });
  std::ostringstream f;
  f.precision(3);
  if (b < o.res.size()) {
    const std::size_t b2 = best_run(o, [&](std::size_t k) { return k != b; });
    f << "Nearest the reference tank at L: " << o.res[b].c.label << " (height error " << 100 * reference_error(o.records[b]) << " %";
    if (b2 < o.res.size()) f << "; next " << o.res[b2].c.label << ", " << 100 * reference_error(o.records[b2]) << " %";
    f << "); the thesis found h = 1.2 dx best: ";
    std::size_t thesis = o.res.size();
    for (std::size_t k = 0; k < vs.size(); ++k)
      if (vs[k].h_over_dx == 1.2 && o.res[k].run.health.ok) thesis = k;
    if (thesis == b) f << "this holds here";
    else if (thesis == o.res.size()) f << "that run did not finish";
    else {
      const double gap = 100 * (reference_error(o.records[thesis]) - reference_error(o.records[b]));
      f << "h = 1.2 dx is " << gap << " points further from the reference, "
        << (gap <= height_reproducibility_points
                ? "within the reproducibility of these heights (a rounding-level change of the computation moves them by up to "
                  "0.3 points at h >= 1.2 dx), so h = 1.2 dx and " + o.res[b].c.label + " are not distinguished here"
                : "beyond the reproducibility of these heights: this does not hold here");
    }
    v.findings.push_back(f.str());
  }
  for (std::size_t k = 0; k < o.res.size(); ++k) {
    std::ostringstream g;
    g.precision(3);
    g << o.res[k].c.label << ": ";
    if (!o.res[k].run.health.ok) g << "unstable (" << o.res[k].run.health.detail << ")";
    else g << "height at L " << 100 * (o.records[k].H1_over_reference_L - 1) << " % from the reference tank's ("
           << 100 * (o.records[k].H1_over_biesel_L - 1) << " % from Biesel), NRMS " << o.records[k].nrms_reference_L
           << " against the tank, " << std::lround(o.res[k].run.wall_time_s) << " s";
    v.findings.push_back(g.str());
  }
  std::ostringstream intro;
  intro << "Thesis case 2 (Section~\\ref{sec:validation}) with the thesis preset (cubic spline, artificial viscosity "
           "$\\alpha = 0.1$, Lennard-Jones walls, staggered lattice) at "
        << 50 * rows << "~$\\times$~" << rows << " particles, $h/\\Delta x$ = 0.8, 1.0, 1.2 (the thesis's) and 1.5, 2.0.";
  declare_section(out, "Sensitivity to the smoothing length", intro.str(), o, "$h$",
                  heights_figure(title.str(), "h / dx", o, xs, std::vector<std::string>(vs.size(), "thesis preset"), false,
                                 "First-harmonic height against $h/\\Delta x$ at the three gauges."));
}

void run_particle_count(const StudyContext& ctx, StudyOutput& out) {
  const Form form = ctx.form;
  std::vector<Variant> vs;
  auto add = [&](const std::string& preset, int rows) {
    vs.push_back({preset + " preset, " + std::to_string(50 * rows) + " x " + std::to_string(rows), preset, rows, 0});
  };
  if (form == Form::quick) {
    for (int n : {5, 8}) add("thesis", n);
  } else {
    for (int n : {5, 8, 10, 15}) add("thesis", n);
    add("modern", 10);
    if (form == Form::full) {
      add("thesis", 20);
      add("modern", 15);
      add("modern", 20);
    }
  }
  const auto o = run_variants("particle-count", vs, ctx.sweep);
  declare_tables(out, o);
  Verdict& v = out.verdict;
  std::vector<double> xs;
  std::vector<std::string> series;
  for (const auto& x : vs) {
    xs.push_back(x.rows);
    series.push_back(x.preset + " preset");
  }

  for (const std::string preset : {"thesis", "modern"}) {
    const std::size_t b = best_run(o, [&](std::size_t k) { return vs[k].preset == preset; });
    if (b == o.res.size()) continue;
    std::ostringstream f;
    f.precision(3);
    f << preset << " preset: nearest the reference tank at L with " << vs[b].rows * 50 << " x " << vs[b].rows
      << " (height error " << 100 * reference_error(o.records[b]) << " %, " << std::lround(o.res[b].run.wall_time_s)
      << " s); H1 / H1_ref - 1 by count:";
    for (std::size_t k = 0; k < vs.size(); ++k)
      if (vs[k].preset == preset)
        f << " " << vs[k].rows * 50 << "x" << vs[k].rows << " "
          << (o.records[k].stable ? 100 * (o.records[k].H1_over_reference_L - 1) : NAN) << " %";
    v.findings.push_back(f.str());
  }
  // The finest modern run is the other yardstick (self-convergence: what refining still changes).
  std::size_t finest = vs.size();
  for (std::size_t k = 0; k < vs.size(); ++k)
    if (vs[k].preset == "modern" && o.records[k].stable && (finest == vs.size() || vs[k].rows > vs[finest].rows)) finest = k;
  if (finest < vs.size()) {
    std::ostringstream f;
    f.precision(3);
    f << "Against the finest modern run (" << vs[finest].rows * 50 << " x " << vs[finest].rows << ", H1 at L "
      << o.records[finest].H1_over_biesel_L << " x Biesel):";
    for (std::size_t k = 0; k < vs.size(); ++k)
      if (k != finest && o.records[k].stable)
        f << " " << vs[k].preset << " " << vs[k].rows * 50 << "x" << vs[k].rows << " "
          << 100 * (o.records[k].H1_over_biesel_L / o.records[finest].H1_over_biesel_L - 1) << " %";
    v.findings.push_back(f.str());
  }
  declare_section(out, "Sensitivity to the particle count",
                  "Thesis case 2 at the thesis's 250~$\\times$~5, 400~$\\times$~8 and 500~$\\times$~10 particles (columns over "
                  "the 20~m tank $\\times$ rows over the depth) and finer, with the thesis preset, and the modern preset beside it.",
                  o, "run",
                  heights_figure("Thesis case 2: first-harmonic height against the particles per depth (columns = 50 x rows)",
                                 "particles per depth", o, xs, series, true,
                                 "First-harmonic height against the particles per depth."));
}

const bool registered_smoothing = register_study(
    {"smoothing-length", "thesis case 2 with h = 0.8, 1.0, 1.2 (the thesis's), 1.5 and 2 x the spacing", run_smoothing_length, 40});
const bool registered_count = register_study(
    {"particle-count", "thesis case 2 from 250 x 5 to 1000 x 20 particles, both presets", run_particle_count, 41});

}  // namespace

}  // namespace studies
