// The tank's sections of a scene: [scene], [fluid], [resolution], [tank], [absorber], [initial_wave],
// [[obstacle]], [[gauge]], [[probe]], [output] (docs/scene-format.md).
#include <cstdio>
#include <numbers>

#include "io/presets.hpp"
#include "io/scene/reader.hpp"

namespace io::scene {

namespace {
double parse_gauge_x(const toml::node& n, const std::string& file, const std::string& key,
                     const std::optional<waves::LinearWave>& wave, std::string& text) {
  if (n.is_number()) {
    const double v = n.value<double>().value();
    if (!std::isfinite(v)) throw SceneError(file, line_of(n), key, "must be finite");
    text = std::to_string(v);
    return v;
  }
  if (!n.is_string()) throw SceneError(file, line_of(n), key, "must be metres (a number) or wavelengths (\"1.5L\")");
  text = n.as_string()->get();
  if (text.empty() || (text.back() != 'L' && text.back() != 'l'))
    throw SceneError(file, line_of(n), key, "= \"" + text + "\": a string must be a number of wavelengths like \"1.5L\"");
  double f = 0;
  try {
    std::size_t used = 0;
    f = std::stod(text.substr(0, text.size() - 1), &used);
    if (used != text.size() - 1 || !std::isfinite(f)) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw SceneError(file, line_of(n), key, "= \"" + text + "\" is not a number of wavelengths like \"1.5L\"");
  }
  if (!wave) throw SceneError(file, line_of(n), key, "wavelengths need a wavemaker with a period_s");
  return f * wave->wavelength_m;
}

// The lowest point of the bed (0 for a flat bed).
double bed_bottom_m(const flume::FlumeSpec& s) {
  double y = 0;
  for (const auto& p : s.bed) y = std::min(y, p.y);
  return y;
}

// Do segments ab and cd share a point? (Orientation tests; collinear overlaps count.)
bool segments_meet(flume::Point a, flume::Point b, flume::Point c, flume::Point d) {
  const auto cross = [](flume::Point o, flume::Point p, flume::Point q) { return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x); };
  const auto sign = [](double v) { return (v > 0) - (v < 0); };
  const auto within = [](flume::Point o, flume::Point p, flume::Point q) {  // q on the line op: inside its box?
    return std::min(o.x, p.x) <= q.x && q.x <= std::max(o.x, p.x) && std::min(o.y, p.y) <= q.y && q.y <= std::max(o.y, p.y);
  };
  const int d1 = sign(cross(a, b, c)), d2 = sign(cross(a, b, d)), d3 = sign(cross(c, d, a)), d4 = sign(cross(c, d, b));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(a, b, c)) || (d2 == 0 && within(a, b, d)) || (d3 == 0 && within(c, d, a)) ||
         (d4 == 0 && within(c, d, b));
}

// Why a polygon is not a solid body, or "" when it is one: a simple polygon (no repeated
// vertex, no two edges meeting but neighbours at their shared vertex) enclosing at least the
// area of one particle, dx^2.
std::string polygon_problem(const std::vector<flume::Point>& poly, double dx) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (std::hypot(poly[i].x - poly[j].x, poly[i].y - poly[j].y) < 1e-6 * dx)
        return "points " + std::to_string(i + 1) + " and " + std::to_string(j + 1) + " are the same (a repeated vertex)";
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      if (segments_meet(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]))
        return "edges " + std::to_string(i + 1) + "-" + std::to_string((i + 1) % n + 1) + " and " + std::to_string(j + 1) + "-" +
               std::to_string((j + 1) % n + 1) + " cross (a self-intersecting outline is not a body)";
    }
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % n];
    area2 += a.x * b.y - b.x * a.y;
  }
  if (std::abs(area2) / 2 < dx * dx)
    return "encloses " + shown(std::abs(area2) / 2) + " m^2, less than one particle's area (" + shown(dx * dx) + " m^2)";
  return "";
}

}  // namespace

void read_scene_section(Context& c, flume::FlumeSpec& s) {
  Reader scene = c.section("scene");
  s.name = scene.string("name", std::nullopt);
  s.duration_s = scene.number("duration_s", std::nullopt, 0, 1e6, true);
  c.duration_line = scene.line_of_key("duration_s");
  c.max_particle_steps = scene.number("max_particle_steps", c.max_particle_steps, 1, 1e18);
  s.preset = scene.string("preset", "thesis", preset_names());
  s.settle_s = scene.number("settle_s", s.settle_s, 0, 1e4);
  s.settle_timescale_s = scene.number("settle_timescale_s", s.settle_timescale_s, 0, 1e3, true);
  scene.finish();
}

