// The breakwater studies' building blocks (breakwater.cpp), shared with their CI short form
// (tests/regression/test_breakwater_short.cpp): the family of geometries in
// studies/breakwater/base.toml, the runs (broadband, regular, empty flume) and their analysis.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "studies/study.hpp"

namespace studies {

// The family: depth h = 0.40 m, the crest's seaward face at 2.10 m (base.toml).
constexpr double breakwater_depth_m = 0.40, breakwater_face_m = 2.10;

// An impermeable rectangle on the bed: crest height d/h and full crest width B/h.
struct Geometry {
  double d_over_h, B_over_h;
  double height_m() const { return d_over_h * breakwater_depth_m; }
  double width_m() const { return B_over_h * breakwater_depth_m; }
  double crest_depth_m() const { return breakwater_depth_m - height_m(); }  // h1
  std::string label() const;  // "d/h = 0.5, B/h = 1"
  bool operator==(const Geometry&) const = default;
};

// A scheme and resolution: its label and the --set overrides.
struct Resolution {
  std::string label;
  std::vector<std::string> sets;
  int particles_per_depth;
};
extern const Resolution thesis_resolution;     // thesis preset, 15 per depth (4,400 fluid particles: the thesis's "about 5,000")
extern const Resolution production_resolution; // modern preset, 15 per depth
extern const Resolution coarse_resolution;     // modern preset, 10 per depth (the CI short form)
extern const Resolution fine_resolution;       // modern preset, 20 per depth (full form)

// The broadband paddle: odd multiples of 1/20 s in 0.5 ... 1.2 Hz, each component's height 3 %
// of the depth over the crest, so the significant height 4 sigma is 11 % of h1 for every crest.
constexpr double multisine_repeat_s = 20.0, component_height_over_h1 = 0.03;
// Runs last two repeats; the analysis uses the second (the first lets the reflections between
// the paddle and the crest and the transients of the start settle).
constexpr double broadband_duration_s = 40.0, broadband_window_from_s = 20.0;
// Regular runs: 30 s, analysed from 20 s (five or more whole periods).
constexpr double regular_duration_s = 30.0, regular_window_from_s = 20.0;

// Tolerances: at the production resolution, for H/h1 <= 0.2, |Kr - Kr_theory| <= 0.05
// at every frequency measured and the transmitted first harmonic within 10 % of Kt.
constexpr double breakwater_kr_tolerance = 0.05, breakwater_kt_tolerance = 0.10;
// The regular waves: H/h1 = 0.1 (linear theory's range). Order 11 (T = 20/11 s = 1.82 s) is both
// the surface and velocity studies' wave and one of the method comparison's, so the run is shared.
constexpr double regular_height_over_h1 = 0.10;
constexpr int shared_regular_order = 11;

// The cases: the multisine over a crest (or the empty flume, geometry nullptr), and a regular
// wave of one component's period (order n: T = 20 s / n) and height.
Case broadband_case(const Geometry* g, const Resolution& f);
Case regular_case(const Geometry& g, const Resolution& f, int order, double height_m);

// Per frequency: the seaward separation (incident a_I, reflected a_R), the lee one (transmitted
// a_T and what the absorber sends back), linear theory's Kr and Kt for the crest.
struct SpectralPoint {
  double frequency_hz = 0, kh = 0, omega2h_over_g = 0;
  double incident_m = 0, reflected_m = 0, transmitted_m = 0, lee_reflected_m = 0;
  double Kr = 0, Kt = 0, Kr_lee = 0;   // a_R/a_I, a_T/a_I, lee a_R/a_T
  double Kr_theory = 0, Kt_theory = 0;
  double residual_m = 0;
  bool ok = false;
  std::string why;
};
struct CurveOutcome {
  bool ok = false;
  std::string why;
  std::vector<SpectralPoint> points;
  double window_from_s = 0, window_to_s = 0;
};
// g nullptr: the empty flume (theory Kr = 0, Kt = 1).
CurveOutcome analyse_broadband(const CaseResult& r, const Geometry* g);
// A regular run: the same separation at its one period, over the whole periods of the window.
SpectralPoint analyse_regular(const CaseResult& r, const Geometry& g);

// Gauge indices in base.toml.
constexpr std::size_t seaward_gauges[3] = {0, 1, 2}, crest_gauge = 3, lee_gauges[3] = {4, 5, 6};

}  // namespace studies
