// The world's ground truth against the planner's verdict, for `rampart run` and `rampart batch`
// (docs/mission-log.md, verdict.world_check): a mission the planner declares completed must be so
// in the simulated world too.
#pragma once

#include "rampart/planner/mission.hpp"
#include "rampart/sim/simulator.hpp"
#include "rampart/viz/mission_log.hpp"

namespace rampart::cli {

/** A drawer counts as open when it is truly pulled out at least this far, metres. */
inline constexpr double kDrawerOpenAtLeast_m = 0.05;

/**
 * Checks @p result's end against @p sim's truth. For every sensor proposition true in the task
 * controller's last state, what its binding (@p setup.bindings) lets the world check:
 *  - `inside: <colour> zone`: the robot truly inside a zone of that colour on a horizontal surface
 *    (sim::Simulator::RobotInside; "robot_in_zone");
 *  - `done: A`, A bound to `open_drawer: N`: drawer N (from the floor) of a desk truly pulled out
 * at least kDrawerOpenAtLeast_m ("drawer_open"). Every other true sensor proposition is listed in
 * `unchecked`. `claimed` is @p result's outcome.
 */
viz::LogWorldCheck CheckAgainstWorld(const sim::Simulator& sim, const planner::MissionSetup& setup,
                                     const planner::MissionResult& result);

}  // namespace rampart::cli
