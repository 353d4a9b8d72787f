/** @file
 * A scenario's mission, ready to run (target rampart::sim_mission): the planner's MissionSetup and
 * MissionOptions from a scenario file. This is how `rampart run` sets a mission up; a program does
 * the same in a few lines:
 *
 * @code{.cpp}
 *   const rampart::sim::Scenario scenario = rampart::sim::LoadScenario("experiment2.yaml");
 *   const rampart::planner::MissionSetup setup = rampart::sim::MissionSetupFor(scenario);
 *   rampart::sim::Simulator robot(scenario, seed);  // the robot and its sensors
 *   const rampart::planner::MissionResult result = rampart::planner::RunMission(
 *       robot, robot, setup, rampart::sim::MissionOptionsFor(scenario));
 * @endcode
 *
 * It sits in a target of its own beside rampart::sim because it uses the planner, which the
 * simulator itself never does (the simulator implements the planner's interfaces only).
 */
#pragma once

#include "rampart/planner/mission.hpp"
#include "rampart/sim/scenario.hpp"

namespace rampart::sim {

/**
 * What the planner starts from for @p scenario: its task compiled against its design library
 * (`library:`, else the shipped one; actions no behaviour can satisfy forbidden), its `bindings:`,
 * the shipped structures and templates, and the tags of the pieces its `materials:` name (the robot
 * knows which tag is on which of its augmentation modules, not where they are).
 * @throws InputError naming file:line for a bad task, library or bindings.
 */
planner::MissionSetup MissionSetupFor(const Scenario& scenario);

/** Default MissionOptions with the scenario's time limit (`time_limit_s:`). */
planner::MissionOptions MissionOptionsFor(const Scenario& scenario);

}  // namespace rampart::sim
