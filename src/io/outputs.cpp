#include "io/outputs.hpp"

#include "io/tex.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "flume/standing_wave.hpp"
#include "flume/wave_heights.hpp"
#include "io/checkpoint.hpp"
#include "io/effect_json.hpp"
#include "sph/binary_io.hpp"
#include "io/vtu_writer.hpp"
#include "waves/dispersion.hpp"
#include "waves/solitary.hpp"
#include "waves/wavemaker.hpp"

namespace io {

RunWriter::RunWriter(const std::string& dir, const flume::Flume& flume, bool progress_bar)
    : dir_(dir), progress_bar_(progress_bar) {
  const auto& spec = flume.spec();
  for (const auto& g : spec.gauges) gauge_names_.push_back(g.name);
  for (const auto& p : spec.probes) probe_names_.push_back(p.name);
  for (const auto& r : spec.runups) runup_names_.push_back(r.name);
  gauge_eta.resize(spec.gauges.size());
  runup_m.resize(spec.runups.size());
  piston_ = spec.wavemaker.type == flume::WavemakerSpec::Type::Piston;
  absorbing_ = piston_ && spec.wavemaker.active_absorption;
  if (spec.output.frame_interval_s > 0) std::filesystem::create_directories(dir + "/frames");
}

void RunWriter::on_gauges(const flume::GaugeSample& s) {
  for (std::size_t k = 0; k < s.eta.size(); ++k) gauge_eta[k].push_back(s.eta[k]);
  gauge_t.push_back(s.t);
  fluid_front_x.push_back(s.fluid_front_x);
  if (piston_) {
    paddle_rows_.push_back(s.t);
    paddle_rows_.insert(paddle_rows_.end(), s.paddle.begin(), s.paddle.end());
  }
  for (std::size_t k = 0; k < s.runup.size(); ++k) runup_m[k].push_back(s.runup[k]);
  if (!probe_names_.empty()) {
    probe_rows_.push_back(s.t);
    probe_rows_.insert(probe_rows_.end(), s.probes.begin(), s.probes.end());
  }
}

void RunWriter::on_energy(const flume::EnergySample& e) {
  for (double v : {e.t, e.kinetic, e.potential, e.total(), e.elastic, e.max_speed_mps, e.wall_work_J, e.wall_exchange_J})
    energy_rows_.push_back(v);
}

namespace {
std::string frame_name(int index) {
  std::ostringstream name;
  name << "frame_" << std::setw(5) << std::setfill('0') << index << ".vtu";
  return name.str();
}
}  // namespace

template <class Write> void RunWriter::keeping_going(Write&& write) {
  try {
    write();
  } catch (const WriteError& e) {
    if (write_failure_.empty()) write_failure_ = e.what();
  }
}

void RunWriter::on_frame(const flume::Flume& f, int index) {
  keeping_going([&] {
    write_vtu(dir_ + "/frames/" + frame_name(index), f.solver().fluid(), f.solver().walls(), f.solver().config().eos);
    frame_times_.push_back(f.solver().time());  // frame k is frame_name(k): the run numbers them from 0
    std::vector<std::pair<double, std::string>> frames;
    for (std::size_t k = 0; k < frame_times_.size(); ++k) frames.emplace_back(frame_times_[k], frame_name(static_cast<int>(k)));
    write_pvd(dir_ + "/frames/frames.pvd", frames);
  });
}

void RunWriter::on_progress(const flume::Flume& f, double fraction, double wall_s) {
  const double eta_s = fraction > 1e-6 ? wall_s * (1.0 - fraction) / fraction : 0.0;
  const int pct = static_cast<int>(std::floor(100.0 * std::min(fraction, 1.0)));
  if (progress_bar_) {
    const int width = 30, filled = pct * width / 100;
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  t = %7.3f s  %6.1f s elapsed  ETA %6.1f s", filled,
                 "##############################", width - filled, "", pct, f.solver().time(), wall_s, eta_s);
    if (fraction >= 1.0) std::fprintf(stderr, "\n");
  } else {
    if (wall_s - last_printed_s_ < 10.0 && fraction < 1.0) return;
    last_printed_s_ = wall_s;
    std::fprintf(stderr, "sphflume: %3d%%  t = %.3f s  step %ld  %.1f s elapsed  ETA %.1f s\n", pct,
                 f.solver().time(), f.solver().steps(), wall_s, eta_s);
  }
}

