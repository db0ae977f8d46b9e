// The open-boundary studies (thesis sec. III.1): how well each absorber at the far
// end absorbs thesis case 1 (d = 0.8 m, T = 2 s, stroke 0.1 m).
//   open-boundary-type:    no treatment, vertical plates, horizontal plates, lattice, sponge;
//   open-boundary-spacing: vertical plates every 2, 3, 4 particle spacings;
//   open-boundary-length:  vertical plates over 0.5 L to 2 L.
// Base scene: studies/open-boundary/base.toml. Each case is run with the thesis preset at the
// thesis's 10 particles per depth and with the modern preset at the same resolution.
//
// The absorber's reflection coefficient. Three gauges (4.5 L, 4.6 L, 4.75 L: Mansard & Funke's
// spacing rule x12 = L/10, x13 = L/4) lie between the paddle and the zone, which starts at
// 5.5 L. Their window opens when the wave reflected at the far end of the zone has passed the
// first gauge, one period after the ramp (ramp + T + (2 x_end - x_1) / c_g), and closes when
// the wave reflected by the zone's front and re-reflected by the paddle reaches it
// ((2 x_s + x_1) / c_g); whole periods only. The scheme's own decay along the flume makes the
// reflected wave lose height between the zone and the gauges, so Kr is also given corrected
// for it: Kr exp(2 kappa (x_s - x_c)), kappa fitted on the incident wave alone at three
// upstream gauges (1.5 L, 2.5 L, 3.5 L), each in its window before any reflection arrives.
#include <cmath>
#include <sstream>

#include "flume/flume.hpp"
#include "io/scene.hpp"
#include "studies/open_boundary.hpp"
#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"
#include "waves/reflection.hpp"

