// study-accuracy-cost: what accuracy costs in time. Gathers every thesis-case-2 run
// of the sensitivity studies (smoothing-length, particle-count) and of study-validation from
// their runs.json, and draws the first-harmonic height error at L against the wall time of
// the run (log-log; two runs at a time on 2 cores, the last of a sweep on both once alone), the thesis's choices
// marked, the cheapest run within 5 % and within 10 % labelled. The error against the
// potential-flow reference tank first (case 2's nonlinear reference), then against Biesel and
// against the finest modern run; the reference tank's own cost and convergence error beside. It runs nothing itself:
// `make study-accuracy-cost` runs the three studies first when their results are missing.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "studies/study.hpp"
#include "studies/wave_validation.hpp"

namespace studies {

namespace {

const std::vector<std::string> sources{"smoothing-length", "particle-count", "validation"};

// The thesis's own choices: its three particle counts with h = 1.2 dx, cubic spline.
bool thesis_choice(const RunRecord& r) {
  return r.preset == "thesis" && std::abs(r.h_over_dx - 1.2) < 1e-9 && (r.rows == 5 || r.rows == 8 || r.rows == 10);
}

std::string describe(const RunRecord& r) {
  std::ostringstream s;
  s.precision(3);
  s << r.preset << " " << r.columns << "x" << r.rows << ", h = " << r.h_over_dx << " dx";
  return s.str();
}

void run(const StudyContext& ctx, StudyOutput& out) {
  if (ctx.sweep.plan) return;  // it runs nothing: nothing to plan
  const std::filesystem::path studies_dir = std::filesystem::path(ctx.dir).parent_path();
  std::vector<RunRecord> runs;
  for (const auto& s : sources) {
    const auto p = studies_dir / s / "runs.json";
    std::ifstream in(p);
    if (!in)
      throw std::runtime_error(p.string() + ": missing; run `make study-" + s + "` first (make study-accuracy-cost does)");
    nlohmann::json j;
    try {
      in >> j;
      for (const auto& e : j) {
        RunRecord r = RunRecord::from_json(e);
        if (r.thesis_case == 2) runs.push_back(r);
      }
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(p.string() + ": not a runs.json of sphflume (" + e.what() + ")");
    }
  }
  std::sort(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.wall_time_s < b.wall_time_s; });
  // Two error measures. Against Biesel (the issue's): for case 2 (Ursell 107) linear theory is
  // not the wave's reference, so part of this error is physics. Against the finest stable
  // modern-preset run (most particles): the self-convergence error, what resolution and scheme
  // cost, the reference run itself left out.
  const RunRecord* finest = nullptr;
  for (const auto& r : runs)
    if (r.stable && r.preset == "modern" && (!finest || r.particles > finest->particles)) finest = &r;
  // The reference tank's records (preset "reference"): its error against the reference is its
  // own grid convergence (record_of_reference); against the finest SPH run it has none.
  const auto is_tank = [](const RunRecord& r) { return r.preset == "reference"; };
  std::vector<double> err_reference, err_biesel, err_finest;
  for (const auto& r : runs) {
    err_reference.push_back(std::abs(r.H1_over_reference_L - 1));  // NaN without a reference
    err_biesel.push_back(r.H1_error_L);
    err_finest.push_back(finest && &r != finest && !is_tank(r) ? std::abs(r.H1_over_biesel_L / finest->H1_over_biesel_L - 1) : NAN);
  }
  auto cheapest_within = [&](const std::vector<double>& err, double tol) -> const RunRecord* {
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (!is_tank(runs[k]) && runs[k].stable && std::isfinite(err[k]) && err[k] <= tol) return &runs[k];
    return nullptr;
  };
  const RunRecord* tank = nullptr;
  for (const auto& r : runs)
    if (is_tank(r)) tank = &r;

  Verdict& v = out.verdict;
  std::ostream& csv = out.file("accuracy_cost.csv");
  csv << "study,label,preset,rows,columns,h_over_dx,particles,particle_steps,wall_time_s,stable,H1_over_biesel_L,"
               "error_vs_reference_tank_percent,error_vs_biesel_percent,error_vs_finest_modern_percent,nrms_L,"
               "nrms_reference_L,thesis_choice\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    csv << r.study << ",\"" << r.label << "\"," << r.preset << "," << r.rows << "," << r.columns << "," << r.h_over_dx
              << "," << r.particles << "," << r.particle_steps << "," << r.wall_time_s << "," << (r.stable ? 1 : 0) << ","
              << r.H1_over_biesel_L << "," << 100 * err_reference[k] << "," << 100 * err_biesel[k] << "," << 100 * err_finest[k]
              << "," << r.nrms_L << "," << r.nrms_reference_L << "," << (thesis_choice(r) ? 1 : 0) << "\n";
  }

