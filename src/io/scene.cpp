#include "io/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "waves/dispersion.hpp"
#include "waves/wavemaker.hpp"

namespace io {

SceneError::SceneError(const std::string& f, long l, const std::string& k, const std::string& m)
    : std::runtime_error(f + ":" + std::to_string(l) + ": " + (k.empty() ? "" : "key '" + k + "': ") + m),
      file(f), key(k), line(l) {}

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t max_particles = 20'000'000;  // beyond this the run would not fit in memory

long line_of(const toml::node& n) { return static_cast<long>(n.source().begin.line); }

// Reads one table with a fixed set of keys. Every key read is marked; finish() rejects the rest.
class Reader {
 public:
  Reader(const toml::table& t, std::string path, const std::string& file, long line)
      : t_(t), path_(std::move(path)), file_(file), line_(line) {}

  std::string full(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  [[noreturn]] void fail(const std::string& k, const std::string& msg) const {
    const toml::node* n = t_.get(k);
    throw SceneError(file_, n ? line_of(*n) : line_, full(k), msg);
  }
  bool has(const std::string& k) { seen_.insert(k); return t_.contains(k); }
  const toml::node* node(const std::string& k) { seen_.insert(k); return t_.get(k); }

  double number(const std::string& k, std::optional<double> def, double lo = -inf, double hi = inf,
                bool lo_open = false) {
    const toml::node* n = node(k);
    if (!n) {
      if (!def) throw SceneError(file_, line_, full(k), "is required but missing");
      return *def;
    }
    if (!n->is_number()) fail(k, std::string("must be a number, got ") + type_name(*n));
    const double v = n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
    if (!std::isfinite(v)) fail(k, "must be finite");
    if (v < lo || (lo_open && v == lo) || v > hi) {
      std::ostringstream s;
      s << "= " << v << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
      fail(k, s.str());
    }
    return v;
  }
  std::optional<double> optional_number(const std::string& k, double lo = -inf, double hi = inf, bool lo_open = false) {
    if (!t_.contains(k)) { seen_.insert(k); return std::nullopt; }
    return number(k, std::nullopt, lo, hi, lo_open);
  }
  long integer(const std::string& k, std::optional<long> def, long lo, long hi) {
    const toml::node* n = node(k);
    if (!n) {
      if (!def) throw SceneError(file_, line_, full(k), "is required but missing");
      return *def;
    }
    if (!n->is_integer()) fail(k, std::string("must be an integer, got ") + type_name(*n));
    const long v = static_cast<long>(n->as_integer()->get());
    if (v < lo || v > hi) fail(k, "= " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::string string(const std::string& k, std::optional<std::string> def,
                     const std::vector<std::string>& allowed = {}) {
    const toml::node* n = node(k);
    if (!n) {
      if (!def) throw SceneError(file_, line_, full(k), "is required but missing");
      return *def;
    }
    if (!n->is_string()) fail(k, std::string("must be a string, got ") + type_name(*n));
    std::string v = n->as_string()->get();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
      fail(k, "= \"" + v + "\" is not one of " + list);
    }
    return v;
  }
  std::vector<flume::Point> points(const std::string& k) {
    const toml::node* n = node(k);
    std::vector<flume::Point> out;
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(k, "must be an array of [x, y] pairs in metres");
    for (const toml::node& e : *a) {
      const toml::array* p = e.as_array();
      if (!p || p->size() != 2 || !(*p)[0].is_number() || !(*p)[1].is_number())
        throw SceneError(file_, line_of(e), full(k), "each point must be [x_m, y_m]");
      const double x = (*p)[0].value<double>().value(), y = (*p)[1].value<double>().value();
      if (!std::isfinite(x) || !std::isfinite(y)) throw SceneError(file_, line_of(e), full(k), "points must be finite");
      out.push_back({x, y});
    }
    return out;
  }
  std::vector<std::string> strings(const std::string& k) {
    const toml::node* n = node(k);
    std::vector<std::string> out;
    const toml::array* a = n ? n->as_array() : nullptr;
    if (n && !a) fail(k, "must be an array of strings");
    if (a)
      for (const toml::node& e : *a) {
        if (!e.is_string()) throw SceneError(file_, line_of(e), full(k), "must be an array of strings");
        out.push_back(e.as_string()->get());
      }
    return out;
  }
  const toml::table* table(const std::string& k) {
    const toml::node* n = node(k);
    if (n && !n->is_table()) fail(k, "must be a table");
    return n ? n->as_table() : nullptr;
  }
  void finish() const {
    for (auto&& [k, v] : t_)
      if (!seen_.count(std::string(k.str())))
        throw SceneError(file_, static_cast<long>(k.source().begin.line ? k.source().begin.line : v.source().begin.line),
                         full(std::string(k.str())), "unknown key");
  }
  long line() const { return line_; }
  long line_of_key(const std::string& k) const { const toml::node* n = t_.get(k); return n ? line_of(*n) : line_; }
  const std::string& file() const { return file_; }

 private:
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }
  const toml::table& t_;
  std::string path_, file_;
  long line_;
  std::set<std::string> seen_;
};

Reader sub(Reader& parent, const std::string& k, const toml::table& t) {
  return Reader(t, parent.full(k), parent.file(), line_of(t));
}

// toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable when it asks whether one of the code
// points U+00A1-U+0499, U+2C5E-U+2FFF, U+3001-U+3057 or U+FB26-U+FEFE is whitespace (a stray
// accented letter after a value is enough): undefined behaviour, found by `make fuzz` (the
// ranges measured by calling its classifier on every code point). TOML allows non-ASCII text
// only inside strings and comments, so such text elsewhere is refused here, with its line,
// before toml++ sees it.
void refuse_bare_non_ascii(const std::string& text, const std::string& file, long first_line) {
  enum class In { plain, comment, basic, literal, ml_basic, ml_literal } in = In::plain;
  long line = first_line;
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      if (in == In::comment || in == In::basic || in == In::literal) in = In::plain;
      continue;
    }
    switch (in) {
      case In::plain:
        if (c >= 0x80) throw SceneError(file, line, "", "TOML syntax: a non-ASCII character outside a string or comment");
        if (c == '#') in = In::comment;
        else if (c == '"') { if (text.compare(i, 3, "\"\"\"") == 0) { in = In::ml_basic; i += 2; } else in = In::basic; }
        else if (c == '\'') { if (text.compare(i, 3, "'''") == 0) { in = In::ml_literal; i += 2; } else in = In::literal; }
        break;
      case In::comment: break;
      case In::basic:
        if (c == '\\') { if (i + 1 < n && text[i + 1] != '\n') ++i; }
        else if (c == '"') in = In::plain;
        break;
      case In::literal: if (c == '\'') in = In::plain; break;
      case In::ml_basic:
        if (c == '\\') { if (i + 1 < n && text[i + 1] != '\n') ++i; }
        else if (text.compare(i, 3, "\"\"\"") == 0) { in = In::plain; i += 2; }
        break;
      case In::ml_literal: if (text.compare(i, 3, "'''") == 0) { in = In::plain; i += 2; } break;
    }
  }
}

