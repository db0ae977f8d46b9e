// The breakwater's flow (thesis sec. III.2, Figs. 15 and 16), regular waves of
// T = 20/11 s = 1.82 s (omega^2 h / g = 0.49) over the crest d/h = 0.5, B/h = 1:
//   breakwater-surface:  elevation in front of (s3), over (crest) and behind (t1) the crest, with
//                        linear theory's transmitted wave (Kt a_I, Mei & Black 1969), and the
//                        harmonics the crest releases (harmonic analysis at every gauge), at
//                        H/h1 = 0.1 (linear theory's range) and 0.3 (above it), against the
//                        potential-flow reference tank on the same scene (the crest part of its
//                        bed, corners rounded over two cells) on two grids, each harmonic judged
//                        only where the tank's two grids agree;
//   breakwater-velocity: particles coloured by speed with velocity vectors near the crest at four
//                        phases of the last period, and the same frames as VTU.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "flume/flume.hpp"
#include "io/plots.hpp"
#include "reference/reference_run.hpp"
#include "io/vtu_writer.hpp"
#include "studies/breakwater.hpp"
#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"

namespace studies {
namespace {

constexpr double kr_tol = breakwater_kr_tolerance, kt_tol = breakwater_kt_tolerance;
constexpr int order = shared_regular_order;  // T = 20 s / 11
constexpr double linear_h_over_h1 = regular_height_over_h1, steep_h_over_h1 = 0.30;
const Geometry crest{0.5, 1.0};
constexpr int harmonics = 4;

struct SurfaceRun {
  std::string label;
  const Resolution* res;
  double h_over_h1;
};

struct GaugeHarmonics {
  std::string gauge;
  double x_m;
  std::vector<double> a;  // harmonic amplitudes 1..4 [m]
  double phase1;          // first harmonic's phase [rad]
  double mean;
};

// Harmonics at gauges s3 .. t3 (index 2 on) over the whole periods from regular_window_from_s.
std::vector<GaugeHarmonics> harmonics_at_gauges(const flume::FlumeSpec& spec, const std::vector<double>& t,
                                                const std::vector<std::vector<double>>& eta, double T) {
  std::vector<GaugeHarmonics> out;
  for (std::size_t gi = 2; gi < spec.gauges.size() && gi < eta.size(); ++gi) {
    const auto h = waves::harmonic_analysis(t, eta[gi], T, regular_window_from_s, t.back() + 1e-9, harmonics);
    out.push_back({spec.gauges[gi].name, spec.gauges[gi].x_m, h.amplitude, h.phase[0], h.mean});
  }
  return out;
}

// The mean amplitude of harmonic n (0-based) over the lee gauges t1 .. t3.
double lee_mean(const std::vector<GaugeHarmonics>& g, int n) {
  double sum = 0;
  int count = 0;
  for (const auto& x : g)
    if (x.gauge[0] == 't') { sum += x.a[n]; ++count; }
  return count ? sum / count : NAN;
}

// The reference tank on one wave height's scene, on two grids: 160 and 320 points per
// fundamental wavelength over the crest (40 and 80 per third harmonic there), 12 layers.
struct CrestReference {
  reference::ReferenceRun fine, finer;
  std::vector<GaugeHarmonics> fine_harmonics, finer_harmonics;
  SpectralPoint separation;  // Kr and Kt of the finer run
};

void run_surface(const StudyContext& ctx, StudyOutput& out) {
  const Form form = ctx.form;
  std::vector<SurfaceRun> runs;
  if (form == Form::quick) runs = {{"H/h1 = 0.1", &coarse_resolution, linear_h_over_h1}};
  else {
    runs = {{"H/h1 = 0.1", &production_resolution, linear_h_over_h1},
            {"H/h1 = 0.1", &thesis_resolution, linear_h_over_h1},
            {"H/h1 = 0.3", &production_resolution, steep_h_over_h1}};
    if (form == Form::full) runs.push_back({"H/h1 = 0.1", &fine_resolution, linear_h_over_h1});
  }
  std::vector<Case> cases;
  for (const auto& r : runs) cases.push_back(regular_case(crest, *r.res, order, r.h_over_h1 * crest.crest_depth_m()));
  const auto res = run_sweep("studies/breakwater/base.toml", cases, ctx.sweep);

  Verdict& v = out.verdict;
  const double T = multisine_repeat_s / order;
  const auto w = waves::dispersion(breakwater_depth_m, T);
  std::vector<SpectralPoint> sep;
  std::vector<std::vector<GaugeHarmonics>> harm(res.size());
  std::ostream& hcsv = out.file("harmonics.csv");
  hcsv << "run,resolution,gauge,x_m,mean_m,a1_m,a2_m,a3_m,a4_m,a1_over_incident,a2_over_a1,a3_over_a1,a4_over_a1\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    v.particle_steps += r.particle_steps;
    sep.push_back(analyse_regular(r, crest));
    if (!r.run.health.ok) continue;
    harm[k] = harmonics_at_gauges(r.spec, r.t, r.eta, T);
    for (const auto& g : harm[k])
      hcsv << '"' << runs[k].label << "\",\"" << runs[k].res->label << "\"," << g.gauge << "," << g.x_m << ","
                 << g.mean << "," << g.a[0] << "," << g.a[1] << "," << g.a[2] << "," << g.a[3] << ","
                 << g.a[0] / sep[k].incident_m << "," << g.a[1] / g.a[0] << "," << g.a[2] / g.a[0] << ","
                 << g.a[3] / g.a[0] << "\n";
  }