namespace studies {

namespace {
const std::string base_scene = "studies/open-boundary/base.toml";
// The base scene's wavelength (its depth and period, by linear dispersion).
double base_wavelength_m() {
  const flume::FlumeSpec s = io::load_scene(base_scene);
  return waves::dispersion(s.depth_m, s.wavemaker.period_s, s.g_mps2()).wavelength_m;
}
}  // namespace
namespace {

struct PresetForm { std::string label; std::vector<std::string> sets; };
const PresetForm thesis_form{"thesis preset, 10 per depth", {"scene.preset=\"thesis\"", "resolution.particles_per_depth=10"}};
const PresetForm modern_form{"modern preset, 10 per depth", {"scene.preset=\"modern\"", "resolution.particles_per_depth=10"}};
const PresetForm modern_fine_form{"modern preset, 20 per depth", {"scene.preset=\"modern\"", "resolution.particles_per_depth=20"}};

// How far the Kr of one configuration moves under a rounding-level change of the computation:
// the build before the Verlet lists and the one after differ only in the order of the sums,
// and moved the modern preset's Kr by 0.01 to 0.04 (vertical plates, lattice, the spacings
// and lengths) and by 0.062 (horizontal plates, 0.180 -> 0.118). Differences below this
// are not evidence for one configuration over another.
constexpr double kr_reproducibility = 0.06;

// Positions in wavelengths (see the header).
constexpr double zone_start_L = 5.5;
const std::vector<double> upstream_L{1.5, 2.5, 3.5}, separation_L{4.5, 4.6, 4.75};

}  // namespace

AbsorberOutcome analyse_absorber(const CaseResult& r) {
  AbsorberOutcome o;
  if (!r.run.health.ok) { o.why = r.run.health.detail; return o; }
  const auto& s = r.spec;
  const double T = s.wavemaker.period_s;
  const auto w = waves::dispersion(s.depth_m, T, s.g_mps2());
  const double L = w.wavelength_m, cg = w.group_celerity_mps, ramp = s.wavemaker.ramp_periods * T;
  const double xs = zone_start_L * L, xend = s.length_m;
  const std::size_t nu = upstream_L.size();
  // Decay of the incident wave: each upstream gauge before the first reflection (from x_s).
  std::vector<double> xu, Hu;
  for (std::size_t k = 0; k < nu; ++k) {
    const double x = s.gauges[k].x_m, t0 = x / cg + ramp + T, t1 = (2 * xs - x) / cg;
    if (t1 - t0 < T) continue;
    const auto h = waves::harmonic_analysis(r.t, r.eta[k], T, t0, t1, 3);
    xu.push_back(x);
    Hu.push_back(2 * h.amplitude[0]);
  }
  const double kappa = xu.size() >= 2 ? waves::exponential_decay_fit(xu, Hu).kappa : 0.0;
  o.decay_per_L = 100 * (1 - std::exp(-kappa * L));
  // Separation window.
  const double x1 = s.gauges[nu].x_m;
  const double t_from = ramp + T + (2 * xend - x1) / cg, t_to = (2 * xs + x1) / cg;
  if (t_to - t_from < 2 * T) {
    std::ostringstream m;
    m << "the separation window [" << t_from << ", " << t_to << "] s holds fewer than two periods";
    o.why = m.str();
    return o;
  }
  std::vector<std::vector<double>> rec;
  std::vector<double> pos;
  for (std::size_t k = nu; k < nu + separation_L.size(); ++k) { rec.push_back(r.eta[k]); pos.push_back(s.gauges[k].x_m); }
  const auto mf = waves::separate_reflection(r.t, rec, pos, T, s.depth_m, t_from, t_to, waves::ReflectionMethod::MansardFunke, s.g_mps2());
  o.Kr = mf.Kr;
  const double xc = (pos.front() + pos.back()) / 2;
  o.Kr_corrected = mf.Kr * std::exp(2 * kappa * (xs - xc));
  o.t_from = mf.t_from;
  o.t_to = mf.t_to;
  // Steadiness: height per period at the first separation gauge from the window's start to
  // the end of the record, as coefficient of variation.
  double sum = 0, sum2 = 0;
  for (double t = t_from; t + T <= r.t.back() + 1e-9; t += T) {
    const auto h = waves::harmonic_analysis(r.t, r.eta[nu], T, t, t + T, 1);
    o.period_mid.push_back(t + T / 2);
    o.period_height.push_back(2 * h.amplitude[0]);
    sum += o.period_height.back();
    sum2 += o.period_height.back() * o.period_height.back();
  }
  const double n = static_cast<double>(o.period_height.size());
  if (n >= 2) o.steadiness = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) / (sum / n);
  o.ok = true;
  return o;
}

std::vector<std::string> absorber_sets(const Absorber& a, double L) {
  const double xs = zone_start_L * L, lz = a.length_L * L;
  std::vector<std::string> sets{"tank.length_m=" + std::to_string(xs + lz)};
  if (a.type == "none") return sets;
  sets.push_back("absorber.type=\"" + a.type + "\"");
  sets.push_back("absorber.length_m=" + std::to_string(lz));
  if (a.type != "sponge") {
    sets.push_back("absorber.spacing=" + std::to_string(a.spacing));
    sets.push_back("absorber.start_m=" + std::to_string(xs));
  }
  return sets;
}

