// What the validation and sensitivity studies share: the thesis's two validation
// cases as base scenes, the comparison of a run's gauge records with wave theory, and one
// record per run (accuracy and cost) that study-accuracy-cost gathers.
//
// Case 1 (studies/validation/case1.toml): d = 0.8 m, T = 2 s, stroke 0.1 m, gauges L, 1.5L, 2L.
// Case 2 (studies/validation/case2.toml): d = 0.4 m, T = 4.1 s, stroke 0.34 m, gauges 0.5L, L, 1.5L.
//
// The steady window at a gauge opens one period after the ramped wave front has passed it
// (front at the group celerity: x / c_g + ramp + T) and closes at the end of the record when
// the far end is a sponge (its reflection, Kr ~ 0.03, is what the comparison then carries), or
// when the wave reflected by a plain far wall arrives ((2 L_tank - x) / c_g); whole periods.
//
// The nonlinear reference (as the thesis compared with a BEM tank): the potential-flow reference
// tank (src/reference) on the same scene, compared over the same window at every gauge.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/reference_run.hpp"
#include "studies/study.hpp"

namespace studies {

std::string thesis_case_scene(int case_number);  // "studies/validation/case<N>.toml"

// The reference tank on a case's scene and, when asked, its own convergence: the same scene
// with the grid halved (twice the cells and twice the layers) and with the time step halved.
// The change each makes is the largest |eta - eta_base| at any gauge over the whole record,
// divided by Biesel's height (below 1 %). And what its beach returns: the same tank lengthened
// by its sponge's length, the sponge twice as long (the gauges where they were): the change of
// the first-harmonic height at each gauge over its steady window, the tank's own uncertainty
// there. The runs go `jobs` at a time.
struct CaseReference {
  reference::ReferenceRun run, finer_grid, finer_step, longer_beach;
  bool convergence = false;  // finer_grid, finer_step and longer_beach ran
  double biesel_m = 0;
  double grid_change = NAN, step_change = NAN;  // fractions of biesel_m
  std::vector<double> beach_change;             // per gauge: H1 / H1 with the longer beach - 1
  bool ok() const { return run.ok && (!convergence || (finer_grid.ok && finer_step.ok && longer_beach.ok)); }
  std::string failure() const;  // why a run stopped, when !ok()
};
CaseReference reference_of_case(const flume::FlumeSpec& spec, bool convergence, const SweepOptions& sweep);

struct GaugeComparison {
  std::string gauge;
  double x_m = 0, x_over_L = 0;
  double t_from_s = 0, t_to_s = 0;
  int periods = 0;
  double H1_m = 0, biesel_m = 0, H1_over_biesel = 0;  // first-harmonic height (2 a_1)
  double phase_error_rad = 0;  // phase of the first harmonic minus k x, in (-pi, pi]; > 0: SPH lags
  double a2_m = 0, a2_stokes_m = 0;  // second-harmonic amplitude, measured and Stokes's bound one
  double nrms_linear = 0;  // sqrt(sum (eta - eta_lin)^2 / sum eta_lin^2) over the window
  double nrms_stokes2 = 0;
  // Against the reference tank's record at the same gauge over the same window (when given).
  bool reference_ok = false;
  double H1_reference_m = 0, H1_over_reference = 0;
  double phase_vs_reference_rad = 0;  // SPH's first-harmonic phase minus the reference's; > 0: SPH lags
  double a2_reference_m = 0;
  double nrms_reference = 0;          // sqrt(sum (eta - eta_ref)^2 / sum eta_ref^2)
  bool ok = false;
  std::string why;  // when not ok
};
// A run's gauges against linear and Stokes theory and, with `reference`, against that run of the
// reference tank (same scene and gauges; its samples interpolated to the run's gauge times).
std::vector<GaugeComparison> compare_with_theory(const CaseResult& r, const reference::ReferenceRun* reference = nullptr);
// The same for a run of the reference tank itself (against `finer`, a finer run of it, if given).
std::vector<GaugeComparison> compare_with_theory(const flume::FlumeSpec& spec, const reference::ReferenceRun& tank,
                                                 const reference::ReferenceRun* finer = nullptr);

// The gauge nearest x = x_over_L wavelengths, or nullptr.
const GaugeComparison* gauge_at(const std::vector<GaugeComparison>& g, double x_over_L);

// One run of a validation or sensitivity study: what it cost and how far it is from theory at
// the gauge at 1 L. Written to runs.json; study-accuracy-cost reads it back.
struct RunRecord {
  std::string study, label, preset;
  int thesis_case = 0, rows = 0, columns = 0;
  double h_over_dx = 0, spacing_m = 0;
  std::size_t particles = 0;
  long steps = 0;
  double particle_steps = 0, wall_time_s = 0;
  bool stable = false;
  double H1_over_biesel_L = 0;  // H1 / H_Biesel at the gauge at 1 L
  double H1_error_L = 0;        // |H1 / H_Biesel - 1| there
  double phase_error_L_rad = 0;
  double nrms_L = 0;
  // Against the reference tank at L (NaN when the study had none): H1 / H1_ref, and for a
  // record of the reference itself (preset "reference") its base grid against the grid halved.
  double H1_over_reference_L = NAN, nrms_reference_L = NAN;
  nlohmann::json to_json() const;
  static RunRecord from_json(const nlohmann::json& j);
};
RunRecord record_of(const std::string& study, const CaseResult& r, const std::vector<GaugeComparison>& g);
// The record of a case's reference run (wall time, grid as rows = layers and columns = cells,
// its height at L against Biesel and, with convergence, against its grid halved).
RunRecord record_of_reference(const std::string& study, const flume::FlumeSpec& spec, const CaseReference& ref);
void write_runs(StudyOutput& out, const std::vector<RunRecord>& runs);  // runs.json and runs.csv

// Fig. 9 of the thesis: eta / H_B against t / T at each gauge, SPH and theory (linear, and
// Stokes second order when `stokes2`), the reference tank when given (as the thesis drew its BEM
// solution), the steady window shaded; one panel per gauge.
io::Figure elevation_against_theory(const std::string& stem, const std::string& title, const CaseResult& r,
                                    const std::vector<GaugeComparison>& g, bool stokes2,
                                    const reference::ReferenceRun* reference = nullptr);


}  // namespace studies
