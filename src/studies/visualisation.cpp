// The visualisation studies (thesis sec. III.1):
//   profiles:  free-surface profiles along the flume, one line per T/8 over two periods of the
//              steady state, offset vertically (thesis Fig. 10), cases 1 and 2, beside the
//              potential-flow reference tank's at the same instants;
//   snapshots: particles coloured by speed with velocity vectors at t = 4, 6, ..., 18 s
//              (thesis Fig. 11), case 1, and the same frames as VTU for ParaView.
// Both use the modern preset at 10 particles per depth (cheap; study-validation gives its
// accuracy) on the validation scenes (studies/validation/case1.toml, case2.toml).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "flume/gauges.hpp"
#include "io/plots.hpp"
#include "io/scene.hpp"
#include "io/vtu_writer.hpp"
#include "reference/reference_run.hpp"
#include "studies/study.hpp"
#include "studies/wave_validation.hpp"
#include "waves/dispersion.hpp"
#include "waves/wavemaker.hpp"

namespace studies {

namespace {

const std::vector<std::string> preset_sets{"scene.preset=\"modern\"", "resolution.particles_per_depth=10"};

struct Profile { double t; std::vector<double> eta; };
struct ProfileRecord {
  double t_from = 0, t_to = 0;  // the two periods drawn
  std::vector<double> x;
  std::vector<Profile> profiles;
};

// Celerity from two profiles dt apart: the shift s that best matches eta2(x + s) to eta1(x)
// over x in [from, to] (largest mean product over shifts of whole samples up to s_max, then
// a parabola through the best and its neighbours).
double celerity_between(const std::vector<double>& x, const std::vector<double>& eta1, const std::vector<double>& eta2,
                        double dt, double from, double to, double s_max) {
  const double dx = x[1] - x[0];
  const int m_max = static_cast<int>(std::ceil(s_max / dx));
  std::vector<double> score(m_max + 1, 0.0);
  for (int m = 0; m <= m_max; ++m) {
    int n = 0;
    for (std::size_t i = 0; i + m < x.size(); ++i)
      if (x[i] >= from && x[i + m] <= to) { score[m] += eta1[i] * eta2[i + m]; ++n; }
    score[m] = n ? score[m] / n : -1e300;
  }
  int best = 0;
  for (int m = 1; m <= m_max; ++m)
    if (score[m] > score[best]) best = m;
  double shift = best;
  if (best > 0 && best < m_max) {
    const double a = score[best - 1], b = score[best], c = score[best + 1], den = a - 2 * b + c;
    if (den < 0) shift += 0.5 * (a - c) / den;
  }
  return shift * dx / dt;
}

// The wavelength (celerity x T, successive profiles T/8 apart matched over 0.5 L .. the sponge)
// and the height (max - min over the two periods, averaged over 0.5 L .. the sponge) of a
// record of profiles.
struct ProfileMeasures { double wavelength_m = NAN, height_m = NAN; };
ProfileMeasures measure(const ProfileRecord& rec, double T, double L, double c, double x_end) {
  ProfileMeasures m;
  double csum = 0;
  for (std::size_t p = 1; p < rec.profiles.size(); ++p)
    csum += celerity_between(rec.x, rec.profiles[p - 1].eta, rec.profiles[p].eta, T / 8, 0.5 * L, x_end, 2 * c * T / 8);
  if (rec.profiles.size() > 1) m.wavelength_m = csum / (rec.profiles.size() - 1) * T;
  double Hsum = 0;
  int Hn = 0;
  for (std::size_t i = 0; i < rec.x.size(); ++i) {
    if (rec.x[i] < 0.5 * L) continue;
    double lo = 1e9, hi = -1e9;
    for (const auto& p : rec.profiles) { lo = std::min(lo, p.eta[i]); hi = std::max(hi, p.eta[i]); }
    Hsum += hi - lo;
    ++Hn;
  }
  if (Hn) m.height_m = Hsum / Hn;
  return m;
}

// The reference tank's surface at the SPH profiles' times and points: its grid's surface every
// gauge interval, interpolated linearly in time and along x.
ProfileRecord reference_profiles(const reference::ReferenceRun& ref, const ProfileRecord& sph) {
  ProfileRecord out;
  out.t_from = sph.t_from;
  out.t_to = sph.t_to;
  out.x = sph.x;
  auto along = [&](const reference::ReferenceRun::Frame& f, double x) {
    const auto it = std::lower_bound(f.x.begin(), f.x.end(), x);
    if (it == f.x.begin()) return f.eta.front();
    if (it == f.x.end()) return f.eta.back();
    const std::size_t i = static_cast<std::size_t>(it - f.x.begin());
    const double w = (x - f.x[i - 1]) / (f.x[i] - f.x[i - 1]);
    return (1 - w) * f.eta[i - 1] + w * f.eta[i];
  };
  for (const auto& p : sph.profiles) {
    const auto it = std::lower_bound(ref.frames.begin(), ref.frames.end(), p.t,
                                     [](const reference::ReferenceRun::Frame& f, double t) { return f.t < t; });
    if (it == ref.frames.end() || it == ref.frames.begin()) continue;
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double w = (p.t - a.t) / (b.t - a.t);
    Profile q{p.t, {}};
    for (double x : out.x) q.eta.push_back((1 - w) * along(a, x) + w * along(b, x));
    out.profiles.push_back(std::move(q));
  }
  return out;
}

void run_profiles(const StudyContext& ctx, StudyOutput& out) {
  Verdict& v = out.verdict;
  out.section_title = "Free-surface profiles";
  out.section() << "The free surface along the flume (the gauges' kernel fluid-fraction surface, sampled "
         "every particle spacing), one line every $T/8$ over two periods of the steady state, each offset upward from "
         "the last (thesis Fig.~10), beside the potential-flow reference tank's surface on the same scene at the same "
         "instants. Modern preset, 10 particles per depth, validation scenes. Case 1 is judged against linear theory "
         "and the tank, case 2 (Ursell number 107) against the tank alone: wavelength (celerity $\\times\\,T$) within "
         "3\\,\\%, envelope height within 10\\,\\%, and the profiles' normalised RMS difference from the tank's within 0.25.\n";
  std::ostream& csv = out.file("profiles.csv");
  csv << "case,source,t_s,x_m,eta_m\n";
  for (int c : {1, 2}) {
    const auto spec0 = [&] {
      std::vector<std::string> sets = preset_sets;
      return io::load_scene(thesis_case_scene(c), sets);
    }();
    const auto w = waves::dispersion(spec0.depth_m, spec0.wavemaker.period_s, spec0.g_mps2());
    const double T = spec0.wavemaker.period_s, L = w.wavelength_m;
    const double x_end = spec0.length_m - spec0.absorber.length_m;  // the sponge's start
    // Steady from the paddle to the sponge once the front has passed it and one period more.
    const double steady = x_end / w.group_celerity_mps + spec0.wavemaker.ramp_periods * T + T;
    ProfileRecord rec;
    rec.t_from = std::ceil(steady / (T / 8)) * (T / 8);
    rec.t_to = rec.t_from + 2 * T;
    const double duration = rec.t_to + 1e-6;
    // From beyond the paddle's reach (half its stroke plus two spacings) to the sponge.
    for (double x = 0.5 * spec0.wavemaker.stroke_m + 2 * spec0.spacing_m; x <= x_end; x += spec0.spacing_m) rec.x.push_back(x);
    Case k{"case " + std::to_string(c), preset_sets, T / 8};
    std::ostringstream d;
    d.precision(17);
    d << "scene.duration_s=" << duration;
    k.overrides.push_back(d.str());
    auto hook = [&](std::size_t, const flume::Flume& fl, int) {
      const double t = fl.solver().time();
      if (t < rec.t_from - 1e-6) return;
      Profile p{t, {}};
      for (double x : rec.x)
        p.eta.push_back(flume::free_surface_elevation(fl.solver().fluid(), fl.spec().kernel, fl.smoothing_length(),
                                                      fl.spacing(), x, fl.bed_y(x), fl.still_level())
                            .elevation_m);
      rec.profiles.push_back(std::move(p));
    };
    const auto res = run_sweep(thesis_case_scene(c), {k}, ctx.sweep, hook);
    const auto& r = res.front();
    v.particle_steps += r.particle_steps;
    const std::string which = "case " + std::to_string(c);
    // The reference tank on the same scene and duration, its surface kept every gauge interval
    // (listed, not run, in a plan).
    flume::FlumeSpec ref_spec = r.spec;
    ref_spec.output.frame_interval_s = ref_spec.output.gauge_interval_s;
    const auto tank = r.run.health.ok || ctx.sweep.plan
                          ? run_reference_of_study(ref_spec, reference::ReferenceOptions{}, ctx.sweep, "reference tank, " + which)
                          : reference::ReferenceRun{};
    if (!r.run.health.ok) {
      v.metrics.push_back({"stable: " + which, 0, "the run finishes (" + r.run.health.detail + ")", 1, false, ""});
      continue;
    }
    const ProfileRecord ref = tank.ok ? reference_profiles(tank, rec) : ProfileRecord{};
    for (const auto& [source, record] : {std::pair<const char*, const ProfileRecord*>{"SPH", &rec}, {"reference", &ref}})
      for (const auto& p : record->profiles)
        for (std::size_t i = 0; i < record->x.size(); ++i)
          csv << c << "," << source << "," << p.t << "," << record->x[i] << "," << p.eta[i] << "\n";
    const double HB = r.spec.wavemaker.stroke_m * waves::piston_height_over_stroke(w.kh);
    const ProfileMeasures sph = measure(rec, T, L, w.celerity_mps, x_end);
    const bool linear_is_a_reference = c == 1;  // Ursell 4.7 against 107 (study-validation)
    const double L_err = 100 * (sph.wavelength_m / L - 1), H_err = 100 * (sph.height_m / HB - 1);
    if (linear_is_a_reference) {
      // The wavelength must follow the dispersion relation within 3 % (a 0.2 rad phase error per
      // wavelength).
      v.metrics.push_back({"wavelength (celerity x T) from the profiles / linear - 1, " + which, L_err,
                           "linear dispersion relation", 3.0, std::abs(L_err) <= 3.0, "%"});
      v.metrics.push_back({"envelope height from the profiles / Biesel - 1, " + which, H_err,
                           "Biesel piston transfer function", 10.0, std::abs(H_err) <= 10.0, "%"});
    }
    std::ostringstream f;
    f.precision(3);
    f << which << ": wavelength (celerity x T) from the profiles " << sph.wavelength_m << " m against linear " << L << " m ("
      << L_err << " %), height of the envelope " << sph.height_m << " m against Biesel " << HB << " m (" << H_err << " %)";
    if (!tank.ok) {
      v.metrics.push_back({"reference tank runs, " + which, 0, "the reference tank stopped: " + tank.failure, 1, false, ""});
    } else {
      const ProfileMeasures rm = measure(ref, T, L, w.celerity_mps, x_end);
      double num = 0, den = 0;
      for (std::size_t p = 0; p < ref.profiles.size() && p < rec.profiles.size(); ++p)
        for (std::size_t i = 0; i < rec.x.size(); ++i) {
          if (rec.x[i] < 0.5 * L) continue;
          num += (rec.profiles[p].eta[i] - ref.profiles[p].eta[i]) * (rec.profiles[p].eta[i] - ref.profiles[p].eta[i]);
          den += ref.profiles[p].eta[i] * ref.profiles[p].eta[i];
        }
      const double nrms = std::sqrt(num / den);
      const double Lr = 100 * (sph.wavelength_m / rm.wavelength_m - 1), Hr = 100 * (sph.height_m / rm.height_m - 1);
      v.metrics.push_back({"wavelength from the profiles / the reference tank's - 1, " + which, Lr,
                           "potential-flow reference tank, same scene and instants", 3.0, std::abs(Lr) <= 3.0, "%"});
      v.metrics.push_back({"envelope height from the profiles / the reference tank's - 1, " + which, Hr,
                           "potential-flow reference tank", 10.0, std::abs(Hr) <= 10.0, "%"});
      v.metrics.push_back({"normalised RMS difference of the profiles from the reference tank's, " + which, nrms,
                           "potential-flow reference tank, 0.5 L to the sponge over two periods", 0.25, nrms <= 0.25, ""});
      f << "; the reference tank (" << tank.cells << " x " << tank.layers << " cells, " << tank.wall_time_s
        << " s): wavelength " << rm.wavelength_m << " m (" << 100 * (rm.wavelength_m / L - 1) << " % from linear), envelope "
        << rm.height_m << " m (" << 100 * (rm.height_m / HB - 1) << " % from Biesel); SPH against it: wavelength " << Lr
        << " %, envelope " << Hr << " %, NRMS " << nrms;
      if (c == 2)
        f << ". At Ursell 107 the wave is cnoidal (sharp crests, long flat troughs): its crest-to-trough height is not "
             "the linear height, and potential flow says by how much";
    }
    v.findings.push_back(f.str());

    // The figure: one line per T/8, offset by a fixed fraction of the wave height; the
    // reference tank's surface dashed over each.
    const double offset = 0.6 * HB;
    std::ostringstream title, caption;
    title.precision(3);
    title << "Thesis case " << c << ": free surface along the flume every T/8 from t = " << rec.t_from << " s (each line "
          << offset << " m above the last; dashed: the potential-flow reference tank)";
    caption.precision(3);
    caption << "Thesis case " << c << ": free-surface profiles every $T/8$ from $t = " << rec.t_from
            << "$~s (red: every period), and the potential-flow reference tank's at the same instants (dashed black).";
    io::Panel panel{title.str(), "x / L", "{/Symbol h} + offset [m]", {"unset key", "set xrange [0:" + std::to_string(x_end / L) + "]"}};
    for (std::size_t p = 0; p < rec.profiles.size(); ++p) {
      io::Series line{"", std::string("lines lw 1.5 lc rgb '") + (p % 8 == 0 ? "#d04010" : "#1f5fbf") + "'"};
      for (std::size_t i = 0; i < rec.x.size(); ++i) line.add(rec.x[i] / L, rec.profiles[p].eta[i] + p * offset);
      panel.series.push_back(line);
      if (p >= ref.profiles.size()) continue;
      io::Series dashed{"", "lines lw 1 dt 2 lc rgb '#202020'"};
      for (std::size_t i = 0; i < ref.x.size(); ++i) dashed.add(ref.x[i] / L, ref.profiles[p].eta[i] + p * offset);
      panel.series.push_back(dashed);
    }
    io::Figure fig{"profiles_case" + std::to_string(c), 1300, 1000, "", {}, {panel}, caption.str(), 0.9};
    out.figure(std::move(fig));
  }
}

void run_snapshots(const StudyContext& ctx, StudyOutput& out) {
  const std::string& dir = ctx.dir;
  Verdict& v = out.verdict;
  const std::vector<double> times{4, 6, 8, 10, 12, 14, 16, 18};
  std::filesystem::create_directories(dir + "/frames");
  Case k{"case 1", preset_sets, 2.0};
  k.overrides.push_back("scene.duration_s=18");
  std::vector<std::pair<double, std::string>> written;
  double max_speed = 0;
  std::vector<std::string> stems;
  auto hook = [&](std::size_t, const flume::Flume& fl, int) {
    const double t = fl.solver().time();
    const long whole = std::lround(t);
    if (std::abs(t - whole) > 1e-6 || whole < 4 || whole > 18) return;
    std::ostringstream name;
    name << "snapshot_t" << (whole < 10 ? "0" : "") << whole;
    const double L = waves::dispersion(fl.spec().depth_m, fl.spec().wavemaker.period_s, fl.spec().g_mps2()).wavelength_m;
    io::plot_snapshot(dir, fl, name.str(), 2.5 * L);
    stems.push_back(name.str());
    const std::string vtu = name.str() + ".vtu";
    io::write_vtu(dir + "/frames/" + vtu, fl.solver().fluid(), fl.solver().walls(), fl.solver().config().eos);
    written.emplace_back(t, vtu);
    max_speed = std::max(max_speed, fl.max_fluid_speed());
  };
  const auto res = run_sweep(thesis_case_scene(1), {k}, ctx.sweep, hook);
  const auto& r = res.front();
  io::write_pvd(dir + "/frames/snapshots.pvd", written);
  v.particle_steps = r.particle_steps;
  const auto& s = r.spec;
  const auto w = waves::dispersion(s.depth_m, s.wavemaker.period_s, s.g_mps2());
  const double a = 0.5 * s.wavemaker.stroke_m * waves::piston_height_over_stroke(w.kh);
  const double u_surface = a * w.omega / std::tanh(w.kh), u_paddle = 0.5 * s.wavemaker.stroke_m * w.omega;
  const double bound = 2 * std::max(u_surface, u_paddle);
  v.metrics.push_back({"stable over 18 s", r.run.health.ok ? 1.0 : 0.0, "the run finishes (" + r.run.health.detail + ")", 1,
                       r.run.health.ok, ""});
  v.metrics.push_back({"frames written (t = 4, 6, ..., 18 s)", static_cast<double>(written.size()), "eight frames", 8,
                       written.size() == times.size(), ""});
  v.metrics.push_back({"fluid particles inside a wall (largest over the run)", static_cast<double>(r.run.max_wall_penetrations),
                       "none", 0, r.run.max_wall_penetrations == 0, ""});
  v.metrics.push_back({"largest fluid speed in the frames", max_speed,
                       "twice the larger of linear theory's surface orbital speed and the paddle's", bound,
                       max_speed <= bound, "m/s"});
  std::ostringstream f;
  f.precision(3);
  f << "Largest fluid speed in the frames " << max_speed << " m/s; linear theory's surface orbital speed " << u_surface
    << " m/s, the paddle's " << u_paddle << " m/s; " << written.size() << " VTU frames in frames/snapshots.pvd";
  v.findings.push_back(f.str());

  out.section_title = "Velocity snapshots";
  std::ostream& tex = out.section();
  tex << "Thesis case 1, modern preset, 10 particles per depth: particles coloured by speed "
         "with velocity vectors (every particle's vector scaled so that the fastest is two spacings long) from the "
         "paddle to $2.5\\,L$, at $t = 4, 6, \\dots, 18$~s (thesis Fig.~11). The same frames are written as VTU "
         "(\\texttt{frames/snapshots.pvd}, for ParaView).\n";
  // Four frames per figure, two side by side (each frame is three stacked strips of the flume).
  for (std::size_t i = 0; i < stems.size(); ++i) {
    if (i % 4 == 0) tex << "\\begin{figure}[htbp]\\centering\n";
    tex << "\\includegraphics[width=0.49\\textwidth]{studies/snapshots/" << stems[i] << ".pdf}"
        << (i % 2 == 1 ? "\\\\\n" : "\\hfill\n");
    if (i % 4 == 3 || i + 1 == stems.size())
      tex << "\\caption{Thesis Fig.~11: speed and velocity vectors, t = " << 4 + 2 * (i / 4) * 4 << " to "
          << 4 + 2 * i << "~s (left to right, top to bottom).}\\end{figure}\n";
  }
}

const bool registered_profiles = register_study(
    {"profiles", "free-surface profiles along the flume every T/8, cases 1 and 2 (thesis Fig. 10)", run_profiles, 31});
const bool registered_snapshots = register_study(
    {"snapshots", "particles coloured by speed with velocity vectors, case 1, and VTU frames (thesis Fig. 11)", run_snapshots, 32});

}  // namespace

}  // namespace studies
