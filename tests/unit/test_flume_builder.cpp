// The flume builder places what the scene says: the lattice count, no water inside an
// obstacle or under the bed, every water particle at least 0.75 dx from the walls, walls
// half a spacing outside the solid surface, the paddle following X(t) and a trajectory CSV.
#define BOOST_TEST_MODULE flume_builder
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include "flume/flume.hpp"
#include "flume/piston.hpp"
#include "io/outputs.hpp"
#include "io/scene.hpp"
#include "flume/simulation.hpp"

BOOST_AUTO_TEST_CASE(demo_lattice_count) {
  const auto spec = io::load_scene(std::string(SPHFLUME_SOURCE_DIR) + "/scenes/demo_thesis.toml");
  const flume::Flume fl(spec);
  // 10 staggered rows over 40 m at dx = 0.08: 5 rows of 500 and 5 shifted rows of 499.
  BOOST_TEST(fl.fluid_count() == 4995u);
  BOOST_TEST(std::abs(spec.spacing_m - 0.08) < 1e-15);
}

BOOST_AUTO_TEST_CASE(slope_and_obstacle) {
  const auto spec = io::parse_scene(R"(
[scene]
name = "geometry"
duration_s = 1.0
settle_s = 0
[fluid]
depth_m = 0.4
[resolution]
particles_per_depth = 16
[tank]
length_m = 8.0
bed_m = [[0.0, 0.0], [5.0, 0.0], [8.0, 0.25]]
[[obstacle]]
x_m = 2.5
width_m = 0.4
height_m = 0.2
[[obstacle]]
polygon_m = [[4.0, 0.0], [4.6, 0.0], [4.3, 0.15]]
)", "geometry.toml");
  const flume::Flume fl(spec);
  const auto& f = fl.solver().fluid();
  const auto& w = fl.solver().walls();
  const double dx = spec.spacing_m;
  double min_gap = 1e9;
  for (std::size_t i = 0; i < f.size(); ++i) {
    BOOST_TEST(f.y[i] > fl.bed_y(f.x[i]), "water under the bed at x = " << f.x[i]);
    for (const auto& o : spec.obstacles)
      BOOST_TEST(!flume::point_in_polygon(o.polygon, f.x[i], f.y[i]), "water inside " << o.name << " at " << f.x[i]);
    for (std::size_t k = 0; k < w.size(); ++k) min_gap = std::min(min_gap, std::hypot(f.x[i] - w.x[k], f.y[i] - w.y[k]));
  }
  BOOST_TEST(min_gap >= 0.75 * dx - 1e-12, "closest water-wall distance " << min_gap / dx << " dx");
  BOOST_TEST(fl.wall_penetrations() == 0);
  // The bed's wall particles sit half a spacing behind the surface, along its normal, at x = 6.5 on
  // the slope (rising 0.25 over 3 m): (bed(x) - y) cos(theta) = dx / 2.
  bool found = false;
  const double cos_theta = 3.0 / std::hypot(3.0, 0.25);
  for (std::size_t k = 0; k < w.size(); ++k)
    if (std::abs(w.x[k] - 6.5) < 0.5 * dx && std::abs((fl.bed_y(w.x[k]) - w.y[k]) * cos_theta - 0.5 * dx) < 1e-9) found = true;
  BOOST_TEST(found);
}

