// study-wave-generation: second-order generation of a regular wave. The piston of
// studies/wave-generation/ (kh = 0.60, H/d = 0.1) driven to first and to second order
// (`wavemaker.order`); the second harmonic along the gauges split into its bound and free waves
// (flume::second_harmonic_along_flume) against second-order theory (Stokes; Schaffer 1996, with
// Madsen's 1971 closed form beside it) and against the potential-flow reference tank's own run of
// each paddle (src/reference: the same scenes, fully nonlinear, 80 points a wavelength).
// Forms: quick (the 12 m flume of test_second_order_short), standard (14 m, 10 per depth),
// full (adds 20 per depth).
#include <cmath>
#include <sstream>

#include "flume/wave_heights.hpp"
#include "reference/reference_run.hpp"
#include "studies/study.hpp"

namespace studies {
namespace {

void run(const StudyContext& ctx, StudyOutput& out) {
  const bool quick = ctx.form == Form::quick;
  const std::string scene = quick ? "studies/wave-generation/quick.toml" : "studies/wave-generation/base.toml";
  const double t_from = quick ? 11.0 : 13.0;
  std::vector<int> resolutions{10};
  if (ctx.form == Form::full) resolutions.push_back(20);
  std::vector<Case> cases;
  for (int n : resolutions)
    for (int order : {1, 2})
      cases.push_back({"order " + std::to_string(order) + ", " + std::to_string(n) + " per depth",
                       {"resolution.particles_per_depth=" + std::to_string(n), "wavemaker.order=" + std::to_string(order)}});
  const auto res = run_sweep(scene, cases, ctx.sweep);

  std::ostream& csv = out.file("second_harmonic.csv");
  csv << "case,x_m,first_m,second_m\n";
  std::ostream& sum = out.file("split.csv");
  sum << "case,first_m,bound_m,free_m,rms_residual_m,theory_bound_m,theory_free_first_order_m\n";
  io::Panel along{"Second-harmonic amplitude along the flume", "x [m]", "a_2 [mm]", {"set key top right", "set yrange [0:6]"}};
  std::vector<flume::SecondHarmonicAlongFlume> splits, reference_splits;
  // The reference tank on each paddle's scene (the first resolution's: it has none of its own).
  for (std::size_t c = 0; c < 2; ++c) {
    reference::ReferenceOptions opt;
    opt.points_per_wavelength = 80;  // 40 per free second-harmonic wavelength
    const auto ref = run_reference_of_study(res[c].spec, opt, ctx.sweep, "reference tank, order " + std::to_string(c + 1));
    if (ctx.sweep.plan) continue;  // listed, not run
    if (!ref.ok) {
      out.verdict.metrics.push_back({"reference tank runs, order " + std::to_string(c + 1), 0, "it stopped: " + ref.failure, 1, false, ""});
      return;
    }
    const auto split = flume::second_harmonic_along_flume(res[c].spec, ref.gauge_t, ref.gauge_eta, t_from, 4);
    reference_splits.push_back(split);
    const std::string label = "reference, order " + std::to_string(c + 1);
    io::Series line{label, "lines dt 2"};
    for (std::size_t i = 0; i < split.x.size(); ++i) {
      csv << '"' << label << "\"," << split.x[i] << ',' << split.first[i] << ',' << split.second[i] << "\n";
      line.add(split.x[i], 1000 * split.second[i]);
    }
    along.series.push_back(line);
    sum << '"' << label << "\"," << split.mean_first_m << ',' << split.bound_m << ',' << split.free_m << ',' << split.rms_residual_m
        << ',' << split.theory_bound_m << ',' << split.theory_free_first_order_m << "\n";
  }
  if (ctx.sweep.plan) return;  // every run listed
  for (const auto& r : res) {
    out.verdict.particle_steps += r.particle_steps;
    const auto s = flume::second_harmonic_along_flume(r.spec, r.t, r.eta, t_from, 4);
    splits.push_back(s);
    io::Series line{r.c.label, "linespoints pt 7"};
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      csv << '"' << r.c.label << "\"," << s.x[i] << ',' << s.first[i] << ',' << s.second[i] << "\n";
      line.add(s.x[i], 1000 * s.second[i]);
    }
    along.series.push_back(line);
    sum << '"' << r.c.label << "\"," << s.mean_first_m << ',' << s.bound_m << ',' << s.free_m << ',' << s.rms_residual_m
        << ',' << s.theory_bound_m << ',' << s.theory_free_first_order_m << "\n";
  }
  // Theory: bound and free of a first-order paddle beating (|A_b e^{i 2k x} - A_f e^{i k2 x}|),
  // and the bound harmonic alone (a paddle of order 2).
  const auto& first = splits.front();
  const double Ab = 1000 * first.theory_bound_m, Af = 1000 * first.theory_free_first_order_m;
  std::ostringstream beat;
  beat << "sqrt(" << Ab * Ab << " + " << Af * Af << " - 2*" << Ab * Af << "*cos(" << (first.k_bound - first.k_free) << "*x))";
  along.curves.push_back(io::reference_curve(beat.str(), "theory, order 1 (Stokes bound + Schaffer free)"));
  along.curves.push_back(io::reference_curve(std::to_string(Ab), "theory, order 2 (bound only)"));