// toml::parse behind that guard; a syntax error becomes a SceneError at its line. The text is
// first parsed with every non-ASCII byte replaced by 'a', so toml++ never meets one while
// scanning a malformed token (it classifies the characters of a bad value before reporting it:
// found by `make fuzz`); only a document that is valid TOML that way, and has its non-ASCII
// text only in strings and comments, is parsed as written.
toml::table parse_toml(const std::string& text, const std::string& file, const std::string& key = "") {
  auto fail = [&](const toml::parse_error& e) {
    return SceneError(file, key.empty() ? static_cast<long>(e.source().begin.line) : 0, key,
                      "TOML syntax: " + std::string(e.description()));
  };
  std::string ascii = text;
  bool has_non_ascii = false;
  for (char& c : ascii)
    if (static_cast<unsigned char>(c) >= 0x80) { c = 'a'; has_non_ascii = true; }
  if (has_non_ascii) {
    try {
      (void)toml::parse(ascii, file);
    } catch (const toml::parse_error& e) {
      throw fail(e);
    }
    refuse_bare_non_ascii(text, file, key.empty() ? 1 : 0);
  }
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw fail(e);
  }
}

void apply_override(toml::table& root, const std::string& ov, const std::string& file) {
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(file, 0, ov, "--set expects section.key=value");
  const std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = parse_toml("v = " + value, file, path);
  } catch (const SceneError&) {
    // A bare word is taken as a string, so --set wavemaker.type=piston works.
    try { parsed = parse_toml("v = \"" + value + "\"", file, path); } catch (const SceneError& e) {
      const std::string what = e.what(), tag = "TOML syntax: ";
      const auto k = what.find(tag);
      throw SceneError(file, 0, path, "--set value is not a TOML value: " + (k == std::string::npos ? what : what.substr(k + tag.size())));
    }
  }
  toml::table* t = &root;
  std::string rest = path;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    std::string part = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    // "obstacle[0]" names the first table of an array of tables ([[obstacle]]).
    if (const auto br = part.find('['); br != std::string::npos && part.back() == ']') {
      const std::string name = part.substr(0, br), index = part.substr(br + 1, part.size() - br - 2);
      toml::array* arr = t->get(name) ? t->get(name)->as_array() : nullptr;
      std::size_t i = 0;
      try { i = std::stoul(index); } catch (const std::exception&) {
        throw SceneError(file, 0, path, "--set index [" + index + "] is not a number");
      }
      if (!arr || !arr->is_array_of_tables() || i >= arr->size())
        throw SceneError(file, 0, path, "--set path names no [[" + name + "]] table number " + index);
      t = arr->get(i)->as_table();
      continue;
    }
    toml::node* n = t->get(part);
    if (!n) { t->insert(part, toml::table{}); n = t->get(part); }
    if (!n->is_table()) throw SceneError(file, 0, path, "--set path does not name a table");
    t = n->as_table();
  }
  t->insert_or_assign(rest, *parsed.get("v"));
}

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
    if (used != text.size() - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw SceneError(file, line_of(n), key, "= \"" + text + "\" is not a number of wavelengths like \"1.5L\"");
  }
  if (!wave) throw SceneError(file, line_of(n), key, "wavelengths need a wavemaker with a period_s");
  return f * wave->wavelength_m;
}