// Each table on its own: one that cannot be written does not stop the others.
void write_gauge_table(const std::string& path, const std::vector<std::string>& names, const std::vector<double>& t,
                       const std::vector<std::vector<double>>& eta) {
  AtomicTextFile g(path);
  g.out() << "t";
  for (const auto& n : names) g.out() << "," << n;
  g.out() << "\n";
  for (std::size_t r = 0; r < t.size(); ++r) {
    g.out() << t[r];
    for (const auto& e : eta) g.out() << "," << e[r];
    g.out() << "\n";
  }
  g.commit();
}

namespace {
// Rows kept flat, `columns` numbers each, as CSV lines.
void write_flat_rows(std::ostream& out, const std::vector<double>& rows, std::size_t columns) {
  for (std::size_t r = 0; r + columns <= rows.size(); r += columns) {
    for (std::size_t c = 0; c < columns; ++c) out << (c ? "," : "") << rows[r + c];
    out << "\n";
  }
}
}  // namespace

void RunWriter::write_tables() {
  keeping_going([&] { write_gauge_table(dir_ + "/gauges.csv", gauge_names_, gauge_t, gauge_eta); });
  keeping_going([&] {
    AtomicTextFile e(dir_ + "/energy.csv");
    e.out() << "t,kinetic,potential,total,elastic,max_speed,wall_work,wall_exchange\n";
    write_flat_rows(e.out(), energy_rows_, energy_columns);
    e.commit();
  });
  if (piston_) keeping_going([&] {
    // The paddle's motion at the gauge times: position (from x = 0, the rest position the
    // gauges are measured from), velocity and acceleration; an absorbing paddle's correction
    // (displacement) and the incoming wave it read at its face.
    AtomicTextFile p(dir_ + "/paddle.csv");
    p.out() << (absorbing_ ? "t,x,u,a,absorption_x,incoming_eta\n" : "t,x,u,a\n");
    write_flat_rows(p.out(), paddle_rows_, absorbing_ ? 6 : 4);
    p.commit();
  });
  if (!runup_names_.empty())
    keeping_going([&] { write_gauge_table(dir_ + "/runup.csv", runup_names_, gauge_t, runup_m); });
  if (!probe_names_.empty()) keeping_going([&] {
    AtomicTextFile p(dir_ + "/probes.csv");
    p.out() << "t";
    for (const auto& n : probe_names_) p.out() << "," << n << "_u," << n << "_v," << n << "_p";
    p.out() << "\n";
    write_flat_rows(p.out(), probe_rows_, 1 + 3 * probe_names_.size());
    p.commit();
  });
}

void RunWriter::finish() { write_tables(); }

// The time series first: a checkpoint too big for the disk does not cost them.
void RunWriter::on_checkpoint(const flume::Flume& f, const flume::RunCursor& cursor) {
  write_tables();
  keeping_going([&] {
    nlohmann::json header = header_;
    header["time_s"] = f.solver().time();
    header["step"] = f.solver().steps();
    write_checkpoint(checkpoint_path(), header, f, cursor, *this);
  });
}

void RunWriter::on_failure(const flume::Flume& f) {
  if (f.solver().last_good_fluid().size() == 0) return;  // it failed before its first step
  keeping_going([&] {
    std::filesystem::create_directories(dir_ + "/frames");
    write_vtu(dir_ + "/frames/last_good.vtu", f.solver().last_good_fluid(), f.solver().walls(), f.solver().config().eos);
  });
}

void RunWriter::save(std::ostream& out) const {
  using sph::binary::put;
  put(out, gauge_t);
  for (const auto& eta : gauge_eta) put(out, eta);
  put(out, fluid_front_x);
  put(out, energy_rows_);
  put(out, probe_rows_);
  put(out, frame_times_);
  for (const auto& R : runup_m) put(out, R);
  put(out, paddle_rows_);
}

