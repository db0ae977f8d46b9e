// The breakwater family's runs and their analysis (thesis sec. III.2); the studies
// themselves are in breakwater_studies.cpp.
//
// Separation. Three gauges seaward of the crest (s1, s2, s3: 1.0, 1.2, 1.5 m, the last 0.6 m from
// the face) give the incident and reflected waves by Mansard & Funke, three behind it (t1, t2,
// t3: 0.6, 0.8, 1.1 m behind the lee face, the mirror image) the transmitted wave and what the
// absorber sends back. A broadband run is analysed by frequency
// (waves::separate_reflection_spectrum) over whole repeats of its multisine; a regular run over
// whole periods (waves::separate_reflection). Kr = a_R / a_I and Kt = a_T / a_I, with a_I the
// incident amplitude at the seaward gauges, compared with Mei & Black's (1969) eigenfunction
// matching for the same rectangle (waves::obstacle_reflection, 300 modes: converged to 1e-4).
#include "studies/breakwater.hpp"

#include <cmath>
#include <sstream>

#include "waves/dispersion.hpp"
#include "waves/obstacle.hpp"
#include "waves/reflection.hpp"

namespace studies {

std::string Geometry::label() const {
  std::ostringstream s;
  s << "d/h = " << d_over_h << ", B/h = " << B_over_h;
  return s.str();
}

const Resolution thesis_resolution{"thesis preset, 15 per depth",
                                   {"scene.preset=\"thesis\"", "resolution.particles_per_depth=15"}, 15};
const Resolution production_resolution{"modern preset, 15 per depth",
                                       {"scene.preset=\"modern\"", "resolution.particles_per_depth=15"}, 15};
const Resolution coarse_resolution{"modern preset, 10 per depth",
                                   {"scene.preset=\"modern\"", "resolution.particles_per_depth=10"}, 10};
const Resolution fine_resolution{"modern preset, 20 per depth",
                                 {"scene.preset=\"modern\"", "resolution.particles_per_depth=20"}, 20};

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::vector<std::string> geometry_sets(const Geometry& g) {
  return {"obstacle[0].height_m=" + num(g.height_m()), "obstacle[0].width_m=" + num(g.width_m()),
          "gauge[3].x=" + num(breakwater_face_m + 0.5 * g.width_m()),
          // The lee gauges mirror the seaward ones: 0.6, 0.8 and 1.1 m behind the crest's lee face.
          "gauge[4].x=" + num(breakwater_face_m + g.width_m() + 0.6),
          "gauge[5].x=" + num(breakwater_face_m + g.width_m() + 0.8),
          "gauge[6].x=" + num(breakwater_face_m + g.width_m() + 1.1),
          "scene.name=\"submerged breakwater, " + g.label() + "\""};
}

SpectralPoint theory_point(const Geometry* g, double T) {
  SpectralPoint p;
  const auto w = waves::dispersion(breakwater_depth_m, T);
  p.frequency_hz = 1.0 / T;
  p.kh = w.kh;
  p.omega2h_over_g = w.omega * w.omega * breakwater_depth_m / waves::standard_gravity;
  if (g) {
    const auto th = waves::obstacle_reflection(breakwater_depth_m, g->height_m(), g->width_m(), T);
    p.Kr_theory = th.Kr;
    p.Kt_theory = th.Kt;
  } else {
    p.Kr_theory = 0;
    p.Kt_theory = 1;
  }
  return p;
}

void fill(SpectralPoint& p, const waves::ReflectionResult& sea, const waves::ReflectionResult& lee) {
  p.incident_m = sea.incident_amplitude;
  p.reflected_m = sea.reflected_amplitude;
  p.transmitted_m = lee.incident_amplitude;
  p.lee_reflected_m = lee.reflected_amplitude;
  p.Kr = sea.Kr;
  p.Kt = lee.incident_amplitude / sea.incident_amplitude;
  p.Kr_lee = lee.Kr;
  p.residual_m = sea.residual;
  p.ok = std::isfinite(p.Kr) && std::isfinite(p.Kt);
  if (!p.ok) p.why = sea.warnings.empty() ? (lee.warnings.empty() ? "not finite" : lee.warnings.back()) : sea.warnings.back();
}

std::vector<std::vector<double>> pick(const CaseResult& r, const std::size_t (&idx)[3]) {
  return {r.eta.at(idx[0]), r.eta.at(idx[1]), r.eta.at(idx[2])};
}
std::vector<double> positions(const CaseResult& r, const std::size_t (&idx)[3]) {
  return {r.spec.gauges.at(idx[0]).x_m, r.spec.gauges.at(idx[1]).x_m, r.spec.gauges.at(idx[2]).x_m};
}

}  // namespace

