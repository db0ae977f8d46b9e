// Text for LaTeX: any bytes in, text LaTeX typesets as written out (a scene name or a path
// cannot inject a command or break the report's build).
#pragma once
#include <string>

namespace io {

// Escapes LaTeX's special characters (% & # _ $ { } ^ ~ < > \), and replaces control
// characters and bytes that are not valid UTF-8 by '?'.
std::string tex_escape(const std::string& s);

}  // namespace io