void RunWriter::load(std::istream& in) {
  using sph::binary::get;
  constexpr std::uint64_t max_rows = 1ull << 32;
  get(in, gauge_t, max_rows);
  for (auto& eta : gauge_eta) {
    get(in, eta, max_rows);
    if (eta.size() != gauge_t.size()) throw std::runtime_error("checkpoint is corrupt (gauge series of unequal length)");
  }
  get(in, fluid_front_x, max_rows);
  if (fluid_front_x.size() != gauge_t.size()) throw std::runtime_error("checkpoint is corrupt (front series of unequal length)");
  get(in, energy_rows_, max_rows);
  get(in, probe_rows_, max_rows);
  get(in, frame_times_, max_rows);
  for (auto& R : runup_m) {
    get(in, R, max_rows);
    if (R.size() != gauge_t.size()) throw std::runtime_error("checkpoint is corrupt (run-up series of unequal length)");
  }
  get(in, paddle_rows_, max_rows);
}

std::string state_fingerprint(const sph::FluidParticles& f) {
  std::vector<std::size_t> by_id(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) by_id[f.id[i]] = i;
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    unsigned char b[sizeof(double)];
    std::memcpy(b, &v, sizeof v);
    for (unsigned char c : b) { h ^= c; h *= 1099511628211ull; }
  };
  for (std::size_t i : by_id) {
    mix(f.x[i]); mix(f.y[i]); mix(f.vx[i]); mix(f.vy[i]); mix(f.rho[i]);
    if (!f.e.empty()) mix(f.e[i]);
  }
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

