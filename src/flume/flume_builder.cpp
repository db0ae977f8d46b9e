// Builds the particles of a flume (thesis sec. II): a staggered lattice of water
// (Dalrymple & Knio 2000) at hydrostatic density, a line of wall particles for the bed,
// the far wall, the piston paddle and each obstacle, all placed half a spacing outside the
// solid surface so that the first water particles sit one spacing r0 = dx from them; with
// dummy-particle walls, further layers behind that line fill the kernel support.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "flume/flume.hpp"
#include "flume/gauges.hpp"
#include "flume/standing_wave.hpp"
#include "sph/binary_io.hpp"
#include "sph/neighbour_grid.hpp"

namespace flume {
namespace {

// Points every `step` of arc length along an open polyline (both ends included).
void sample_polyline(const std::vector<Point>& line, double step, bool closed,
                     std::vector<Point>& out) {
  std::vector<Point> pts = line;
  if (closed) pts.push_back(line.front());
  double carry = 0;  // arc length since the last sample
  out.push_back(pts.front());
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double dx = pts[k].x - pts[k - 1].x, dy = pts[k].y - pts[k - 1].y;
    const double len = std::hypot(dx, dy);
    double s = step - carry;
    while (s <= len + 1e-12) {
      out.push_back({pts[k - 1].x + dx * s / len, pts[k - 1].y + dy * s / len});
      s += step;
    }
    carry = len - (s - step);
  }
  if (closed && !out.empty() && out.size() > 1 &&
      std::hypot(out.back().x - out.front().x, out.back().y - out.front().y) < 0.5 * step)
    out.pop_back();
}

// The point at arc length s (0 <= s < perimeter) along a closed polygon.
Point point_along(const std::vector<Point>& ring, double s) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point& a = ring[k];
    const Point& b = ring[(k + 1) % ring.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (s <= len || k + 1 == ring.size()) {
      const double t = len > 0 ? std::min(s / len, 1.0) : 0.0;
      return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    }
    s -= len;
  }
  return ring.front();
}

// Where an obstacle's wall ring enters the bed (an obstacle's polygon reaches below the bed's
// surface: a rectangle is sunk 2 dx into it, a block may stand on a raised bed), the ring's
// samples every `step` from its start (`samples`, at arc lengths 0, step, ...) are kept
// only above half a spacing over the bed's first wall layer, so on a steep face the first kept
// one can lie up to 1.5 spacings along the ring from where the ring meets that layer. Where the
// ring's line between the two passes farther than 0.7 spacings from every wall particle so far
// (`walls`: the bed's layers, the ring's kept samples), a water particle fits there out of the
// wall backstop's reach (0.7 dx): the stability suite's block on a step let one in. Returns the
// points that close each such gap, spaced evenly from the crossing to the kept sample;
// `height(p)` is p's height above the bed's first layer. Rings that leave no such gap (a gentle
// slope's foot, where the bed's layer lies close under the ring) get no point, so their layout
// is as it was to the bit.
template <class Height>
std::vector<Point> junction_points(const std::vector<Point>& ring, double step, const std::vector<Point>& samples,
                                   const Height& height, const sph::WallParticles& walls) {
  const double total = perimeter(ring);
  const auto wrap = [total](double s) { return s - total * std::floor(s / total); };
  // Where the ring crosses the layer: sign changes on a fine scan, refined by bisection.
  std::vector<double> crossings;
  const int scan = std::max(64, static_cast<int>(std::ceil(32 * total / step)));
  for (int k = 0; k < scan; ++k) {
    double a = total * k / scan, b = total * (k + 1) / scan;
    const bool above_a = height(point_along(ring, a)) > 0;
    if (above_a == (height(point_along(ring, b)) > 0)) continue;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (a + b);
      ((height(point_along(ring, m)) > 0) == above_a ? a : b) = m;
    }
    crossings.push_back(0.5 * (a + b));
  }
  std::vector<double> kept;  // arc lengths of the samples kept
  for (std::size_t j = 0; j < samples.size(); ++j)
    if (height(samples[j]) > 0.5 * step) kept.push_back(j * step);
  std::vector<Point> out;
  if (crossings.size() < 2 || kept.empty()) return out;
  // From a crossing to the nearest kept sample in the direction `dir` (+1 along the ring, -1 back).
  const auto close_gap = [&](double from, int dir) {
    double gap = total;
    for (double s : kept) gap = std::min(gap, wrap(dir * (s - from)));
    for (double c : crossings)  // the run ends at the next crossing: no sample between means no run to close
      if (c != from && wrap(dir * (c - from)) < gap) return;
    if (gap <= 1.2 * step) return;
    double widest = 0;  // the ring's line from the crossing to the kept sample: its largest distance to a wall particle
    for (int q = 1; q < 64; ++q) {
      const Point p = point_along(ring, wrap(from + dir * gap * q / 64));
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t w = 0; w < walls.size(); ++w) nearest = std::min(nearest, std::hypot(walls.x[w] - p.x, walls.y[w] - p.y));
      widest = std::max(widest, nearest);
    }
    if (widest <= 0.7 * step) return;
    const long n = static_cast<long>(std::ceil(gap / (1.2 * step)));
    for (long j = 1; j < n; ++j) {
      const Point p = point_along(ring, wrap(from + dir * gap * j / n));
      if (height(p) > 0.5 * step) out.push_back(p);
    }
  };
  for (double c : crossings) {
    const double ahead = height(point_along(ring, wrap(c + 0.25 * step))) > 0 ? +1 : -1;
    close_gap(c, static_cast<int>(ahead));
  }
  return out;
}