Case broadband_case(const Geometry* g, const Resolution& f) {
  Case c{(g ? g->label() : std::string("empty flume")) + ", broadband, " + f.label, f.sets};
  const double h1 = g ? g->crest_depth_m() : 0.5 * breakwater_depth_m;  // the empty flume: as d/h = 0.5
  c.overrides.push_back("wavemaker.height_m=" + num(component_height_over_h1 * h1));
  c.overrides.push_back("scene.duration_s=" + num(broadband_duration_s));
  if (g) for (const auto& s : geometry_sets(*g)) c.overrides.push_back(s);
  else {
    c.overrides.push_back("obstacle=[]");
    c.overrides.push_back("scene.name=\"empty flume (breakwater family)\"");
  }
  return c;
}

Case regular_case(const Geometry& g, const Resolution& f, int order, double height_m) {
  const double T = multisine_repeat_s / order;
  std::ostringstream label;
  label.precision(3);
  label << g.label() << ", regular T = " << T << " s, H = " << height_m << " m, " << f.label;
  Case c{label.str(), f.sets};
  for (const auto& s : geometry_sets(g)) c.overrides.push_back(s);
  // The base scene's multisine replaced by a regular wave (an inline table replaces the section).
  c.overrides.push_back("wavemaker={type=\"piston\", period_s=" + num(T) + ", height_m=" + num(height_m) +
                        ", ramp_periods=2}");
  c.overrides.push_back("scene.duration_s=" + num(regular_duration_s));
  return c;
}

CurveOutcome analyse_broadband(const CaseResult& r, const Geometry* g) {
  CurveOutcome o;
  if (!r.run.health.ok) { o.why = r.run.health.detail; return o; }
  const auto& wm = r.spec.wavemaker;
  std::vector<int> orders;
  for (const auto& c : wm.components) orders.push_back(static_cast<int>(std::lround(wm.repeat_s / c.period_s)));
  const double t_end = r.t.empty() ? 0.0 : r.t.back();
  try {
    const auto sea = waves::separate_reflection_spectrum(r.t, pick(r, seaward_gauges), positions(r, seaward_gauges),
                                                         wm.repeat_s, orders, r.spec.depth_m, broadband_window_from_s,
                                                         t_end + 1e-9);
    const auto lee = waves::separate_reflection_spectrum(r.t, pick(r, lee_gauges), positions(r, lee_gauges), wm.repeat_s,
                                                         orders, r.spec.depth_m, broadband_window_from_s, t_end + 1e-9);
    for (std::size_t j = 0; j < orders.size(); ++j) {
      SpectralPoint p = theory_point(g, wm.repeat_s / orders[j]);
      fill(p, sea[j], lee[j]);
      o.points.push_back(p);
    }
    o.window_from_s = sea.front().t_from;
    o.window_to_s = sea.front().t_to;
    o.ok = true;
  } catch (const std::exception& e) {
    o.why = e.what();
  }
  return o;
}

SpectralPoint analyse_regular(const CaseResult& r, const Geometry& g) {
  const double T = r.spec.wavemaker.period_s;
  SpectralPoint p = theory_point(&g, T);
  if (!r.run.health.ok) { p.why = r.run.health.detail; return p; }
  const double t_end = r.t.empty() ? 0.0 : r.t.back() + 1e-9;
  try {
    const auto sea = waves::separate_reflection(r.t, pick(r, seaward_gauges), positions(r, seaward_gauges), T,
                                                r.spec.depth_m, regular_window_from_s, t_end, waves::ReflectionMethod::MansardFunke);
    const auto lee = waves::separate_reflection(r.t, pick(r, lee_gauges), positions(r, lee_gauges), T, r.spec.depth_m,
                                                regular_window_from_s, t_end, waves::ReflectionMethod::MansardFunke);
    fill(p, sea, lee);
  } catch (const std::exception& e) {
    p.why = e.what();
  }
  return p;
}

}  // namespace studies