  // The figure: one panel per error measure, the cheapest runs within 5 % and 10 % labelled.
  std::ostringstream finest_name;
  if (finest) finest_name << describe(*finest);
  const std::vector<std::pair<std::string, const std::vector<double>*>> measures{
      {"|H_1 / H_{1,ref} - 1| at L [%]", &err_reference},
      {"|H_1 / H_{Biesel} - 1| at L [%]", &err_biesel},
      {"|H_1 / H_1(" + finest_name.str() + ") - 1| at L [%]", &err_finest}};
  const std::vector<std::string> panel_titles{"against the potential-flow reference tank (the tank: its grid halved)",
                                              "against linear theory (Biesel)", "against the finest modern-preset run"};
  struct Family { std::string title, colour; int pt; std::function<bool(const RunRecord&)> in; };
  const std::vector<Family> families{
      {"thesis preset, particle count", "#1f5fbf", 7, [](const RunRecord& r) { return r.preset == "thesis" && r.study == "particle-count"; }},
      {"thesis preset, smoothing length", "#6fa0ff", 5, [](const RunRecord& r) { return r.preset == "thesis" && r.study == "smoothing-length"; }},
      {"thesis preset, validation", "#404040", 13, [](const RunRecord& r) { return r.preset == "thesis" && r.study == "validation"; }},
      {"modern preset", "#d04010", 9, [](const RunRecord& r) { return r.preset == "modern"; }},
      {"potential-flow reference tank", "#8a2be2", 11, is_tank},
  };
  io::Figure fig{"accuracy_cost", 1300, 1650,
                 "What accuracy costs: thesis case 2, first-harmonic height error at L against wall time (two runs at a "
                 "time on 2 cores; the last run of a sweep takes both once alone)",
                 {"set logscale xy", "set key outside right", "set yrange [0.1:100]", "set xrange [10:3000]"}};
  fig.caption = "Error against wall time; circled: the thesis's choices.";
  fig.report_width = 0.9;
  for (std::size_t pi = 0; pi < measures.size(); ++pi) {
    const auto& err = *measures[pi].second;
    io::Panel p{panel_titles[pi],
                pi + 1 == measures.size() ? "wall time of the run [s]" : "", measures[pi].first};
    const RunRecord* within5 = cheapest_within(err, 0.05);
    int label = 1;
    for (double tol : {0.05, 0.10})
      if (const RunRecord* r = cheapest_within(err, tol)) {
        if (tol > 0.05 && r == within5) continue;  // one label when the same run meets both
        const std::size_t k = static_cast<std::size_t>(r - &runs[0]);
        std::ostringstream l;
        l << "set label " << label << " "
          << io::gnuplot_quoted("cheapest within " +
                                (tol <= 0.05 && r == cheapest_within(err, 0.10) ? std::string("5 % (and 10 %)")
                                                                                : std::to_string(std::lround(100 * tol)) + " %") +
                                ": " + describe(*r))
          << " at first " << r->wall_time_s << ", first " << std::max(0.1, 100 * err[k]) << " offset 1.5,"
          << (label == 1 ? "1.2" : "-1.2") << " font ',10'";
        p.settings.push_back(l.str());
        ++label;
      }
    p.curves = {"5 with lines dt 2 lc rgb '#2a9d40' title '5 %'", "10 with lines dt 2 lc rgb '#a07010' title '10 %'"};
    for (const auto& f : families) {
      io::Series pts{f.title, "points pt " + std::to_string(f.pt) + " ps 1.6 lc rgb '" + f.colour + "'"};
      for (std::size_t k = 0; k < runs.size(); ++k)
        if (runs[k].stable && std::isfinite(err[k]) && f.in(runs[k])) pts.add(runs[k].wall_time_s, std::max(0.1, 100 * err[k]));
      if (!pts.rows.empty()) p.series.push_back(pts);
    }
    io::Series marks{"the thesis choices", "points pt 6 ps 3 lw 2 lc rgb '#000000'"};
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (runs[k].stable && std::isfinite(err[k]) && thesis_choice(runs[k]))
        marks.add(runs[k].wall_time_s, std::max(0.1, 100 * err[k]));
    if (!marks.rows.empty()) p.series.push_back(marks);
    fig.panels.push_back(p);
  }

