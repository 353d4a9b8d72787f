// Generated worlds on the command line: `rampart scenario generate` and `rampart batch --generate`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <string>

#include "batch.hpp"
#include "commands.hpp"
#include "rampart/sim/generate.hpp"
#include "run_mission.hpp"

namespace rampart::cli {

/** Registers `rampart scenario generate FAMILY --seed N [--count K] --out DIR`. */
void AddScenarioCommands(CLI::App& app, Action* action);

/** Registers `--generate FAMILY`, `--worlds DIR` and the range flags on `rampart batch`. */
void AddGeneratedBatchOptions(CLI::App* batch);
/** Whether `--generate` was given. */
bool GeneratedBatchRequested();
/** `batch --generate`: draws @p runs worlds from @p first_seed, writes them (with the tasks they
 * name) to --worlds, and returns the run list of them, each at its own seed, for RunBatchPlan.
 * @p scenario must be empty (a SCENARIO and --generate together are bad input). */
BatchPlan GeneratedBatch(const std::string& scenario, int runs, std::uint64_t first_seed, int jobs,
                         const RunSettings& settings);
/** The run list of @p runs worlds of the family @p family_name drawn from @p first_seed with
 * @p options, written to @p worlds_dir (empty: worlds-FAMILY-SEED) with the tasks they name:
 * GeneratedBatch without the command line's flags (the Python `batch(generate=...)`). */
BatchPlan GeneratedBatchPlan(const std::string& family_name, int runs, std::uint64_t first_seed,
                             int jobs, const RunSettings& settings,
                             const std::filesystem::path& worlds_dir,
                             const sim::GenerateOptions& options);

}  // namespace rampart::cli
