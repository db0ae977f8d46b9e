// What `sphflume run` writes into its output directory: gauges.csv, energy.csv,
// probes.csv, frames/ (VTU + PVD) while running, and summary.json at the end. Every file is
// written under a temporary name and renamed when complete.
#pragma once
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flume/simulation.hpp"

namespace io {

// A text file written to "<path>.part" and renamed to <path> by commit().
class AtomicTextFile {
 public:
  explicit AtomicTextFile(std::string path);
  std::ofstream& out() { return out_; }
  void commit();
 private:
  std::string path_;
  std::ofstream out_;
};

void write_text_atomically(const std::string& path, const std::string& text);

class RunWriter : public flume::RunObserver {
 public:
  RunWriter(const std::string& dir, const flume::Flume& flume, bool progress_bar);
  void on_gauges(const flume::Flume&) override;
  void on_energy(const flume::Flume&) override;
  void on_frame(const flume::Flume&, int index) override;
  void on_progress(const flume::Flume&, double fraction, double wall_s) override;
  void finish();  // commits the files and the .pvd index

  // Kept in memory for the figures.
  std::vector<double> gauge_t;
  std::vector<std::vector<double>> gauge_eta;  // per gauge

 private:
  std::string dir_;
  bool progress_bar_;
  double last_printed_s_ = -1e9;  // wall time of the last plain progress line
  AtomicTextFile gauges_, energy_;
  std::unique_ptr<AtomicTextFile> probes_;
  std::vector<std::pair<double, std::string>> frames_;
};

nlohmann::json summary_json(const flume::Flume& flume, const flume::RunResult& result, int threads);
// Steady wave height at every gauge against Biesel (regular piston waves only).
nlohmann::json wave_heights_json(const flume::FlumeSpec& spec, const std::vector<double>& t,
                                 const std::vector<std::vector<double>>& eta);
// The summary's numbers as LaTeX macros (\sfSteps, \sfWallTime, ...) for the report.
std::string summary_tex(const nlohmann::json& summary);

}  // namespace io