nlohmann::json summary_json(const flume::Flume& fl, const flume::RunResult& r, int threads) {
  using nlohmann::json;
  const auto& spec = fl.spec();
  const auto& s = fl.solver();
  const auto& cfg = s.config();
  json j;
  j["scene"] = spec.name;
  j["scene_file"] = spec.source;
  j["preset"] = spec.preset;
  j["status"] = r.health.ok ? "ok" : "unstable";
  if (!r.health.ok)
    j["failure"] = {{"quantity", r.health.quantity}, {"detail", r.health.detail}, {"step", r.health.step},
                    {"time_s", r.health.time_s}, {"particle", r.health.particle}, {"value", r.health.value}};
  j["effects"] = cfg.effect_names();
  j["particles"] = {{"fluid", fl.fluid_count()}, {"wall", fl.wall_count()}};
  j["spacing_m"] = spec.spacing_m;
  j["smoothing_ratio"] = spec.smoothing_ratio;
  j["smoothing_length_m"] = fl.smoothing_length();
  j["sound_speed_mps"] = cfg.eos.c0;
  j["sound_speed_rule"] = spec.sound_speed_mps
                              ? "given in the scene (physics.sound_speed_mps)"
                              : "c0 = mach_factor x max(sqrt(g d), max paddle speed), mach_factor = " +
                                    std::to_string(spec.mach_factor);
  j["density_kgpm3"] = cfg.eos.rho0;
  j["particle_mass_kgpm"] = s.fluid().mass;
  // Each listed effect's parameters as the run used them (resolved defaults included).
  cfg.effects.for_each([&](const auto& e) {
    if (e) {
      json params = effect_parameters_json(*e);
      if (!params.empty()) j[std::string(std::decay_t<decltype(*e)>::name)] = params;
    }
  });
  j["steps"] = r.steps;
  j["settle"] = {{"duration_s", spec.settle_s}, {"timescale_s", spec.settle_timescale_s}, {"steps", r.settle_steps}};
  j["simulated_time_s"] = s.time();
  j["wall_time_s"] = r.wall_time_s;
  // Settling steps count too: the wall time includes them.
  const double particle_steps = static_cast<double>(fl.fluid_count() + fl.wall_count()) * (r.steps + r.settle_steps);
  j["particle_steps"] = particle_steps;
  j["particle_steps_per_s"] = r.wall_time_s > 0 ? particle_steps / r.wall_time_s : 0.0;
  j["threads"] = threads;
  j["state_fingerprint"] = state_fingerprint(s.fluid());
  j["neighbour_lists"] = {{"skin_over_support", cfg.neighbour_skin_ratio}, {"rebuilds", s.neighbour_rebuilds()}};
  j["max_density_deviation"] = s.max_density_deviation_seen();
  j["wall_penetrations"] = r.max_wall_penetrations;
  j["max_fluid_speed_mps"] = r.max_speed_mps;
  j["final_max_fluid_speed_mps"] = r.final_max_speed_mps;
  j["time_step"] = {{"min_s", r.time_step.min_dt_s}, {"max_s", r.time_step.max_dt_s},
                    {"mean_s", r.time_step.mean_dt_s},
                    {"steps_limited_by", {{"courant", r.time_step.limited_by_courant},
                                          {"viscous", r.time_step.limited_by_viscous},
                                          {"force", r.time_step.limited_by_force},
                                          {"output_time", r.time_step.limited_by_output}}},
                    {"courant", cfg.time_step.courant}, {"viscous", cfg.time_step.viscous},
                    {"force", cfg.time_step.force}};
  json gauges = json::array();
  for (std::size_t k = 0; k < spec.gauges.size(); ++k) {
    const auto& g = spec.gauges[k];
    // zero_offset_m: what the gauge subtracts from the surface's height above the still-water
    // level; settled_level_m: where the water settled at the gauge before t = 0 (the still
    // level's drift; absent without settling).
    nlohmann::json gj = {{"name", g.name}, {"x_m", g.x_m}, {"x", g.x_text},
                         {"zero", flume::GaugeSpec::zero_names[static_cast<int>(g.zero)]},
                         {"zero_offset_m", fl.gauge_offset(k)}};
    if (k < fl.gauge_zeros().size()) {
      gj["settled_level_m"] = fl.gauge_zeros()[k];
      gj["settled_level_dx"] = fl.gauge_zeros()[k] / spec.spacing_m;
    }
    gauges.push_back(gj);
  }
  j["gauges"] = gauges;
  json probes = json::array();
  for (const auto& p : spec.probes) probes.push_back({{"name", p.name}, {"x_m", p.x_m}, {"y_m", p.y_m}});
  j["probes"] = probes;
  const auto& wm = spec.wavemaker;
  if (wm.type == flume::WavemakerSpec::Type::Piston) {
    json w = {{"type", "piston"}};
    if (!wm.trajectory_csv.empty()) {
      w["trajectory_csv"] = wm.trajectory_csv;
      w["interpolation"] = wm.trajectory_interpolation == flume::WavemakerSpec::Interpolation::Cubic ? "cubic" : "linear";
      w["time_offset_s"] = wm.trajectory_time_offset_s;
      w["start_position_m"] = flume::PistonMotion(wm)(0.0).dx;  // where the paddle stands at t = 0
    }
    if (wm.period_s > 0) {
      const auto lw = waves::dispersion(spec.depth_m, wm.period_s, spec.g_mps2());
      w["period_s"] = wm.period_s;
      w["wavelength_m"] = lw.wavelength_m;
      w["kh"] = lw.kh;
      w["group_celerity_mps"] = lw.group_celerity_mps;
      if (wm.trajectory_csv.empty()) {
        w["stroke_m"] = wm.stroke_m;
        w["ramp_periods"] = wm.ramp_periods;
        w["biesel_height_m"] = wm.stroke_m * waves::piston_height_over_stroke(lw.kh);
        w["order"] = wm.order;
        if (wm.order == 2) w["second_order_amplitude_m"] = wm.second_order_amplitude_m;
      }
      if (const auto* a = fl.absorption())
        w["absorption"] = {{"type", "active"},
                           {"method", "Schaffer & Klopman (2000), linear at the scene's period, the incoming wave read at the paddle's face"},
                           {"gauge_x_m", a->gauge_x_m()}, {"gain_per_s", a->gain()}, {"lag_s", a->lag_s()},
                           {"drift_s", a->drift_s()}, {"near_field_per_displacement", a->near_field()},
                           {"two_cos_k_delta", a->standing()}, {"travel_m", spec.paddle_travel_m()}};
    }
    if (wm.signal == flume::WavemakerSpec::Signal::Solitary) {
      w["signal"] = "solitary";
      w["height_m"] = *wm.height_m;
      w["stroke_m"] = wm.stroke_m;
      w["motion_duration_s"] = wm.trajectory_t.back();
      w["celerity_third_order_mps"] = waves::SolitaryWave{spec.depth_m, *wm.height_m}.celerity_third_order_mps();
    }
    if (wm.signal == flume::WavemakerSpec::Signal::Multisine) {
      w["signal"] = "multisine";
      w["repeat_s"] = wm.repeat_s;
      w["ramp_s"] = wm.ramp_s;
      json comps = json::array();
      for (const auto& c : wm.components)
        comps.push_back({{"frequency_hz", 1.0 / c.period_s}, {"stroke_m", c.stroke_m}, {"phase_rad", c.phase_rad},
                         {"biesel_height_m", c.height_m}});
      w["components"] = comps;
    }
    j["wavemaker"] = w;
  }
  return j;
}

}  // namespace io

