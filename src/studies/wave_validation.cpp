#include "studies/wave_validation.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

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
}  // namespace

std::vector<GaugeComparison> compare_with_theory(const CaseResult& r) {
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
    out.push_back(c);
  }
  return out;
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
          {"H1_over_biesel_L", H1_over_biesel_L}, {"H1_error_L", H1_error_L}, {"phase_error_L_rad", phase_error_L_rad}, {"nrms_L", nrms_L}};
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
  return r;
}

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
  if (const auto* at = gauge_at(g, 1.0); at && at->ok) {
    o.H1_over_biesel_L = at->H1_over_biesel;
    o.H1_error_L = std::abs(at->H1_over_biesel - 1);
    o.phase_error_L_rad = at->phase_error_rad;
    o.nrms_L = at->nrms_linear;
  } else {
    o.stable = false;
  }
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
                                    const std::vector<GaugeComparison>& g, bool stokes2) {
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
      lab << ": H_1/H_B = " << g[k].H1_over_biesel << ", phase error " << g[k].phase_error_rad << " rad, NRMS "
          << g[k].nrms_linear;
    io::Series band{"steady window", "filledcurves lc rgb '#40a040'"}, sph{"SPH", "lines lw 2 lc rgb '#1f5fbf'"},
        lin{"linear (Biesel, dispersion)", "lines lw 1.5 dt 2 lc rgb '#d04010'"},
        st{"Stokes 2nd order", "lines lw 1.2 dt 3 lc rgb '#202020'"};
    band.using_columns = "1:(-0.8):(1.2)";
    if (g[k].ok) { band.add(g[k].t_from_s / T, -0.8, 1.2); band.add(g[k].t_to_s / T, -0.8, 1.2); }
    for (std::size_t i = 0; k < r.eta.size() && i < r.t.size(); ++i) {
      sph.add(r.t[i] / T, r.eta[k][i] / H);
      lin.add(r.t[i] / T, io::linear_theory_elevation(s, g[k].x_m, r.t[i]) / H);
      if (r.t[i] >= g[k].t_from_s) st.add(r.t[i] / T, wave.stokes2(g[k].x_m, r.t[i]) / H);
    }
    io::Panel p{lab.str(), k + 1 == g.size() ? "t / T" : "", "{/Symbol h} / H_B", {}, {}, {band, sph, lin}};
    if (stokes2) p.series.push_back(st);
    fig.panels.push_back(p);
  }
  return fig;
}

}  // namespace studies