  // The reference tank for each wave height, on the scene of its first run (two grids at once;
  // the quick form only the first).
  std::map<double, CrestReference> refs;
  for (std::size_t k = 0; k < res.size(); ++k) {
    if (refs.count(runs[k].h_over_h1) || (!res[k].run.health.ok && !ctx.sweep.plan)) continue;
    CrestReference& c = refs[runs[k].h_over_h1];
    reference::ReferenceOptions fine, finer;
    fine.points_per_wavelength = 160;
    finer.points_per_wavelength = 320;
    const auto& spec = res[k].spec;
    std::thread other;
    const std::string label = "reference tank, " + runs[k].label;
    if (form != Form::quick) {
      if (ctx.sweep.plan) c.finer = run_reference_of_study(spec, finer, ctx.sweep, label + ", 320 per wavelength");
      else other = std::thread([&] { c.finer = run_reference_of_study(spec, finer, ctx.sweep, label); });
    }
    c.fine = run_reference_of_study(spec, fine, ctx.sweep, label + ", 160 per wavelength");
    if (other.joinable()) other.join();
    for (const auto* run : {&c.fine, &c.finer})
      if (run->steps > 0)
        std::fprintf(stderr, "  %-40s %4d x %2d cells %8ld steps %8.1f s  %s\n", ("reference tank, " + runs[k].label).c_str(),
                     run->cells, run->layers, run->steps, run->wall_time_s, run->ok ? "ok" : ("STOPPED: " + run->failure).c_str());
    const reference::ReferenceRun& best = c.finer.steps > 0 ? c.finer : c.fine;
    if (c.fine.ok) c.fine_harmonics = harmonics_at_gauges(spec, c.fine.gauge_t, c.fine.gauge_eta, T);
    if (c.finer.ok) c.finer_harmonics = harmonics_at_gauges(spec, c.finer.gauge_t, c.finer.gauge_eta, T);
    if (best.ok) {
      CaseResult as_run;
      as_run.spec = spec;
      as_run.t = best.gauge_t;
      as_run.eta = best.gauge_eta;
      as_run.run.health.ok = true;
      c.separation = analyse_regular(as_run, crest);
    }
    for (const auto* hs : {&c.fine_harmonics, &c.finer_harmonics})
      for (const auto& g : *hs)
        hcsv << '"' << runs[k].label << "\",\"reference tank, " << (hs == &c.fine_harmonics ? c.fine.cells : c.finer.cells)
             << " cells\"," << g.gauge << "," << g.x_m << "," << g.mean << "," << g.a[0] << "," << g.a[1] << "," << g.a[2] << ","
             << g.a[3] << "," << (c.separation.ok ? g.a[0] / c.separation.incident_m : NAN) << "," << g.a[1] / g.a[0] << ","
             << g.a[2] / g.a[0] << "," << g.a[3] / g.a[0] << "\n";
  }