// An obstacle's face off the lattice (the breakwater's seaward face at 2.1 m, dx = 0.4/15 m:
// the lattice's column stood 0.25 dx from it, and the settling pushed that particle into the
// solid): the water keeps at least 0.45 dx from every face; a face on the lattice keeps its
// column at 0.5 dx.
BOOST_AUTO_TEST_CASE(water_keeps_off_an_obstacle_face_off_the_lattice) {
  const auto segment_distance = [](double px, double py, const flume::Point& a, const flume::Point& b) {
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double t = std::clamp(((px - a.x) * ex + (py - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    return std::hypot(px - a.x - t * ex, py - a.y - t * ey);
  };
  for (const char* face : {"2.1", "2.1333333333333333"}) {  // off the lattice; on it (80 dx: a column 0.5 dx away)
    const bool on_lattice = std::string(face) != "2.1";
    const auto spec = io::load_scene(std::string(SPHFLUME_SOURCE_DIR) + "/studies/breakwater/base.toml",
                                     {std::string("obstacle[0].x_m=") + face, "scene.settle_s=0"});
    const flume::Flume fl(spec);
    const auto& f = fl.solver().fluid();
    const auto& poly = spec.obstacles.at(0).polygon;
    const double dx = spec.spacing_m;
    double closest = 1e9;
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t k = 0; k < poly.size(); ++k)
        closest = std::min(closest, segment_distance(f.x[i], f.y[i], poly[k], poly[(k + 1) % poly.size()]));
    BOOST_TEST_MESSAGE("face at " << face << " m: closest water " << closest / dx << " dx from the obstacle");
    BOOST_TEST(closest >= 0.45 * dx, "water " << closest / dx << " dx from the obstacle's face at " << face << " m");
    if (on_lattice) BOOST_TEST(closest <= 0.5 * dx + 1e-9);  // its column 0.5 dx from the face is kept
    BOOST_TEST(fl.wall_penetrations() == 0);
  }
}

// An obstacle standing on a raised bed (the stability suite's block on a step; its polygon
// reaches down into the step): its first wall layer must meet the bed's with no gap a particle
// could pass. Every point of that layer's line, from the bed's first layer up each face and
// over the top, lies within the wall backstop's reach (0.7 dx) of a wall particle; a face's
// line between two of its own particles is 0.5 dx from them. The layout before 2026-12-25 left
// 0.78 dx where the block's lee face met the step, and one particle went in there.
BOOST_AUTO_TEST_CASE(obstacle_on_a_raised_bed_meets_the_bed_layer) {
  const auto spec = io::load_scene(std::string(SPHFLUME_SOURCE_DIR) + "/studies/stability/steps_and_corners.toml",
                                   {"scene.preset=\"modern\"", "scene.settle_s=0"});
  const flume::Flume fl(spec);
  const auto& w = fl.solver().walls();
  const double dx = spec.spacing_m;
  const auto& poly = spec.obstacles.at(0).polygon;  // the block: x 4.2-4.6, y 0-0.25, the step at 0.15
  double x0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const auto& p : poly) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double bed_layer = fl.bed_y(0.5 * (x0 + x1)) - 0.5 * dx;
  const auto nearest_wall = [&](double x, double y) {
    double d = 1e9;
    for (std::size_t k = 0; k < w.size(); ++k) d = std::min(d, std::hypot(w.x[k] - x, w.y[k] - y));
    return d;
  };
  // The first layer's line: both faces 0.5 dx inside, from the bed's layer up, and the top.
  const double left = x0 + 0.5 * dx, right = x1 - 0.5 * dx, top = y1 - 0.5 * dx;
  double worst = 0, worst_x = 0, worst_y = 0;
  const auto probe = [&](double x, double y) {
    const double d = nearest_wall(x, y);
    if (d > worst) worst = d, worst_x = x, worst_y = y;
  };
  for (double y = bed_layer; y <= top; y += 0.02 * dx) probe(left, y), probe(right, y);
  for (double x = left; x <= right; x += 0.02 * dx) probe(x, top);
  BOOST_TEST_MESSAGE("the block's first wall layer: farthest point from a wall particle " << worst / dx << " dx at ("
                                                                                          << worst_x << ", " << worst_y << ")");
  BOOST_TEST(worst <= 0.7 * dx, "a gap of " << worst / dx << " dx in the block's first wall layer at (" << worst_x << ", "
                                            << worst_y << ")");
  // and no wall particle on top of another near the block
  for (std::size_t k = 0; k < w.size(); ++k)
    for (std::size_t m = k + 1; m < w.size(); ++m)
      if (w.x[k] > x0 - 3 * dx && w.x[k] < x1 + 3 * dx && w.y[k] > bed_layer - 3 * dx)
        BOOST_TEST(std::hypot(w.x[k] - w.x[m], w.y[k] - w.y[m]) > 0.5 * dx,
                   "(" << w.x[k] << ", " << w.y[k] << ") and (" << w.x[m] << ", " << w.y[m] << ")");
  BOOST_TEST(fl.wall_penetrations() == 0);
}

BOOST_AUTO_TEST_CASE(piston_motion_and_trajectory) {
  flume::WavemakerSpec s;
  s.type = flume::WavemakerSpec::Type::Piston;
  s.period_s = 2.0;
  s.stroke_m = 0.1;
  s.ramp_periods = 2;
  const flume::PistonMotion m(s);
  const double w = std::numbers::pi;
  BOOST_TEST(m(0.0).dx == 0.0);
  BOOST_TEST(m(0.0).vx == 0.0);
  for (double t : {4.0, 5.3, 7.77}) {  // after the ramp: X = S/2 sin(wt)
    BOOST_TEST(std::abs(m(t).dx - 0.05 * std::sin(w * t)) < 1e-15);
    BOOST_TEST(std::abs(m(t).vx - 0.05 * w * std::cos(w * t)) < 1e-14);
  }
  const double e = 1e-6;  // during the ramp the velocity is the derivative of the displacement
  BOOST_TEST(std::abs((m(1.3 + e).dx - m(1.3 - e).dx) / (2 * e) - m(1.3).vx) < 1e-8);

  // A trajectory CSV with interpolation = "linear" is interpolated linearly, held at its ends.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sphflume_traj_test";
  fs::create_directories(dir);
  std::ofstream(dir / "paddle.csv") << "t,x\n0,0\n1,0.02\n2,-0.01\n";
  std::ofstream(dir / "s.toml") << "[scene]\nname = \"t\"\nduration_s = 1\n[fluid]\ndepth_m = 0.5\n[resolution]\n"
                                   "particles_per_depth = 8\n[tank]\nlength_m = 3\n[wavemaker]\ntype = \"piston\"\n"
                                   "trajectory_csv = \"paddle.csv\"\ninterpolation = \"linear\"\n";
  const auto spec = io::load_scene((dir / "s.toml").string());
  const flume::PistonMotion tm(spec.wavemaker);
  BOOST_TEST(std::abs(tm(0.5).dx - 0.01) < 1e-15);
  BOOST_TEST(std::abs(tm(1.5).dx - 0.005) < 1e-15);
  BOOST_TEST(std::abs(tm(1.5).vx + 0.03) < 1e-15);
  BOOST_TEST(tm(5.0).dx == -0.01);
  BOOST_TEST(tm(5.0).vx == 0.0);
  fs::remove_all(dir);
}

// The default interpolation is a natural cubic spline: for a smooth record sampled at 50 Hz
// it returns the motion's velocity and acceleration, continuous across the samples (what the
// dummy walls' pressure needs), and the sound-speed rule sees the record's true peak speed.
BOOST_AUTO_TEST_CASE(trajectory_cubic_spline) {
  flume::WavemakerSpec s;
  s.type = flume::WavemakerSpec::Type::Piston;
  const double w = std::numbers::pi, A = 0.05, dt = 0.02;
  for (int k = 0; k <= 200; ++k) {
    s.trajectory_t.push_back(k * dt);
    s.trajectory_x.push_back(A * std::sin(w * k * dt));
  }
  const flume::PistonMotion m(s);
  BOOST_TEST((s.trajectory_interpolation == flume::WavemakerSpec::Interpolation::Cubic));
  double ex = 0, ev = 0, ea = 0, jump_v = 0, jump_a = 0;
  for (double t = 0.5; t < 3.5; t += 0.0037) {  // away from the natural ends
    ex = std::max(ex, std::abs(m(t).dx - A * std::sin(w * t)));
    ev = std::max(ev, std::abs(m(t).vx - A * w * std::cos(w * t)));
    ea = std::max(ea, std::abs(m(t).ax + A * w * w * std::sin(w * t)));
  }
  for (int k = 25; k < 175; ++k) {  // across each sample: no jump in velocity or acceleration
    const double tk = k * dt, e = 1e-9;
    jump_v = std::max(jump_v, std::abs(m(tk + e).vx - m(tk - e).vx));
    jump_a = std::max(jump_a, std::abs(m(tk + e).ax - m(tk - e).ax));
  }
  // The cubic spline's error bounds (Hall & Meyer 1976) with max |d4X/dt4| = A w^4: 5/384 dt^4,
  // 1/24 dt^3 and 3/8 dt^2 times it; away from its ends the natural spline meets them too.
  const double f4 = A * std::pow(w, 4);
  BOOST_TEST(ex < 5.0 / 384 * std::pow(dt, 4) * f4);
  BOOST_TEST(ev < 1.0 / 24 * std::pow(dt, 3) * f4);
  BOOST_TEST(ea < 3.0 / 8 * std::pow(dt, 2) * f4);
  BOOST_TEST(jump_v < 1e-9);
  BOOST_TEST(jump_a < 1e-6);
  BOOST_TEST(std::abs(m.max_speed_mps() - A * w) < 1e-5 * A * w);
}

// A lab record: the clock starting at 12 s (time_offset_s), times in ms and positions in mm
// in named columns among others, the paddle pulled back before its stroke (start_position_m).
// The water is laid against the paddle where it starts, and the run is the same, to the bit,
// as the run of the equivalent record already in the tank's frame and the run's clock.
BOOST_AUTO_TEST_CASE(trajectory_from_a_lab_record) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sphflume_lab_record_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream lab(dir / "lab.csv");
    lab << "time_ms,gauge1_mm,paddle_mm\n";
    for (int k = 0; k <= 200; ++k) {
      const double t = 12.0 + 0.01 * k, s = std::clamp((t - 12.4) / 1.0, 0.0, 1.0);
      char row[96];
      std::snprintf(row, sizeof row, "%.3f,%.2f,%.6f\n", 1000 * t, 0.5 * k, -40 + 60 * (0.5 - 0.5 * std::cos(std::numbers::pi * s)));
      lab << row;
    }
  }
  const std::string head = "[scene]\nname = \"lab\"\nduration_s = 0.3\nsettle_s = 0.2\n[fluid]\ndepth_m = 0.3\n"
                           "[resolution]\nparticles_per_depth = 8\n[tank]\nlength_m = 1.5\n[wavemaker]\ntype = \"piston\"\n";
  std::ofstream(dir / "lab.toml") << head << "trajectory_csv = \"lab.csv\"\ntime_column = \"time_ms\"\ntime_unit = \"ms\"\n"
                                             "position_column = \"paddle_mm\"\nposition_unit = \"mm\"\ntime_offset_s = 12.2\n"
                                             "start_position_m = -0.05\n";
  const auto lab = io::load_scene((dir / "lab.toml").string());
  const auto& wl = lab.wavemaker;
  BOOST_TEST(wl.trajectory_t.size() == 201u);
  BOOST_TEST(std::abs(wl.trajectory_t.front() + 0.2) < 1e-12);   // 12.0 s of the record is t = -0.2 s
  BOOST_TEST(std::abs(wl.trajectory_t.back() - 1.8) < 1e-12);
  BOOST_TEST(std::abs(wl.trajectory_x.front() + 0.05) < 1e-12);  // at rest, shifted from -40 mm to -0.05 m
  BOOST_TEST(std::abs(wl.trajectory_x.back() - 0.01) < 1e-12);   // +20 mm - 40 mm + the same shift
  const flume::PistonMotion m(wl);
  BOOST_TEST(std::abs(m(0.0).dx + 0.05) < 1e-15);

  // The equivalent record, written from the transformed samples (17 digits: the same doubles).
  {
    std::ofstream eq(dir / "equivalent.csv");
    eq << "t,x\n";
    for (std::size_t k = 0; k < wl.trajectory_t.size(); ++k) {
      char row[96];
      std::snprintf(row, sizeof row, "%.17g,%.17g\n", wl.trajectory_t[k], wl.trajectory_x[k]);
      eq << row;
    }
  }
  std::ofstream(dir / "equivalent.toml") << head << "trajectory_csv = \"equivalent.csv\"\n";
  const auto eq = io::load_scene((dir / "equivalent.toml").string());
  BOOST_TEST(eq.wavemaker.trajectory_t == wl.trajectory_t);
  BOOST_TEST(eq.wavemaker.trajectory_x == wl.trajectory_x);

  flume::Flume a(lab), b(eq);
  // Water against the paddle where it starts: its first column half a spacing in front of the
  // paddle's face at X(0), whose first layer of wall particles is at X(0) - dx/2.
  const auto& fa = a.solver().fluid();
  const double dx = lab.spacing_m, x_min = *std::min_element(fa.x.begin(), fa.x.end());
  BOOST_TEST(std::abs(x_min - (-0.05 + 0.5 * dx)) < 1e-12);
  BOOST_TEST(std::abs(a.paddle_x(0.0) - (-0.05 - 0.5 * dx)) < 1e-12);
  double paddle_front = -1e9;
  const auto& wa = a.solver().walls();
  for (std::size_t k = 0; k < wa.size(); ++k)
    if (wa.body[k] == 1) paddle_front = std::max(paddle_front, wa.x[k]);
  BOOST_TEST(std::abs(paddle_front - (-0.05 - 0.5 * dx)) < 1e-12);
  flume::RunObserver quiet;
  flume::run(a, flume::schedule_of(lab), quiet);
  flume::run(b, flume::schedule_of(eq), quiet);
  BOOST_TEST(io::state_fingerprint(a.solver().fluid()) == io::state_fingerprint(b.solver().fluid()));
  BOOST_TEST(a.solver().time() == b.solver().time());
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(multisine_piston_motion) {
  flume::WavemakerSpec s;
  s.type = flume::WavemakerSpec::Type::Piston;
  s.signal = flume::WavemakerSpec::Signal::Multisine;
  s.repeat_s = 20.0;
  s.ramp_s = 4.0;
  s.components = {{20.0 / 11, 0.01, 0.3, 0.006}, {20.0 / 13, 0.008, -1.2, 0.006}};
  const flume::PistonMotion m(s);
  BOOST_TEST(m(0.0).dx == 0.0);
  BOOST_TEST(m(0.0).vx == 0.0);
  for (double t : {5.0, 9.1, 13.7}) {  // after the ramp: the sum of the components, repeating every 20 s
    double x = 0, v = 0;
    for (const auto& c : s.components) {
      const double w = 2 * std::numbers::pi / c.period_s;
      x += 0.5 * c.stroke_m * std::sin(w * t + c.phase_rad);
      v += 0.5 * c.stroke_m * w * std::cos(w * t + c.phase_rad);
    }
    BOOST_TEST(std::abs(m(t).dx - x) < 1e-15);
    BOOST_TEST(std::abs(m(t).vx - v) < 1e-14);
    BOOST_TEST(std::abs(m(t + 20.0).dx - x) < 1e-12);
  }
  const double e = 1e-6;  // during the ramp too, velocity and acceleration are the derivatives
  for (double t : {1.3, 3.1, 7.0}) {
    BOOST_TEST(std::abs((m(t + e).dx - m(t - e).dx) / (2 * e) - m(t).vx) < 1e-8);
    BOOST_TEST(std::abs((m(t + e).vx - m(t - e).vx) / (2 * e) - m(t).ax) < 1e-6);
  }
  double bound = m.max_speed_mps(), fastest = 0;
  for (double t = 0; t < 40; t += 0.001) fastest = std::max(fastest, std::abs(m(t).vx));
  BOOST_TEST(fastest <= bound);
}