namespace io {

nlohmann::json wave_heights_json(const flume::FlumeSpec& spec, const std::vector<double>& t,
                                 const std::vector<std::vector<double>>& eta) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < eta.size(); ++k) {
    std::string why;
    const auto h = flume::steady_wave_height(spec, k, t, eta[k], &why);
    if (!h) {
      out.push_back({{"gauge", spec.gauges[k].name}, {"skipped", why}});
      continue;
    }
    out.push_back({{"gauge", h->gauge}, {"x_m", h->x_m}, {"window_s", {h->t_from_s, h->t_to_s}}, {"periods", h->periods},
                   {"height_m", h->height_m}, {"zero_crossing_height_m", h->crossing_height_m},
                   {"biesel_height_m", h->biesel_height_m}, {"height_over_biesel", h->ratio}});
  }
  return out;
}

nlohmann::json runup_json(const flume::Flume& fl, const std::vector<double>& t,
                           const std::vector<std::vector<double>>& runup_m) {
  const flume::FlumeSpec& spec = fl.spec();
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t k = 0; k < spec.runups.size() && k < runup_m.size(); ++k) {
    const auto& u = spec.runups[k];
    const double sin_beta = (u.to.y - u.from.y) / std::hypot(u.to.x - u.from.x, u.to.y - u.from.y);
    nlohmann::json r = {{"name", u.name}, {"line_m", {{u.from.x, u.from.y}, {u.to.x, u.to.y}}}, {"band_dx", u.band_dx},
                        {"resolution_m", spec.spacing_m * sin_beta},
                        {"zero", flume::GaugeSpec::zero_names[static_cast<int>(u.zero)]}, {"zero_offset_m", fl.runup_offset(k)}};
    // The reading on the settled water above the still level (the shoreline at rest; absent without settling).
    if (k < fl.runup_zeros().size()) r["settled_reading_m"] = fl.runup_zeros()[k];
    if (!runup_m[k].empty()) {
      const auto top = std::max_element(runup_m[k].begin(), runup_m[k].end());
      r["max_m"] = *top;
      r["t_of_max_s"] = t[static_cast<std::size_t>(top - runup_m[k].begin())];
      r["at_start_m"] = runup_m[k].front();  // the reading on the water as it settled (t = 0)
    }
    out.push_back(r);
  }
  return out;
}

nlohmann::json standing_wave_json(const flume::FlumeSpec& spec, double c0, const std::vector<double>& t,
                                  const std::vector<std::vector<double>>& eta) {
  const int g = flume::antinode_gauge(spec);
  if (g < 0) return {{"skipped", "no gauge"}};
  const auto d = flume::standing_wave_damping(spec, c0, t, eta[g]);
  const auto& th = d.theory;
  nlohmann::json j{{"gauge", spec.gauges[g].name},
                   {"mode", spec.initial_wave.mode},
                   {"amplitude_m", spec.initial_wave.amplitude_m},
                   {"k_per_m", th.k},
                   {"kd", th.kd},
                   {"omega_linear_rad_s", th.omega},
                   {"nu_m2ps", th.nu_m2ps},
                   {"nu_source", th.nu_source},
                   {"viscous_rate_per_s", th.viscous_rate_per_s}};
  if (!d.ok) {
    j["skipped"] = d.reason;
    return j;
  }
  j["fit_window_s"] = {d.fit.t_from_s, d.fit.t_to_s};
  j["omega_rad_s"] = d.fit.omega_rad_s;
  j["frequency_error_percent"] = d.frequency_error_percent;
  j["rate_per_s"] = d.fit.rate_per_s;
  j["rate_standard_error_per_s"] = d.fit.rate_standard_error_per_s;
  j["numerical_rate_per_s"] = d.numerical_rate_per_s;
  j["rate_over_viscous"] = d.rate_over_viscous;
  j["equivalent_decay_percent_per_L"] = d.equivalent_decay_percent_per_L;
  j["fit_rms_residual_m"] = d.fit.rms_residual_m;
  return j;
}