double signed_area(const std::vector<Point>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& u = p[k];
    const Point& v = p[(k + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}


// The corner b moved by d along the unit normals n1, n2 of its two edges: b + d (n1 + n2) /
// (1 + n1.n2) lies on both edges shifted by d.
Point miter_offset(const Point& b, double n1x, double n1y, double n2x, double n2y, double d) {
  const double dot = n1x * n2x + n1y * n2y;
  const double s = d / std::max(1.0 + dot, 1e-6);
  return {b.x + s * (n1x + n2x), b.y + s * (n1y + n2y)};
}

// Moves each edge of a counter-clockwise polygon inward by d (outward for d < 0) and intersects
// neighbours.
std::vector<Point> inset_polygon(std::vector<Point> p, double d) {
  if (signed_area(p) < 0) std::reverse(p.begin(), p.end());
  const std::size_t n = p.size();
  std::vector<Point> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = p[(k + n - 1) % n];
    const Point& b = p[k];
    const Point& c = p[(k + 1) % n];
    // Inward normals of edges a->b and b->c (left of the edge for a CCW polygon).
    const double l1 = std::hypot(b.x - a.x, b.y - a.y), l2 = std::hypot(c.x - b.x, c.y - b.y);
    const double n1x = -(b.y - a.y) / l1, n1y = (b.x - a.x) / l1;
    const double n2x = -(c.y - b.y) / l2, n2y = (c.x - b.x) / l2;
    out[k] = miter_offset(b, n1x, n1y, n2x, n2y, d);
  }
  return out;
}

// An open polyline running right to left (the bed from the far end back) moved by d to its
// left-hand side, below the bed: each vertex by miter_offset (an end vertex along its one
// segment's normal), as inset_polygon does for solids.
std::vector<Point> offset_below(const std::vector<Point>& line, double d) {
  const std::size_t n = line.size();
  if (n < 2) return line;
  std::vector<double> nx(n - 1), ny(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double ex = line[k + 1].x - line[k].x, ey = line[k + 1].y - line[k].y, l = std::hypot(ex, ey);
    nx[k] = -ey / l;  // left of the direction of travel: below, for a bed walked from right to left
    ny[k] = ex / l;
  }
  std::vector<Point> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < n ? k : n - 2;
    out[k] = miter_offset(line[k], nx[a], ny[a], nx[b], ny[b], d);
  }
  return out;
}

}  // namespace