namespace {

// "modern preset, 20 per depth" -> "modern, 20", for the tables.
std::string short_label(std::string s) {
  for (const char* cut : {" preset", " per depth"})
    if (const auto p = s.find(cut); p != std::string::npos) s.erase(p, std::string(cut).size());
  return s;
}

void run_open_boundary(const std::vector<Absorber>& absorbers, const std::vector<PresetForm>& forms, const SweepOptions& sweep,
                       const std::string& what, const std::string& thesis_best, StudyOutput& out_files) {
  const std::string base = base_scene;
  const double L = base_wavelength_m();
  std::vector<Case> cases;
  for (const PresetForm& f : forms)
    for (const Absorber& a : absorbers) {
      Case c{a.label + ", " + f.label, f.sets};
      for (const auto& s : absorber_sets(a, L)) c.overrides.push_back(s);
      cases.push_back(c);
    }
  const auto res = run_sweep(base, cases, sweep);
  std::vector<AbsorberOutcome> out;
  for (const auto& r : res) out.push_back(analyse_absorber(r));

  Verdict& v = out_files.verdict;
  std::ostream& csv = out_files.file("summary.csv");
  csv << "absorber,form,status,Kr,Kr_decay_corrected,decay_percent_per_L,height_cv,window_from_s,window_to_s,"
               "particles,steps,wall_time_s\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    const auto& o = out[k];
    const Absorber& a = absorbers[k % absorbers.size()];
    const PresetForm& f = forms[k / absorbers.size()];
    v.particle_steps += r.particle_steps;
    csv << '"' << a.label << "\",\"" << f.label << "\"," << (o.ok ? "ok" : "failed") << "," << o.Kr << ","
              << o.Kr_corrected << "," << o.decay_per_L << "," << o.steadiness << "," << o.t_from << "," << o.t_to << ","
              << r.particles << "," << r.run.steps << "," << r.run.wall_time_s << "\n";
    if (!o.ok) {
      v.metrics.push_back({"analysed: " + r.c.label, 0, o.why, 1, false, ""});
      continue;
    }
    // The bound for the best absorber is Kr <= 0.10 at the production resolution; each
    // absorber is reported against it, the plain wall included (it must miss).
    v.metrics.push_back({"Kr (decay-corrected), " + r.c.label, o.Kr_corrected,
                         "target: the best absorber reflects at most 10 %", 0.10, o.Kr_corrected <= 0.10, ""});
    v.metrics.push_back({"Kr (as measured), " + r.c.label, o.Kr, "Mansard-Funke, three gauges", 0.10, o.Kr <= 0.10, ""});
  }

  // Findings: the best absorber per form, and whether the thesis's conclusion holds.
  for (std::size_t f = 0; f < forms.size(); ++f) {
    // The thesis compared structures only: its conclusion is checked among them, the plain
    // wall and the sponge aside.
    std::size_t best = absorbers.size();
    for (std::size_t a = 0; a < absorbers.size(); ++a) {
      const auto& o = out[f * absorbers.size() + a];
      const bool structure = absorbers[a].type != "none" && absorbers[a].type != "sponge";
      if (structure && o.ok && (best == absorbers.size() || o.Kr_corrected < out[f * absorbers.size() + best].Kr_corrected)) best = a;
    }
    std::ostringstream m;
    m.precision(3);
    if (best == absorbers.size()) m << forms[f].label << ": no case could be analysed";
    else {
      const auto& o = out[f * absorbers.size() + best];
      std::size_t thesis = absorbers.size();
      for (std::size_t a = 0; a < absorbers.size(); ++a)
        if (absorbers[a].label.find(thesis_best) != std::string::npos && out[f * absorbers.size() + a].ok) thesis = a;
      m << forms[f].label << ": the structure that reflects least is " << absorbers[best].label << " (Kr " << o.Kr_corrected
        << " decay-corrected, " << o.Kr << " as measured); the thesis found " << thesis_best << " best: ";
      if (o.decay_per_L > 20) m << "this form cannot judge it";
      else if (thesis == best) m << "its conclusion holds here";
      else if (thesis == absorbers.size()) m << "that case could not be analysed";
      else {
        const double gap = out[f * absorbers.size() + thesis].Kr_corrected - o.Kr_corrected;
        if (gap <= kr_reproducibility)
          m << "it reflects " << out[f * absorbers.size() + thesis].Kr_corrected << ", only " << gap
            << " more, within the reproducibility of these Kr (" << kr_reproducibility
            << ": a rounding-level change of the computation moves them that much), so the data do not decide";
        else
          m << "it reflects " << out[f * absorbers.size() + thesis].Kr_corrected << ", " << gap
            << " more, beyond the reproducibility of these Kr (" << kr_reproducibility << "): its conclusion does not hold here";
      }
      if (o.decay_per_L > 20)
        m << ". The scheme decays by " << o.decay_per_L << " % per wavelength in this form, so the reflected wave "
          << "reaching the gauges is much weaker than the one leaving the absorber and the decay correction, which "
             "assumes a uniform exponential decay, is not reliable (values above 1 are not physical)";
    }
    v.findings.push_back(m.str());
  }

