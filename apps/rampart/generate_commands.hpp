// Generated worlds on the command line: `rampart scenario generate` and `rampart batch --generate`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "batch.hpp"
#include "commands.hpp"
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

}  // namespace rampart::cli
