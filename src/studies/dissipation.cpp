// The dissipation study: the scheme's own damping of a standing wave in a closed basin (the
// second mode, kh = 0.98, studies/dissipation/basin.toml), against the viscous rate 2 nu k^2 of
// linear theory (Lamb 1932; Colagrossi et al. 2013 measure SPH the same way): how much of the
// wave's decay is the scheme's, at each resolution, and what it costs. A viscous basin
// (nu = 5e-3 m^2/s, where the physical rate dominates) checks the meter: the measured rate
// minus the scheme's own at the same resolution must be Lamb's with the Monaghan-Cleary
// viscosity, and half of it with Morris's form (its dissipation mu |grad v|^2 is half of
// 2 mu e:e for an irrotational flow).
#include <cmath>
#include <sstream>

#include "flume/standing_wave.hpp"
#include "io/presets.hpp"
#include "studies/study.hpp"

namespace studies {
namespace {

constexpr double viscous_nu = 5e-3;  // [m^2/s] the meter's check: 2 nu k^2 = 0.04 1/s at k = 2 1/m

struct Config {
  std::string label, short_label;
  std::vector<std::string> sets;
};
const Config modern{"modern preset", "modern", {"scene.preset=\"modern\""}};
const Config fourtakas{"fourtakas preset (production until 2026-12-17: Fourtakas diffusion, h = 2 dx)", "fourtakas",
                       {"scene.preset=\"fourtakas\""}};
const Config thesis{"thesis preset", "thesis", {"scene.preset=\"thesis\""}};
const Config viscous{"Monaghan-Cleary viscosity, nu = 5e-3 m^2/s", "viscous (M-C)",
                     {"scene.preset=\"modern\"",
                      "physics.effects=[\"monaghan_cleary_viscosity\", \"delta_sph\", \"gravity\", \"dummy_particle_walls\"]",
                      "physics.monaghan_cleary_viscosity.kinematic_viscosity_m2ps=5e-3"}};
const Config viscous_morris{"Morris viscosity, nu = 5e-3 m^2/s", "viscous (Morris)",
                            {"scene.preset=\"modern\"", "physics.laminar_viscosity.kinematic_viscosity_m2ps=5e-3"}};

struct Row {
  const Config* config;
  int per_depth;
};

std::vector<Row> rows_of(Form form) {
  std::vector<Row> r{{&modern, 10}, {&modern, 20}, {&fourtakas, 10}, {&viscous, 10}, {&viscous_morris, 10}, {&thesis, 10}};
  if (form == Form::quick) return r;
  r.push_back({&viscous, 20});
  r.push_back({&fourtakas, 20});
  if (form == Form::full)
    for (Row x : {Row{&modern, 40}, Row{&thesis, 20}, Row{&viscous_morris, 20}}) r.push_back(x);
  return r;
}

void run(const StudyContext& ctx, StudyOutput& out) {
  const std::vector<Row> rows = rows_of(ctx.form);
  std::vector<Case> cases;
  for (const Row& r : rows) {
    Case k{r.config->label + ", " + std::to_string(r.per_depth) + " per depth", r.config->sets};
    k.overrides.push_back("resolution.particles_per_depth=" + std::to_string(r.per_depth));
    cases.push_back(k);
  }
  auto res = run_sweep("studies/dissipation/basin.toml", cases, ctx.sweep);
  std::vector<flume::StandingWaveDamping> dmp;
  for (const auto& r : res)
    dmp.push_back(r.run.health.ok ? flume::standing_wave_damping(r.spec, r.spec.sound_speed_for(0.0), r.t, r.eta.at(flume::antinode_gauge(r.spec)))
                                  : flume::StandingWaveDamping{});
  // The scheme's own rate of the modern preset at a resolution (for the viscous check).
  auto modern_rate = [&](int per_depth) -> const flume::StandingWaveDamping* {
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k].config == &modern && rows[k].per_depth == per_depth && dmp[k].ok) return &dmp[k];
    return nullptr;
  };