std::string summary_tex(const nlohmann::json& j, const std::string& prefix) {
  std::ostringstream o;
  auto num = [&](const std::string& name, double v, int precision) {
    o << "\\def\\sf" << prefix << name << "{" << std::setprecision(precision) << std::defaultfloat << v << "}\n";
  };
  auto text = [&](const std::string& name, const std::string& v) {
    o << "\\def\\sf" << prefix << name << "{" << tex_escape(v) << "}\n";
  };
  if (prefix.empty()) o << "% generated by sphflume run from summary.json; do not edit\n";
  text("Scene", j["scene"].get<std::string>());
  text("Status", j["status"].get<std::string>());
  std::string effects;
  for (const auto& e : j["effects"]) effects += (effects.empty() ? "" : ", ") + e.get<std::string>();
  text("Effects", effects);
  num("ParticlesFluid", j["particles"]["fluid"].get<double>(), 10);
  num("ParticlesWall", j["particles"]["wall"].get<double>(), 10);
  num("Spacing", j["spacing_m"].get<double>(), 4);
  num("SmoothingLength", j["smoothing_length_m"].get<double>(), 4);
  num("SoundSpeed", j["sound_speed_mps"].get<double>(), 4);
  num("Steps", j["steps"].get<double>(), 10);
  num("SettleSteps", j["settle"]["steps"].get<double>(), 10);
  num("SettleTime", j["settle"]["duration_s"].get<double>(), 4);
  num("SimulatedTime", j["simulated_time_s"].get<double>(), 4);
  num("WallTime", j["wall_time_s"].get<double>(), 3);
  num("ParticleStepsPerSecond", j["particle_steps_per_s"].get<double>() / 1e6, 3);
  num("Threads", j["threads"].get<double>(), 3);
  num("MaxDensityDeviation", 100 * j["max_density_deviation"].get<double>(), 3);
  num("WallPenetrations", j["wall_penetrations"].get<double>(), 10);
  num("MeanDt", 1e3 * j["time_step"]["mean_s"].get<double>(), 3);
  num("MaxSpeed", j["max_fluid_speed_mps"].get<double>(), 3);
  if (j.contains("artificial_viscosity")) {
    num("Alpha", j["artificial_viscosity"]["alpha"].get<double>(), 3);
    num("Beta", j["artificial_viscosity"]["beta"].get<double>(), 3);
  }
  if (j.contains("lennard_jones_wall")) num("LJStrength", j["lennard_jones_wall"]["strength_m2ps2"].get<double>(), 4);
  if (j.contains("wavemaker") && j["wavemaker"].contains("biesel_height_m")) {
    num("Wavelength", j["wavemaker"]["wavelength_m"].get<double>(), 4);
    num("BieselHeight", j["wavemaker"]["biesel_height_m"].get<double>(), 4);
    num("Kh", j["wavemaker"]["kh"].get<double>(), 4);
  }
  if (j.contains("wave_heights")) {
    const char* names[] = {"A", "B", "C", "D", "E", "F"};
    int k = 0;
    for (const auto& h : j["wave_heights"]) {
      if (k >= 6) break;
      if (!h.contains("height_m")) { ++k; continue; }
      const std::string n = names[k++];
      num("GaugeX" + n, h["x_m"].get<double>(), 4);
      num("GaugeH" + n, h["height_m"].get<double>(), 3);
      num("GaugeRatio" + n, h["height_over_biesel"].get<double>(), 3);
      num("GaugeFrom" + n, h["window_s"][0].get<double>(), 3);
      num("GaugeTo" + n, h["window_s"][1].get<double>(), 3);
      text("GaugeName" + n, h["gauge"].get<std::string>());
    }
  }
  if (j.contains("preset")) text("Preset", j["preset"].get<std::string>());
  // The run drawn beside this one (--beside), as \sfBeside... macros.
  if (prefix.empty() && j.contains("beside") && j["beside"].contains("summary"))
    o << summary_tex(j["beside"]["summary"], "Beside");
  return o.str();
}

}  // namespace io
