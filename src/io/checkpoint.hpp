// Checkpoints of a run (`output.checkpoint_interval_s`, SIGINT/SIGTERM) and `sphflume run
// --resume DIR`. One file, DIR/checkpoint.bin, written under a temporary name and renamed:
// a header (JSON: format, solver identity, the run's inputs: the scene's text, path and
// overrides, the bytes of every other file it read, the run's options), then the solver's state (Solver::save_state), the gauges' zero
// readings, the run cursor and the writer's series. Resuming rebuilds the flume from the
// header's scene and loads the rest into it: the run continues bit for bit.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "flume/flume.hpp"
#include "flume/simulation.hpp"
#include "io/scene.hpp"

namespace io {

// Everything a run was started with, kept in its checkpoints byte for byte (text that is not
// valid UTF-8 is stored as hex), so `--resume` rebuilds the same flume from any directory
// whatever has happened to the scene or its trajectory file since.
struct RunInputs {
  std::string scene_file, scene_text;
  std::vector<std::string> overrides;
  SceneFiles files;  // the files the scene read besides itself (a paddle trajectory)
  bool figures = true, frames = true;
  std::string beside;
  // `--record FILE`: the run-cache entry written at the end, of this canonical scene.
  std::string record_file, record_scene;
  double checkpoint_interval_s = 0;  // `--checkpoint-interval`; 0: the scene's output.checkpoint_interval_s
};
nlohmann::json header_of(const RunInputs& inputs);
RunInputs inputs_of(const nlohmann::json& header);  // throws std::runtime_error if a field is missing

class RunWriter;

// The identity of the solver build (its sources, compiler and flags): a checkpoint is resumed
// only by the build that wrote it, so the continuation is the same arithmetic.
const char* solver_identity();

void write_checkpoint(const std::string& path, const nlohmann::json& header, const flume::Flume& flume,
                      const flume::RunCursor& cursor, const RunWriter& writer);

struct Checkpoint {
  nlohmann::json header;
  std::string payload;  // the binary part, for restore_checkpoint
};
// Reads and checks the header (format, solver identity); throws std::runtime_error with a
// sentence for the user.
Checkpoint read_checkpoint(const std::string& path);
// Loads the payload into a flume built from the header's scene, the cursor and the writer.
void restore_checkpoint(const Checkpoint& c, flume::Flume& flume, flume::RunCursor& cursor, RunWriter& writer);

}  // namespace io
