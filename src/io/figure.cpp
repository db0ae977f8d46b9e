#include "io/figure.hpp"

#include <gnuplot-iostream.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace io {

namespace {

constexpr const char* palette[] = {"#1f5fbf", "#d04010", "#2a9d40", "#a07010", "#7040a0", "#404040", "#10a0a0", "#c03080"};

bool has_word(const std::string& clause, const std::string& word) {
  std::istringstream in(clause);
  for (std::string w; in >> w;)
    if (w == word) return true;
  return false;
}

// The series' clause in the house style: a house colour when it names none, lines 2 wide.
std::string styled(const std::string& with, std::size_t& next_colour) {
  std::string clause = with;
  const bool draws_lines = clause.rfind("lines", 0) == 0 || clause.rfind("linespoints", 0) == 0;
  if (draws_lines && !has_word(clause, "lw") && !has_word(clause, "linewidth")) clause += " lw 2";
  if (!has_word(clause, "lc") && !has_word(clause, "linecolor") && !has_word(clause, "palette"))
    clause += std::string(" lc rgb '") + house_colour(next_colour++) + "'";
  return clause;
}

void draw_panel(Gnuplot& gp, const Figure& f, const Panel& p, bool alone) {
  gp << "reset\nset grid\nset key top right\n";
  for (const auto& s : f.settings) gp << s << "\n";
  const std::string& title = alone && p.title.empty() ? f.title : p.title;
  if (!title.empty()) gp << "set title " << gnuplot_quoted(title) << "\n";
  if (!p.xlabel.empty()) gp << "set xlabel " << gnuplot_quoted(p.xlabel) << "\n";
  if (!p.ylabel.empty()) gp << "set ylabel " << gnuplot_quoted(p.ylabel) << "\n";
  for (const auto& s : p.settings) gp << s << "\n";
  std::size_t colour = 0;
  std::vector<std::string> items = p.curves;
  for (const Series& s : p.series) {
    std::string item = "'-'";
    if (!s.using_columns.empty()) item += " using " + s.using_columns;
    item += " with " + styled(s.with, colour);
    item += s.title.empty() ? " notitle" : " title " + gnuplot_quoted(s.title);
    items.push_back(item);
  }
  if (items.empty()) items.push_back("NaN notitle");
  gp << "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) gp << (i ? ", " : "") << items[i];
  gp << "\n";
  for (const Series& s : p.series) {
    if (!s.rows.empty()) {
      gp.send1d(s.rows);
      continue;
    }
    // gnuplot needs a record for every '-': one undefined row, as wide as the series reads.
    const std::size_t columns = std::max<std::size_t>(2, std::count(s.using_columns.begin(), s.using_columns.end(), ':') + 1);
    gp.send1d(std::vector<std::vector<double>>{std::vector<double>(columns, NAN)});
  }
}

}  // namespace

std::string figure_output(const std::string& stem, const std::string& ext, int width_px, int height_px) {
  std::ostringstream o;
  if (ext == "png") o << "set terminal pngcairo size " << width_px << "," << height_px << " font 'Sans,11'\n";
  else o << "set terminal pdfcairo size " << width_px / 150.0 << "in," << height_px / 150.0 << "in font 'Sans,10'\n";
  o << "set output " << gnuplot_quoted(stem + "." + ext) << "\n";
  return o.str();
}

const char* house_colour(std::size_t i) { return palette[i % std::size(palette)]; }

std::string reference_curve(const std::string& expression, const std::string& title) {
  return expression + " with lines lw 1.5 dt 2 lc rgb '#808080' title " + gnuplot_quoted(title);
}

std::string gnuplot_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

void draw(const std::string& dir, const Figure& f) {
  for (const char* ext : {"png", "pdf"}) {
    Gnuplot gp;
    gp << figure_output(dir + "/" + f.stem, ext, f.width_px, f.height_px);
    const bool alone = f.panels.size() == 1;
    if (!alone) {
      const std::size_t columns = static_cast<std::size_t>(std::max(1, f.columns));
      gp << "set multiplot layout " << (f.panels.size() + columns - 1) / columns << "," << columns;
      if (!f.title.empty()) gp << " title " << gnuplot_quoted(f.title);
      gp << "\n";
    }
    for (const Panel& p : f.panels) draw_panel(gp, f, p, alone);
    if (!alone) gp << "unset multiplot\n";
    gp << "set output\n";
  }
}

}  // namespace io