std::vector<std::pair<double, double>> read_trajectory(const std::string& csv, const std::string& file,
                                                        long line, const std::string& key) {
  // A regular file of sensible size: a device (/dev/zero) or a huge file is refused, not read.
  constexpr std::uintmax_t max_bytes = 64u << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(csv, ec))
    throw SceneError(file, line, key, "trajectory file " + csv + (std::filesystem::exists(csv, ec) ? " is not a regular file" : " does not exist"));
  if (std::filesystem::file_size(csv, ec) > max_bytes)
    throw SceneError(file, line, key, "trajectory file " + csv + " is larger than 64 MB");
  std::ifstream in(csv);
  if (!in) throw SceneError(file, line, key, "cannot open trajectory file " + csv);
  std::vector<std::pair<double, double>> rows;
  std::string s;
  long ln = 0;
  bool header_seen = false;
  while (std::getline(in, s)) {
    ++ln;
    if (s.empty() || s[0] == '#') continue;
    std::replace(s.begin(), s.end(), ',', ' ');
    std::istringstream is(s);
    double t, x;
    if (!(is >> t >> x)) {
      if (rows.empty() && !header_seen) { header_seen = true; continue; }  // one header line
      throw SceneError(file, line, key, csv + ":" + std::to_string(ln) + ": expected two numbers t, x");
    }
    if (!std::isfinite(t) || !std::isfinite(x))
      throw SceneError(file, line, key, csv + ":" + std::to_string(ln) + ": non-finite value");
    if (!rows.empty() && t <= rows.back().first)
      throw SceneError(file, line, key, csv + ":" + std::to_string(ln) + ": times must increase");
    rows.emplace_back(t, x);
  }
  if (rows.size() < 2) throw SceneError(file, line, key, csv + " needs at least two rows of t, x");
  return rows;
}