  // Metrics: the runs in linear theory's range.
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& p = sep[k];
    const std::string where = runs[k].label + ", " + runs[k].res->label;
    if (!p.ok) {
      v.metrics.push_back({"analysed: " + res[k].c.label, 0, p.why, 1, false, ""});
      continue;
    }
    if (runs[k].h_over_h1 > 0.2 + 1e-9) continue;  // above linear theory's range: findings only
    v.metrics.push_back({"|Kr - Kr_theory|, " + where, std::abs(p.Kr - p.Kr_theory),
                         "Mei & Black (1969); target: within 0.05", kr_tol, std::abs(p.Kr - p.Kr_theory) <= kr_tol, ""});
    const double kt_err = std::abs(p.Kt / p.Kt_theory - 1.0);
    v.metrics.push_back({"|transmitted first harmonic / (Kt a_I) - 1|, " + where, kt_err,
                         "Mei & Black (1969); target: within 10 % of Kt", kt_tol, kt_err <= kt_tol, ""});
  }
  // Against the reference tank: the harmonics behind the crest (mean over t1-t3), harmonic n
  // judged where the tank's two grids agree within 5 % (half the tolerance), else said.
  constexpr double harmonic_tol = 0.10, reach = 0.05;
  for (const auto& [h_over_h1, c] : refs) {
    std::ostringstream f;
    f.precision(3);
    f << "The reference tank at H/h1 = " << h_over_h1 << " (" << c.fine.cells << " and " << c.finer.cells << " x "
      << c.fine.layers << " cells, " << c.fine.wall_time_s << " and " << c.finer.wall_time_s << " s, volume drift "
      << c.finer.volume_drift << ")";
    if (!c.fine.ok || (form != Form::quick && !c.finer.ok)) {
      const auto& failed = c.fine.ok ? c.finer : c.fine;
      v.metrics.push_back({"reference tank runs, H/h1 = " + fixed(h_over_h1, 1), 0, "it stopped: " + failed.failure, 1, false, ""});
      continue;
    }
    if (c.separation.ok)
      f << ": Kr " << c.separation.Kr << ", Kt " << c.separation.Kt << " (linear theory " << c.separation.Kr_theory << ", "
        << c.separation.Kt_theory << ")";
    const auto& ref_h = c.finer_harmonics.empty() ? c.fine_harmonics : c.finer_harmonics;
    for (int n = 0; n < 3; ++n) {
      const double change = c.finer_harmonics.empty() ? NAN : std::abs(lee_mean(c.finer_harmonics, n) / lee_mean(c.fine_harmonics, n) - 1);
      const bool reached = std::isfinite(change) && change <= reach;
      f << "; harmonic " << n + 1 << " behind the crest " << 1000 * lee_mean(ref_h, n) << " mm";
      if (std::isfinite(change)) f << " (grid halved: " << 100 * change << " %" << (reached ? ")" : ", not converged: not judged)");
      for (std::size_t k = 0; k < res.size(); ++k) {
        if (runs[k].h_over_h1 != h_over_h1 || harm[k].empty()) continue;
        const double ratio = lee_mean(harm[k], n) / lee_mean(ref_h, n);
        f << "; " << runs[k].res->label << " " << ratio << " x it";
        if (reached)
          v.metrics.push_back({"harmonic " + std::to_string(n + 1) + " behind the crest (t1-t3) / the reference tank's - 1, " +
                                   runs[k].label + ", " + runs[k].res->label,
                               100 * (ratio - 1), "potential-flow reference tank, same scene and window", 100 * harmonic_tol,
                               std::abs(ratio - 1) <= harmonic_tol, "%"});
      }
    }
    v.findings.push_back(f.str());
  }