void read_fluid(Context& c, flume::FlumeSpec& s) {
  Reader fluid = c.section("fluid");
  s.depth_m = fluid.number("depth_m", std::nullopt, 0, 1e3, true);
  s.density_kgpm3 = fluid.number("density_kgpm3", 1000.0, 0, 1e5, true);
  s.arrangement = fluid.string("arrangement", s.arrangement_name(), {"staggered", "square"}) == "square"
                      ? flume::FlumeSpec::Arrangement::Square
                      : flume::FlumeSpec::Arrangement::Staggered;
  if (const toml::node* cn = fluid.node("column_m")) {
    c.column_line = line_of(*cn);
    const toml::array* a = cn->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      fluid.fail("column_m", "must be [x_start_m, x_end_m], two numbers");
    const double x0 = (*a)[0].value<double>().value(), x1 = (*a)[1].value<double>().value();
    if (!std::isfinite(x0) || !std::isfinite(x1) || !(x0 >= 0) || !(x1 > x0))
      fluid.fail("column_m", "needs 0 <= x_start_m < x_end_m, finite");
    s.column_m = {x0, x1};
  }
  fluid.finish();
}

void read_resolution(Context& c, flume::FlumeSpec& s) {
  const std::string& file = c.file;
  Reader res = c.section("resolution");
  c.resolution_line = res.line();
  const bool by_count = res.has("particles_per_depth"), by_spacing = res.has("spacing_m");
  if (by_count == by_spacing)
    throw SceneError(file, res.line(), "resolution", "give exactly one of particles_per_depth and spacing_m");
  if (by_count) s.spacing_m = s.depth_m / static_cast<double>(res.integer("particles_per_depth", std::nullopt, 2, 100000));
  else s.spacing_m = res.number("spacing_m", std::nullopt, 0, s.depth_m / 2, true);
  s.smoothing_ratio = res.number("smoothing_ratio", s.smoothing_ratio, 0.5, 3.0);
  res.finish();
}

void read_tank(Context& c, flume::FlumeSpec& s) {
  const std::string& file = c.file;
  Reader tank = c.section("tank");
  s.length_m = tank.number("length_m", std::nullopt, 0, 1e5, true);
  s.wall_height_m = tank.number("wall_height_m", 1.5 * s.depth_m, 0, 1e4, true);
  if (s.wall_height_m <= s.depth_m) tank.fail("wall_height_m", "must be above the still-water depth");
  s.wall_spacing_ratio = tank.number("wall_spacing_ratio", s.wall_spacing_ratio, 0.2, 1.0);
  s.bed = tank.points("bed_m");
  for (std::size_t k = 1; k < s.bed.size(); ++k)
    if (s.bed[k].x <= s.bed[k - 1].x) tank.fail("bed_m", "bed points must have increasing x");
  for (const auto& p : s.bed)
    if (p.y >= s.depth_m) tank.fail("bed_m", "the bed must stay below the still-water level");
  tank.finish();
  if (s.column_m) {
    if (s.column_m->second > s.length_m)
      throw SceneError(file, c.column_line, "fluid.column_m", "the column must end inside the tank (length_m = " +
                       std::to_string(s.length_m) + " m)");
    if (s.column_m->second - s.column_m->first < 2 * s.spacing_m)
      throw SceneError(file, c.column_line, "fluid.column_m", "the column must be at least two particle spacings wide");
  }
  if (const double travel = s.paddle_travel_m(); travel > 0.25 * s.length_m) {
    const auto& w = s.wavemaker;
    if (!w.trajectory_csv.empty()) {
      // Name the sample: the record's row and time (before the scene's offset).
      std::size_t k = 0;
      for (std::size_t j = 0; j < w.trajectory_x.size(); ++j)
        if (std::abs(w.trajectory_x[j]) > std::abs(w.trajectory_x[k])) k = j;
      throw SceneError(file, c.trajectory_line, "wavemaker.trajectory_csv",
                       "the paddle reaches x = " + shown(w.trajectory_x[k]) + " m (data row " + std::to_string(k + 1) +
                           ", record time " + shown(w.trajectory_t[k] + w.trajectory_time_offset_s) +
                           " s" + (w.trajectory_start_position_m ? ", after start_position_m's shift" : "") +
                           "): more than a quarter of the tank length from x = 0 (the paddle's travel is limited to " +
                           shown(0.25 * s.length_m) + " m)");
    }
    const bool solitary = w.signal == flume::WavemakerSpec::Signal::Solitary;
    throw SceneError(file, solitary ? c.trajectory_line : c.wavemaker_line, solitary ? "wavemaker.height_m" : "wavemaker.stroke_m",
                     "the paddle travel (" + std::to_string(travel) +
                     " m) exceeds a quarter of the tank length");
  }
  c.tank_line = tank.line();
}