const std::vector<std::string> known_effects{"artificial_viscosity", "laminar_viscosity", "density_diffusion",
                                             "gravity", "lennard_jones_wall", "dummy_particle_walls", "particle_shifting", "energy"};
// A preset is the default of every physics choice; a scene's own keys override each one.
struct Preset {
  std::vector<std::string> effects;
  std::string kernel, arrangement;
  double smoothing_ratio, av_alpha;
};
// "thesis": the thesis's scheme (README "The thesis preset"). "modern": the combination that
// measures best in the wave-decay study (README "The modern preset").
const std::map<std::string, Preset> presets{
    {"thesis", {{"artificial_viscosity", "gravity", "lennard_jones_wall"}, "cubic_spline", "staggered", 1.2, 0.1}},
    {"modern", {{"laminar_viscosity", "density_diffusion", "gravity", "dummy_particle_walls"}, "wendland_c2", "square", 2.0, 0.01}}};

}  // namespace

flume::FlumeSpec parse_scene(const std::string& text, const std::string& file,
                             const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, file);
  for (const auto& ov : overrides) apply_override(root, ov, file);

  flume::FlumeSpec s;
  s.source = file;
  Reader top(root, "", file, 1);
  // A required section: its reader, or an error naming the section.
  const auto section = [&](const std::string& k) {
    const toml::table* t = top.table(k);
    if (!t) throw SceneError(file, 1, k, "section [" + k + "] is required");
    return Reader(*t, k, file, line_of(*t));
  };

  // [scene]
  Reader scene = section("scene");
  s.name = scene.string("name", std::nullopt);
  s.duration_s = scene.number("duration_s", std::nullopt, 0, 1e6, true);
  s.preset = scene.string("preset", "thesis", {"thesis", "modern"});
  const Preset& preset = presets.at(s.preset);
  s.av_alpha = preset.av_alpha;
  s.settle_s = scene.number("settle_s", s.settle_s, 0, 1e4);
  s.settle_timescale_s = scene.number("settle_timescale_s", s.settle_timescale_s, 0, 1e3, true);
  scene.finish();

  // [fluid]
  Reader fluid = section("fluid");
  s.depth_m = fluid.number("depth_m", std::nullopt, 0, 1e3, true);
  s.density_kgpm3 = fluid.number("density_kgpm3", 1000.0, 0, 1e5, true);
  s.arrangement = fluid.string("arrangement", preset.arrangement, {"staggered", "square"});
  long column_line = 0;
  if (const toml::node* c = fluid.node("column_m")) {
    column_line = line_of(*c);
    const toml::array* a = c->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      fluid.fail("column_m", "must be [x_start_m, x_end_m], two numbers");
    const double x0 = (*a)[0].value<double>().value(), x1 = (*a)[1].value<double>().value();
    if (!std::isfinite(x0) || !std::isfinite(x1) || !(x0 >= 0) || !(x1 > x0))
      fluid.fail("column_m", "needs 0 <= x_start_m < x_end_m, finite");
    s.column_m = {x0, x1};
  }
  fluid.finish();

  // [resolution]
  Reader res = section("resolution");
  const bool by_count = res.has("particles_per_depth"), by_spacing = res.has("spacing_m");
  if (by_count == by_spacing)
    throw SceneError(file, res.line(), "resolution", "give exactly one of particles_per_depth and spacing_m");
  if (by_count) s.spacing_m = s.depth_m / static_cast<double>(res.integer("particles_per_depth", std::nullopt, 2, 100000));
  else s.spacing_m = res.number("spacing_m", std::nullopt, 0, s.depth_m / 2, true);
  s.smoothing_ratio = res.number("smoothing_ratio", preset.smoothing_ratio, 0.5, 3.0);
  res.finish();

  // [wavemaker] (optional; none means a fixed wall at x = 0)
  std::optional<waves::LinearWave> wave;
  long wm_line = 0;
  if (const toml::table* wt = top.table("wavemaker")) {
    Reader wm(*wt, "wavemaker", file, line_of(*wt));
    wm_line = wm.line();
    const std::string type = wm.string("type", std::nullopt, {"piston", "none"});
    if (type == "piston") {
      auto& w = s.wavemaker;
      w.type = flume::WavemakerSpec::Type::Piston;
      if (wm.has("trajectory_csv")) {
        std::string csv = wm.string("trajectory_csv", std::nullopt);
        namespace fs = std::filesystem;
        if (fs::path(csv).is_relative()) csv = (fs::path(file).parent_path() / csv).string();
        for (const char* k : {"stroke_m", "height_m", "ramp_periods"})
          if (wt->contains(k)) wm.fail(k, "cannot be combined with trajectory_csv");
        const auto rows = read_trajectory(csv, file, wm.line_of_key("trajectory_csv"), "wavemaker.trajectory_csv");
        w.trajectory_csv = csv;
        for (const auto& [t, x] : rows) { w.trajectory_t.push_back(t); w.trajectory_x.push_back(x); }
        w.period_s = wm.number("period_s", 0.0, 0, 1e4);  // optional: for "L" gauges and reporting
      } else if (wm.string("signal", "regular", {"regular", "multisine"}) == "multisine") {
        // A periodic broadband signal (waves::piston_multisine); no single period.
        w.signal = flume::WavemakerSpec::Signal::Multisine;
        for (const char* k : {"period_s", "stroke_m", "ramp_periods"})
          if (wt->contains(k)) wm.fail(k, "a multisine signal takes repeat_s, min_frequency_hz, max_frequency_hz, height_m and ramp_s");
        w.repeat_s = wm.number("repeat_s", std::nullopt, 0, 1e4, true);
        const double f_min = wm.number("min_frequency_hz", std::nullopt, 0, 100, true);
        const double f_max = wm.number("max_frequency_hz", std::nullopt, f_min, 100);
        w.height_m = wm.number("height_m", std::nullopt, 0, s.depth_m, true);
        std::vector<waves::MultisineComponent> comps;
        try {
          comps = waves::piston_multisine(s.depth_m, w.repeat_s, f_min, f_max, *w.height_m);
        } catch (const std::invalid_argument& e) {
          wm.fail("max_frequency_hz", e.what());
        }
        w.stroke_m = 0;
        for (const auto& c : comps) {
          w.components.push_back({1.0 / c.frequency_hz, c.stroke_m, c.phase_rad, c.height_m});
          w.stroke_m += c.stroke_m;  // bounds the excursion
        }
        w.ramp_s = wm.number("ramp_s", 2.0 / f_min, 0, 1e4);
      } else {
        w.period_s = wm.number("period_s", std::nullopt, 0, 1e4, true);
        const bool has_stroke = wm.has("stroke_m"), has_height = wm.has("height_m");
        if (has_stroke == has_height)
          throw SceneError(file, wm.line(), "wavemaker", "give exactly one of stroke_m and height_m");
        w.ramp_periods = wm.number("ramp_periods", 2.0, 0, 1e3);
        if (w.period_s > 0) wave = waves::dispersion(s.depth_m, w.period_s);
        if (has_stroke) {
          w.stroke_m = wm.number("stroke_m", std::nullopt, 0, inf, true);
        } else {
          w.height_m = wm.number("height_m", std::nullopt, 0, s.depth_m, true);
          w.stroke_m = *w.height_m / waves::piston_height_over_stroke(wave->kh);
        }
      }
      if (w.period_s > 0 && !wave) wave = waves::dispersion(s.depth_m, w.period_s);
    } else {
      for (auto&& [k, v] : *wt)
        if (k.str() != "type") wm.fail(std::string(k.str()), "a wavemaker of type \"none\" takes no other keys");
    }
    wm.finish();
  }

  // [tank]
  Reader tank = section("tank");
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
      throw SceneError(file, column_line, "fluid.column_m", "the column must end inside the tank (length_m = " +
                       std::to_string(s.length_m) + " m)");
    if (s.column_m->second - s.column_m->first < 2 * s.spacing_m)
      throw SceneError(file, column_line, "fluid.column_m", "the column must be at least two particle spacings wide");
  }
  if (s.wavemaker.type == flume::WavemakerSpec::Type::Piston) {
    double travel = 0.5 * s.wavemaker.stroke_m;
    for (double x : s.wavemaker.trajectory_x) travel = std::max(travel, std::abs(x));
    if (travel > 0.25 * s.length_m)
      throw SceneError(file, wm_line, "wavemaker.stroke_m", "the paddle travel (" + std::to_string(travel) +
                       " m) exceeds a quarter of the tank length");
  }
  const double cells = (s.length_m / s.spacing_m) * (s.wall_height_m / s.spacing_m);
  if (cells > static_cast<double>(max_particles))
    throw SceneError(file, res.line(), "resolution", "about " + std::to_string(static_cast<long>(cells)) +
                     " particles would not fit in memory (limit " + std::to_string(max_particles) + ")");

  // [absorber] (optional)
  if (const toml::table* at = top.table("absorber")) {
    Reader ab(*at, "absorber", file, line_of(*at));
    s.absorber.type = ab.string("type", std::nullopt, {"none", "sponge", "vertical_plates", "horizontal_plates", "lattice"});
    if (s.absorber.is_structure()) {
      s.absorber.length_m = ab.number("length_m", std::nullopt, 0, 0.9 * s.length_m, true);
      s.absorber.spacing = static_cast<int>(ab.integer("spacing", 3, 2, 100));
      s.absorber.start_m = ab.number("start_m", s.length_m - s.absorber.length_m, 0.1 * s.length_m, s.length_m);
      if (s.absorber.start_m + s.absorber.length_m > s.length_m * (1 + 1e-12))
        ab.fail("length_m", "the structure zone [start_m, start_m + length_m] must end inside the tank (at most " +
                                std::to_string(s.length_m) + " m)");
    }
    if (s.absorber.type == "sponge") {
      s.absorber.length_m = ab.number("length_m", std::nullopt, 0, 0.5 * s.length_m, true);
      const double w = s.wavemaker.period_s > 0 ? 2.0 * 3.141592653589793 / s.wavemaker.period_s : 0.0;
      s.absorber.strength_per_s = ab.number("strength_per_s", w > 0 ? std::optional<double>(2.0 * w) : std::nullopt, 0, 1e4, true);
    }
    ab.finish();
  }

  // [[obstacle]]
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
      for (const auto& p : ob.polygon)
        if (p.x <= 0 || p.x >= s.length_m || p.y >= s.wall_height_m)
          throw SceneError(file, o.line(), o.full(o.has("polygon_m") ? "polygon_m" : "x_m"),
                           "the obstacle must lie inside the tank (0 < x < length_m, below wall_height_m)");
      double minx = inf, maxx = -inf;
      for (const auto& p : ob.polygon) { minx = std::min(minx, p.x); maxx = std::max(maxx, p.x); }
      if (maxx - minx < 2 * s.spacing_m)
        throw SceneError(file, o.line(), o.full("width_m"), "the obstacle is narrower than two particle spacings");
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

  // [[gauge]] and [[probe]]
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
  std::set<std::string> names;
  read_list("gauge", [&](Reader& r, int idx) {
    flume::GaugeSpec g;
    g.name = r.string("name", "g" + std::to_string(idx + 1));
    if (g.name.empty() || g.name.find_first_of(",\"\n ") != std::string::npos)
      r.fail("name", "a gauge name must be non-empty without commas, quotes or spaces");
    if (!names.insert(g.name).second) r.fail("name", "duplicate gauge name \"" + g.name + "\"");
    const toml::node* xn = r.node("x");
    if (!xn) throw SceneError(file, r.line(), r.full("x"), "is required: metres, or wavelengths like \"1.5L\"");
    g.x_m = parse_gauge_x(*xn, file, r.full("x"), wave, g.x_text);
    if (g.x_m <= 0 || g.x_m >= s.length_m)
      r.fail("x", "gauge at x = " + std::to_string(g.x_m) + " m lies outside the tank (0, " + std::to_string(s.length_m) + ")");
    s.gauges.push_back(g);
  });
  read_list("probe", [&](Reader& r, int idx) {
    flume::ProbeSpec p;
    p.name = r.string("name", "p" + std::to_string(idx + 1));
    if (p.name.empty() || p.name.find_first_of(",\"\n ") != std::string::npos)
      r.fail("name", "a probe name must be non-empty without commas, quotes or spaces");
    p.x_m = r.number("x_m", std::nullopt, 0, s.length_m, true);
    p.y_m = r.number("y_m", std::nullopt, -inf, s.wall_height_m);
    s.probes.push_back(p);
  });

  // [physics]
  std::vector<std::string> effects = preset.effects;
  s.kernel = preset.kernel == "wendland_c2" ? sph::KernelType::WendlandC2 : sph::KernelType::CubicSpline;
  if (const toml::table* pt = top.table("physics")) {
    Reader ph(*pt, "physics", file, line_of(*pt));
    const std::string kernel = ph.string("kernel", preset.kernel, {"cubic_spline", "gaussian", "wendland_c2"});
    s.kernel = kernel == "gaussian"      ? sph::KernelType::Gaussian
               : kernel == "wendland_c2" ? sph::KernelType::WendlandC2
                                         : sph::KernelType::CubicSpline;
    if (ph.has("effects")) {
      effects = ph.strings("effects");
      std::set<std::string> uniq;
      for (const auto& e : effects) {
        if (std::find(known_effects.begin(), known_effects.end(), e) == known_effects.end()) {
          std::string list;
          for (const auto& k : known_effects) list += (list.empty() ? "" : ", ") + k;
          ph.fail("effects", "unknown effect \"" + e + "\" (known: " + list + ")");
        }
        if (!uniq.insert(e).second) ph.fail("effects", "effect \"" + e + "\" is listed twice");
      }
      if (std::find(effects.begin(), effects.end(), "lennard_jones_wall") == effects.end() &&
          std::find(effects.begin(), effects.end(), "dummy_particle_walls") == effects.end())
        ph.fail("effects", "a wall model is required (\"lennard_jones_wall\" or \"dummy_particle_walls\")");
      if (std::find(effects.begin(), effects.end(), "artificial_viscosity") != effects.end() &&
          std::find(effects.begin(), effects.end(), "laminar_viscosity") != effects.end())
        ph.fail("effects", "artificial_viscosity and laminar_viscosity are exclusive: list one");
    }
    auto listed = [&](const std::string& e) { return std::find(effects.begin(), effects.end(), e) != effects.end(); };
    auto effect_table = [&](const std::string& e) -> std::optional<Reader> {
      const toml::table* t = ph.table(e);
      if (!t) return std::nullopt;
      if (!listed(e)) ph.fail(e, "parameters given for an effect that is not listed in physics.effects");
      return sub(ph, e, *t);
    };
    if (auto r = effect_table("artificial_viscosity")) {
      s.av_alpha = r->number("alpha", s.av_alpha, 0, 10);
      s.av_beta = r->number("beta", s.av_beta, 0, 10);
      r->finish();
    }
    if (auto r = effect_table("laminar_viscosity")) {
      s.kinematic_viscosity_m2ps = r->number("kinematic_viscosity_m2ps", s.kinematic_viscosity_m2ps, 0, 10, true);
      r->finish();
    }
    if (auto r = effect_table("density_diffusion")) {
      s.diffusion_delta = r->number("delta", s.diffusion_delta, 0, 1, true);
      s.diffusion_variant = r->string("variant", s.diffusion_variant, {"fourtakas", "molteni_colagrossi"});
      r->finish();
    }
    if (auto r = effect_table("gravity")) { s.g_mps2 = r->number("g_mps2", 9.81, 0, 1e3, true); r->finish(); }
    if (auto r = effect_table("lennard_jones_wall")) {
      s.lj_strength_m2ps2 = r->optional_number("strength_m2ps2", 0, inf, true);
      r->finish();
    }
    if (auto r = effect_table("dummy_particle_walls")) {
      s.wall_no_slip = r->string("slip", "free", {"free", "no_slip"}) == "no_slip";
      r->finish();
    }
    if (auto r = effect_table("particle_shifting")) {
      s.shifting_A = r->number("A", s.shifting_A, 0, 100);
      s.shifting_surface_threshold = r->number("surface_threshold", s.shifting_surface_threshold, 0, 2);
      r->finish();
    }
    if (effect_table("energy")) ph.fail("energy", "the energy effect takes no parameters");
    s.integrator = ph.string("integrator", s.integrator, {"leap_frog", "symplectic"});
    s.mach_factor = ph.number("mach_factor", 10.0, 1.0, 1000.0);
    s.sound_speed_mps = ph.optional_number("sound_speed_mps", 0, inf, true);
    s.max_density_deviation = ph.number("max_density_deviation", 0.2, 0, 1, true);
    s.neighbour_skin = ph.number("neighbour_skin", s.neighbour_skin, 0, 1);
    if (const toml::table* tt = ph.table("time_step")) {
      Reader r = sub(ph, "time_step", *tt);
      auto& ts = s.time_step;
      ts.courant = r.number("courant", ts.courant, 0, 2, true);
      ts.viscous = r.number("viscous", ts.viscous, 0, 2, true);
      ts.force = r.number("force", ts.force, 0, 2, true);
      ts.max_dt_s = r.number("max_dt_s", ts.max_dt_s, 0, 10, true);
      ts.min_dt_s = r.number("min_dt_s", ts.min_dt_s, 0, 10, true);
      if (ts.min_dt_s >= ts.max_dt_s) r.fail("min_dt_s", "must be below max_dt_s (" + std::to_string(ts.max_dt_s) + " s)");
      r.finish();
    }
    ph.finish();
  }
  auto listed = [&](const std::string& e) { return std::find(effects.begin(), effects.end(), e) != effects.end(); };
  s.artificial_viscosity = listed("artificial_viscosity");
  s.laminar_viscosity = listed("laminar_viscosity");
  s.density_diffusion = listed("density_diffusion");
  s.gravity = listed("gravity");
  s.lennard_jones_wall = listed("lennard_jones_wall");
  s.dummy_particle_walls = listed("dummy_particle_walls");
  s.particle_shifting = listed("particle_shifting");
  s.energy = listed("energy");

  // [output]
  if (const toml::table* ot = top.table("output")) {
    Reader o(*ot, "output", file, line_of(*ot));
    s.output.gauge_interval_s = o.number("gauge_interval_s", s.output.gauge_interval_s, 0, s.duration_s, true);
    s.output.energy_interval_s = o.number("energy_interval_s", s.output.energy_interval_s, 0, s.duration_s, true);
    s.output.frame_interval_s = o.number("frame_interval_s", s.output.frame_interval_s, 0, 1e6);
    s.output.checkpoint_interval_s = o.number("checkpoint_interval_s", s.output.checkpoint_interval_s, 0, 1e6);
    o.finish();
  }
  top.finish();
  return s;
}

std::string read_scene_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw SceneError(path, 0, "", "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, "", "cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(path, 0, "", "cannot read the scene file");
  return ss.str();
}

flume::FlumeSpec load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_scene_text(path), path, overrides);
}

std::string canonical_scene(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(read_scene_text(path), path);
  for (const auto& ov : overrides) apply_override(root, ov, path);
  if (const toml::table* wm = root["wavemaker"].as_table(); wm && wm->contains("trajectory_csv")) return "";
  std::ostringstream s;
  s << toml::toml_formatter(root, toml::format_flags::none);
  return s.str();
}

}  // namespace io