BOOST_AUTO_TEST_CASE(dummy_particle_wall_layers) {
  // Dummy-particle walls (modern preset, h set to 2 dx): with support 4 dx four layers spaced
  // dx behind the bed, the paddle and the far wall, starting half a spacing outside the solid
  // surface, every one a lattice point (no duplicates), mass rho0 dx^2; an obstacle gets its
  // own inner layers and none below the bed's.
  const auto spec = io::parse_scene(R"(
[scene]
name = "layers"
duration_s = 1.0
preset = "modern"
[fluid]
depth_m = 0.4
[resolution]
particles_per_depth = 10
smoothing_ratio = 2.0
[tank]
length_m = 3.0
[[obstacle]]
x_m = 1.5
width_m = 0.6
height_m = 0.2
)", "layers.toml");
  const flume::Flume fl(spec);
  BOOST_TEST(fl.wall_layers() == 4);
  const auto& w = fl.solver().walls();
  const double dx = spec.spacing_m, L = spec.length_m;
  BOOST_TEST(std::abs(w.mass - 1000.0 * dx * dx) < 1e-12);
  int bed_column = 0, far_row = 0, paddle_row = 0, obstacle_inner = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    for (std::size_t m = k + 1; m < w.size(); ++m)
      BOOST_TEST(std::hypot(w.x[k] - w.x[m], w.y[k] - w.y[m]) > 0.5 * dx, "(" << w.x[k] << ", " << w.y[k] << ") and (" << w.x[m] << ", " << w.y[m] << ")");
    if (std::abs(w.x[k] - (L + 0.5 * dx - 60 * dx)) < 1e-9 && w.y[k] < 0) {  // a column of the bed lattice
      ++bed_column;
      const double layer = (-w.y[k] - 0.5 * dx) / dx;  // 0, 1, 2, 3
      BOOST_TEST(std::abs(layer - std::round(layer)) < 1e-9);
    }
    if (std::abs(w.y[k] - (-0.5 * dx + 3 * dx)) < 1e-9) {
      far_row += w.x[k] > L;
      paddle_row += w.x[k] < 0;
    }
    obstacle_inner += w.x[k] > 1.2 + 1.5 * dx && w.x[k] < 1.8 - 1.5 * dx && w.y[k] > 1.5 * dx && w.y[k] < 0.2 - 1.5 * dx;
  }
  BOOST_TEST(bed_column == 4);
  BOOST_TEST(far_row == 4);
  BOOST_TEST(paddle_row == 4);
  BOOST_TEST(obstacle_inner > 0);
}