void read_absorber(Context& c, flume::FlumeSpec& s) {
  const std::string& file = c.file;
  Reader& top = c.top;
  if (const toml::table* at = top.table("absorber")) {
    Reader ab(*at, "absorber", file, line_of(*at));
    const std::vector<std::string> types(std::begin(flume::AbsorberSpec::names), std::end(flume::AbsorberSpec::names));
    const std::string type = ab.string("type", std::nullopt, types);
    s.absorber.type = static_cast<flume::AbsorberSpec::Type>(std::find(types.begin(), types.end(), type) - types.begin());
    if (s.absorber.is_structure()) {
      s.absorber.length_m = ab.number("length_m", std::nullopt, 0, 0.9 * s.length_m, true);
      s.absorber.spacing = static_cast<int>(ab.integer("spacing", 3, 2, 100));
      s.absorber.start_m = ab.number("start_m", s.length_m - s.absorber.length_m, 0.1 * s.length_m, s.length_m);
      if (s.absorber.start_m + s.absorber.length_m > s.length_m * (1 + 1e-12))
        ab.fail("length_m", "the structure zone [start_m, start_m + length_m] must end inside the tank (at most " +
                                std::to_string(s.length_m) + " m)");
    }
    if (s.absorber.type == flume::AbsorberSpec::Type::Sponge) {
      s.absorber.length_m = ab.number("length_m", std::nullopt, 0, 0.5 * s.length_m, true);
      const double w = s.wavemaker.period_s > 0 ? 2.0 * std::numbers::pi / s.wavemaker.period_s : 0.0;
      s.absorber.strength_per_s = ab.number("strength_per_s", w > 0 ? std::optional<double>(2.0 * w) : std::nullopt, 0, 1e4, true);
    }
    ab.finish();
  }
}

void read_initial_wave(Context& c, flume::FlumeSpec& s) {
  const toml::table* t = c.top.table("initial_wave");
  if (!t) return;
  Reader iw(*t, "initial_wave", c.file, line_of(*t));
  iw.string("type", std::nullopt, {"standing"});
  s.initial_wave.type = flume::InitialWaveSpec::Type::Standing;
  s.initial_wave.mode = static_cast<int>(iw.integer("mode", 1, 1, 1000));
  s.initial_wave.amplitude_m = iw.number("amplitude_m", std::nullopt, 0, 0.5 * s.depth_m, true);
  for (const auto& p : s.bed)
    if (p.y != 0.0) iw.fail("type", "a standing wave needs a flat bed at y = 0 (tank.bed_m is not flat)");
  if (s.column_m) iw.fail("type", "a standing wave fills the whole basin: remove fluid.column_m");
  const double wavelength = 2.0 * s.length_m / s.initial_wave.mode;
  if (wavelength < 8 * s.spacing_m)
    iw.fail("mode", "mode " + std::to_string(s.initial_wave.mode) + " has a wavelength of " + std::to_string(wavelength) +
                        " m, under 8 particle spacings (" + std::to_string(8 * s.spacing_m) + " m)");
  iw.finish();
}

