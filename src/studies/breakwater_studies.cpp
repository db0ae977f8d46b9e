// The breakwater studies (thesis sec. III.2, Figs. 15-19). The family, its runs and
// their analysis are in breakwater.cpp; here are the sweeps, the figures, the verdicts.
//   reflection-frequency: Kr against omega^2 h / g for two crest widths (Fig. 17), broadband
//                         at the thesis's resolution and the production one, and regular waves
//                         at three of the multisine's frequencies to show the two methods agree;
//   reflection-height:    Kr curves for d/h = 0.3, 0.5, 0.7 at B/h = 1 (Fig. 18);
//   reflection-width:     Kr curves for B/h = 0.5, 1, 2, 3 at d/h = 0.5 (Fig. 19);
//   breakwater-surface:   elevation in front of, over and behind the crest, regular waves, with
//                         the linear transmitted wave and the harmonics the crest releases (Fig. 15);
//   breakwater-velocity:  particles and velocity vectors near the crest at four phases (Fig. 16).
// Every reflection study also runs the empty flume (the same multisine without the crest): the
// Kr it measures there is the measurement's floor, and what the absorber returns behind the
// crest bounds the error it adds to a crest's Kr.
#include <gnuplot-iostream.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "flume/flume.hpp"
#include "io/outputs.hpp"
#include "io/plots.hpp"
#include "io/vtu_writer.hpp"
#include "studies/breakwater.hpp"
#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"
#include "waves/obstacle.hpp"

