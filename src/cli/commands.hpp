// The subcommands of the `sphflume` executable. Each registers its options on the app and
// returns a function that runs it and gives the process exit code.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace cli {

// Exit codes, documented in `sphflume --help` and docs/usage.md.
constexpr int exit_ok = 0;
constexpr int exit_error = 1;       // an unexpected failure (I/O, internal)
constexpr int exit_bad_input = 2;   // bad scene or arguments: nothing was written
constexpr int exit_unstable = 3;    // the run went unstable; summary.json says where and why
// (4: a study ran and some metric missed its tolerance; see study_command.cpp)
constexpr int exit_interrupted = 5; // stopped by SIGINT/SIGTERM after writing a checkpoint

using Action = std::function<int()>;
Action add_run_command(CLI::App& app);
Action add_theory_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_reflect_command(CLI::App& app);
Action add_study_command(CLI::App& app);
Action add_preview_command(CLI::App& app);
Action add_presets_command(CLI::App& app);
Action add_claims_command(CLI::App& app);
Action add_reference_command(CLI::App& app);

}  // namespace cli
