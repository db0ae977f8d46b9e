#include "cli/run_files.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/csv.hpp"

namespace cli {

std::string output_directory_problem(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) return "exists and is not a directory";
  fs::create_directories(dir, ec);
  if (ec) return "cannot be created (" + ec.message() + ")";
  const fs::path probe = fs::path(dir) / ".sphflume-write-probe";
  {
    std::ofstream out(probe);
    out << "probe\n";
    out.close();
    if (!out) {
      fs::remove(probe, ec);
      return "is not writable";
    }
  }
  fs::remove(probe, ec);
  return "";
}

Beside read_beside(const std::string& dir, const flume::FlumeSpec& spec) {
  Beside b;
  std::ifstream in(dir + "/summary.json");
  if (!in) throw std::runtime_error("no summary.json there (run that scene first)");
  b.summary = nlohmann::json::parse(in);
  const io::Table t = io::read_csv(dir + "/gauges.csv");
  b.series.t = t.column("t", dir + "/gauges.csv");
  for (const auto& g : spec.gauges) b.series.eta.push_back(t.column(g.name, dir + "/gauges.csv"));
  // A reference tank's summary names its line ("label"); an SPH run's, its preset.
  const std::string preset = b.summary.value("preset", std::string());
  b.series.label = b.summary.contains("label") ? b.summary["label"].get<std::string>()
                   : preset.empty()            ? b.summary.value("scene", dir)
                                               : preset + " preset";
  return b;
}

}  // namespace cli
