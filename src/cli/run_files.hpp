// What the commands that write a run's files share: the output directory's check before
// anything is built, and another run's records read to be drawn beside (--beside DIR).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "flume/flume_spec.hpp"
#include "io/plots.hpp"

namespace cli {

// Why DIR cannot hold a run's outputs, or "": it must be (or become) a directory this process
// can create files in.
std::string output_directory_problem(const std::string& dir);

// Another run drawn and reported beside this one (--beside DIR): an SPH run or a reference tank's.
struct Beside {
  io::GaugeSeries series;
  nlohmann::json summary;  // its summary.json
};
// Reads DIR/summary.json and DIR/gauges.csv; the run must have this scene's gauges.
Beside read_beside(const std::string& dir, const flume::FlumeSpec& spec);

}  // namespace cli