bool point_in_polygon(const std::vector<Point>& poly, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point& a = poly[i];
    const Point& b = poly[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

double Flume::bed_y(double x) const { return bed_height(spec_.bed, x); }

double Flume::paddle_x(double t) const {
  const double dx = spec_.spacing_m;
  return -0.5 * dx + paddle_motion(t).dx;
}

sph::RigidState Flume::paddle_motion(double t) const {
  sph::RigidState s = piston_ ? (*piston_)(t) : sph::RigidState{};
  if (absorption_) {
    const sph::RigidState c = absorption_->correction(t);
    s.dx += c.dx;
    s.vx += c.vx;
    s.ax += c.ax;
  }
  return s;
}

sph::Health Flume::after_step() {
  sph::Health h;
  if (!absorption_) return h;
  const double t = solver_->time();
  const sph::RigidState paddle = paddle_motion(t);
  absorption_->update(t, surface_elevation(absorption_->gauge_x_m()) - absorption_zero_, paddle);
  if (const double travel = spec_.paddle_travel_m(); std::abs(paddle.dx) > travel) {
    h.ok = false;
    h.quantity = "paddle travel";
    h.detail = "the absorbing paddle moved " + std::to_string(paddle.dx) + " m from rest, beyond the travel the tank was built for (" +
               std::to_string(travel) + " m, " + std::to_string(static_cast<int>(WavemakerSpec::absorbing_travel)) +
               " times its own amplitude): the returning wave is much higher than the paddle's own, or the absorption has gone unstable";
    h.step = solver_->steps();
    h.time_s = t;
    h.value = paddle.dx;
  }
  return h;
}

void Flume::save_absorption(std::ostream& out) const {
  if (!absorption_) return;
  sph::binary::put(out, absorption_zero_);
  absorption_->save(out);
}

void Flume::load_absorption(std::istream& in) {
  if (!absorption_) return;
  sph::binary::get(in, absorption_zero_);
  absorption_->load(in);
}

Flume::Flume(const FlumeSpec& spec) : spec_(spec) {
  const double dx = spec_.spacing_m, h = spec_.smoothing_ratio * dx, d = spec_.depth_m;
  const double L = spec_.length_m, ws = spec_.wall_spacing_ratio * dx;
  if (!(dx > 0) || !(d > 0) || !(L > 0)) throw std::invalid_argument("flume: depth, length and spacing must be positive");
  if (spec_.wavemaker.type == WavemakerSpec::Type::Piston)
    piston_ = std::make_unique<PistonMotion>(spec_.wavemaker);
  if (piston_ && spec_.wavemaker.active_absorption)
    absorption_ = std::make_unique<ActiveAbsorption>(spec_.wavemaker, spec_.depth_m, spec_.g_mps2(), spec_.wavemaker.absorption_gauge_m);

  // How far the paddle can move back from rest: the bed must reach beyond it.
  const double travel = spec_.paddle_travel_m();
  const int layers = spec_.wall_layers();
  wall_layers_ = layers;
  const double x_left = -0.5 * dx, x_right = L + 0.5 * dx;
  const double x_bed_start = x_left - travel - (layers - 1) * ws - 2 * dx;
  const double x_bed_end = x_right + (layers - 1) * ws;

  // Walls. Body 0 is fixed (bed, far wall, obstacles), body 1 is the paddle.
  sph::WallParticles walls;
  walls.mass = spec_.density_kgpm3 * ws * ws;
  std::vector<Point> bed_line;  // the first bed layer
  for (int k = 0; k < layers; ++k) {
    // Sampled from the far end back, so that the bed layers line up with the far wall's columns.
    const double off = 0.5 * dx + k * ws;
    std::vector<Point> surface, pts;
    surface.push_back({x_bed_end, bed_height(spec_.bed, x_bed_end)});
    for (auto p = spec_.bed.rbegin(); p != spec_.bed.rend(); ++p)
      if (p->x > x_bed_start && p->x < x_bed_end) surface.push_back(*p);
    surface.push_back({x_bed_start, bed_height(spec_.bed, x_bed_start)});
    // Offset along the bed's normal, not straight down: a steep slope or a step keeps its layers
    // off = 0.5 dx + k ws behind its face (found by the stability suite's step, where vertical
    // offsets put every layer of the face on one line and the water leaked through).
    sample_polyline(offset_below(surface, off), ws, false, pts);
    for (const Point& p : pts) walls.add(p.x, p.y, 0);
    if (k == 0) bed_line = pts;
  }
  const double top = spec_.wall_height_m;
  const std::uint16_t paddle_body = piston_ ? 1 : 0;
  // Where the paddle stands at t = 0 (a trajectory may start away from rest): its particles
  // are placed there, and the water laid against it.
  const double paddle_start = piston_ ? (*piston_)(0.0).dx : 0.0;
  for (int k = 0; k < layers; ++k) {
    for (double y = bed_height(spec_.bed, x_right) - 0.5 * dx + ws; y <= top + 1e-9; y += ws)
      walls.add(x_right + k * ws, y, 0);
    for (double y = bed_height(spec_.bed, x_left) - 0.5 * dx + ws; y <= top + 1e-9; y += ws)
      walls.add(x_left + paddle_start - k * ws, y, paddle_body);
  }
  for (const ObstacleSpec& o : spec_.obstacles) {
    solid_lines_.push_back(inset_polygon(o.polygon, 0.5 * dx));
    const double area = std::abs(signed_area(o.polygon));
    for (int k = 0; k < layers; ++k) {
      const std::vector<Point> ring = k == 0 ? solid_lines_.back() : inset_polygon(o.polygon, 0.5 * dx + k * ws);
      // An inset that has turned inside out, vanished or become thinner than half a wall
      // spacing means the solid is full: area / perimeter is half the thickness of a thin
      // ring, and a ring thinner than ws / 2 would put its opposite edges' particles on top
      // of each other (at exactly half the height it collapses to a line whose area is zero
      // only up to rounding).
      const double a = signed_area(ring);
      if (!(a > 0) || a > area || a < 0.25 * ws * perimeter(ring)) break;
      std::vector<Point> pts;
      sample_polyline(ring, ws, true, pts);
      // Below the bed surface the bed's own layers are the wall already; where the ring enters
      // the bed its particles are brought to within a spacing of the bed's first layer.
      const auto above_bed_layer = [&](const Point& p) { return p.y - (bed_height(spec_.bed, p.x) - 0.5 * dx); };
      for (const Point& p : pts)
        if (above_bed_layer(p) > 0.5 * ws) walls.add(p.x, p.y, 0);
      for (const Point& p : junction_points(ring, ws, pts, above_bed_layer, walls)) walls.add(p.x, p.y, 0);
    }
  }

  // The open-boundary structure (flume_spec.hpp): fixed wall particles on lines spaced
  // spacing x dx, from the bed's first layer up to the top of the walls.
  if (spec_.absorber.is_structure()) {
    const AbsorberSpec& a = spec_.absorber;
    const double step = a.spacing * dx, x0 = a.start_m, x1 = std::min(a.start_m + a.length_m, L - 0.25 * dx);
    if (a.type == AbsorberSpec::Type::VerticalPlates) {
      for (double x = x0; x <= x1 + 1e-9; x += step)
        for (double y = bed_height(spec_.bed, x) + 0.5 * dx; y <= top + 1e-9; y += ws) walls.add(x, y, 0);
    } else {
      const bool rows = a.type == AbsorberSpec::Type::HorizontalPlates;
      for (double x = x0; x <= x1 + 1e-9; x += rows ? ws : step)
        for (double y = bed_height(spec_.bed, x) - 0.5 * dx + step; y <= top + 1e-9; y += step) walls.add(x, y, 0);
    }
  }

  // Physics.
  sph::PhysicsConfig cfg;
  cfg.kernel = spec_.kernel;
  cfg.spacing_m = dx;
  cfg.smoothing_length_m = h;
  cfg.eos.rho0 = spec_.density_kgpm3;
  const double g = spec_.g_mps2();
  cfg.eos.c0 = spec_.sound_speed_for(piston_ ? piston_->max_speed_mps() : 0.0);
  // The listed effects with the scene's parameters; each takes its scene-dependent defaults
  // from the flume's scales (resolve()), and the sponge comes from the absorber.
  cfg.effects = spec_.effects;
  const sph::FlumeScales scales{g, d, d, dx};
  cfg.effects.for_each([&](auto& e) {
    if constexpr (requires { e->resolve(scales); })
      if (e) e->resolve(scales);
  });
  if (spec_.absorber.type == AbsorberSpec::Type::Sponge)
    cfg.effects.set(sph::SpongeLayer{L - spec_.absorber.length_m, L, spec_.absorber.strength_per_s});
  cfg.time_step = spec_.time_step;
  cfg.integrator = spec_.integrator;
  cfg.max_density_deviation = spec_.max_density_deviation;
  cfg.neighbour_skin_ratio = spec_.neighbour_skin;
  double ymin = 0;
  for (double y : walls.y) ymin = std::min(ymin, y);
  cfg.domain = {x_bed_start - 4 * h, ymin - 4 * h, x_bed_end + 4 * h,
                std::max(top, d) + 2 * d + 4 * h};

  // Water: a lattice filling [0, L] x [bed, d] (or the column's [x0, x1] x [bed, d]), staggered
  // rows shifted by dx/2, kept where it is at least 0.75 dx from every wall particle and at
  // least 0.45 dx outside every obstacle's face. (An obstacle's face need not lie on the lattice:
  // with the face at 2.1 m and dx = 0.4/15 m a point 0.25 dx from it was 0.75 dx from its first
  // layer, kept by rounding, and the settling pushed it through the foot into the solid. Faces
  // that do lie on the lattice leave their points 0.5 dx away, kept.)
  sph::NeighbourGrid wall_grid(cfg.domain.xmin, cfg.domain.ymin, cfg.domain.xmax, cfg.domain.ymax, dx);
  std::vector<std::uint32_t> perm;
  wall_grid.sort(walls.x.data(), walls.y.data(), walls.size(), perm);
  std::vector<double> wx(walls.size()), wy(walls.size());
  for (std::size_t k = 0; k < perm.size(); ++k) { wx[k] = walls.x[perm[k]]; wy[k] = walls.y[perm[k]]; }
  const bool staggered = spec_.arrangement == FlumeSpec::Arrangement::Staggered;
  const double min_gap2 = 0.75 * 0.75 * dx * dx;
  std::vector<std::vector<Point>> keep_out;  // each obstacle grown by 0.45 dx
  for (const ObstacleSpec& o : spec_.obstacles) keep_out.push_back(inset_polygon(o.polygon, -0.45 * dx));
  std::vector<Point> water;
  double ymin_bed = 0;
  for (const Point& p : spec_.bed) ymin_bed = std::min(ymin_bed, p.y);
  const long rows = static_cast<long>(std::floor((d - ymin_bed) / dx + 1e-9));
  for (long j = 0; j < rows; ++j) {
    const double y = d - (j + 0.5) * dx;  // rows counted down from the surface
    const double shift = (staggered && (j % 2 == 1)) ? 0.5 * dx : 0.0;
    const double x0 = spec_.column_m ? spec_.column_m->first : paddle_start, x1 = spec_.column_m ? spec_.column_m->second : L;
    const double x_first = x0 + 0.5 * dx + shift, x_last = x1 - 0.5 * dx - shift;
    for (long i = 0;; ++i) {
      const double x = x_first + static_cast<double>(i) * dx;
      if (x > x_last + 1e-9 * dx) break;
      if (y <= bed_height(spec_.bed, x)) continue;
      bool blocked = false;
      for (const auto& s : keep_out) blocked = blocked || point_in_polygon(s, x, y);
      if (blocked) continue;
      wall_grid.for_each_candidate_range(x, y, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t k = b; k < e && !blocked; ++k) {
          const double rx = x - wx[k], ry = y - wy[k];
          blocked = rx * rx + ry * ry < min_gap2;
        }
      });
      if (!blocked) water.push_back({x, y});
    }
  }
  sph::FluidParticles fluid;
  fluid.resize(water.size(), spec_.has<sph::EnergyEquation>());
  fluid.mass = spec_.density_kgpm3 * dx * dx;
  for (std::size_t i = 0; i < water.size(); ++i) {
    fluid.x[i] = water[i].x;
    fluid.y[i] = water[i].y;
    fluid.vx[i] = fluid.vy[i] = 0;
    fluid.rho[i] = cfg.eos.hydrostatic_density(d - water[i].y, spec_.has<sph::Gravity>() ? g : 0.0);
    fluid.id[i] = static_cast<std::uint32_t>(i);
  }
  if (fluid.size() == 0) throw std::invalid_argument("flume: no water particles fit the tank");
  // The paddle's rest positions: the solver adds the motion's displacement, X(0) at t = 0.
  if (paddle_start != 0.0)
    for (std::size_t k = 0; k < walls.size(); ++k)
      if (walls.body[k] == paddle_body && paddle_body == 1) walls.x0[k] -= paddle_start;

  std::vector<sph::BodyMotion> motions(2);
  if (piston_) {
    motions[1] = [this](double t) { return paddle_motion(t); };
  }
  solver_ = std::make_unique<sph::Solver>(cfg, std::move(fluid), std::move(walls), std::move(motions));
}