  // Figures: Kr per absorber and form; the height per period at the first separation gauge.
  std::string ticks = "set xtics (";
  for (std::size_t a = 0; a < absorbers.size(); ++a) ticks += (a ? ", " : "") + io::gnuplot_quoted(absorbers[a].label) + " " + std::to_string(a);
  io::Panel kr{"Reflection coefficient of the far end (" + what + "), thesis case 1", "", "K_r",
               {"set grid noxtics ytics", "set yrange [0:*]", ticks + ") rotate by -20",
                "set xrange [-0.5:" + std::to_string(absorbers.size() - 0.5) + "]"},
               {io::reference_curve("0.1", "K_r = 0.10")}};
  for (std::size_t f = 0; f < forms.size(); ++f) {
    io::Series c{forms[f].label + ", decay-corrected", "linespoints lw 2 pt 7 lc rgb '" + std::string(io::house_colour(f)) + "'"};
    io::Series m{forms[f].label + ", as measured", "points pt 6 ps 1.5 lc rgb '" + std::string(io::house_colour(f)) + "'"};
    for (std::size_t a = 0; a < absorbers.size(); ++a) {
      const auto& o = out[f * absorbers.size() + a];
      if (o.ok) { c.add(a, o.Kr_corrected); m.add(a, o.Kr); }
    }
    kr.series.push_back(c);
    kr.series.push_back(m);
  }
  io::Panel steady{"Wave height per period at x = 4.5 L after the reflection has arrived", "t [s]", "H [m]", {"set key outside right"}};
  for (std::size_t k = 0; k < res.size(); ++k) {
    io::Series p{res[k].c.label, "linespoints lw 1.5"};
    for (std::size_t i = 0; i < out[k].period_mid.size(); ++i) p.add(out[k].period_mid[i], out[k].period_height[i]);
    steady.series.push_back(p);
  }

  out_files.section_title = "Open-boundary structure: " + what;
  std::ostream& tex = out_files.section();
  tex << "Thesis case 1 ($d = 0.8$~m, $T = 2$~s, stroke 0.1~m) with the absorber zone from $x_s = " << zone_start_L
      << "\\,L$ to the far wall. Kr by Mansard \\& Funke from gauges at 4.5, 4.6 and 4.75~$L$ in the window between the "
         "arrival of the wave reflected at the zone's far end and that of the paddle's re-reflection; also corrected "
         "for the scheme's decay along the flume, measured on the incident wave at 1.5, 2.5 and 3.5~$L$.\n"
      << (forms.size() == 1 ? "Only the modern preset runs in this form: the thesis preset loses half the wave height per "
                              "wavelength, so its Kr cannot be measured (Section~\\ref{sec:open-boundary-type}); "
                              "\\texttt{make studies FULL=1} runs it too.\n"
                            : "")
      << "\\begin{table}[htbp]\\centering\\small\n\\begin{tabular}{llrrrrr}\\toprule\n"
         "absorber & form & $K_r$ & $K_r$ corr. & decay [\\%/$L$] & height CV & wall time [s]\\\\\\midrule\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& o = out[k];
    tex << absorbers[k % absorbers.size()].label << " & " << short_label(forms[k / absorbers.size()].label) << " & ";
    if (o.ok) tex << o.Kr << " & " << o.Kr_corrected << " & " << o.decay_per_L << " & " << o.steadiness;
    else tex << "\\multicolumn{4}{c}{not analysed}";
    tex << " & " << res[k].run.wall_time_s << "\\\\\n";
  }
  tex << "\\bottomrule\\end{tabular}\\caption{Reflection of the far end (" << what << ").}\\end{table}\n";
  out_files.figure({"reflection", 1100, 650, "", {}, {kr}, "Kr per absorber."});
  out_files.figure({"steadiness", 1100, 650, "", {}, {steady}, "Wave height per period at 4.5~$L$."});
}