void read_obstacles(Context& c, flume::FlumeSpec& s) {
  const std::string& file = c.file;
  Reader& top = c.top;
  if (const toml::node* on = top.node("obstacle")) {
    const toml::array* arr = on->as_array();
    // An empty array (--set obstacle=[]) removes the scene's obstacles: the empty flume.
    if (!arr || (!arr->empty() && !arr->is_array_of_tables()))
      throw SceneError(file, line_of(*on), "obstacle", "must be [[obstacle]] tables");
    int idx = 0;
    for (const toml::node& e : *arr) {
      Reader o(*e.as_table(), "obstacle[" + std::to_string(idx) + "]", file, line_of(e));
      flume::ObstacleSpec ob;
      ob.name = o.string("name", "obstacle" + std::to_string(idx));
      if (o.has("polygon_m")) {
        ob.polygon = o.points("polygon_m");
        for (const char* k : {"x_m", "width_m", "height_m"})
          if (e.as_table()->contains(k)) o.fail(k, "cannot be combined with polygon_m");
        if (ob.polygon.size() < 3) o.fail("polygon_m", "needs at least three points");
      } else {
        const double x = o.number("x_m", std::nullopt), w = o.number("width_m", std::nullopt, 0, inf, true);
        const double hgt = o.number("height_m", std::nullopt, 0, inf, true);
        // A rectangle standing on the bed: sunk 2 dx into it so no water fits underneath.
        const double base = std::min(0.0, std::min(
            s.bed.empty() ? 0.0 : s.bed.front().y, s.bed.empty() ? 0.0 : s.bed.back().y)) - 2 * s.spacing_m;
        ob.polygon = {{x, base}, {x + w, base}, {x + w, hgt}, {x, hgt}};
      }
      const std::string where = o.full(o.has("polygon_m") ? "polygon_m" : "x_m");
      // Down to the bed's wall layers (a rectangle stands sunk 2 dx into the bed).
      const double floor_m = bed_bottom_m(s) - 4 * s.spacing_m;
      for (const auto& p : ob.polygon)
        if (p.x <= 0 || p.x >= s.length_m || p.y >= s.wall_height_m || p.y < floor_m)
          throw SceneError(file, o.line(), where,
                           "the obstacle must lie inside the tank (0 < x < length_m, from " + shown(floor_m) +
                               " m, four spacings under the bed's lowest point, to below wall_height_m)");
      const char* shape_key = o.has("polygon_m") ? "polygon_m" : "x_m";
      if (const std::string why = polygon_problem(ob.polygon, s.spacing_m); !why.empty())
        o.fail(shape_key, "is not a solid body: " + why);
      double minx = inf, maxx = -inf;
      for (const auto& p : ob.polygon) { minx = std::min(minx, p.x); maxx = std::max(maxx, p.x); }
      if (maxx - minx < 2 * s.spacing_m)
        throw SceneError(file, o.line(), o.full("width_m"), "the obstacle is narrower than two particle spacings");
      if (const double reach = s.paddle_travel_m() + 2 * s.spacing_m; minx <= reach)
        o.fail(shape_key, "the obstacle reaches into the paddle's travel (x <= " + shown(reach) +
                              " m: half the stroke and two spacings)");
      for (const auto& prev : s.obstacles) {
        double pminx = inf, pmaxx = -inf;
        for (const auto& p : prev.polygon) { pminx = std::min(pminx, p.x); pmaxx = std::max(pmaxx, p.x); }
        if (minx < pmaxx + s.spacing_m && pminx < maxx + s.spacing_m)
          throw SceneError(file, o.line(), o.full("x_m"), "overlaps obstacle \"" + prev.name + "\"");
      }
      o.finish();
      s.obstacles.push_back(ob);
      ++idx;
    }
  }
}