  Verdict& v = out.verdict;
  std::ostream& sum = out.file("summary.csv");
  sum << "case,preset,particles_per_depth,status,particles,steps,wall_time_s,omega_rad_s,frequency_error_percent,"
         "rate_per_s,rate_standard_error_per_s,viscous_rate_per_s,numerical_rate_per_s,rate_over_viscous,"
         "equivalent_decay_percent_per_L,nu_m2ps,nu_source\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    const auto& d = dmp[k];
    v.particle_steps += r.particle_steps;
    sum << '"' << r.c.label << "\"," << rows[k].config->short_label << "," << rows[k].per_depth << ","
        << (r.run.health.ok ? "ok" : "unstable") << "," << r.particles << "," << r.run.steps << "," << r.run.wall_time_s
        << "," << d.fit.omega_rad_s << "," << d.frequency_error_percent << "," << d.fit.rate_per_s << ","
        << d.fit.rate_standard_error_per_s << "," << d.theory.viscous_rate_per_s << "," << d.numerical_rate_per_s << ","
        << d.rate_over_viscous << "," << d.equivalent_decay_percent_per_L << "," << d.theory.nu_m2ps << ",\""
        << d.theory.nu_source << "\"\n";
    if (!r.run.health.ok || !d.ok) {
      v.metrics.push_back({"analysed: " + r.c.label, 0,
                           "the run finishes and its antinode fits a damped oscillation (" +
                               (r.run.health.ok ? d.reason : r.run.health.detail) + ")",
                           1, false, ""});
      continue;
    }
    const double freq_tol = rows[k].per_depth >= 20 ? 1.0 : 2.0;  // the celerity goals (wave-decay study at 10)
    v.metrics.push_back({"frequency error, " + r.c.label, d.frequency_error_percent,
                         "linear dispersion relation (goal: within 1 % from 20 per depth, 2 % at 10)", freq_tol,
                         std::abs(d.frequency_error_percent) <= freq_tol, "%"});
    if (rows[k].config == &viscous || rows[k].config == &viscous_morris) {
      // The meter's check: what the viscosity adds to the scheme's own rate against Lamb's
      // 2 nu k^2: all of it for the Monaghan-Cleary form, half for Morris's. Within 10 % of
      // Lamb's rate from 20 per depth, 20 % at 10, where the scheme's own rate (subtracted) is
      // 66 % of Lamb's and not exactly additive.
      if (const auto* m = modern_rate(rows[k].per_depth)) {
        const double added = d.fit.rate_per_s - m->fit.rate_per_s;
        const double lamb = d.theory.viscous_rate_per_s;
        const double expected = rows[k].config == &viscous ? 1.0 : 0.5;
        const double tol = rows[k].per_depth >= 20 ? 0.1 : 0.2;
        v.metrics.push_back({"viscous rate added / Lamb's 2 nu k^2, " + r.c.label, added / lamb,
                             "Lamb (1932): 2 nu k^2 = " + fixed(lamb, 4) + " 1/s" +
                                 (expected < 1 ? "; Morris's form dissipates half of it in irrotational flow" : ""),
                             tol, std::abs(added / lamb - expected) <= tol, ""});
      }
      continue;
    }
    // The target of a progressive wave, at 20 per depth: at most 1 % of the height lost per
    // wavelength (3 % at 10), here as the equivalent of the standing wave's temporal rate.
    const double goal = rows[k].per_depth >= 20 ? 1.0 : 3.0;
    v.metrics.push_back({"equivalent decay per wavelength, " + r.c.label, d.equivalent_decay_percent_per_L,
                         "goal for a progressive wave: at most " + fixed(goal, 0) + " % per wavelength", goal,
                         d.equivalent_decay_percent_per_L <= goal, "%/L"});
  }

  // Findings: the rate against Lamb's and its convergence with resolution, per preset.
  for (const Config* c : {&modern, &fourtakas, &thesis}) {
    std::ostringstream f;
    f.precision(3);
    f << c->label << ": amplitude decay rate";
    bool any = false;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k].config == c && dmp[k].ok) {
        f << (any ? "; " : " ") << dmp[k].fit.rate_per_s << " 1/s at " << rows[k].per_depth << " per depth ("
          << dmp[k].rate_over_viscous << " x Lamb's viscous rate, " << dmp[k].equivalent_decay_percent_per_L
          << " % per wavelength as a progressive wave)";
        any = true;
      }
    if (any) v.findings.push_back(f.str());
  }

  // The figures: the antinode's record against the undamped linear wave; the rate against resolution.
  io::Panel record{"Antinode elevation (x = L/2) over the amplitude set at t = 0", "t / T", "eta / a",
                   {"set key bottom left", "set yrange [-1.15:1.15]"}};
  io::Panel rate{"Amplitude decay rate against resolution", "particles per depth", "decay rate [1/s]",
                 {"set logscale xy", "set key top right", "set xrange [8:50]", "set xtics (10, 20, 40)"}};
  std::size_t colour = 0;
  for (const Config* c : {&modern, &fourtakas, &thesis, &viscous, &viscous_morris}) {
    io::Series s{c->label, std::string("linespoints pt 7 ps 1.2 lw 2 lc rgb '") + io::house_colour(colour) + "'"};
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k].config == c && dmp[k].ok) s.add(rows[k].per_depth, dmp[k].fit.rate_per_s);
    rate.series.push_back(s);
    ++colour;
  }
  const auto& th = dmp.front().theory;
  rate.curves.push_back(io::reference_curve(fixed(2 * viscous_nu * th.k * th.k, 4), "Lamb, nu = 5e-3 m^2/s"));
  // The rate of a progressive wave losing 1 % per wavelength: -ln(0.99) c_g / L.
  const double one_percent = -std::log(0.99) * th.group_celerity_mps * th.k / (2 * M_PI);
  rate.curves.push_back(io::reference_curve(fixed(one_percent, 5), "1 % per wavelength (progressive)"));
  const double a = res.front().spec.initial_wave.amplitude_m;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!res[k].run.health.ok || rows[k].config == &thesis || rows[k].config == &fourtakas) continue;
    io::Series s{res[k].c.label, std::string("lines lw 1.5 lc rgb '") + io::house_colour(k + 3) + "'"};
    for (std::size_t i = 0; i < res[k].t.size(); ++i) s.add(res[k].t[i] / th.period_s, -res[k].eta[0][i] / a);
    record.series.push_back(s);
  }
  out.figure({"antinode", 1200, 600, "", {}, {record},
              "Standing wave in a closed basin: the antinode's elevation (sign turned so it starts upwards).", 0.85});
  out.figure({"rate", 1000, 650, "", {}, {rate},
              "The standing wave's amplitude decay rate against resolution, with Lamb's viscous rate for the "
              "viscous check and the rate at which a progressive wave of the same length loses 1~\\% per wavelength.",
              0.7});

  // The report's section.
  out.section_title = "The scheme's own dissipation: a standing wave";
  std::ostream& tex = out.section();
  tex << "The second mode of a closed basin one wavelength long ($kh = " << th.kd << "$, $T = " << th.period_s
      << "$~s, amplitude " << a << "~m) is started through the still level with the velocity field of linear "
         "theory and left for ten periods; the antinode's record is fitted as $a e^{-\\gamma t}\\cos(\\omega t + "
         "\\phi) + c$. Linear theory damps it at $\\gamma = 2\\nu k^2$ (Lamb 1932), $\\nu$ the viscosity the scheme "
         "lists (for the artificial viscosity its equivalent $\\alpha h c_0/8$); what the scheme adds beyond that "
         "is its own dissipation. The last column is the decay per wavelength a progressive wave of the same "
         "length would show at that rate ($1 - e^{-\\gamma L / c_g}$).\n"
      << "\\begin{table}[htbp]\\centering\\small\n\\begin{tabular}{lrrrrr}\\toprule\n"
         "case & $\\gamma$ [1/s] & $\\gamma / 2\\nu k^2$ & $\\omega$ err.\\ [\\%] & wall time [s] & "
         "equiv.\\ decay [\\%/$L$] \\\\\\midrule\n";
  for (std::size_t k = 0; k < res.size(); ++k)
    tex << tex_escape(rows[k].config->short_label) << ", " << rows[k].per_depth << " per depth & " << dmp[k].fit.rate_per_s
        << " & " << dmp[k].rate_over_viscous << " & " << dmp[k].frequency_error_percent << " & "
        << std::lround(res[k].run.wall_time_s) << " & " << dmp[k].equivalent_decay_percent_per_L << " \\\\\n";
  tex << "\\bottomrule\\end{tabular}\n\\caption{Damping of the standing wave: the fitted rate, its ratio to the "
         "viscous rate of linear theory, the frequency error, the run's wall time and the equivalent decay per "
         "wavelength. Modern: " << tex_escape(io::preset_description("modern")) << " Fourtakas: "
      << tex_escape(io::preset_description("fourtakas")) << " Viscous: the modern preset with $\\nu = 5\\times10^{-3}$~m$^2$/s, where the viscous rate "
         "dominates (the meter's check), in the Monaghan-Cleary form (M-C) and in Morris's.}\n\\end{table}\n";
}

const bool registered = register_study(
    {"dissipation", "the scheme's own damping of a standing wave against Lamb's viscous rate, per resolution", run, 11});

}  // namespace
}  // namespace studies