// One definition for every wall: a fluid particle is through a wall when it is past the wall's
// first particle line, half a spacing behind the face (the paddle's line paddle_x, the far
// wall's L + dx/2, the bed's line dx/2 below it, each obstacle's polygon inset by dx/2). Water
// at rest sits dx/2 in front of the face, so one spacing from that line.
long Flume::count_outside(bool with_obstacles) const {
  const auto& f = solver_->fluid();
  const double dx = spec_.spacing_m;
  const double xl = paddle_x(solver_->time()), xr = spec_.length_m + 0.5 * dx;
  long n = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.x[i], y = f.y[i];
    bool in = x < xl || x > xr || y < bed_y(x) - 0.5 * dx;
    if (with_obstacles)
      for (const auto& s : solid_lines_) in = in || point_in_polygon(s, x, y);
    n += in;
  }
  return n;
}

double Flume::max_fluid_speed() const {
  const auto& f = solver_->fluid();
  double v2 = 0;
  for (std::size_t i = 0; i < f.size(); ++i) v2 = std::max(v2, f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
  return std::sqrt(v2);
}

double Flume::surface_elevation(double x) const {
  return free_surface_elevation(solver_->fluid(), spec_.kernel, smoothing_length(), spec_.spacing_m, x, bed_y(x), still_level())
      .elevation_m;
}

std::vector<double> Flume::gauge_elevations() const {
  std::vector<double> out;
  for (std::size_t k = 0; k < spec_.gauges.size(); ++k) out.push_back(surface_elevation(spec_.gauges[k].x_m) - gauge_offset(k));
  return out;
}

// What a reading subtracts from its height above the still level, by its zero: its settled
// reading (if taken), 0 or -depth. Surface and run-up gauges alike.
double Flume::zero_offset(GaugeSpec::Zero zero, const std::vector<double>& settled, std::size_t k) const {
  switch (zero) {
    case GaugeSpec::Zero::Still: return 0.0;
    case GaugeSpec::Zero::None: return -still_level();
    case GaugeSpec::Zero::Settled: break;
  }
  return k < settled.size() ? settled[k] : 0.0;
}

double Flume::gauge_offset(std::size_t k) const { return zero_offset(spec_.gauges[k].zero, gauge_zero_, k); }

void Flume::start_initial_wave() {
  const InitialWaveSpec& w = spec_.initial_wave;
  if (w.type != InitialWaveSpec::Type::Standing) return;
  // Linear theory (flume_spec.hpp, InitialWaveSpec): the velocity amplitude a g k / omega = a omega / tanh(kd).
  const StandingWaveTheory th = standing_wave_theory(spec_, sound_speed());
  const double k = th.k;
  const double U = w.amplitude_m * th.omega / std::tanh(th.kd) / std::cosh(th.kd);
  solver_->impose_velocity([&](double x, double y) {
    const double yb = std::max(y, 0.0);
    return std::pair{-U * std::cosh(k * yb) * std::sin(k * x), U * std::sinh(k * yb) * std::cos(k * x)};
  });
}

void Flume::zero_gauges() {
  gauge_zero_.clear();
  std::vector<double> settled = gauge_elevations();  // offsets of "still" gauges (0) are all there is yet
  for (std::size_t k = 0; k < settled.size(); ++k) settled[k] += gauge_offset(k);
  gauge_zero_ = std::move(settled);
  if (absorption_) absorption_zero_ = surface_elevation(absorption_->gauge_x_m());
  runup_zero_.clear();
  for (const RunupSpec& r : spec_.runups) {
    const RunupSample at_rest = runup_sample(r);
    runup_zero_.push_back(at_rest.wet ? at_rest.height_m : 0.0);
  }
}

std::vector<double> Flume::probe_readings() const {
  std::vector<double> out;
  for (const ProbeSpec& p : spec_.probes) {
    const ProbeSample v = probe(solver_->fluid(), solver_->config().eos, spec_.kernel, smoothing_length(), p.x_m, p.y_m);
    out.push_back(v.u);
    out.push_back(v.v);
    out.push_back(v.p);
  }
  return out;
}

RunupSample Flume::runup_sample(const RunupSpec& r) const {
  return runup(solver_->fluid(), r.from.x, r.from.y, r.to.x, r.to.y, r.band_dx * spec_.spacing_m, spec_.spacing_m,
               still_level());
}

double Flume::runup_offset(std::size_t k) const { return zero_offset(spec_.runups[k].zero, runup_zero_, k); }

std::vector<double> Flume::runup_heights() const {
  std::vector<double> out;
  for (std::size_t k = 0; k < spec_.runups.size(); ++k) out.push_back(runup_sample(spec_.runups[k]).height_m - runup_offset(k));
  return out;
}

Flume::Energy Flume::energy() const {
  const auto& f = solver_->fluid();
  const double g = spec_.g_mps2();
  // Summed in id order so the value does not depend on the cell ordering of the moment.
  std::vector<std::uint32_t> by_id(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) by_id[f.id[i]] = static_cast<std::uint32_t>(i);
  const sph::TaitEOS& eos = solver_->config().eos;
  Energy e{0, 0, 0};
  for (std::uint32_t i : by_id) {
    e.kinetic += 0.5 * f.mass * (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
    e.potential += f.mass * g * f.y[i];
    e.elastic += f.mass * eos.elastic_energy(f.rho[i]);
  }
  return e;
}

}  // namespace flume