// A drawing of each structure type as built (particles near the zone's start), for the report.
io::Figure types_figure(const std::vector<Absorber>& absorbers) {
  const std::string base = base_scene;
  const double L = base_wavelength_m(), xs = zone_start_L * L;
  io::Figure fig{"types", 1200, 0, "", {"set size ratio -1", "set xrange [-0.6:1.6]", "set yrange [-0.15:1.25]", "set key outside right"}};
  fig.caption = "The three open-boundary structures as built (sphflume's own definitions: the thesis gives no "
                "drawing): vertical plates, horizontal plates and a lattice of single wall particles.";
  for (const auto& a : absorbers) {
    if (a.type == "none" || a.type == "sponge") continue;
    const flume::Flume fl(io::load_scene(base, absorber_sets(a, L)));
    io::Series water{"water", "points pt 7 ps 0.5 lc rgb '#3070d0'"}, wall{"wall", "points pt 7 ps 0.6 lc rgb 'black'"};
    const auto& f = fl.solver().fluid();
    const auto& w = fl.solver().walls();
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.x[i] > xs - 0.6 && f.x[i] < xs + 1.6) water.add(f.x[i] - xs, f.y[i]);
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w.x[i] > xs - 0.6 && w.x[i] < xs + 1.6) wall.add(w.x[i] - xs, w.y[i]);
    std::ostringstream t;
    t.precision(3);
    t << a.label << ", spacing " << a.spacing << " dx (dx = " << fl.spacing() << " m): the zone starts at x - x_s = 0";
    fig.panels.push_back({t.str(), "x - x_s [m]", "y [m]", {}, {}, {water, wall}});
  }
  fig.height_px = 420 * static_cast<int>(fig.panels.size());
  return fig;
}

// The thesis preset decays the wave by 50 % per wavelength at 10 per depth, so its Kr cannot be
// measured (study open-boundary-type, which always runs it); the spacing and length sweeps run
// it in the full form only.
std::vector<PresetForm> presets_of(Form form) {
  if (form == Form::full) return {thesis_form, modern_form};
  return {modern_form};
}

// The type study runs both presets at 10 per depth in every form; the full form adds the modern
// preset at 20 per depth (dx = 0.04 m), where the gaps between plates hold five particles.
void run_type(const StudyContext& ctx, StudyOutput& out) {
  const std::vector<Absorber> a{{"none (plain wall)", "none"}, {"vertical plates", "vertical_plates"},
                                {"horizontal plates", "horizontal_plates"}, {"lattice", "lattice"}, {"sponge", "sponge"}};
  std::vector<PresetForm> forms{thesis_form, modern_form};
  if (ctx.form == Form::full) forms.push_back(modern_fine_form);
  run_open_boundary(a, forms, ctx.sweep, "type", "vertical plates", out);
  out.figure(types_figure(a));
}

void run_spacing(const StudyContext& ctx, StudyOutput& out) {
  run_open_boundary({{"spacing 2 dx", "vertical_plates", 2}, {"spacing 3 dx", "vertical_plates", 3},
                     {"spacing 4 dx", "vertical_plates", 4}},
                    presets_of(ctx.form), ctx.sweep, "spacing of the vertical plates", "spacing 3 dx", out);
}

void run_length(const StudyContext& ctx, StudyOutput& out) {
  std::vector<Absorber> a;
  for (double l : {0.5, 0.75, 1.0, 1.5, 2.0}) {
    std::ostringstream s;
    s << "length " << l << " L";
    a.push_back({s.str(), "vertical_plates", 3, l});
  }
  run_open_boundary(a, presets_of(ctx.form), ctx.sweep, "length of the vertical-plate zone", "length 1 L", out);
}

const bool registered_type = register_study(
    {"open-boundary-type", "which absorbing structure at the far end reflects least (thesis sec. III.1)", run_type, 20});
const bool registered_spacing = register_study(
    {"open-boundary-spacing", "how the spacing of the vertical plates changes their reflection", run_spacing, 21});
const bool registered_length = register_study(
    {"open-boundary-length", "how the length of the vertical-plate zone changes its reflection", run_length, 22});

}  // namespace

}  // namespace studies
