// study-validation (thesis sec. III.1, Fig. 9): thesis cases 1 and 2 against the potential-flow
// reference tank on the same scene (as the thesis compared with BEM), with the tank's own
// convergence, and against linear theory (Biesel height, dispersion phase) and Stokes second
// order, where the Ursell number says whether they apply: case 1 is judged against linear theory
// and the tank, case 2 against the tank alone. Each case runs with the
// thesis preset at the thesis's 10 particles per depth and with the modern preset at the
// production resolution, 15 per depth (dx = 0.053 m in case 1, 0.027 m in case 2); the full
// form adds both cases at 20 per depth. Base scenes: studies/validation/case1.toml, case2.toml.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "studies/study.hpp"
#include "studies/wave_validation.hpp"
#include "waves/dispersion.hpp"
#include "waves/wavemaker.hpp"

namespace studies {

namespace {

struct Run { int thesis_case; std::string preset; int rows; bool production; };

std::string label_of(const Run& r) {
  return "case " + std::to_string(r.thesis_case) + ", " + r.preset + " preset, " + std::to_string(r.rows) + " per depth";
}

// Tolerances (physics; docs/results.md, "Validation"): the first-harmonic height within 10 % of
// Biesel; the phase within 0.2 rad (1/30 of a period: what a 1-2 % celerity error accumulates
// over one wavelength plus the paddle's own lag); the normalised RMS difference within 0.25 (a
// 10 % height error and a 0.2 rad phase error together give 0.22).
constexpr double height_tol = 0.10, phase_tol = 0.2, nrms_tol = 0.25, stokes_ursell_limit = 26.0;

// The reference tank's gauges, as gauges.csv of a run.
void write_reference_gauges(std::ostream& csv, const flume::FlumeSpec& s, const reference::ReferenceRun& ref) {
  csv << "t";
  for (const auto& g : s.gauges) csv << "," << g.name;
  csv << "\n";
  csv.precision(9);
  for (std::size_t i = 0; i < ref.gauge_t.size(); ++i) {
    csv << ref.gauge_t[i];
    for (const auto& eta : ref.gauge_eta) csv << "," << eta[i];
    csv << "\n";
  }
}

void run(const StudyContext& ctx, StudyOutput& out) {
  const Form form = ctx.form;
  std::vector<Run> runs;
  if (form == Form::quick) {
    runs = {{1, "modern", 10, true}, {2, "modern", 10, true}};
  } else {
    runs = {{1, "thesis", 10, false}, {1, "modern", 15, true}, {2, "thesis", 10, false}, {2, "modern", 15, true}};
    if (form == Form::full) {
      runs.push_back({1, "modern", 20, true});
      runs.push_back({2, "modern", 20, true});
    }
  }
  // One sweep over both cases (each with its own base scene), so the two cores stay busy.
  std::vector<Case> cases;
  for (const Run& r : runs)
    cases.push_back({label_of(r), {"scene.preset=\"" + r.preset + "\"", "resolution.particles_per_depth=" + std::to_string(r.rows)},
                     0.0, thesis_case_scene(r.thesis_case)});
  const auto res = run_sweep(thesis_case_scene(1), cases, ctx.sweep);

  Verdict& v = out.verdict;
  std::vector<RunRecord> records;
  // The reference tank on each case's scene (the scene is the case's: the SPH resolution is not
  // the tank's), with its convergence except in the quick form.
  std::map<int, CaseReference> refs;
  for (std::size_t k = 0; k < res.size(); ++k) {
    const int c = runs[k].thesis_case;
    if (refs.count(c)) continue;
    refs[c] = reference_of_case(res[k].spec, form != Form::quick, ctx.sweep);
    const CaseReference& ref = refs[c];
    const std::string which = "case " + std::to_string(c);
    records.push_back(record_of_reference("validation", res[k].spec, ref));
    if (!ref.ok()) {
      v.metrics.push_back({"reference tank runs, " + which, 0, ref.failure(), 1, false, ""});
      continue;
    }
    write_reference_gauges(out.file("reference_gauges_case" + std::to_string(c) + ".csv"), res[k].spec, ref.run);
    std::ostringstream f;
    f.precision(3);
    f << "The potential-flow reference tank on " << which << ": " << ref.run.cells << " x " << ref.run.layers << " cells, dt "
      << ref.run.dt_s << " s, " << ref.run.wall_time_s << " s";
    if (ref.convergence) {
      v.metrics.push_back({"reference tank: largest change at the gauges with its grid halved / H_B, " + which,
                           100 * ref.grid_change, "its own convergence (twice the cells and the layers)", 1, ref.grid_change <= 0.01, "%"});
      v.metrics.push_back({"reference tank: largest change at the gauges with its time step halved / H_B, " + which,
                           100 * ref.step_change, "its own convergence", 1, ref.step_change <= 0.01, "%"});
      f << "; halving its grid changes the gauges by at most " << 100 * ref.grid_change << " % of H_B ("
        << ref.finer_grid.wall_time_s << " s), halving its step by " << 100 * ref.step_change << " % ("
        << ref.finer_step.wall_time_s << " s)";
      f << "; with its beach twice as long the first-harmonic height changes by";
      for (std::size_t g = 0; g < ref.beach_change.size(); ++g)
        f << (g ? ", " : " ") << -100 * ref.beach_change[g] << " %";
      f << " at " << res[k].spec.gauges.front().name << " ... " << res[k].spec.gauges.back().name << " ("
        << ref.longer_beach.wall_time_s << " s): what its 1 L beach returns, the tank's own uncertainty at the gauges";
    }
    v.findings.push_back(f.str());
  }
  std::vector<io::Figure> figures;
  std::ostream& csv = out.file("comparison.csv");
  csv << "run,gauge,x_m,x_over_L,window_from_s,window_to_s,periods,H1_m,biesel_m,H1_over_biesel,phase_error_rad,"
         "a2_m,a2_stokes_m,nrms_linear,nrms_stokes2,H1_reference_m,H1_over_reference,phase_vs_reference_rad,a2_reference_m,"
         "nrms_reference\n";
  std::ostringstream table;
  table.precision(3);
  auto csv_row = [&](const std::string& label, const GaugeComparison& c) {
    csv << '"' << label << "\"," << c.gauge << "," << c.x_m << "," << c.x_over_L << "," << c.t_from_s << "," << c.t_to_s << ","
        << c.periods << "," << c.H1_m << "," << c.biesel_m << "," << c.H1_over_biesel << "," << c.phase_error_rad << ","
        << c.a2_m << "," << c.a2_stokes_m << "," << c.nrms_linear << "," << c.nrms_stokes2 << ",";
    if (c.reference_ok)
      csv << c.H1_reference_m << "," << c.H1_over_reference << "," << c.phase_vs_reference_rad << "," << c.a2_reference_m << ","
          << c.nrms_reference;
    else
      csv << ",,,,";
    csv << "\n";
  };
  // The reference tank's own rows: against theory (its comparison with itself left blank).
  for (const auto& [c, ref] : refs) {
    if (!ref.run.ok) continue;
    const std::size_t k = static_cast<std::size_t>(
        std::find_if(runs.begin(), runs.end(), [c = c](const Run& r) { return r.thesis_case == c; }) - runs.begin());
    for (const auto& g : compare_with_theory(res[k].spec, ref.run)) {
      csv_row("case " + std::to_string(c) + ", reference tank", g);
      table << "case " << c << ", reference & " << g.gauge << " & ";
      if (g.ok)
        table << g.periods << " & " << g.H1_over_biesel << " & " << g.phase_error_rad << " & " << g.a2_m / (0.5 * g.H1_m)
              << " & " << g.a2_stokes_m / (0.5 * g.biesel_m) << " & " << g.nrms_linear << " & & & ";
      else
        table << "\\multicolumn{9}{c}{" << tex_escape(g.why) << "}";
      table << " & " << std::lround(ref.run.wall_time_s) << " \\\\\n";
    }
  }
  for (std::size_t k = 0; k < res.size(); ++k) {
    const Run& run = runs[k];
    const auto& r = res[k];
    const CaseReference& ref = refs.at(run.thesis_case);
    const reference::ReferenceRun* tank = ref.run.ok ? &ref.run : nullptr;
    const auto g = compare_with_theory(r, tank);
    records.push_back(record_of("validation", r, g));
    v.particle_steps += r.particle_steps;
    const auto w = waves::dispersion(r.spec.depth_m, r.spec.wavemaker.period_s, r.spec.g_mps2());
    const double ursell = waves::ursell_number(g.front().biesel_m, w.wavelength_m, r.spec.depth_m);
    const bool stokes_valid = ursell < stokes_ursell_limit;
    // Linear theory is case 1's reference (Ursell 4.7, and the reference tank agrees with it);
    // case 2's is the reference tank alone (Ursell 107: linear and Stokes theory do not apply).
    const bool linear_is_a_reference = stokes_valid;
    std::ostringstream stem;
    stem << "elevation_case" << run.thesis_case << "_" << run.preset << "_" << run.rows;
    std::ostringstream title;
    title.precision(3);
    title << "Thesis case " << run.thesis_case << ", " << run.preset << " preset, " << run.rows
          << " particles per depth: SPH against theory and the potential-flow reference (Ursell number " << ursell << ")";
    figures.push_back(elevation_against_theory(stem.str(), title.str(), r, g, run.thesis_case == 2 || stokes_valid, tank));
    figures.back().caption = "Thesis Fig.~9: " + label_of(run) +
                             ": dimensionless elevation $\\eta/H_B$ against $t/T$ at the gauges, SPH, linear theory" +
                             (run.thesis_case == 2 ? ", Stokes second order" : "") +
                             " and the potential-flow reference tank (as the thesis drew its BEM solution); the steady window shaded.";
    figures.back().report_width = 1.0;
    if (!r.run.health.ok) {
      v.metrics.push_back({"stable: " + r.c.label, 0, "the run finishes (" + r.run.health.detail + ")", 1, false, ""});
      continue;
    }
    for (const auto& c : g) {
      csv_row(r.c.label, c);
      table << "case " << run.thesis_case << ", " << run.preset << ", " << run.rows << " & " << c.gauge << " & ";
      if (c.ok) {
        table << c.periods << " & " << c.H1_over_biesel << " & " << c.phase_error_rad << " & " << c.a2_m / (0.5 * c.H1_m)
              << " & " << c.a2_stokes_m / (0.5 * c.biesel_m) << " & " << c.nrms_linear << " & ";
        if (c.reference_ok) table << c.H1_over_reference << " & " << c.phase_vs_reference_rad << " & " << c.nrms_reference;
        else table << " & & ";
      } else {
        table << "\\multicolumn{9}{c}{" << tex_escape(c.why) << "}";
      }
      table << " & " << std::lround(r.run.wall_time_s) << " \\\\\n";
      if (!c.ok) {
        v.metrics.push_back({"steady window at " + c.gauge + ", " + r.c.label, 0, c.why, 1, false, ""});
        continue;
      }
      const std::string where = " at " + c.gauge + ", " + r.c.label;
      if (linear_is_a_reference) {
        v.metrics.push_back({"first-harmonic height / Biesel - 1" + where, 100 * (c.H1_over_biesel - 1),
                             "Biesel piston transfer function", 100 * height_tol,
                             std::abs(c.H1_over_biesel - 1) <= height_tol, "%"});
        v.metrics.push_back({"first-harmonic phase error" + where, c.phase_error_rad, "linear dispersion relation (k x)",
                             phase_tol, std::abs(c.phase_error_rad) <= phase_tol, "rad"});
        v.metrics.push_back({"normalised RMS difference of the elevation" + where, c.nrms_linear,
                             "linear theory over the steady window", nrms_tol, c.nrms_linear <= nrms_tol, ""});
      }
      if (!c.reference_ok) {
        v.metrics.push_back({"comparison with the reference tank" + where, 0, tank ? "no reference record over the window" : ref.failure(),
                             1, false, ""});
        continue;
      }
      v.metrics.push_back({"first-harmonic height / the reference tank's - 1" + where, 100 * (c.H1_over_reference - 1),
                           "potential-flow reference tank, same scene and window", 100 * height_tol,
                           std::abs(c.H1_over_reference - 1) <= height_tol, "%"});
      v.metrics.push_back({"first-harmonic phase against the reference tank" + where, c.phase_vs_reference_rad,
                           "potential-flow reference tank", phase_tol, std::abs(c.phase_vs_reference_rad) <= phase_tol, "rad"});
      v.metrics.push_back({"normalised RMS difference from the reference tank" + where, c.nrms_reference,
                           "potential-flow reference tank over the steady window", nrms_tol, c.nrms_reference <= nrms_tol, ""});
    }
    // Findings per run: the height at L against theory and the reference, and for the nonlinear
    // case what second order says.
    const auto* atL = gauge_at(g, 1.0);
    const bool have = atL && atL->ok;
    std::ostringstream f;
    f.precision(3);
    f << r.c.label << ": first-harmonic height at L " << (have ? atL->H1_over_biesel : NAN) << " x Biesel, phase error "
      << (have ? atL->phase_error_rad : NAN) << " rad, NRMS " << (have ? atL->nrms_linear : NAN);
    if (have && atL->reference_ok)
      f << "; against the reference tank " << atL->H1_over_reference << " x its height, phase " << atL->phase_vs_reference_rad
        << " rad, NRMS " << atL->nrms_reference;
    f << " (" << std::lround(r.run.wall_time_s) << " s)";
    if (run.production && run.thesis_case == 1)
      f << (have && std::abs(atL->H1_over_biesel - 1) <= height_tol ? "; meets" : "; misses") << " the 10 % production bound";
    if (run.thesis_case == 2 && have) {
      f << "; second harmonic a2/a1 = " << atL->a2_m / (0.5 * atL->H1_m);
      if (atL->reference_ok) f << " (the reference tank: " << atL->a2_reference_m / (0.5 * atL->H1_reference_m) << ")";
      f << " against Stokes's bound " << atL->a2_stokes_m / (0.5 * atL->biesel_m) << ": Ursell " << ursell
        << (stokes_valid ? " (within Stokes's range)" : " puts it far outside Stokes's range (Ur < 26), so the nonlinear reference is "
                                                        "the tank's, not theory's");
    }
    v.findings.push_back(f.str());
  }
  write_runs(out, records);

  out.section_title = "Validation: thesis cases 1 and 2";
  out.section()
      << "Case 1: $d = 0.8$~m, $T = 2$~s, stroke 0.1~m ($kh = 1.04$, Ursell number 4.7); case 2: $d = 0.4$~m, "
         "$T = 4.1$~s, stroke 0.34~m ($kh = 0.31$, $H/d = 0.27$, Ursell number 107). The thesis compared with a BEM "
         "solution (Takikawa \\& Kim 1992); here the nonlinear reference is sphflume's potential-flow reference tank on "
         "the same scene (\\texttt{sphflume reference}: fully nonlinear, inviscid, sigma-transformed finite differences), "
         "beside linear theory (Biesel's height, the dispersion relation's phase $kx$) and Stokes's second order. Case 1 "
         "is judged against linear theory and the tank, case 2 against the tank alone. The tank's own convergence: the "
         "same scene with its grid halved (twice the cells and layers) and with its time step halved; what its beach "
         "returns, from the same tank lengthened by a second beach length. Each gauge's steady "
         "window opens one period after the ramped front (at the group celerity) has passed and runs to the end of the "
         "record (a sponge ends the flume). Tolerances: height within 10\\,\\%, phase within 0.2~rad, normalised RMS "
         "difference within 0.25.\n"
      << "\\begin{table}[htbp]\\centering\\scriptsize\\setlength{\\tabcolsep}{3pt}\n\\begin{tabular}{llrrrrrrrrrr}\\toprule\n"
         "& & & \\multicolumn{5}{c}{against theory} & \\multicolumn{3}{c}{against the reference tank} & \\\\\n"
         "run & gauge & periods & $H_1/H_B$ & phase [rad] & $a_2/a_1$ & Stokes $a_2/a_1$ & NRMS & $H_1/H_{1,\\mathrm{ref}}$ & "
         "phase [rad] & NRMS & wall [s]\\\\\\midrule\n"
      << table.str() << "\\bottomrule\\end{tabular}\n\\caption{SPH and the reference tank at the gauges.}\\end{table}\n";
  for (auto& f : figures) out.figure(std::move(f));
  out.preview("validation-case2", "The validation study's case 2 as built (case 1: figure~\\ref{fig:preview-case1}).");
}

const bool registered = register_study(
    {"validation", "thesis cases 1 and 2 at the gauges against the potential-flow reference tank and linear theory (thesis Fig. 9)", run, 30});

}  // namespace

}  // namespace studies
