// The run cache's entries (studies/run_cache.hpp).
#include "studies/run_cache.hpp"

#include <cstdint>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "flume/calibration.hpp"
#include "io/checkpoint.hpp"

namespace studies {

namespace {
// FNV-1a, 64 bit: a cache key, not a cryptographic hash.
std::uint64_t fnv1a(const std::string& data, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char ch : data) { h ^= ch; h *= 1099511628211ull; }
  return h;
}
}  // namespace

std::string cache_key_of(const std::string& canonical_scene) {
  std::ostringstream name;
  name << std::hex << fnv1a(std::string(io::solver_identity()) + '\n' + canonical_scene);
  return name.str();
}

std::string cache_file_of(const std::string& run_cache, const std::string& canonical_scene) {
  return run_cache + '/' + cache_key_of(canonical_scene) + ".json";
}

nlohmann::json cache_entry_json(const CaseResult& r, const std::string& scene) {
  const auto& h = r.run.health;
  const auto& ts = r.run.time_step;
  return {{"format", 4}, {"scene", scene}, {"particles", r.particles}, {"particle_steps", r.particle_steps},
          {"health", {{"ok", h.ok}, {"quantity", h.quantity}, {"detail", h.detail}, {"step", h.step},
                      {"time_s", h.time_s}, {"particle", h.particle}, {"value", h.value}}},
          {"wall_time_s", r.run.wall_time_s}, {"steps", r.run.steps}, {"settle_steps", r.run.settle_steps},
          {"max_wall_penetrations", r.run.max_wall_penetrations}, {"max_speed_mps", r.run.max_speed_mps},
          {"final_max_speed_mps", r.run.final_max_speed_mps},
          {"time_step", {{"min_dt_s", ts.min_dt_s}, {"max_dt_s", ts.max_dt_s}, {"mean_dt_s", ts.mean_dt_s},
                         {"limited_by_courant", ts.limited_by_courant}, {"limited_by_viscous", ts.limited_by_viscous},
                         {"limited_by_force", ts.limited_by_force}, {"limited_by_output", ts.limited_by_output}}},
          {"t", r.t}, {"eta", r.eta}, {"probe", r.probe}, {"runup", r.runup}, {"runup_settled", r.runup_settled}, {"x_max", r.x_max}, {"energy_t", r.energy_t},
          {"energy", r.energy}, {"wall_work", r.wall_work},
          {"wall_exchange", r.wall_exchange}, {"max_density_deviation", r.max_density_deviation},
          {"particles_outside_tank", r.particles_outside_tank},
          {"stroke_m", r.spec.wavemaker.stroke_m}};  // as run: a calibrated paddle's (flume/calibration.hpp)
}

bool read_cache_entry(const std::string& file, const std::string& scene, CaseResult& r) {
  std::ifstream in(file);
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    if (j.at("format") != 4 || j.at("scene") != scene) return false;
    auto& h = r.run.health;
    const auto& jh = j.at("health");
    h.ok = jh.at("ok"); h.quantity = jh.at("quantity"); h.detail = jh.at("detail"); h.step = jh.at("step");
    h.time_s = jh.at("time_s"); h.particle = jh.at("particle"); h.value = jh.at("value");
    r.run.wall_time_s = j.at("wall_time_s"); r.run.steps = j.at("steps"); r.run.settle_steps = j.at("settle_steps");
    r.run.max_wall_penetrations = j.at("max_wall_penetrations"); r.run.max_speed_mps = j.at("max_speed_mps");
    r.run.final_max_speed_mps = j.at("final_max_speed_mps");
    auto& ts = r.run.time_step;
    const auto& jt = j.at("time_step");
    ts.min_dt_s = jt.at("min_dt_s"); ts.max_dt_s = jt.at("max_dt_s"); ts.mean_dt_s = jt.at("mean_dt_s");
    ts.limited_by_courant = jt.at("limited_by_courant"); ts.limited_by_viscous = jt.at("limited_by_viscous");
    ts.limited_by_force = jt.at("limited_by_force"); ts.limited_by_output = jt.at("limited_by_output");
    r.particles = j.at("particles");
    r.particle_steps = j.at("particle_steps");
    r.t = j.at("t").get<std::vector<double>>();
    r.eta = j.at("eta").get<std::vector<std::vector<double>>>();
    r.probe = j.at("probe").get<std::vector<std::vector<double>>>();
    r.runup = j.at("runup").get<std::vector<std::vector<double>>>();
    r.runup_settled = j.at("runup_settled").get<std::vector<double>>();
    r.x_max = j.at("x_max").get<std::vector<double>>();
    r.energy_t = j.at("energy_t").get<std::vector<double>>();
    r.energy = j.at("energy").get<std::vector<double>>();
    r.wall_work = j.at("wall_work").get<std::vector<double>>();
    r.wall_exchange = j.at("wall_exchange").get<std::vector<double>>();
    r.max_density_deviation = j.at("max_density_deviation");
    r.particles_outside_tank = j.at("particles_outside_tank");
    if (r.spec.wavemaker.target)
      r.spec = flume::with_calibrated_stroke(r.spec, flume::Calibration{{}, j.at("stroke_m").get<double>(), true, ""});
    return true;
  } catch (const std::exception&) {
    return false;  // a damaged entry is run again and overwritten
  }
}

void write_cache_entry(const std::string& file, const CaseResult& r, const std::string& scene) {
  io::write_text_atomically(file, cache_entry_json(r, scene).dump() + "\n");
}

CaseResult case_result_of(const io::RunWriter& w, const flume::Flume& fl, const flume::RunResult& run) {
  CaseResult r;
  r.spec = fl.spec();
  r.run = run;
  r.t = w.gauge_t;
  r.eta = w.gauge_eta;
  r.x_max = w.fluid_front_x;
  r.runup = w.runup_m;
  r.runup_settled = fl.runup_zeros();
  // probes.csv's rows: t, then u, v, p of each probe; the sweep keeps one series a reading.
  const std::size_t readings = 3 * fl.spec().probes.size();
  if (readings > 0) {
    r.probe.assign(readings, {});
    const auto& rows = w.probe_rows();
    for (std::size_t at = 0; at + 1 + readings <= rows.size(); at += 1 + readings)
      for (std::size_t k = 0; k < readings; ++k) r.probe[k].push_back(rows[at + 1 + k]);
  }
  // energy.csv's rows: t, kinetic, potential, total, elastic, max_speed, wall_work, wall_exchange.
  const auto& e = w.energy_rows();
  for (std::size_t at = 0; at + io::RunWriter::energy_columns <= e.size(); at += io::RunWriter::energy_columns) {
    r.energy_t.push_back(e[at]);
    r.energy.push_back(e[at + 3]);
    r.wall_work.push_back(e[at + 6]);
    r.wall_exchange.push_back(e[at + 7]);
  }
  r.particles = fl.fluid_count() + fl.wall_count();
  r.max_density_deviation = fl.solver().max_density_deviation_seen();
  r.particles_outside_tank = fl.fluid_outside_tank();
  r.particle_steps = static_cast<double>(r.particles) * (r.run.steps + r.run.settle_steps);
  return r;
}

}  // namespace studies
