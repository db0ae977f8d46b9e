#include "io/tex.hpp"

namespace io {

namespace {
// The length of the valid UTF-8 sequence starting at s[i] (1-4), or 0 when it is not one
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) { n = 3; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
  else if (c >= 0xF0 && c <= 0xF4) { n = 4; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
  else return 0;
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}
}  // namespace

std::string tex_escape(const std::string& s) {
  std::string e;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    if (n == 0) { e += '?'; ++i; continue; }
    if (n > 1) { e.append(s, i, n); i += n; continue; }
    const char ch = s[i++];
    switch (ch) {
      case '^': e += "\\textasciicircum{}"; break;
      case '~': e += "\\textasciitilde{}"; break;
      case '<': e += "\\textless{}"; break;
      case '>': e += "\\textgreater{}"; break;
      case '\\': e += "\\textbackslash{}"; break;
      case '%': case '&': case '#': case '_': case '$': case '{': case '}': e += '\\'; e += ch; break;
      default: e += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f ? '?' : ch;
    }
  }
  return e;
}

}  // namespace io
