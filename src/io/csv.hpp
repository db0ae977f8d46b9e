// Reading numeric CSV tables with a header line (the gauges.csv that `sphflume run` writes).
#pragma once
#include <string>
#include <vector>

namespace io {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // columns[c][row]
  const std::vector<double>& column(const std::string& name, const std::string& file) const;
};

// Throws std::runtime_error naming the file and line of any malformed row.
Table read_csv(const std::string& path);

}  // namespace io
