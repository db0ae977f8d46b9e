#include "studies/wave_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>

#include "io/outputs.hpp"
#include "io/plots.hpp"
#include "waves/dispersion.hpp"
#include "waves/harmonics.hpp"
#include "waves/wavemaker.hpp"

namespace studies {

std::string thesis_case_scene(int n) { return "studies/validation/case" + std::to_string(n) + ".toml"; }

namespace {
// The steady progressive wave of linear theory for the scene's piston: (H_B / 2) cos(k x - omega t),
// H_B Biesel's height for the stroke (Dean & Dalrymple 1991, eq. 6.23), and its Stokes
// second-order counterpart with the same first harmonic (eq. 11.36). Solved once per scene.
struct Wave {
  waves::LinearWave w;
  double a, depth;
  explicit Wave(const flume::FlumeSpec& s)
      : w(waves::dispersion(s.depth_m, s.wavemaker.period_s, s.g_mps2())),
        a(0.5 * s.wavemaker.stroke_m * waves::piston_height_over_stroke(w.kh)),
        depth(s.depth_m) {}
  double linear(double x, double t) const { return a * std::cos(w.k * x - w.omega * t); }
  double stokes2(double x, double t) const { return waves::stokes2_elevation(a, w.k, depth, w.k * x - w.omega * t); }
};
double wrap(double a) { return a - 2 * std::numbers::pi * std::round(a / (2 * std::numbers::pi)); }

// A record sampled at times t (ascending), linearly interpolated at time tq (clamped).
double sample_at(const std::vector<double>& t, const std::vector<double>& v, double tq) {
  const auto it = std::lower_bound(t.begin(), t.end(), tq);
  if (it == t.begin()) return v.front();
  if (it == t.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double w = (tq - t[i - 1]) / (t[i] - t[i - 1]);
  return (1 - w) * v[i - 1] + w * v[i];
}

// The largest |eta_b - eta_a| at any gauge over the record of a (b interpolated to a's times).
double largest_change(const reference::ReferenceRun& a, const reference::ReferenceRun& b) {
  double worst = 0;
  for (std::size_t g = 0; g < a.gauge_eta.size() && g < b.gauge_eta.size(); ++g)
    for (std::size_t i = 0; i < a.gauge_t.size(); ++i)
      worst = std::max(worst, std::abs(sample_at(b.gauge_t, b.gauge_eta[g], a.gauge_t[i]) - a.gauge_eta[g][i]));
  return worst;
}
}  // namespace

std::string CaseReference::failure() const {
  for (const auto* r : {&run, &finer_grid, &finer_step, &longer_beach})
    if (!r->ok) {
      std::ostringstream s;
      s.precision(3);
      s << (r == &run ? "the reference tank" : r == &finer_grid ? "the reference tank on the halved grid"
                                             : r == &finer_step ? "the reference tank at half the step"
                                                                : "the reference tank with the longer beach")
        << " stopped at t = " << r->failure_time_s << " s: " << r->failure;
      return s.str();
    }
  return "";
}

CaseReference reference_of_case(const flume::FlumeSpec& spec, bool convergence, const SweepOptions& sweep) {
  const int jobs = sweep.plan ? 1 : sweep.jobs;
  CaseReference out;
  out.convergence = convergence;
  out.biesel_m = Wave(spec).a * 2;
  const reference::ReferenceOptions base;
  out.run = run_reference_of_study(spec, base, sweep, "reference tank: " + spec.name);
  if (!sweep.plan)
    std::fprintf(stderr, "  %-40s %4d x %2d cells %8ld steps %8.1f s  %s\n", "reference tank", out.run.cells, out.run.layers,
                 out.run.steps, out.run.wall_time_s, out.run.ok ? "ok" : ("STOPPED: " + out.run.failure).c_str());
  if (!convergence || (!out.run.ok && !sweep.plan)) return out;
  // Halving the grid: twice the cells and the layers; halving the step: dt_base / 2 divides the
  // gauge interval exactly (reference_run.cpp fits dt to it), so ask for twice the steps of the
  // base run's actual dt.
  reference::ReferenceOptions grid = base, step = base;
  grid.cells = 2 * out.run.cells;
  grid.layers = 2 * out.run.layers;
  step.steps_per_period = 2 * out.run.reference_period_s / out.run.dt_s;
  std::mutex print;
  flume::FlumeSpec longer = spec;
  if (spec.absorber.type == flume::AbsorberSpec::Type::Sponge) {
    longer.length_m += spec.absorber.length_m;
    longer.absorber.length_m *= 2;
  }
  auto solve = [&](reference::ReferenceRun& into, const flume::FlumeSpec& scene, const reference::ReferenceOptions& o,
                   const char* label) {
    into = run_reference_of_study(scene, o, sweep, std::string(label) + ": " + spec.name);
    if (sweep.plan) return;
    std::lock_guard<std::mutex> lock(print);
    std::fprintf(stderr, "  %-40s %4d x %2d cells %8ld steps %8.1f s  %s\n", label, into.cells, into.layers, into.steps,
                 into.wall_time_s, into.ok ? "ok" : ("STOPPED: " + into.failure).c_str());
  };
  auto step_and_beach = [&] {
    solve(out.finer_step, spec, step, "reference tank, half the time step");
    solve(out.longer_beach, longer, base, "reference tank, beach twice as long");
  };
  if (jobs >= 2) {
    std::thread other(step_and_beach);
    solve(out.finer_grid, spec, grid, "reference tank, grid halved");
    other.join();
  } else {
    solve(out.finer_grid, spec, grid, "reference tank, grid halved");
    step_and_beach();
  }
  if (out.finer_grid.ok) out.grid_change = largest_change(out.run, out.finer_grid) / out.biesel_m;
  if (out.finer_step.ok) out.step_change = largest_change(out.run, out.finer_step) / out.biesel_m;
  if (out.longer_beach.ok && out.run.ok)
    for (const auto& g : compare_with_theory(spec, out.run, &out.longer_beach))
      out.beach_change.push_back(g.reference_ok ? g.H1_over_reference - 1 : NAN);
  return out;
}

std::vector<GaugeComparison> compare_with_theory(const CaseResult& r, const reference::ReferenceRun* ref) {
  std::vector<GaugeComparison> out;
  const auto& s = r.spec;
  const Wave wave(s);
  const auto& w = wave.w;
  const double a = wave.a;
  const double T = s.wavemaker.period_s, ramp = s.wavemaker.ramp_periods * T;
  const bool sponge = s.absorber.type == flume::AbsorberSpec::Type::Sponge;
  for (std::size_t g = 0; g < s.gauges.size(); ++g) {
    GaugeComparison c;
    c.gauge = s.gauges[g].name;
    c.x_m = s.gauges[g].x_m;
    c.x_over_L = c.x_m / w.wavelength_m;
    c.biesel_m = 2 * a;
    c.a2_stokes_m = waves::stokes2_second_harmonic(a, w.k, s.depth_m);
    if (!r.run.health.ok || g >= r.eta.size() || r.t.empty()) {
      c.why = r.run.health.ok ? "no record" : r.run.health.detail;
      out.push_back(c);
      continue;
    }
    const double from = c.x_m / w.group_celerity_mps + ramp + T;
    const double to = sponge ? r.t.back() : std::min(r.t.back(), (2 * s.length_m - c.x_m) / w.group_celerity_mps);
    c.periods = static_cast<int>(std::floor((to - from) / T + 1e-9));
    if (c.periods < 1) {
      c.why = "no whole steady period in the record";
      out.push_back(c);
      continue;
    }
    c.t_from_s = from;
    c.t_to_s = from + c.periods * T;
    const auto h = waves::harmonic_analysis(r.t, r.eta[g], T, c.t_from_s, c.t_to_s, 4);
    c.H1_m = 2 * h.amplitude[0];
    c.H1_over_biesel = c.H1_m / c.biesel_m;
    // eta_lin = a cos(omega t - k x): the first harmonic's phase should be k x.
    c.phase_error_rad = wrap(h.phase[0] - w.k * c.x_m);
    c.a2_m = h.amplitude[1];
    double d_lin = 0, d_st = 0, n_lin = 0, n_st = 0;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      if (r.t[i] < c.t_from_s - 1e-9 || r.t[i] > c.t_to_s + 1e-9) continue;
      const double el = wave.linear(c.x_m, r.t[i]), es = wave.stokes2(c.x_m, r.t[i]);
      d_lin += (r.eta[g][i] - el) * (r.eta[g][i] - el);
      d_st += (r.eta[g][i] - es) * (r.eta[g][i] - es);
      n_lin += el * el;
      n_st += es * es;
    }
    c.nrms_linear = std::sqrt(d_lin / n_lin);
    c.nrms_stokes2 = std::sqrt(d_st / n_st);
    c.ok = true;
    if (ref && g < ref->gauge_eta.size() && !ref->gauge_t.empty() && ref->gauge_t.back() >= c.t_to_s - 1e-9) {
      std::vector<double> eta_ref(r.t.size());
      double d_ref = 0, n_ref = 0;
      for (std::size_t i = 0; i < r.t.size(); ++i) {
        eta_ref[i] = sample_at(ref->gauge_t, ref->gauge_eta[g], r.t[i]);
        if (r.t[i] < c.t_from_s - 1e-9 || r.t[i] > c.t_to_s + 1e-9) continue;
        d_ref += (r.eta[g][i] - eta_ref[i]) * (r.eta[g][i] - eta_ref[i]);
        n_ref += eta_ref[i] * eta_ref[i];
      }
      const auto hr = waves::harmonic_analysis(r.t, eta_ref, T, c.t_from_s, c.t_to_s, 4);
      c.H1_reference_m = 2 * hr.amplitude[0];
      c.H1_over_reference = c.H1_m / c.H1_reference_m;
      c.phase_vs_reference_rad = wrap(h.phase[0] - hr.phase[0]);
      c.a2_reference_m = hr.amplitude[1];
      c.nrms_reference = std::sqrt(d_ref / n_ref);
      c.reference_ok = true;
    }
    out.push_back(c);
  }
  return out;
}

std::vector<GaugeComparison> compare_with_theory(const flume::FlumeSpec& spec, const reference::ReferenceRun& tank,
                                                 const reference::ReferenceRun* finer) {
  CaseResult as_run;
  as_run.spec = spec;
  as_run.t = tank.gauge_t;
  as_run.eta = tank.gauge_eta;
  as_run.run.health.ok = tank.ok;
  if (!tank.ok) as_run.run.health.detail = "the reference tank stopped: " + tank.failure;
  return compare_with_theory(as_run, finer);
}

const GaugeComparison* gauge_at(const std::vector<GaugeComparison>& g, double x_over_L) {
  const GaugeComparison* best = nullptr;
  for (const auto& c : g)
    if (!best || std::abs(c.x_over_L - x_over_L) < std::abs(best->x_over_L - x_over_L)) best = &c;
  return best && std::abs(best->x_over_L - x_over_L) < 0.05 ? best : nullptr;
}

nlohmann::json RunRecord::to_json() const {
  return {{"study", study}, {"label", label}, {"preset", preset}, {"case", thesis_case}, {"rows", rows},
          {"columns", columns}, {"h_over_dx", h_over_dx}, {"spacing_m", spacing_m}, {"particles", particles},
          {"steps", steps}, {"particle_steps", particle_steps}, {"wall_time_s", wall_time_s}, {"stable", stable},
          {"H1_over_biesel_L", H1_over_biesel_L}, {"H1_error_L", H1_error_L}, {"phase_error_L_rad", phase_error_L_rad}, {"nrms_L", nrms_L},
          // NaN (no reference) is written as null
          {"H1_over_reference_L", std::isfinite(H1_over_reference_L) ? nlohmann::json(H1_over_reference_L) : nlohmann::json()},
          {"nrms_reference_L", std::isfinite(nrms_reference_L) ? nlohmann::json(nrms_reference_L) : nlohmann::json()}};
}

RunRecord RunRecord::from_json(const nlohmann::json& j) {
  RunRecord r;
  r.study = j.at("study");
  r.label = j.at("label");
  r.preset = j.at("preset");
  r.thesis_case = j.at("case");
  r.rows = j.at("rows");
  r.columns = j.at("columns");
  r.h_over_dx = j.at("h_over_dx");
  r.spacing_m = j.at("spacing_m");
  r.particles = j.at("particles");
  r.steps = j.at("steps");
  r.particle_steps = j.at("particle_steps");
  r.wall_time_s = j.at("wall_time_s");
  r.stable = j.at("stable");
  r.H1_over_biesel_L = j.at("H1_over_biesel_L");
  r.H1_error_L = j.at("H1_error_L");
  r.phase_error_L_rad = j.at("phase_error_L_rad");
  r.nrms_L = j.at("nrms_L");
  // Optional (runs.json of a study without the reference): absent or null is NaN.
  for (auto [key, into] : {std::pair{"H1_over_reference_L", &r.H1_over_reference_L}, std::pair{"nrms_reference_L", &r.nrms_reference_L}})
    if (j.contains(key) && !j.at(key).is_null()) *into = j.at(key).get<double>();
  return r;
}

namespace {
// A record's numbers at the gauge at 1 L (unstable when there is none).
void fill_at_L(RunRecord& o, const std::vector<GaugeComparison>& g) {
  const auto* at = gauge_at(g, 1.0);
  if (!at || !at->ok) {
    o.stable = false;
    return;
  }
  o.H1_over_biesel_L = at->H1_over_biesel;
  o.H1_error_L = std::abs(at->H1_over_biesel - 1);
  o.phase_error_L_rad = at->phase_error_rad;
  o.nrms_L = at->nrms_linear;
  if (at->reference_ok) {
    o.H1_over_reference_L = at->H1_over_reference;
    o.nrms_reference_L = at->nrms_reference;
  }
}
}  // namespace

RunRecord record_of(const std::string& study, const CaseResult& r, const std::vector<GaugeComparison>& g) {
  RunRecord o;
  o.study = study;
  o.label = r.c.label;
  o.preset = r.spec.preset.empty() ? "custom" : r.spec.preset;
  o.thesis_case = r.spec.depth_m > 0.6 ? 1 : 2;
  o.rows = static_cast<int>(std::lround(r.spec.depth_m / r.spec.spacing_m));
  o.columns = static_cast<int>(std::lround(r.spec.length_m / r.spec.spacing_m));
  o.h_over_dx = r.spec.smoothing_ratio;
  o.spacing_m = r.spec.spacing_m;
  o.particles = r.particles;
  o.steps = r.run.steps;
  o.particle_steps = r.particle_steps;
  o.wall_time_s = r.run.wall_time_s;
  o.stable = r.run.health.ok;
  fill_at_L(o, g);
  return o;
}

RunRecord record_of_reference(const std::string& study, const flume::FlumeSpec& spec, const CaseReference& ref) {
  RunRecord o;
  o.study = study;
  o.label = "potential-flow reference tank";
  o.preset = "reference";
  o.thesis_case = spec.depth_m > 0.6 ? 1 : 2;
  o.rows = ref.run.layers;
  o.columns = ref.run.cells;
  o.spacing_m = ref.run.dx_m;
  o.steps = ref.run.steps;
  o.wall_time_s = ref.run.wall_time_s;
  o.stable = ref.run.ok;
  const auto g = compare_with_theory(spec, ref.run, ref.convergence && ref.finer_grid.ok ? &ref.finer_grid : nullptr);
  fill_at_L(o, g);
  return o;
}

void write_runs(StudyOutput& out, const std::vector<RunRecord>& runs) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : runs) j.push_back(r.to_json());
  out.file("runs.json") << j.dump(2) << "\n";
  std::ostream& csv = out.file("runs.csv");
  csv << "study,label,preset,case,rows,columns,h_over_dx,spacing_m,particles,steps,particle_steps,wall_time_s,"
         "stable,H1_over_biesel_L,H1_error_L,phase_error_L_rad,nrms_L\n";
  for (const auto& r : runs)
    csv << r.study << ",\"" << r.label << "\"," << r.preset << "," << r.thesis_case << "," << r.rows << "," << r.columns << ","
        << r.h_over_dx << "," << r.spacing_m << "," << r.particles << "," << r.steps << "," << r.particle_steps << ","
        << r.wall_time_s << "," << (r.stable ? 1 : 0) << "," << r.H1_over_biesel_L << "," << r.H1_error_L << ","
        << r.phase_error_L_rad << "," << r.nrms_L << "\n";
}