BOOST_AUTO_TEST_CASE(open_boundary_structures) {
  // Each structure type fills its zone as documented: vertical plates are columns every
  // spacing x dx from the zone's start, horizontal plates rows every spacing x dx above the
  // bed's first layer, the lattice both; no water particle closer than 0.75 dx to any of them.
  auto build = [](const std::string& type) {
    return flume::Flume(io::parse_scene(R"(
[scene]
name = "structures"
duration_s = 1.0
[fluid]
depth_m = 0.4
[resolution]
particles_per_depth = 10
[tank]
length_m = 4.0
[absorber]
type = ")" + type + R"("
length_m = 1.0
spacing = 3
)", "structures.toml"));
  };
  const double dx = 0.04, x0 = 3.0;
  for (const std::string type : {"vertical_plates", "horizontal_plates", "lattice"}) {
    const flume::Flume fl = build(type);
    const auto& w = fl.solver().walls();
    std::set<long> xs, ys;
    for (std::size_t k = 0; k < w.size(); ++k)
      if (w.x[k] > x0 - 1e-9 && w.x[k] < 4.0 - 0.25 * dx && w.y[k] > 0) {
        xs.insert(std::lround((w.x[k] - x0) / dx));
        ys.insert(std::lround((w.y[k] + 0.5 * dx) / dx));
      }
    BOOST_TEST_MESSAGE(type << ": " << xs.size() << " columns, " << ys.size() << " rows");
    if (type == "horizontal_plates") {
      BOOST_TEST(xs.size() == 25u);                      // every dx along 1 m (the last one clear of the far wall)
      for (long r : ys) BOOST_TEST(r % 3 == 0);          // rows every 3 dx above the bed line
    } else {
      BOOST_TEST(xs.size() == 9u);                       // 0, 3, ..., 24 dx
      for (long c : xs) BOOST_TEST(c % 3 == 0);
      if (type == "lattice") for (long r : ys) BOOST_TEST(r % 3 == 0);
    }
    const auto& f = fl.solver().fluid();
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t k = 0; k < w.size(); ++k)
        if (w.x[k] > x0 - 1e-9) BOOST_TEST_REQUIRE(std::hypot(f.x[i] - w.x[k], f.y[i] - w.y[k]) >= 0.75 * dx - 1e-12);
  }
}