void read_gauges_and_probes(Context& c, flume::FlumeSpec& s) {
  const std::string& file = c.file;
  Reader& top = c.top;
  const auto& wave = c.wave;
  auto read_list = [&](const char* key, auto&& fn) {
    if (const toml::node* n = top.node(key)) {
      const toml::array* arr = n->as_array();
      if (!arr || !arr->is_array_of_tables())
        throw SceneError(file, line_of(*n), key, std::string("must be [[") + key + "] tables");
      int idx = 0;
      for (const toml::node& e : *arr) {
        Reader r(*e.as_table(), std::string(key) + "[" + std::to_string(idx) + "]", file, line_of(e));
        fn(r, idx++);
        r.finish();
      }
    }
  };
  // A column name of the instrument's CSV: `prefix` and its number by default, no commas, quotes
  // or spaces, and (given `taken`) not one the same CSV already has.
  auto column_name = [](Reader& r, const std::string& prefix, int idx, const std::string& what,
                        std::set<std::string>* taken) {
    const std::string name = r.string("name", prefix + std::to_string(idx + 1));
    if (name.empty() || name.find_first_of(",\"\n ") != std::string::npos)
      r.fail("name", "a " + what + " name must be non-empty without commas, quotes or spaces");
    if (taken && !taken->insert(name).second) r.fail("name", "duplicate " + what + " name \"" + name + "\"");
    return name;
  };
  std::set<std::string> names, runup_names;
  read_list("gauge", [&](Reader& r, int idx) {
    flume::GaugeSpec g;
    g.name = column_name(r, "g", idx, "gauge", &names);
    const toml::node* xn = r.node("x");
    if (!xn) throw SceneError(file, r.line(), r.full("x"), "is required: metres, or wavelengths like \"1.5L\"");
    g.x_m = parse_gauge_x(*xn, file, r.full("x"), wave, g.x_text);
    if (g.x_m <= 0 || g.x_m >= s.length_m)
      r.fail("x", "gauge at x = " + std::to_string(g.x_m) + " m lies outside the tank (0, " + std::to_string(s.length_m) + ")");
    const std::string zero = r.string("zero", "settled", {"settled", "still", "none"});
    g.zero = zero == "still" ? flume::GaugeSpec::Zero::Still : zero == "none" ? flume::GaugeSpec::Zero::None : flume::GaugeSpec::Zero::Settled;
    s.gauges.push_back(g);
  });
  read_list("runup", [&](Reader& r, int idx) {
    flume::RunupSpec u;
    u.name = column_name(r, "r", idx, "run-up gauge", &runup_names);
    if (!r.node("line_m")) r.fail("line_m", "is required: [[x, y] low on the slope, [x, y] higher up] in metres");
    const std::vector<flume::Point> line = r.points("line_m");
    if (line.size() != 2) r.fail("line_m", "must be two points, [[x, y] low on the slope, [x, y] higher up]");
    u.from = line[0];
    u.to = line[1];
    if (!(u.to.y > u.from.y)) r.fail("line_m", "its second point must lie higher than its first (the line runs up the slope)");
    for (const flume::Point& q : line)
      if (q.x < 0 || q.x > s.length_m || q.y > s.wall_height_m)
        r.fail("line_m", "point (" + std::to_string(q.x) + ", " + std::to_string(q.y) + ") m lies outside the tank (x in [0, " +
                             std::to_string(s.length_m) + "], y up to the walls' " + std::to_string(s.wall_height_m) + ")");
    u.band_dx = r.number("band_dx", u.band_dx, 0, 10, true);
    const std::string zero = r.string("zero", "settled", {"settled", "still", "none"});
    u.zero = zero == "still" ? flume::GaugeSpec::Zero::Still : zero == "none" ? flume::GaugeSpec::Zero::None : flume::GaugeSpec::Zero::Settled;
    s.runups.push_back(u);
  });
  read_list("probe", [&](Reader& r, int idx) {
    flume::ProbeSpec p;
    p.name = column_name(r, "p", idx, "probe", nullptr);
    p.x_m = r.number("x_m", std::nullopt, 0, s.length_m, true);
    p.y_m = r.number("y_m", std::nullopt, -inf, s.wall_height_m);
    s.probes.push_back(p);
  });
}

void read_output(Context& c, flume::FlumeSpec& s) {
  const std::string& file = c.file;
  Reader& top = c.top;
  if (const toml::table* ot = top.table("output")) {
    Reader o(*ot, "output", file, line_of(*ot));
    s.output.gauge_interval_s = o.number("gauge_interval_s", s.output.gauge_interval_s, 0, s.duration_s, true);
    s.output.energy_interval_s = o.number("energy_interval_s", s.output.energy_interval_s, 0, s.duration_s, true);
    s.output.frame_interval_s = o.number("frame_interval_s", s.output.frame_interval_s, 0, 1e6);
    s.output.checkpoint_interval_s = o.number("checkpoint_interval_s", s.output.checkpoint_interval_s, 0, 1e6);
    // A sampling clock finer than a thousand of the smallest steps the solver accepts would
    // force steps it must take for a collapse: refused here as the bad value it is.
    const double finest = 1000 * s.time_step.min_dt_s;
    for (const auto& [key, v] : {std::pair{"gauge_interval_s", s.output.gauge_interval_s},
                                 std::pair{"energy_interval_s", s.output.energy_interval_s},
                                 std::pair{"frame_interval_s", s.output.frame_interval_s},
                                 std::pair{"checkpoint_interval_s", s.output.checkpoint_interval_s}})
      if (v > 0 && v < finest)
        o.fail(key, "= " + shown(v) + " s is finer than 1000 x physics.time_step.min_dt_s (" + shown(finest) +
                        " s): no sampling interval of a run is that short");
    o.finish();
  }
  top.finish();
}

}  // namespace io::scene
