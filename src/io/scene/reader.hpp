// The scene reader's parts (src/io/scene/*.cpp), one file per concern: the TOML text and its
// guards (toml_text.cpp), the sections of the tank (sections.cpp), the wavemaker
// (wavemaker.cpp), the physics and presets (physics.cpp), and parse_scene, which calls them in
// order (parse_scene.cpp). Internal to src/io.
#pragma once
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "flume/flume_spec.hpp"
#include "io/scene.hpp"
#include "waves/dispersion.hpp"

namespace io::scene {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t max_particles = 20'000'000;  // beyond this the run would not fit in memory

// The node's line in the scene file; 0 for a value given by --set (parsed under the source
// name "--set", toml_text.cpp) or a table an override created.
// A number for a message: %g, so 1e-12 does not print as 0.000000.
inline std::string shown(double v, int digits = 6) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

inline long line_of(const toml::node& n) {
  if (n.source().path && *n.source().path == "--set") return 0;
  return static_cast<long>(n.source().begin.line);
}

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

inline Reader sub(Reader& parent, const std::string& k, const toml::table& t) {
  return Reader(t, parent.full(k), parent.file(), line_of(t));
}

// What the sections learn that later sections need.
struct Context {
  const std::string& file;
  Reader& top;
  std::optional<waves::LinearWave> wave;  // the regular wave, once [wavemaker] is read
  long wavemaker_line = 0, column_line = 0, resolution_line = 0, duration_line = 0, trajectory_line = 0, tank_line = 0,
       target_line = 0;
  SceneFiles* files = nullptr;  // the other files read, and copies to read them from (scene.hpp)
  double max_particle_steps = 1e11;  // scene.max_particle_steps: the cost a scene may have (cost.cpp)
  // A required section: its reader, or an error naming the section.
  Reader section(const std::string& k) const {
    const toml::table* t = top.table(k);
    if (!t) throw SceneError(file, 1, k, "section [" + k + "] is required");
    return Reader(*t, k, file, line_of(*t));
  }
};

// toml_text.cpp
toml::table parse_toml(const std::string& text, const std::string& file, const std::string& key = "");
void apply_override(toml::table& root, const std::string& ov, const std::string& file);
// physics.cpp: the preset's defaults under the scene's own keys; then [physics].
const toml::table& preset_table(const std::string& name);
void apply_preset(toml::table& root, const std::string& preset);
void read_physics(Context& c, flume::FlumeSpec& s);
// sections.cpp
void read_scene_section(Context& c, flume::FlumeSpec& s);
void read_fluid(Context& c, flume::FlumeSpec& s);
void read_resolution(Context& c, flume::FlumeSpec& s);
void read_tank(Context& c, flume::FlumeSpec& s);
void read_absorber(Context& c, flume::FlumeSpec& s);
void read_initial_wave(Context& c, flume::FlumeSpec& s);
void read_obstacles(Context& c, flume::FlumeSpec& s);
void read_gauges_and_probes(Context& c, flume::FlumeSpec& s);
// wavemaker.cpp: the calibration's gauge, once the gauges are read.
void resolve_wavemaker_target(Context& c, flume::FlumeSpec& s);
void read_output(Context& c, flume::FlumeSpec& s);
// wavemaker.cpp
void read_wavemaker(Context& c, flume::FlumeSpec& s);
// cost.cpp: the particles against max_particles and the run's cost (particles x steps)
// against scene.max_particle_steps, once the whole scene is read.
void check_cost(const Context& c, const flume::FlumeSpec& s);

}  // namespace io::scene