  for (std::size_t m = 0; m < 3; ++m) {
    const auto& err = *measures[m].second;
    const std::string against = m == 0 ? "the reference tank" : m == 1 ? "Biesel" : "the finest modern run (" + finest_name.str() + ")";
    const std::string reference = m == 0 ? "potential-flow reference tank" : m == 1 ? "Biesel piston transfer function" : "self-convergence";
    double best = INFINITY;
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (!is_tank(runs[k]) && runs[k].stable && std::isfinite(err[k])) best = std::min(best, err[k]);
    for (double tol : {0.05, 0.10}) {
      std::ostringstream name;
      name << "some case-2 run is within " << std::lround(100 * tol) << " % of " << against << " at L";
      v.metrics.push_back({name.str(), 100 * best, reference, 100 * tol, best <= tol, "%"});
      std::ostringstream f;
      f.precision(3);
      if (const RunRecord* r = cheapest_within(err, tol))
        f << "The cheapest run within " << std::lround(100 * tol) << " % of " << against << " at L: " << describe(*r) << " ("
          << r->study << "), " << 100 * err[static_cast<std::size_t>(r - &runs[0])] << " % in " << std::lround(r->wall_time_s)
          << " s";
      else
        f << "No run comes within " << std::lround(100 * tol) << " % of " << against << " at L (best " << 100 * best << " %)";
      v.findings.push_back(f.str());
    }
  }
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (thesis_choice(runs[k]) && runs[k].study == "particle-count") {
      std::ostringstream f;
      f.precision(3);
      f << "The thesis's " << runs[k].columns << "x" << runs[k].rows << ": " << 100 * err_reference[k]
        << " % from the reference tank, " << 100 * err_biesel[k] << " % from Biesel, " << 100 * err_finest[k]
        << " % from the finest modern run, in " << std::lround(runs[k].wall_time_s) << " s";
      v.findings.push_back(f.str());
    }
  if (tank) {
    std::ostringstream f;
    f.precision(3);
    f << "The potential-flow reference tank (" << tank->columns << " x " << tank->rows << " cells) solves case 2 in "
      << tank->wall_time_s << " s on one core, its height at L within " << 100 * err_reference[static_cast<std::size_t>(tank - &runs[0])]
      << " % of its own on the grid halved";
    if (const RunRecord* r = cheapest_within(err_reference, 0.10))
      f << "; the cheapest SPH run within 10 % of it takes " << std::lround(r->wall_time_s) << " s ("
        << r->wall_time_s / tank->wall_time_s << " x the tank)";
    v.findings.push_back(f.str());
  }

  out.section_title = "Accuracy against cost";
  std::ostream& tex = out.section();
  tex << "Every thesis-case-2 run of Sections~\\ref{sec:validation}, \\ref{sec:smoothing-length} "
         "and \\ref{sec:particle-count}: the first-harmonic height error at $L$ against the wall time of the run (two "
         "runs at a time on two cores, one thread each; the last run of a sweep takes both cores once it is alone, so "
         "its wall time understates its one-core cost, by about 20~\\% for the longest runs (case 2 modern at 15 per depth, thesis 750 x 15); a run served by the "
         "run cache shows its original run's time). Case 2 is a strongly nonlinear wave (Ursell number 107): its "
         "reference is the potential-flow reference tank on the same scene (Section~\\ref{sec:validation}), drawn with "
         "its own cost and, as its error, the change its height at $L$ takes when its grid is halved. Biesel's linear "
         "height and the finest modern-preset run (the self-convergence error, what resolution and scheme cost) follow.\n";
  out.figure(std::move(fig));
  tex << "\\begin{table}[htbp]\\centering\\scriptsize\\setlength{\\tabcolsep}{3pt}\n\\resizebox{\\textwidth}{!}{\\begin{tabular}{llrrrrrrr}\\toprule\n"
         "run & study & particles & particle-steps & wall [s] & err.\\ ref.\\ [\\%] & err.\\ Biesel [\\%] & err.\\ finest [\\%] & "
         "NRMS ref.\\ $L$\\\\\\midrule\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    if (is_tank(r))
      tex << "reference tank, " << r.columns << " x " << r.rows << " cells & " << r.study << " & & " << r.steps << " steps & "
          << std::lround(r.wall_time_s) << " & ";
    else
      tex << tex_escape(describe(r)) << (thesis_choice(r) ? " (thesis)" : "") << " & " << r.study << " & " << r.particles
          << " & " << r.particle_steps << " & " << std::lround(r.wall_time_s) << " & ";
    if (r.stable) {
      auto cell = [&](double e) {
        if (std::isfinite(e)) tex << 100 * e;
        else tex << "--";
      };
      cell(err_reference[k]);
      tex << " & ";
      cell(err_biesel[k]);
      tex << " & ";
      if (std::isfinite(err_finest[k])) tex << 100 * err_finest[k];
      else tex << (&r == finest ? "ref." : "--");
      tex << " & ";
      if (is_tank(r) || !std::isfinite(r.nrms_reference_L)) tex << "--";
      else tex << r.nrms_reference_L;
    } else {
      tex << "\\multicolumn{4}{c}{unstable}";
    }
    tex << "\\\\\n";
  }
  tex << "\\bottomrule\\end{tabular}}\\caption{Every run, cheapest first.}\\end{table}\n";
}

const bool registered = register_study(
    {"accuracy-cost", "what accuracy costs in time: every case-2 run's height error (against the reference tank, Biesel, the finest run) against its wall time, the tank's own cost beside (runs nothing)", run, 42});

}  // namespace

}  // namespace studies
