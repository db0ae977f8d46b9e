// What `sphflume run` writes into its output directory: gauges.csv, energy.csv,
// probes.csv, frames/ (VTU + PVD), checkpoint.bin, and summary.json at the end. Every file is
// written under a temporary name and renamed when complete.
#pragma once
#include <fstream>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "flume/simulation.hpp"
#include "io/atomic_file.hpp"

namespace io {

using AtomicTextFile = AtomicFile;  // text: 9 significant digits

// Keeps the time series in memory and writes them whole (gauges.csv, energy.csv, probes.csv
// and the frames' .pvd index), atomically, at every checkpoint and at the end: a run killed at
// any moment leaves complete files of what it had written so far.
class RunWriter : public flume::RunObserver {
 public:
  RunWriter(const std::string& dir, const flume::Flume& flume, bool progress_bar);
  void on_gauges(const flume::GaugeSample&) override;
  void on_energy(const flume::EnergySample&) override;
  void on_frame(const flume::Flume&, int index) override;
  void on_progress(const flume::Flume&, double fraction, double wall_s) override;
  // Writes DIR/checkpoint.bin (header, solver state, cursor, these series) and the files so far.
  void on_checkpoint(const flume::Flume&, const flume::RunCursor&) override;
  // Writes the last good fluid state as frames/last_good.vtu.
  void on_failure(const flume::Flume&) override;
  void finish();  // writes the files and the .pvd index

  // A file that could not be written (WriteError) does not end the program: the first such
  // failure is kept here and the run stops (must_stop); the other files are still written
  // where they can be, each whole or not at all.
  bool must_stop() const override { return !write_failure_.empty(); }
  const std::string& write_failure() const { return write_failure_; }

  // What a checkpoint records about how to rebuild the run (scene text, overrides, options).
  void set_checkpoint_header(nlohmann::json header) { header_ = std::move(header); }
  std::string checkpoint_path() const { return dir_ + "/checkpoint.bin"; }
  void save(std::ostream& out) const;  // the series, for a checkpoint
  void load(std::istream& in);

  // Kept in memory for the figures (and the run-cache entry of `sphflume run --record`).
  std::vector<double> gauge_t;
  std::vector<std::vector<double>> gauge_eta;  // per gauge
  std::vector<double> fluid_front_x;           // the fluid's largest x at the gauge times [m]
  std::vector<std::vector<double>> runup_m;    // per run-up gauge, at the gauge times [m]
  // energy.csv's and probes.csv's rows, flat: energy_columns a row; t and u, v, p of each probe.
  static constexpr std::size_t energy_columns = 8;
  const std::vector<double>& energy_rows() const { return energy_rows_; }
  const std::vector<double>& probe_rows() const { return probe_rows_; }

 private:
  void write_tables();
  std::string dir_;
  bool progress_bar_;
  double last_printed_s_ = -1e9;  // wall time of the last plain progress line
  std::vector<std::string> gauge_names_, probe_names_, runup_names_;
  std::vector<double> energy_rows_;  // t, kinetic, potential, total, elastic, max_speed, wall_work, wall_exchange per row
  std::vector<double> probe_rows_;   // t, then u, v per probe, per row
  std::vector<double> frame_times_;
  bool piston_ = false, absorbing_ = false;
  std::vector<double> paddle_rows_;  // a piston's motion as run (its own and any absorption's): t, x, u, a (and absorption_x, incoming_eta) per row
  nlohmann::json header_;
  std::string write_failure_;
  template <class Write> void keeping_going(Write&& write);  // runs write, notes a WriteError
};

// gauges.csv: "t,<name>,..." then one row per sample (eta[g][row]), written atomically. `run` and
// `reference` write their records with it, so every analysis reads both the same way.
void write_gauge_table(const std::string& path, const std::vector<std::string>& names, const std::vector<double>& t,
                       const std::vector<std::vector<double>>& eta);

// The final fluid state in id order, hashed (FNV-1a, 64 bits, over the bytes of x, y, vx, vy,
// rho and e): equal fingerprints mean bit-identical states (restart, thread counts).
std::string state_fingerprint(const sph::FluidParticles& f);

nlohmann::json summary_json(const flume::Flume& flume, const flume::RunResult& result, int threads);
// Each run-up gauge's line, band, resolution (dx sin beta), zero (and the settled reading it
// subtracts), largest run-up above its zero, when it came, and its reading at t = 0 (runup.csv
// holds the series).
nlohmann::json runup_json(const flume::Flume& flume, const std::vector<double>& t,
                          const std::vector<std::vector<double>>& runup_m);
// Steady wave height at every gauge against Biesel (regular piston waves only).
nlohmann::json wave_heights_json(const flume::FlumeSpec& spec, const std::vector<double>& t,
                                 const std::vector<std::vector<double>>& eta);
// A standing wave's damping at the gauge nearest an antinode against linear theory (scenes with
// [initial_wave] type = "standing"; flume/standing_wave.hpp); c0 the run's sound speed.
nlohmann::json standing_wave_json(const flume::FlumeSpec& spec, double c0, const std::vector<double>& t,
                                  const std::vector<std::vector<double>>& eta);
// The summary's numbers as LaTeX macros (\sfSteps, \sfWallTime, ...) for the report.
// prefix: the macros are \sf<prefix><Name>; the --beside run's come as \sfBeside<Name>.
std::string summary_tex(const nlohmann::json& summary, const std::string& prefix = "");

}  // namespace io
