#include "io/csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace io {

const std::vector<double>& Table::column(const std::string& name, const std::string& file) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return columns[c];
  std::string known;
  for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
  throw std::runtime_error(file + ": no column '" + name + "' (columns: " + known + ")");
}

Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  Table t;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (t.header.empty()) {
      t.header = cells;
      t.columns.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != t.header.size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + std::to_string(cells.size()) + " values, header has " +
                               std::to_string(t.header.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || !std::isfinite(v))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": '" + cells[c] + "' is not a finite number");
      t.columns[c].push_back(v);
    }
  }
  if (t.header.empty()) throw std::runtime_error(path + ": empty file");
  return t;
}

}  // namespace io