  // Findings: separation and harmonics per run.
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& p = sep[k];
    if (!p.ok || harm[k].size() < 3) continue;
    std::ostringstream m;
    m.precision(3);
    m << runs[k].label << ", " << runs[k].res->label << ": incident amplitude " << p.incident_m << " m (H/h1 = "
      << 2 * p.incident_m / crest.crest_depth_m() << "), Kr " << p.Kr << " (theory " << p.Kr_theory << "), Kt " << p.Kt
      << " (theory " << p.Kt_theory << ")";
    const GaugeHarmonics *over = nullptr, *lee = nullptr;
    for (const auto& g : harm[k]) {
      if (g.gauge == "crest") over = &g;
      if (g.gauge == "t1") lee = &g;
    }
    if (over && lee) {
      m << "; second and third harmonics over the crest " << 100 * over->a[1] / over->a[0] << " % and "
        << 100 * over->a[2] / over->a[0] << " % of the first, behind it (t1) " << 100 * lee->a[1] / lee->a[0] << " % and "
        << 100 * lee->a[2] / lee->a[0] << " %";
      double lo = 1e9, hi = 0;
      for (const auto& g : harm[k])
        if (g.gauge[0] == 't') { lo = std::min(lo, g.a[1] / g.a[0]); hi = std::max(hi, g.a[1] / g.a[0]); }
      m << " (the second harmonic's share varies from " << 100 * lo << " to " << 100 * hi
        << " % over t1-t3: free and bound second harmonics travel at different speeds and beat)";
    }
    if (runs[k].h_over_h1 > 0.2) m << "; above linear theory's range (H/h1 > 0.2) the crest turns more of the wave into "
                                      "higher harmonics, and the linear Kr and Kt no longer describe the first harmonic alone";
    v.findings.push_back(m.str());
  }

  // Fig. 15: the last three periods at s3, crest and t1; linear theory's transmitted wave at t1.
  std::ostringstream title;
  title.precision(3);
  title << "Free surface in front of, over and behind the crest d/h = 0.5, B/h = 1, T = " << T << " s (thesis Fig. 15)";
  io::Figure surface{"surface", 1100, 1000, title.str(), {"set key outside right top"}};
  surface.caption = "Thesis Fig.~15: elevation in front of, over and behind the crest; dashed, linear theory's transmitted wave.";
  surface.report_width = 0.9;
  const std::vector<std::pair<std::string, std::string>> panels{
      {"s3", "in front (s3, x = 1.5 m)"}, {"crest", "over the crest (x = 2.3 m)"}, {"t1", "behind (t1, x = 3.1 m)"}};
  for (std::size_t pi = 0; pi < panels.size(); ++pi) {
    io::Panel panel{panels[pi].second, pi + 1 == panels.size() ? "t [s]" : "", "{/Symbol h} [m]"};
    for (std::size_t k = 0; k < res.size(); ++k) {
      if (!res[k].run.health.ok) continue;
      std::size_t gi = 0;
      for (std::size_t q = 0; q < res[k].spec.gauges.size(); ++q)
        if (res[k].spec.gauges[q].name == panels[pi].first) gi = q;
      io::Series sph{"SPH, " + runs[k].label + ", " + runs[k].res->label, "lines lw 1.5 lc rgb '" + std::string(io::house_colour(k)) + "'"};
      for (std::size_t i = 0; i < res[k].t.size(); ++i)
        if (res[k].t[i] >= res[k].t.back() - 3 * T) sph.add(res[k].t[i], res[k].eta[gi][i]);
      panel.series.push_back(sph);
      // The reference tank of this run's height, once per height.
      const auto it = refs.find(runs[k].h_over_h1);
      const bool first_of_height = std::find_if(runs.begin(), runs.begin() + static_cast<long>(k), [&](const SurfaceRun& o) {
                                     return o.h_over_h1 == runs[k].h_over_h1;
                                   }) == runs.begin() + static_cast<long>(k);
      if (it != refs.end() && first_of_height) {
        const auto& tank = it->second.finer.ok && it->second.finer.steps > 0 ? it->second.finer : it->second.fine;
        if (tank.ok) {
          io::Series pot{"reference tank, " + runs[k].label, "lines lw 1.5 dt 2 lc rgb '#8a2be2'"};
          for (std::size_t i = 0; i < tank.gauge_t.size(); ++i)
            if (tank.gauge_t[i] >= tank.gauge_t.back() - 3 * T) pot.add(tank.gauge_t[i], tank.gauge_eta[gi][i]);
          panel.series.push_back(pot);
        }
      }
      // Linear theory's transmitted wave: amplitude Kt a_I (a_I this run's incident amplitude),
      // the phase of the run's own first harmonic at t1.
      if (panels[pi].first == "t1" && sep[k].ok && k == 0) {
        const GaugeHarmonics* lee = nullptr;
        for (const auto& g : harm[k]) if (g.gauge == "t1") lee = &g;
        if (lee) {
          io::Series lin{"linear transmitted wave, K_t a_I (" + runs[k].label + ")", "lines lw 2 dt 2 lc rgb 'black'"};
          for (const auto& row : sph.rows)
            lin.add(row[0], lee->mean + sep[k].Kt_theory * sep[k].incident_m * std::cos(w.omega * row[0] - lee->phase1));
          panel.series.push_back(lin);
        }
      }
    }
    surface.panels.push_back(panel);
  }
  std::ostream& csv = out.file("surface.csv");
  csv << "run,resolution,t_s,eta_s3_m,eta_crest_m,eta_t1_m,eta_t1_linear_transmitted_m\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    if (!res[k].run.health.ok || harm[k].size() < 3) continue;
    const GaugeHarmonics* lee = nullptr;
    for (const auto& g : harm[k]) if (g.gauge == "t1") lee = &g;
    for (std::size_t i = 0; i < res[k].t.size(); ++i) {
      const double t = res[k].t[i];
      if (t < res[k].t.back() - 3 * T) continue;
      csv << '"' << runs[k].label << "\",\"" << runs[k].res->label << "\"," << t << "," << res[k].eta[2][i] << ","
          << res[k].eta[3][i] << "," << res[k].eta[4][i] << ","
          << (lee && sep[k].ok ? lee->mean + sep[k].Kt_theory * sep[k].incident_m * std::cos(w.omega * t - lee->phase1) : NAN)
          << "\n";
    }
  }
  // The harmonics along the flume, relative to the incident amplitude.
  io::Panel along{"Harmonic amplitudes a_n along the flume over the incident a_I (grey: the crest)", "x [m]", "a_n / a_I",
                  {"set logscale y", "set yrange [0.003:2]", "set key outside right",
                   "set style rect fc rgb '#dddddd' fs solid 0.5 noborder",
                   "set object 1 rect from 2.1, graph 0 to 2.5, graph 1"}};
  const int point_types[] = {7, 5, 9, 11};
  for (std::size_t k = 0; k < res.size(); ++k) {
    if (harm[k].empty() || !sep[k].ok) continue;
    for (int n = 0; n < harmonics; ++n) {
      io::Series d{"n = " + std::to_string(n + 1) + ", " + runs[k].label + ", " + runs[k].res->label,
                   "linespoints pt " + std::to_string(point_types[n]) + " lc rgb '" + io::house_colour(k) + "'"};
      for (const auto& g : harm[k]) d.add(g.x_m, g.a[n] / sep[k].incident_m);
      along.series.push_back(d);
    }
  }

  for (const auto& [h_over_h1, c] : refs) {
    const auto& hs = c.finer_harmonics.empty() ? c.fine_harmonics : c.finer_harmonics;
    if (hs.empty() || !c.separation.ok) continue;
    for (int n = 0; n < harmonics; ++n) {
      io::Series d{"n = " + std::to_string(n + 1) + ", reference tank, H/h1 = " + fixed(h_over_h1, 1),
                   std::string("linespoints dt ") + (h_over_h1 > 0.2 ? "4" : "2") + " pt " + std::to_string(point_types[n]) +
                       " lc rgb '" + (h_over_h1 > 0.2 ? "#c080ff" : "#8a2be2") + "'"};
      for (const auto& g : hs) d.add(g.x_m, g.a[n] / c.separation.incident_m);
      along.series.push_back(d);
    }
  }

  out.section_title = "Submerged breakwater: free surface";
  std::ostream& tex = out.section();
  tex << "Regular waves of $T = " << T
      << "$~s ($\\omega^2 h/g = " << w.omega * w.omega * breakwater_depth_m / waves::standard_gravity
      << "$) over the crest $d/h = 0.5$, $B/h = 1$ (0.2~m high, 0.4~m wide, from 2.1~m) in the breakwater flume, at "
         "$H/h_1 = 0.1$ (linear theory's range) and $0.3$ (above it). Harmonics by least squares over the whole periods "
         "from 20 to 30~s; Kr and Kt by Mansard \\& Funke at the seaward and lee gauges. The potential-flow reference tank "
         "solves the same scenes with the crest as part of its bed (its corners rounded over two cells: the method needs "
         "a single-valued bed) on two grids, 160 and 320 points per wavelength over the crest; a harmonic behind the crest "
         "is compared with it (within 10\\,\\%) only where the two grids agree within 5\\,\\%.\n";
  out.figure(std::move(surface));
  out.figure({"harmonics", 1100, 650, "", {}, {along}, "Harmonic amplitudes along the flume: the crest releases higher harmonics."});
  tex << "\\begin{table}[htbp]\\centering\\small\n\\begin{tabular}{llrrrrr}\\toprule\nrun & resolution & $K_r$ & $K_r^{th}$ & "
         "$K_t$ & $K_t^{th}$ & wall time [s]\\\\\\midrule\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    if (!sep[k].ok) continue;
    tex << tex_escape(runs[k].label) << " & " << tex_escape(runs[k].res->label) << " & " << sep[k].Kr << " & "
        << sep[k].Kr_theory << " & " << sep[k].Kt << " & " << sep[k].Kt_theory << " & " << res[k].run.wall_time_s << "\\\\\n";
  }
  for (const auto& [h_over_h1, c] : refs)
    if (c.separation.ok)
      tex << "H/h1 = " << h_over_h1 << " & reference tank, " << (c.finer.ok && c.finer.steps ? c.finer.cells : c.fine.cells)
          << " cells & " << c.separation.Kr << " & " << c.separation.Kr_theory << " & " << c.separation.Kt << " & "
          << c.separation.Kt_theory << " & " << (c.finer.steps ? c.finer.wall_time_s : c.fine.wall_time_s) << "\\\\\n";
  tex << "\\bottomrule\\end{tabular}\\caption{Reflection and transmission of the regular waves.}\\end{table}\n";
  out.preview("breakwater", "The breakwater studies' base scene as built ($d/h = 0.5$, $B/h = 1$, sponge; thesis Fig.~14).");
}

