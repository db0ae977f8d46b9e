// study-validation (thesis sec. III.1, Fig. 9): thesis cases 1 and 2 against linear
// theory (Biesel height, dispersion phase) and, for case 2, Stokes second order for the bound
// second harmonic, where the Ursell number says whether it applies. Each case runs with the
// thesis preset at the thesis's 10 particles per depth and with the modern preset at the
// production resolution, 15 per depth (dx = 0.053 m in case 1, 0.027 m in case 2); the full
// form adds both cases at 20 per depth. Base scenes: studies/validation/case1.toml, case2.toml.
#include <cmath>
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
  std::vector<io::Figure> figures;
  std::ostream& csv = out.file("comparison.csv");
  csv << "run,gauge,x_m,x_over_L,window_from_s,window_to_s,periods,H1_m,biesel_m,H1_over_biesel,phase_error_rad,"
               "a2_m,a2_stokes_m,nrms_linear,nrms_stokes2\n";
  std::ostringstream table;
  table.precision(3);
  for (std::size_t k = 0; k < res.size(); ++k) {
    const Run& run = runs[k];
    const auto& r = res[k];
    const auto g = compare_with_theory(r);
    records.push_back(record_of("validation", r, g));
    v.particle_steps += r.particle_steps;
    const auto w = waves::dispersion(r.spec.depth_m, r.spec.wavemaker.period_s, r.spec.g_mps2());
    const double ursell = waves::ursell_number(g.front().biesel_m, w.wavelength_m, r.spec.depth_m);
    const bool stokes_valid = ursell < stokes_ursell_limit;
    std::ostringstream stem;
    stem << "elevation_case" << run.thesis_case << "_" << run.preset << "_" << run.rows;
    std::ostringstream title;
    title.precision(3);
    title << "Thesis case " << run.thesis_case << ", " << run.preset << " preset, " << run.rows
          << " particles per depth: SPH against theory (Ursell number " << ursell << ")";
    figures.push_back(elevation_against_theory(stem.str(), title.str(), r, g, run.thesis_case == 2 || stokes_valid));
    figures.back().caption = "Thesis Fig.~9: " + label_of(run) +
                             ": dimensionless elevation $\\eta/H_B$ against $t/T$ at the gauges, SPH and linear theory" +
                             (run.thesis_case == 2 ? " and Stokes second order" : "") + "; the steady window shaded.";
    figures.back().report_width = 1.0;
    if (!r.run.health.ok) {
      v.metrics.push_back({"stable: " + r.c.label, 0, "the run finishes (" + r.run.health.detail + ")", 1, false, ""});
      continue;
    }
    for (const auto& c : g) {
      csv << '"' << r.c.label << "\"," << c.gauge << "," << c.x_m << "," << c.x_over_L << "," << c.t_from_s << ","
                << c.t_to_s << "," << c.periods << "," << c.H1_m << "," << c.biesel_m << "," << c.H1_over_biesel << ","
                << c.phase_error_rad << "," << c.a2_m << "," << c.a2_stokes_m << "," << c.nrms_linear << ","
                << c.nrms_stokes2 << "\n";
      table << "case " << run.thesis_case << ", " << run.preset << ", " << run.rows << " & " << c.gauge << " & ";
      if (c.ok)
        table << c.periods << " & " << c.H1_over_biesel << " & " << c.phase_error_rad << " & " << c.a2_m / (0.5 * c.H1_m)
              << " & " << c.a2_stokes_m / (0.5 * c.biesel_m) << " & " << c.nrms_linear;
      else
        table << "\\multicolumn{6}{c}{" << tex_escape(c.why) << "}";
      table << " & " << std::lround(r.run.wall_time_s) << " \\\\\n";
      if (!c.ok) {
        v.metrics.push_back({"steady window at " + c.gauge + ", " + r.c.label, 0, c.why, 1, false, ""});
        continue;
      }
      const std::string where = " at " + c.gauge + ", " + r.c.label;
      v.metrics.push_back({"first-harmonic height / Biesel - 1" + where, 100 * (c.H1_over_biesel - 1),
                           "Biesel piston transfer function", 100 * height_tol,
                           std::abs(c.H1_over_biesel - 1) <= height_tol, "%"});
      v.metrics.push_back({"first-harmonic phase error" + where, c.phase_error_rad, "linear dispersion relation (k x)",
                           phase_tol, std::abs(c.phase_error_rad) <= phase_tol, "rad"});
      v.metrics.push_back({"normalised RMS difference of the elevation" + where, c.nrms_linear,
                           "linear theory over the steady window", nrms_tol, c.nrms_linear <= nrms_tol, ""});
    }
    // Findings per run: the height at L, and for the nonlinear case what second order says.
    const auto* atL = gauge_at(g, 1.0);
    std::ostringstream f;
    f.precision(3);
    f << r.c.label << ": first-harmonic height at L " << (atL && atL->ok ? atL->H1_over_biesel : NAN) << " x Biesel, phase error "
      << (atL && atL->ok ? atL->phase_error_rad : NAN) << " rad, NRMS " << (atL && atL->ok ? atL->nrms_linear : NAN) << " ("
      << std::lround(r.run.wall_time_s) << " s)";
    if (run.production && run.thesis_case == 1)
      f << (atL && atL->ok && std::abs(atL->H1_over_biesel - 1) <= height_tol ? "; meets" : "; misses")
        << " the 10 % production bound";
    if (run.thesis_case == 2 && atL && atL->ok)
      f << "; second harmonic a2/a1 = " << atL->a2_m / (0.5 * atL->H1_m) << " against Stokes's bound "
        << atL->a2_stokes_m / (0.5 * atL->biesel_m) << ", but Ursell " << ursell
        << (stokes_valid ? " (within Stokes's range)" : " puts it far outside Stokes's range (Ur < 26): a cnoidal wave, "
                                                        "and a piston without second-order control also sheds free second harmonics");
    v.findings.push_back(f.str());
  }
  write_runs(out, records);

  out.section_title = "Validation: thesis cases 1 and 2";
  out.section()
      << "Case 1: $d = 0.8$~m, $T = 2$~s, stroke 0.1~m ($kh = 1.04$, Ursell number 4.7); case 2: $d = 0.4$~m, "
         "$T = 4.1$~s, stroke 0.34~m ($kh = 0.31$, $H/d = 0.27$, Ursell number 107). The thesis compared with a BEM "
         "solution we do not have; here the reference is linear theory (Biesel's height, the dispersion relation's "
         "phase $kx$) and Stokes's second order. Each gauge's steady window opens one period after the ramped front "
         "(at the group celerity) has passed and runs to the end of the record (a 1~$L$ sponge ends the flume). "
         "Tolerances: height within 10\\,\\%, phase within 0.2~rad, normalised RMS difference within 0.25.\n"
      << "\\begin{table}[htbp]\\centering\\scriptsize\n\\begin{tabular}{llrrrrrrr}\\toprule\n"
         "run & gauge & periods & $H_1/H_B$ & phase err.\\ [rad] & $a_2/a_1$ & Stokes $a_2/a_1$ & NRMS & wall [s]\\\\\\midrule\n"
      << table.str() << "\\bottomrule\\end{tabular}\n\\caption{SPH against theory at the gauges.}\\end{table}\n";
  for (auto& f : figures) out.figure(std::move(f));
  out.preview("validation-case2", "The validation study's case 2 as built (case 1: figure~\\ref{fig:preview-case1}).");
}

const bool registered = register_study(
    {"validation", "thesis cases 1 and 2 at the gauges against linear theory and Stokes second order (thesis Fig. 9)", run, 30});

}  // namespace

}  // namespace studies
