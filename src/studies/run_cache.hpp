// The run cache's entries: one JSON file a run (its records, health and cost), named by a hash
// of the solver's identity and the run's canonical scene (io::canonical_scene). The in-process
// sweep (studies/sweep.hpp) and `sphflume run --record` (a Slurm task, studies/slurm_backend.hpp)
// write the same entry for the same run, bit for bit but for its wall time.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "flume/flume.hpp"
#include "flume/simulation.hpp"
#include "io/outputs.hpp"
#include "studies/sweep.hpp"

namespace studies {

// run_cache/<hash>.json for the scene of this build; the hash as a name alone: cache_key_of.
std::string cache_key_of(const std::string& canonical_scene);
std::string cache_file_of(const std::string& run_cache, const std::string& canonical_scene);

// The entry (format 4: with the run-up series) of a finished run (ok or unstable) of the scene.
nlohmann::json cache_entry_json(const CaseResult& r, const std::string& canonical_scene);
// Reads an entry into r (records, health, cost; of r.spec only a calibrated paddle's stroke as run; not r.c): false when there is none,
// or it is unreadable, of another format or of another scene.
bool read_cache_entry(const std::string& file, const std::string& canonical_scene, CaseResult& r);
// Written whole under a temporary name and renamed (io::write_text_atomically); throws io::WriteError.
void write_cache_entry(const std::string& file, const CaseResult& r, const std::string& canonical_scene);

// What the sweep records of a run, from `sphflume run`'s writer (its series, kept through
// checkpoints and resumes) and the flume and result at its end.
CaseResult case_result_of(const io::RunWriter& writer, const flume::Flume& flume, const flume::RunResult& run);

}  // namespace studies