void run_velocity(const StudyContext& ctx, StudyOutput& out) {
  const std::string& dir = ctx.dir;
  const Resolution& res_used = ctx.form == Form::quick ? coarse_resolution : production_resolution;
  const double T = multisine_repeat_s / order, H = linear_h_over_h1 * crest.crest_depth_m();
  Case k = regular_case(crest, res_used, order, H);
  k.label += ", frames";
  k.frame_interval_s = T / 4;
  std::filesystem::create_directories(dir + "/frames");
  const double x0 = breakwater_face_m - 0.8, x1 = breakwater_face_m + crest.width_m() + 0.8;
  std::vector<std::pair<double, std::string>> written;
  std::vector<std::string> stems;
  double max_speed = 0, max_speed_x = 0, max_speed_y = 0;
  auto hook = [&](std::size_t, const flume::Flume& fl, int) {
    const double t = fl.solver().time();
    if (t < regular_duration_s - T - 1e-6 || t > regular_duration_s - 1e-6) return;
    const int phase = static_cast<int>(stems.size());
    const std::string name = "velocity_phase" + std::to_string(phase);
    io::plot_snapshot(dir, fl, name, x1, x0);
    stems.push_back(name);
    io::write_vtu(dir + "/frames/" + name + ".vtu", fl.solver().fluid(), fl.solver().walls(), fl.solver().config().eos);
    written.emplace_back(t, name + ".vtu");
    const auto& f = fl.solver().fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f.x[i] < x0 || f.x[i] > x1) continue;
      const double s = std::hypot(f.vx[i], f.vy[i]);
      if (s > max_speed) { max_speed = s; max_speed_x = f.x[i]; max_speed_y = f.y[i]; }
    }
  };
  const auto res = run_sweep("studies/breakwater/base.toml", {k}, ctx.sweep, hook);
  const auto& r = res.front();
  io::write_pvd(dir + "/frames/velocity.pvd", written);

  Verdict& v = out.verdict;
  v.particle_steps = r.particle_steps;
  // Linear theory's orbital speed at the surface over the crest (depth h1, the incident amplitude
  // H/2 times Green's shoaling factor (h/h1)^(1/4)); the fluid may not exceed twice it.
  const double h1 = crest.crest_depth_m();
  const auto w1 = waves::dispersion(h1, T);
  const double a1 = 0.5 * H * std::pow(breakwater_depth_m / h1, 0.25);
  const double u_crest = a1 * w1.omega / std::tanh(w1.kh), bound = 2 * u_crest;
  v.metrics.push_back({"stable over the run", r.run.health.ok ? 1.0 : 0.0, "the run finishes (" + r.run.health.detail + ")", 1,
                       r.run.health.ok, ""});
  v.metrics.push_back({"frames written (four phases of the last period)", static_cast<double>(written.size()), "four frames",
                       4, written.size() == 4, ""});
  v.metrics.push_back({"fluid particles inside a wall (largest over the run)", static_cast<double>(r.run.max_wall_penetrations),
                       "none", 0, r.run.max_wall_penetrations == 0, ""});
  v.metrics.push_back({"largest fluid speed near the crest in the frames", max_speed,
                       "twice linear theory's surface orbital speed over the crest", bound, max_speed <= bound, "m/s"});
  std::ostringstream f;
  f.precision(3);
  f << "Largest speed near the crest " << max_speed << " m/s at x = " << max_speed_x << " m, y = " << max_speed_y
    << " m (the crest spans " << breakwater_face_m << " to " << breakwater_face_m + crest.width_m() << " m, top at "
    << crest.height_m() << " m); linear theory's surface orbital speed over the crest " << u_crest << " m/s; "
    << written.size() << " VTU frames in frames/velocity.pvd";
  v.findings.push_back(f.str());

  out.section_title = "Submerged breakwater: velocity field";
  std::ostream& tex = out.section();
  tex << "Regular waves of $T = "
      << T << "$~s, $H/h_1 = 0.1$, over the crest $d/h = 0.5$, $B/h = 1$, " << tex_escape(res_used.label)
      << ": particles coloured by speed with velocity vectors (the fastest two spacings long) from 0.8~m in front of "
         "the crest to 0.8~m behind it, at four phases of the last period (thesis Fig.~16). The same frames are written "
         "as VTU (\\texttt{frames/velocity.pvd}).\n\\begin{figure}[htbp]\\centering\n";
  for (std::size_t i = 0; i < stems.size(); ++i)
    tex << "\\includegraphics[width=0.49\\textwidth]{studies/breakwater-velocity/" << stems[i] << ".pdf}"
        << (i % 2 == 1 ? "\\\\\n" : "\\hfill\n");
  tex << "\\caption{Thesis Fig.~16: velocity near the crest at phases 0, T/4, T/2, 3T/4 of the last period.}\\end{figure}\n";
}

const bool registered_surface = register_study(
    {"breakwater-surface", "the free surface in front of, over and behind the submerged crest, and its harmonics (thesis Fig. 15)",
     run_surface, 50});
const bool registered_velocity = register_study(
    {"breakwater-velocity", "the velocity field near the crest at four phases, and VTU frames (thesis Fig. 16)", run_velocity, 51});

}  // namespace

}  // namespace studies
