// Each module's subcommands register themselves on the top-level CLI11 app.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace rampart::cli {

/** Work to run after parsing: the selected subcommand's body. */
using Action = std::function<int()>;

/** Registers `rampart map …`. Sets *action when one of its subcommands is selected. */
void AddMapCommands(CLI::App& app, Action* action);

/** Registers `rampart synth SPEC …` (GR(1) synthesis). Sets *action when selected. */
void AddSynthCommands(CLI::App& app, Action* action);

/** Registers `rampart regions MAP` and `rampart characterize MAP` (paper §III-A). */
void AddCharacterizeCommands(CLI::App& app, Action* action);

/** Registers `rampart view DIR` (serve a mission viewer directory on localhost). */
void AddViewCommands(CLI::App& app, Action* action);
/** Registers `rampart task compile|synth TASK` (the task language, paper §III-C). */
void AddTaskCommands(CLI::App& app, Action* action);
/** Registers `rampart library check` and `rampart structures list|design` (paper §III-C). */
void AddLibraryCommands(CLI::App& app, Action* action);
/** Registers `rampart sim render|map SCENARIO` (the simulator's sensors and perception). */
void AddSimCommands(CLI::App& app, Action* action);
/** Registers `rampart run SCENARIO` and `rampart batch SCENARIO` (the planner, paper §V). */
void AddRunCommands(CLI::App& app, Action* action);
/** Registers `rampart scenario generate FAMILY` (generated worlds, docs/generated-worlds.md). */
void AddScenarioCommands(CLI::App& app, Action* action);

}  // namespace rampart::cli