// Gauge zeros: three gauges at one place read from the settled level, the still-water level
// and nothing. At t = 0 the first reads 0, the second the still level's drift while settling,
// the third the depth plus that drift; they differ by constants ever after.
BOOST_AUTO_TEST_CASE(gauge_zero_choices) {
  const std::string scene = "[scene]\nname = \"z\"\nduration_s = 0.1\nsettle_s = 0.3\n[fluid]\ndepth_m = 0.3\n"
                            "[resolution]\nparticles_per_depth = 8\n[tank]\nlength_m = 1.2\n"
                            "[[gauge]]\nname = \"settled\"\nx = 0.6\n"
                            "[[gauge]]\nname = \"still\"\nx = 0.6\nzero = \"still\"\n"
                            "[[gauge]]\nname = \"none\"\nx = 0.6\nzero = \"none\"\n";
  const auto spec = io::parse_scene(scene, "zeros.toml");
  flume::Flume fl(spec);
  struct First : flume::RunObserver {
    std::vector<std::vector<double>> rows;
    void on_gauges(const flume::GaugeSample& s) override { rows.push_back(s.eta); }
  } rec;
  const auto res = flume::run(fl, flume::schedule_of(spec), rec);
  BOOST_REQUIRE(res.health.ok);
  BOOST_REQUIRE(fl.gauge_zeros().size() == 3u);
  const double drift = fl.gauge_zeros()[0];
  BOOST_TEST(drift == fl.gauge_zeros()[1]);
  BOOST_TEST(drift == fl.gauge_zeros()[2]);
  BOOST_TEST(rec.rows.front()[0] == 0.0);
  BOOST_TEST(std::abs(rec.rows.front()[1] - drift) < 1e-15);
  BOOST_TEST(std::abs(rec.rows.front()[2] - (0.3 + drift)) < 1e-15);
  BOOST_TEST(fl.gauge_offset(0) == drift);
  BOOST_TEST(fl.gauge_offset(1) == 0.0);
  BOOST_TEST(fl.gauge_offset(2) == -0.3);
  for (const auto& r : rec.rows) {
    BOOST_TEST(std::abs(r[1] - r[0] - drift) < 1e-12);
    BOOST_TEST(std::abs(r[2] - r[0] - (0.3 + drift)) < 1e-12);
  }
  BOOST_TEST_MESSAGE("still level after 0.3 s of settling: " << drift / spec.spacing_m << " dx");
}