  for (std::size_t n = 0; n < resolutions.size(); ++n) {
    const auto& o1 = splits[2 * n];
    const auto& o2 = splits[2 * n + 1];
    const std::string at = ", " + std::to_string(resolutions[n]) + " per depth";
    const double free_err = o1.free_m / o1.theory_free_first_order_m - 1, bound_err = o1.bound_m / o1.theory_bound_m - 1;
    out.verdict.metrics.push_back({"free second harmonic of a first-order paddle / second-order theory - 1" + at, 100 * free_err,
                                   "Schaffer (1996); 10 %: the split's accuracy with the SPH's own short-wave celerity error",
                                   10, std::abs(free_err) <= 0.10, "%"});
    out.verdict.metrics.push_back({"bound second harmonic / Stokes - 1, order 1" + at, 100 * bound_err,
                                   "Stokes second order", 10, std::abs(bound_err) <= 0.10, "%"});
    const double ratio = o2.free_m / o1.free_m;
    out.verdict.metrics.push_back({"free second harmonic, order 2 / order 1" + at, 100 * ratio,
                                   "goal: second-order generation leaves at most 10 % of it", 10, ratio <= 0.10, "%"});
    const double ref_free_err = o1.free_m / reference_splits[0].free_m - 1;
    out.verdict.metrics.push_back({"free second harmonic of a first-order paddle / the reference tank's - 1" + at,
                                   100 * ref_free_err, "the potential-flow reference, same scene and window", 10,
                                   std::abs(ref_free_err) <= 0.10, "%"});
    std::ostringstream f;
    f << "At " << resolutions[n] << " per depth a first-order paddle sheds a free second harmonic of " << 1000 * o1.free_m
      << " mm (second-order theory: " << 1000 * o1.theory_free_first_order_m << " mm; the reference tank, same scene: "
      << 1000 * reference_splits[0].free_m << " mm) beside the bound " << 1000 * o1.bound_m << " mm (Stokes: "
      << 1000 * o1.theory_bound_m << " mm); driven to second order it leaves " << 1000 * o2.free_m << " mm, " << 100 * ratio
      << " % of it (the reference: " << 1000 * reference_splits[1].free_m << " mm, "
      << 100 * reference_splits[1].free_m / reference_splits[0].free_m << " %). Fit residuals " << 1000 * o1.rms_residual_m
      << " / " << 1000 * o2.rms_residual_m << " mm (the reference: " << 1000 * reference_splits[0].rms_residual_m << " / "
      << 1000 * reference_splits[1].rms_residual_m << " mm): the SPH's free second harmonic is about 3 % shorter than "
      << "linear dispersion says (the kernel's smoothing of short waves); docs/results.md, \"Second-order wave generation\".";
    out.verdict.findings.push_back(f.str());
  }
  out.section_title = "Second-order wave generation";
  out.section() << "A piston moved by a sine sheds a free second harmonic that beats against the one bound to the wave. "
                   "The flume of \\texttt{studies/wave-generation} (depth 0.4~m, $T = 2.235$~s, $kh = 0.60$, $H = 0.04$~m) "
                   "is driven to first order and to second order (\\texttt{wavemaker.order = 2}, Sch\\\"affer 1996); the second "
                   "harmonic over four periods at each gauge is split by least squares into a bound wave ($2k$) and a free "
                   "one ($k_2$ of the dispersion relation), and the same is done for the potential-flow reference tank's run of "
                   "each scene.\n";
  out.figure({"second_harmonic", 1000, 650, "", {}, {along},
              "Second-harmonic amplitude along the flume: SPH with a first- and a second-order paddle against theory and the reference tank."});
}

const bool registered = register_study({"wave-generation", "second-order wave generation: the free second harmonic a piston sheds, and its cancellation", run, 33});

}  // namespace
}  // namespace studies
