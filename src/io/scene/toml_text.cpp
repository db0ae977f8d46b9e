// The scene's TOML text: reading the file, the guard in front of toml++, the --set
// overrides and the canonical text (the run cache's key).
#include <filesystem>
#include <fstream>

#include "io/scene/reader.hpp"

namespace io {
namespace scene {

// toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable when it asks whether one of the code
// points U+00A1-U+0499, U+2C5E-U+2FFF, U+3001-U+3057 or U+FB26-U+FEFE is whitespace (a stray
// accented letter after a value is enough): undefined behaviour, found by `make fuzz` (the
// ranges measured by calling its classifier on every code point). TOML allows non-ASCII text
// only inside strings and comments, so such text elsewhere is refused here, with its line,
// before toml++ sees it.
namespace {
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
}  // namespace

// toml::parse behind that guard; a syntax error becomes a SceneError at its line. The text is
// first parsed with every non-ASCII byte replaced by 'a', so toml++ never meets one while
// scanning a malformed token (it classifies the characters of a bad value before reporting it:
// found by `make fuzz`); only a document that is valid TOML that way, and has its non-ASCII
// text only in strings and comments, is parsed as written.
toml::table parse_toml(const std::string& text, const std::string& file, const std::string& key) {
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
    // An override's value is parsed under the source name "--set", so a message about it
    // says where it came from (line_of, reader.hpp).
    return toml::parse(text, key.empty() ? std::string_view(file) : std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    throw fail(e);
  }
}

void apply_override(toml::table& root, const std::string& ov, const std::string& file) {
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(file, 0, ov, "--set expects section.key=value");
  const std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
  if (ov.find_first_of("\n\r") != std::string::npos)
    throw SceneError(file, 0, path, "--set value contains a line break (one key=value per --set)");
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

}  // namespace scene

std::string read_scene_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw SceneError(path, 0, "", "not a regular file");
  // A scene is a page of TOML; a file of gigabytes is a mistake, refused before it is read.
  constexpr std::uintmax_t max_bytes = 16u << 20;
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > max_bytes)
    throw SceneError(path, 0, "", "the scene file is " + std::to_string(size >> 20) + " MB; a scene is at most 16 MB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, "", "cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(path, 0, "", "cannot read the scene file");
  return ss.str();
}

std::string canonical_scene(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root = scene::parse_toml(read_scene_text(path), path);
  for (const auto& ov : overrides) scene::apply_override(root, ov, path);
  if (const toml::table* wm = root["wavemaker"].as_table(); wm && wm->contains("trajectory_csv")) return "";
  std::ostringstream s;
  s << toml::toml_formatter(root, toml::format_flags::none);
  return s.str();
}

}  // namespace io
