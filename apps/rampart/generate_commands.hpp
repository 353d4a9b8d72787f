// Generated worlds on the command line: `rampart scenario generate` and `rampart batch --generate`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "commands.hpp"
#include "run_mission.hpp"

namespace rampart::cli {

/** Registers `rampart scenario generate FAMILY --seed N [--count K] --out DIR`. */
void AddScenarioCommands(CLI::App& app, Action* action);

/** Registers `--generate FAMILY`, `--worlds DIR` and the range flags on `rampart batch`. */
void AddGeneratedBatchOptions(CLI::App* batch);
/** Whether `--generate` was given. */
bool GeneratedBatchRequested();
/** Draws @p runs worlds from @p first_seed, writes them, runs each at its own seed, prints the
 * table with the verdicts against the worlds and every failure with its scenario file.
 * @p scenario must be empty (a SCENARIO and --generate together are bad input). */
int RunGeneratedBatch(const std::string& scenario, int runs, std::uint64_t first_seed, int jobs,
                      const RunSettings& settings);

}  // namespace rampart::cli