namespace studies {
namespace {

constexpr double kr_tol = breakwater_kr_tolerance, kt_tol = breakwater_kt_tolerance;
// The method comparison's regular waves (H/h1 = 0.1): 0.55, 0.75, 0.95 Hz.
const std::vector<int> comparison_orders{shared_regular_order, 15, 19};

const Geometry narrow{0.5, 1.0}, wide{0.5, 2.0};

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

// Linear theory over a wider band than the measurements (0.2 ... 1.3 Hz), for the curves and
// for locating the first peak of Kr.
struct TheoryCurve {
  std::vector<double> f, x, Kr, Kt;  // x = omega^2 h / g
};
TheoryCurve theory_curve(const Geometry& g) {
  TheoryCurve c;
  for (double f = 0.2; f <= 1.3 + 1e-9; f += 0.01) {
    const auto w = waves::dispersion(breakwater_depth_m, 1.0 / f);
    const auto th = waves::obstacle_reflection(breakwater_depth_m, g.height_m(), g.width_m(), 1.0 / f);
    c.f.push_back(f);
    c.x.push_back(w.omega * w.omega * breakwater_depth_m / waves::standard_gravity);
    c.Kr.push_back(th.Kr);
    c.Kt.push_back(th.Kt);
  }
  return c;
}
// The lowest-frequency local maximum of Kr (the first peak: where B is about a quarter of the
// wavelength over the crest).
std::pair<double, double> first_peak(const TheoryCurve& c) {
  for (std::size_t i = 1; i + 1 < c.f.size(); ++i)
    if (c.Kr[i] >= c.Kr[i - 1] && c.Kr[i] > c.Kr[i + 1]) return {c.f[i], c.Kr[i]};
  return {NAN, NAN};
}

struct Curve {
  Geometry g;
  const Resolution* res;
  CurveOutcome o;
  const CaseResult* run;
};

const Curve* find_curve(const std::vector<Curve>& curves, const Geometry& g, const Resolution* r) {
  for (const auto& c : curves)
    if (c.res == r && c.g == g) return &c;
  return nullptr;
}

struct Errors {
  double kr = 0, kr_at = 0, kt = 0, kt_at = 0;  // largest |dKr| and |Kt/Kt_th - 1|, and where [Hz]
  double kt_within_tol_below_hz = 0;            // Kt is within its tolerance at every frequency up to this one
  double hm0_over_h1 = 0;                       // significant height of the incident multisine / h1
};
Errors errors_of(const Curve& c) {
  Errors e;
  double var = 0;
  bool kt_held = true;  // every point so far, in increasing frequency, within the Kt tolerance
  for (const auto& p : c.o.points) {
    if (!p.ok) continue;
    var += 0.5 * p.incident_m * p.incident_m;
    const double dk = std::abs(p.Kr - p.Kr_theory), dt = std::abs(p.Kt / p.Kt_theory - 1.0);
    if (dk > e.kr) { e.kr = dk; e.kr_at = p.frequency_hz; }
    if (dt > e.kt) { e.kt = dt; e.kt_at = p.frequency_hz; }
    kt_held = kt_held && dt <= kt_tol;
    if (kt_held) e.kt_within_tol_below_hz = p.frequency_hz;
  }
  e.hm0_over_h1 = 4.0 * std::sqrt(var) / c.g.crest_depth_m();
  return e;
}

// The forms: quick (CI-sized), standard, full. `thesis_too`: the thesis's resolution as well.
std::vector<const Resolution*> resolutions(Form form, bool thesis_too) {
  if (form == Form::quick) return {&coarse_resolution};
  std::vector<const Resolution*> r;
  if (thesis_too || form == Form::full) r.push_back(&thesis_resolution);
  r.push_back(&production_resolution);
  if (form == Form::full) r.push_back(&fine_resolution);
  return r;
}
bool judged(const Resolution* r) { return r != &thesis_resolution; }  // the tolerances bind production and finer

void write_points_csv(io::AtomicTextFile& csv, const std::string& geometry, const std::string& res,
                      const std::string& method, const SpectralPoint& p) {
  csv.out() << '"' << geometry << "\",\"" << res << "\"," << method << "," << p.frequency_hz << "," << p.omega2h_over_g
            << "," << p.kh << "," << (p.ok ? "ok" : "failed") << "," << p.Kr << "," << p.Kr_theory << "," << p.Kt << ","
            << p.Kt_theory << "," << p.Kr_lee << "," << p.incident_m << "," << p.reflected_m << "," << p.transmitted_m
            << "," << p.residual_m << "\n";
}
const char* points_header =
    "geometry,resolution,method,frequency_hz,omega2h_over_g,kh,status,Kr,Kr_theory,Kt,Kt_theory,Kr_lee,"
    "incident_m,reflected_m,transmitted_m,residual_m\n";

const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// Kr (top) and Kt (bottom) against omega^2 h / g: theory lines, SPH points per resolution, and
// regular-wave points where given.
void plot_curves(const std::string& stem, const std::string& title, const std::vector<Geometry>& geometries,
                 const std::vector<TheoryCurve>& theory, const std::vector<Curve>& curves,
                 const std::vector<std::pair<std::size_t, SpectralPoint>>& regular, const std::string& regular_label) {
  for (const char* ext : {"png", "pdf"}) {
    Gnuplot gp;
    gp << io::figure_output(stem, ext, 1300, 950);
    gp << "set multiplot layout 2,1 title '" << title << "'\nset grid\nset key outside right top\n"
       << "set xrange [0.2:2.8]\nset xlabel '{/Symbol w}^2 h / g'\n"
       << "set lmargin at screen 0.07\nset rmargin at screen 0.60\n";  // both panels' axes aligned
    bool any_thesis = false;
    for (const auto& c : curves) any_thesis = any_thesis || c.res == &thesis_resolution;
    for (int panel = 0; panel < 2; ++panel) {
      gp << (panel == 0 ? "set ylabel 'K_r'\nset yrange [0:0.7]\n"
                        : (any_thesis ? "set ylabel 'K_t'\nset yrange [0:1.15]\n" : "set ylabel 'K_t'\nset yrange [0.6:1.15]\n"));
      gp << "plot ";
      std::vector<std::vector<std::pair<double, double>>> data;
      bool first = true;
      for (std::size_t gi = 0; gi < geometries.size(); ++gi) {
        const char* col = colours[gi % 6];
        gp << (first ? "" : ", ") << "'-' with lines lw 2 lc rgb '" << col << "' title '" << geometries[gi].label()
           << ", theory'";
        first = false;
        std::vector<std::pair<double, double>> th;
        for (std::size_t i = 0; i < theory[gi].x.size(); ++i)
          th.emplace_back(theory[gi].x[i], panel == 0 ? theory[gi].Kr[i] : theory[gi].Kt[i]);
        data.push_back(th);
        for (const auto& c : curves) {
          if (!(c.g == geometries[gi])) continue;
          const bool thesis = c.res == &thesis_resolution;
          gp << ", '-' with points pt " << (thesis ? 6 : (c.res == &fine_resolution ? 9 : 7)) << " ps 1.6 lc rgb '" << col
             << "' title 'SPH, " << c.res->label << " (" << fixed(c.run->run.wall_time_s / std::max<std::size_t>(1, c.o.points.size()), 0)
             << " s per frequency)'";
          std::vector<std::pair<double, double>> pts;
          for (const auto& p : c.o.points)
            if (p.ok) pts.emplace_back(p.omega2h_over_g, panel == 0 ? p.Kr : p.Kt);
          if (pts.empty()) pts.emplace_back(NAN, NAN);
          data.push_back(pts);
        }
      }
      if (!regular.empty()) {
        gp << ", '-' with points pt 3 ps 2.5 lw 2 lc rgb 'black' title '" << regular_label << "'";
        std::vector<std::pair<double, double>> pts;
        for (const auto& [gi, p] : regular)
          if (p.ok) pts.emplace_back(p.omega2h_over_g, panel == 0 ? p.Kr : p.Kt);
        if (pts.empty()) pts.emplace_back(NAN, NAN);
        data.push_back(pts);
      }
      gp << "\n";
      for (const auto& d : data) gp.send1d(d);
    }
    gp << "unset multiplot\n";
  }
}

struct CurveStudy {
  std::string study, title, what;  // what: "two crest widths", "crest height", "crest width"
  std::vector<Geometry> geometries;
  bool thesis_too = false;          // the thesis's resolution in the standard form
  bool regular_comparison = false;  // regular waves at the first geometry, production resolution
  std::string varied;               // "height", "width" or "" (no trend to judge)
};

// A crest gap h1 = h - d thinner than six particle spacings cannot hold the modern preset's kernel
// support (4 dx) with water around it: such a crest runs at 20 per depth too in the standard
// form (d/h = 0.7: 4.5 spacings over the crest at 15 per depth, 6 at 20).
bool thin_gap(const Geometry& g, const Resolution& r) {
  return g.crest_depth_m() < 6.0 * breakwater_depth_m / r.particles_per_depth - 1e-12;
}

Verdict run_curves(const CurveStudy& cs, const std::string& dir, Form form, const SweepOptions& sweep) {
  const std::string base = "studies/breakwater/base.toml";
  const auto res_list = resolutions(form, cs.thesis_too);
  const Resolution* judge_res = form == Form::quick ? &coarse_resolution : &production_resolution;
  std::vector<Case> cases;
  std::vector<std::pair<Geometry, const Resolution*>> who;
  for (const Resolution* r : res_list)
    for (const Geometry& g : cs.geometries) {
      cases.push_back(broadband_case(&g, *r));
      who.emplace_back(g, r);
    }
  if (form == Form::standard)
    for (const Geometry& g : cs.geometries)
      if (thin_gap(g, production_resolution)) {
        cases.push_back(broadband_case(&g, fine_resolution));
        who.emplace_back(g, &fine_resolution);
      }
  const std::size_t empty_index = cases.size();
  cases.push_back(broadband_case(nullptr, *judge_res));
  const std::size_t regular_from = cases.size();
  const bool regular = cs.regular_comparison && form != Form::quick;
  if (regular)
    for (int n : comparison_orders)
      cases.push_back(regular_case(cs.geometries.front(), production_resolution, n,
                                   regular_height_over_h1 * cs.geometries.front().crest_depth_m()));
  const auto res = run_sweep(base, cases, sweep);

  Verdict v;
  v.study = cs.study;
  v.form = form;
  for (const auto& r : res) v.particle_steps += r.particle_steps;

  std::vector<Curve> curves;
  for (std::size_t k = 0; k < empty_index; ++k)
    curves.push_back({who[k].first, who[k].second, analyse_broadband(res[k], &who[k].first), &res[k]});
  const CurveOutcome empty = analyse_broadband(res[empty_index], nullptr);
  std::vector<std::pair<std::size_t, SpectralPoint>> regular_points;
  if (regular)
    for (std::size_t k = regular_from; k < res.size(); ++k) regular_points.emplace_back(0, analyse_regular(res[k], cs.geometries.front()));

  std::vector<TheoryCurve> theory;
  for (const auto& g : cs.geometries) theory.push_back(theory_curve(g));

  // CSV: every point, the dense theory, and the runs' costs.
  {
    io::AtomicTextFile csv(dir + "/curves.csv");
    csv.out() << points_header;
    for (const auto& c : curves)
      for (const auto& p : c.o.points) write_points_csv(csv, c.g.label(), c.res->label, "broadband", p);
    for (const auto& p : empty.points) write_points_csv(csv, "empty flume", judge_res->label, "broadband", p);
    for (const auto& [gi, p] : regular_points)
      write_points_csv(csv, cs.geometries.front().label(), production_resolution.label, "regular", p);
    csv.commit();
    io::AtomicTextFile th(dir + "/theory.csv");
    th.out() << "geometry,frequency_hz,omega2h_over_g,Kr_theory,Kt_theory\n";
    for (std::size_t gi = 0; gi < cs.geometries.size(); ++gi)
      for (std::size_t i = 0; i < theory[gi].f.size(); ++i)
        th.out() << '"' << cs.geometries[gi].label() << "\"," << theory[gi].f[i] << "," << theory[gi].x[i] << ","
                 << theory[gi].Kr[i] << "," << theory[gi].Kt[i] << "\n";
    th.commit();
    io::AtomicTextFile runs(dir + "/runs.csv");
    runs.out() << "run,status,particles,steps,wall_time_s,frequencies,wall_time_per_frequency_s\n";
    for (std::size_t k = 0; k < res.size(); ++k) {
      const double nf = k < regular_from ? static_cast<double>(res[k].spec.wavemaker.components.size()) : 1.0;
      runs.out() << '"' << res[k].c.label << "\"," << (res[k].run.health.ok ? "ok" : "unstable") << "," << res[k].particles
                 << "," << res[k].run.steps << "," << res[k].run.wall_time_s << "," << nf << ","
                 << res[k].run.wall_time_s / nf << "\n";
    }
    runs.commit();
  }

  // Metrics.
  for (const auto& c : curves) {
    if (!c.o.ok) {
      v.metrics.push_back({"analysed: " + c.run->c.label, 0, c.o.why, 1, false, ""});
      continue;
    }
    const Errors e = errors_of(c);
    const std::string where = c.g.label() + ", " + c.res->label;
    v.metrics.push_back({"largest |Kr - Kr_theory| over 0.55-1.15 Hz, " + where, e.kr,
                         "Mei & Black (1969) eigenfunction matching; target: within 0.05 at every frequency", kr_tol,
                         e.kr <= kr_tol, ""});
    v.metrics.push_back({"largest |Kt / Kt_theory - 1| over 0.55-1.15 Hz, " + where, e.kt,
                         "Mei & Black (1969); target: the transmitted first harmonic within 10 % of Kt", kt_tol,
                         e.kt <= kt_tol, ""});
  }
  double empty_kr = 0, empty_kr_at = 0, absorber = 0, absorber_at = 0;
  if (empty.ok) {
    for (const auto& p : empty.points) {
      if (p.Kr > empty_kr) { empty_kr = p.Kr; empty_kr_at = p.frequency_hz; }
      if (p.Kr_lee > absorber) { absorber = p.Kr_lee; absorber_at = p.frequency_hz; }
    }
    v.metrics.push_back({"largest Kr measured in the empty flume (the measurement's floor), " + judge_res->label, empty_kr,
                         "zero: no crest; must stay below the Kr tolerance for the crests' Kr to mean anything", kr_tol,
                         empty_kr <= kr_tol, ""});
  } else {
    v.metrics.push_back({"analysed: empty flume", 0, empty.why, 1, false, ""});
  }
  double regular_gap = 0;
  for (std::size_t i = 0; i < regular_points.size(); ++i) {
    const auto& p = regular_points[i].second;
    const Curve* bb = find_curve(curves, cs.geometries.front(), &production_resolution);
    if (!p.ok || !bb || !bb->o.ok) {
      v.metrics.push_back({"analysed: " + res[regular_from + i].c.label, 0, p.ok ? "no broadband run" : p.why, 1, false, ""});
      continue;
    }
    const SpectralPoint* q = nullptr;
    for (const auto& b : bb->o.points)
      if (std::abs(b.frequency_hz - p.frequency_hz) < 1e-9) q = &b;
    if (!q) continue;
    const double gap = std::abs(p.Kr - q->Kr);
    regular_gap = std::max(regular_gap, gap);
    v.metrics.push_back({"|Kr regular - Kr broadband| at " + fixed(p.frequency_hz, 2) + " Hz, " + cs.geometries.front().label() +
                             ", " + production_resolution.label,
                         gap, "the two methods agree (within the Kr tolerance)", kr_tol, gap <= kr_tol, ""});
    v.metrics.push_back({"|Kr regular - Kr_theory| at " + fixed(p.frequency_hz, 2) + " Hz, " + cs.geometries.front().label() +
                             ", " + production_resolution.label,
                         std::abs(p.Kr - p.Kr_theory), "Mei & Black (1969)", kr_tol, std::abs(p.Kr - p.Kr_theory) <= kr_tol, ""});
  }

  // Findings.
  for (const auto& c : curves) {
    if (!c.o.ok) continue;
    const Errors e = errors_of(c);
    std::ostringstream m;
    m.precision(3);
    m << c.g.label() << ", " << c.res->label << ": Kr within " << e.kr << " of linear theory (largest at " << e.kr_at
      << " Hz), Kt within " << 100 * e.kt << " % (largest at " << e.kt_at << " Hz)";
    if (e.kt > kt_tol) {
      if (e.kt_within_tol_below_hz > 0) m << "; Kt is within 10 % up to " << e.kt_within_tol_below_hz << " Hz";
      else m << "; Kt is not within 10 % at any frequency";
    }
    m << "; incident significant height " << e.hm0_over_h1 << " h1";
    if (!judged(c.res)) m << " (the thesis's resolution and scheme: reported, not judged)";
    v.findings.push_back(m.str());
  }
  if (empty.ok) {
    std::ostringstream m;
    m.precision(2);
    double kt_max = 0;
    for (const auto& th : theory) for (double k : th.Kt) kt_max = std::max(kt_max, k);
    m << "Empty flume (" << judge_res->label << "): the separation finds Kr up to " << empty_kr << " (at " << empty_kr_at
      << " Hz) where there is nothing to reflect: the floor of these measurements. Behind the crest the absorber returns up "
         "to "
      << absorber << " of the wave (at " << absorber_at << " Hz); passing back through the crest (Kt^2 <= "
      << kt_max * kt_max << ") it adds at most " << absorber * kt_max * kt_max << " to a crest's Kr, in a phase that "
      << "varies with frequency";
    double decay = 0, decay_at = 0;
    for (const auto& p : empty.points)
      if (1.0 - p.Kt > decay) { decay = 1.0 - p.Kt; decay_at = p.frequency_hz; }
    m << ". Between the seaward and the lee gauges (2.1 m apart at their centres) the empty flume's wave loses up to " << 100 * decay << " % (at "
      << decay_at << " Hz): the scheme's own damping, which the measured Kt carries too";
    v.findings.push_back(m.str());
  }
  if (regular && !regular_points.empty()) {
    double wall_regular = 0;
    for (std::size_t k = regular_from; k < res.size(); ++k) wall_regular += res[k].run.wall_time_s;
    const Curve* bb = find_curve(curves, cs.geometries.front(), &production_resolution);
    std::ostringstream m;
    m.precision(3);
    m << "Regular waves (H/h1 = " << regular_height_over_h1 << ", one frequency per run, the thesis's method) and the "
      << "broadband run agree within " << regular_gap << " in Kr at " << regular_points.size() << " frequencies";
    if (bb) {
      const double nf = static_cast<double>(bb->o.points.size());
      m << "; cost: " << bb->run->run.wall_time_s / nf << " s of wall time per frequency broadband (" << nf
        << " frequencies from one " << bb->run->run.wall_time_s << " s run) against " << wall_regular / regular_points.size()
        << " s per frequency with regular waves (wall times depend on how the runs shared the cores); in particle-steps, "
           "which do not: "
        << bb->run->particle_steps / nf << " per frequency broadband against "
        << [&] {
             double ps = 0;
             for (std::size_t k = regular_from; k < res.size(); ++k) ps += res[k].particle_steps;
             return ps / static_cast<double>(regular_points.size());
           }()
        << " regular";
    }
    v.findings.push_back(m.str());
  }
  // The thesis's conclusions, where the study varies one dimension.
  if (!cs.varied.empty()) {
    std::ostringstream m;
    m.precision(3);
    m << "The thesis: " << (cs.varied == "height" ? "higher" : "wider")
      << " crests reflect more, and the peak of Kr moves to longer periods. Linear theory: ";
    std::vector<double> th_peak_f, th_peak_kr, th_max;
    for (const auto& th : theory) {
      const auto [f, kr] = first_peak(th);
      th_peak_f.push_back(f);
      th_peak_kr.push_back(kr);
      double mx = 0;
      for (std::size_t i = 0; i < th.f.size(); ++i)
        if (th.f[i] >= 0.5 && th.f[i] <= 1.2) mx = std::max(mx, th.Kr[i]);
      th_max.push_back(mx);
    }
    for (std::size_t gi = 0; gi < cs.geometries.size(); ++gi)
      m << (gi ? "; " : "") << cs.geometries[gi].label() << ": first peak Kr " << th_peak_kr[gi] << " at " << th_peak_f[gi]
        << " Hz (T = " << 1.0 / th_peak_f[gi] << " s), largest Kr in 0.5-1.2 Hz " << th_max[gi];
    const auto monotone = [](const std::vector<double>& v, int sign) {
      for (std::size_t i = 1; i < v.size(); ++i)
        if (!(sign * (v[i] - v[i - 1]) > 0)) return false;
      return true;
    };
    m << ". In theory the first peak " << (monotone(th_peak_kr, +1) ? "rises" : "does not rise monotonically") << " and "
      << (monotone(th_peak_f, -1) ? "moves to longer periods" : "does not move monotonically to longer periods") << " as the crest "
      << (cs.varied == "height" ? "rises" : "widens");
    // SPH: the largest Kr measured per geometry and where, production resolution.
    std::vector<double> sph_max, sph_at;
    for (const auto& g : cs.geometries)
      for (const auto& c : curves)
        if (c.res == judge_res && c.g == g && c.o.ok) {
          double mx = 0, at = NAN;
          for (const auto& p : c.o.points)
            if (p.ok && p.Kr > mx) { mx = p.Kr; at = p.frequency_hz; }
          sph_max.push_back(mx);
          sph_at.push_back(at);
        }
    if (sph_max.size() == cs.geometries.size()) {
      m << ". SPH (" << judge_res->label << "), largest Kr measured: ";
      for (std::size_t gi = 0; gi < sph_max.size(); ++gi)
        m << (gi ? "; " : "") << sph_max[gi] << " at " << sph_at[gi] << " Hz";
      m << " (theory's largest in the band: ";
      for (std::size_t gi = 0; gi < th_max.size(); ++gi) m << (gi ? ", " : "") << th_max[gi];
      m << "). The largest Kr in the band " << (monotone(sph_max, +1) ? "rises" : "does not rise monotonically") << " in SPH and "
        << (monotone(th_max, +1) ? "rises" : "does not rise monotonically") << " in theory";
    }
    v.findings.push_back(m.str());
  }

  double regular_wall = 0;
  for (std::size_t k = regular_from; k < res.size(); ++k) regular_wall += res[k].run.wall_time_s;
  plot_curves(dir + "/reflection", cs.title, cs.geometries, theory, curves, regular_points,
              "SPH regular waves, " + production_resolution.label + " (" +
                  fixed(regular_wall / std::max<std::size_t>(1, regular_points.size()), 0) + " s per frequency)");

  // section.tex
  std::ostringstream tex;
  tex.precision(3);
  tex << "% generated by sphflume study " << cs.study << "; do not edit\n\\clearpage\n\\section{Submerged breakwater: "
      << tex_escape(cs.title) << "}\n\\label{sec:" << cs.study << "}\n"
      << "An impermeable rectangle on the bed of a 0.40~m deep flume (crest height $d$, full width $B$, depth over the "
         "crest $h_1 = h - d$), seaward face 2.1~m from the paddle; a sponge over the last 4.5~m. The paddle runs a "
         "multisine (odd multiples of 1/20~s in 0.5--1.2~Hz, Schroeder phases, each component's stroke from Biesel for a "
         "height of $0.03\\,h_1$); Kr and Kt at each component by Mansard \\& Funke in the frequency domain, three gauges "
         "seaward (1.0, 1.2, 1.5~m) and three behind the crest, their mirror image (0.6, 0.8, 1.1~m behind the lee face), over the second 20~s repeat. Lines: linear "
         "potential theory (Mei \\& Black 1969 eigenfunction matching, the problem Ijima \\& Sasaki 1971 solved).\n"
      << "\\begin{figure}[htbp]\\centering\\includegraphics[width=0.9\\textwidth]{studies/" << cs.study
      << "/reflection.pdf}\\caption{" << tex_escape(cs.title)
      << ": Kr (top) and Kt (bottom). The cost in the key is each run's wall time over the frequencies it measures "
         "(runs two at a time on 2 cores).}\\end{figure}\n"
      << "\\begin{table}[htbp]\\centering\\small\n\\resizebox{\\textwidth}{!}{\\begin{tabular}{llrrrrr}\\toprule\n"
         "crest & run & max $|\\Delta K_r|$ & max $|K_t/K_t^{th} - 1|$ & $K_t$ within 10\\,\\% up to [Hz] & $H_{m0}/h_1$ & wall time [s]\\\\\\midrule\n";
  for (const auto& c : curves) {
    if (!c.o.ok) continue;
    const Errors e = errors_of(c);
    tex << tex_escape(c.g.label()) << " & " << tex_escape(c.res->label) << " & " << fixed(e.kr, 3) << " & "
        << fixed(e.kt, 3) << " & " << (e.kt_within_tol_below_hz > 0 ? fixed(e.kt_within_tol_below_hz, 2) : std::string("-")) << " & "
        << fixed(e.hm0_over_h1, 2) << " & " << fixed(c.run->run.wall_time_s, 0) << "\\\\\n";
  }
  tex << "\\bottomrule\\end{tabular}}\\caption{Largest differences from linear theory over the band (tolerances 0.05 and "
         "10\\,\\% at the production resolution).}\\end{table}\n";
  tex << findings_tex(v.findings);
  io::write_text_atomically(dir + "/section.tex", tex.str());
  return v;
}

}  // namespace

Verdict run_reflection_frequency(const std::string& dir, Form form, const SweepOptions& sweep) {
  CurveStudy cs{"reflection-frequency", "Kr against frequency for two crest widths (thesis Fig. 17)", "two crest widths",
                {narrow, wide}, true, true, ""};
  if (form == Form::quick) cs.geometries = {narrow};
  return run_curves(cs, dir, form, sweep);
}

Verdict run_reflection_height(const std::string& dir, Form form, const SweepOptions& sweep) {
  CurveStudy cs{"reflection-height", "Kr for three crest heights, B/h = 1 (thesis Fig. 18)", "crest height",
                {{0.3, 1.0}, {0.5, 1.0}, {0.7, 1.0}}, false, false, "height"};
  if (form == Form::quick) cs.geometries = {{0.5, 1.0}};
  return run_curves(cs, dir, form, sweep);
}

Verdict run_reflection_width(const std::string& dir, Form form, const SweepOptions& sweep) {
  CurveStudy cs{"reflection-width", "Kr for four crest widths, d/h = 0.5 (thesis Fig. 19)", "crest width",
                {{0.5, 0.5}, {0.5, 1.0}, {0.5, 2.0}, {0.5, 3.0}}, false, false, "width"};
  if (form == Form::quick) cs.geometries = {{0.5, 1.0}};
  return run_curves(cs, dir, form, sweep);
}

}  // namespace studies