io::Figure elevation_against_theory(const std::string& stem, const std::string& title, const CaseResult& r,
                                    const std::vector<GaugeComparison>& g, bool stokes2,
                                    const reference::ReferenceRun* ref) {
  const auto& s = r.spec;
  const double T = s.wavemaker.period_s, H = g.empty() ? 1 : g.front().biesel_m;
  const Wave wave(s);
  io::Figure fig{stem, 1300, 300 * static_cast<int>(std::max<std::size_t>(1, g.size())) + 80, title,
                 {"set key outside right", "set yrange [-0.8:1.2]", "set style fill transparent solid 0.12 noborder"}};
  for (std::size_t k = 0; k < g.size(); ++k) {
    std::ostringstream lab;
    lab.precision(3);
    lab << "gauge " << g[k].gauge << " (x = " << g[k].x_m << " m)";
    if (g[k].ok)
      lab << ": linear H_1/H_B " << g[k].H1_over_biesel << ", phase " << g[k].phase_error_rad << ", NRMS " << g[k].nrms_linear;
    if (g[k].reference_ok)
      lab << "; tank H_1 x " << g[k].H1_over_reference << ", phase " << g[k].phase_vs_reference_rad << ", NRMS "
          << g[k].nrms_reference;
    io::Series band{"steady window", "filledcurves lc rgb '#40a040'"}, sph{"SPH", "lines lw 2 lc rgb '#1f5fbf'"},
        lin{"linear (Biesel, dispersion)", "lines lw 1.5 dt 2 lc rgb '#d04010'"},
        st{"Stokes 2nd order", "lines lw 1.2 dt 3 lc rgb '#202020'"},
        pot{"potential-flow reference tank", "lines lw 1.5 lc rgb '#e09000'"};
    band.using_columns = "1:(-0.8):(1.2)";
    if (g[k].ok) { band.add(g[k].t_from_s / T, -0.8, 1.2); band.add(g[k].t_to_s / T, -0.8, 1.2); }
    for (std::size_t i = 0; k < r.eta.size() && i < r.t.size(); ++i) {
      sph.add(r.t[i] / T, r.eta[k][i] / H);
      lin.add(r.t[i] / T, io::linear_theory_elevation(s, g[k].x_m, r.t[i]) / H);
      if (r.t[i] >= g[k].t_from_s) st.add(r.t[i] / T, wave.stokes2(g[k].x_m, r.t[i]) / H);
    }
    if (ref && k < ref->gauge_eta.size())
      for (std::size_t i = 0; i < ref->gauge_t.size(); ++i) pot.add(ref->gauge_t[i] / T, ref->gauge_eta[k][i] / H);
    io::Panel p{lab.str(), k + 1 == g.size() ? "t / T" : "", "{/Symbol h} / H_B", {}, {}, {band, sph, lin}};
    if (stokes2) p.series.push_back(st);
    if (!pot.rows.empty()) p.series.push_back(pot);
    fig.panels.push_back(p);
  }
  return fig;
}

}  // namespace studies
