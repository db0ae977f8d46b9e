// The one plotting layer: a figure is declared as data (panels of series and reference curves)
// and drawn by gnuplot through gnuplot-iostream in the house style, as PNG (to look at) and PDF
// (for the report). Every figure sphflume draws goes through draw().
//
// The house style: Sans 11 (PNG) / 10 (PDF); a grid; the key top right; data lines 2 wide;
// series without a colour of their own take the house palette in order (house_colour);
// reference curves (theory, targets) dashed grey (reference_curve). Each panel starts from
// gnuplot's defaults plus the house style and the figure's settings, so what one panel sets
// (a log scale, a label) never leaks into the next.
#pragma once
#include <string>
#include <vector>

namespace io {

// One data series: rows of columns (x, y, and more for `using 1:2:3`), drawn `with` a gnuplot
// clause ("lines", "points pt 7 ps 1.2", "linespoints lw 2 dt 2 lc rgb '#808080'",
// "filledcurves", "vectors", "points palette"). A series with no rows draws nothing but keeps
// its key entry.
struct Series {
  std::string title;  // key entry; empty: none
  std::string with = "linespoints";
  std::vector<std::vector<double>> rows = {};
  std::string using_columns = {};  // "1:2:3"; empty: gnuplot's default
  void add(double x, double y) { rows.push_back({x, y}); }
  void add(double x, double y, double z) { rows.push_back({x, y, z}); }
};

struct Panel {
  std::string title = {}, xlabel = {}, ylabel = {};
  // gnuplot commands for this panel, whole: "set yrange [0:1.05]", "set logscale xy",
  // "set key bottom left", "set label 1 'x' at 1,2", "unset key".
  std::vector<std::string> settings = {};
  // Curves given as gnuplot expressions with their clause, drawn before the series:
  // reference_curve("1", "Biesel").
  std::vector<std::string> curves = {};
  std::vector<Series> series = {};
};

struct Figure {
  std::string stem;  // file name without extension (relative to the directory given to draw)
  int width_px = 1000, height_px = 650;
  std::string title = {};             // the figure's own title over its panels (one panel: its title when it has none)
  std::vector<std::string> settings = {};  // gnuplot commands for every panel (after the house style)
  std::vector<Panel> panels = {};          // one or more, in `columns` columns, row by row
  // The report's caption and width (fraction of \textwidth) when the figure goes into a study's section.
  std::string caption = {};
  double report_width = 0.85;
  int columns = 1;
};

// Draws <dir>/<stem>.png and .pdf. Titles and key entries may hold any text: quotes are escaped.
void draw(const std::string& dir, const Figure& figure);

// The house palette's colour number i (cycled): '#rrggbb'.
const char* house_colour(std::size_t i);
// A reference curve: `expression` dashed grey with a key entry.
std::string reference_curve(const std::string& expression, const std::string& title);
// The house terminal and output for <stem>.<ext> ("png": pngcairo at width x height pixels;
// "pdf": pdfcairo at the same aspect, 150 pixels to the inch), for a drawing that lays itself out
// (sphflume preview's free layout of panels and insets) rather than through draw().
std::string figure_output(const std::string& stem, const std::string& ext, int width_px, int height_px);
// `text` as a gnuplot single-quoted string (with its quotes).
std::string gnuplot_quoted(const std::string& text);

}  // namespace io
