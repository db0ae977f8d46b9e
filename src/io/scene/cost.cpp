// The run's cost, estimated from the scene before anything is built: particles x steps.
// A scene whose cost is above scene.max_particle_steps is refused (a near-jump in a paddle
// record sets c0 to 1e5 m/s and asks for 1e7 steps without a word); a user who means it
// raises the limit. The estimate follows the builder and the time-step rule:
//   particles: the water over the bed (or the column) at dx^2 each, plus the wall layers
//              along the bed, the end walls, the obstacles' outlines and the structure;
//   steps:     (settle_s + duration_s) / dt, dt = courant h / (c0 + v) (the Courant
//              condition of sph/time_step.hpp) with v = max(sqrt(g d), paddle speed), capped at max_dt_s,
//              plus one step per frame (the run lands a step on each; gauge and energy
//              samples between steps are interpolated, flume/simulation.hpp).
// The viscous and force conditions and the artificial viscosity's signal speed can only
// shorten dt: the two demo scenes came within 10 % of their runs (docs/scene-format.md).
#include <cstdio>

#include "flume/piston.hpp"
#include "io/scene/reader.hpp"

namespace io {
namespace scene {

namespace {
// Three significant digits: an estimate.
std::string brief(double v) { return shown(v, 3); }

// Water, walls and structure as the builder lays them (flume_builder.cpp), to within a few %.
double particle_estimate(const flume::FlumeSpec& s) {
  const double dx = s.spacing_m, ws = s.wall_spacing_ratio * dx, d = s.depth_m;
  const auto [x0, x1] = s.column_m.value_or(std::pair{0.0, s.length_m});
  constexpr int samples = 4096;
  double water_area = 0;
  for (int k = 0; k < samples; ++k) {
    const double x = x0 + (k + 0.5) * (x1 - x0) / samples;
    water_area += std::max(0.0, d - flume::bed_height(s.bed, x)) * (x1 - x0) / samples;
  }
  const double layers = s.wall_layers();
  double bed_length = 0;
  for (std::size_t k = 1; k < s.bed.size(); ++k)
    bed_length += std::hypot(s.bed[k].x - s.bed[k - 1].x, s.bed[k].y - s.bed[k - 1].y);
  bed_length = std::max(bed_length, s.length_m);
  double walls = layers * (bed_length + s.wall_height_m - flume::bed_height(s.bed, 0) + s.wall_height_m -
                           flume::bed_height(s.bed, s.length_m)) / ws;
  for (const auto& o : s.obstacles) walls += layers * flume::perimeter(o.polygon) / ws;
  if (s.absorber.is_structure()) {
    const double step = s.absorber.spacing * dx, height = s.wall_height_m - flume::bed_height(s.bed, s.absorber.start_m);
    using T = flume::AbsorberSpec::Type;
    const double lines = s.absorber.length_m / step + 1;
    walls += s.absorber.type == T::VerticalPlates     ? lines * height / ws
             : s.absorber.type == T::HorizontalPlates ? (height / step) * s.absorber.length_m / ws
                                                      : lines * height / step;
  }
  return water_area / (dx * dx) + walls;
}
}  // namespace

}  // namespace scene

RunCostEstimate estimate_run_cost(const flume::FlumeSpec& s) {
  RunCostEstimate e;
  e.paddle_speed_mps = s.wavemaker.type == flume::WavemakerSpec::Type::Piston ? flume::PistonMotion(s.wavemaker).max_speed_mps() : 0.0;
  e.sound_speed_mps = s.sound_speed_for(e.paddle_speed_mps);
  const double v = std::max(std::sqrt(s.g_mps2() * s.depth_m), e.paddle_speed_mps);
  const double h = s.smoothing_ratio * s.spacing_m;
  e.time_step_s = std::min(s.time_step.courant * h / (e.sound_speed_mps + v), s.time_step.max_dt_s);
  e.steps = (s.settle_s + s.duration_s) / e.time_step_s;
  if (s.output.frame_interval_s > 0) e.steps += s.duration_s / s.output.frame_interval_s;
  e.particles = scene::particle_estimate(s);
  return e;
}

namespace scene {

void check_cost(const Context& c, const flume::FlumeSpec& s) {
  const RunCostEstimate e = estimate_run_cost(s);
  if (e.particles > static_cast<double>(max_particles)) {
    const bool deep_bed = !s.bed.empty() && std::any_of(s.bed.begin(), s.bed.end(), [](auto p) { return p.y < 0; });
    throw SceneError(c.file, deep_bed ? c.tank_line : c.resolution_line, deep_bed ? "tank.bed_m" : "resolution",
                     "about " + brief(e.particles) + " particles (water, walls and structure as the builder lays them) " +
                         "would not fit in memory (limit " + brief(static_cast<double>(max_particles)) + ")");
  }
  const double cost = e.particle_steps(), c0 = e.sound_speed_mps, paddle = e.paddle_speed_mps;
  if (cost <= c.max_particle_steps) return;
  std::string why = "c0 = " + brief(c0) + " m/s";
  if (s.sound_speed_mps) why += " (physics.sound_speed_mps)";
  else if (paddle > std::sqrt(s.g_mps2() * s.depth_m))
    why += " from the paddle's fastest motion, " + brief(paddle) + " m/s" +
           (s.wavemaker.trajectory_csv.empty() ? "" : " (in wavemaker.trajectory_csv: a near-jump between two samples?)");
  // The line to change: the record that sets c0, or the duration.
  const bool record = !s.sound_speed_mps && !s.wavemaker.trajectory_t.empty() && paddle > std::sqrt(s.g_mps2() * s.depth_m);
  // 5e6 particle-steps/s: the solver on 2 cores (docs/performance.md, measured 2026-12-14).
  throw SceneError(c.file, record ? c.trajectory_line : c.duration_line, record ? (s.wavemaker.trajectory_csv.empty() ? "wavemaker.height_m" : "wavemaker.trajectory_csv") : "scene.duration_s",
                   "this run would cost about " + brief(cost) + " particle-steps (" + brief(e.particles) + " particles x " +
                       brief(e.steps) + " steps of dt = " + brief(e.time_step_s) + " s; " + why + "), about " +
                       brief(cost / 5e6 / 3600) + " hours at 5e6 particle-steps/s, above scene.max_particle_steps = " +
                       brief(c.max_particle_steps) + "; raise that limit if this is meant");
}

}  // namespace scene
}  // namespace io
