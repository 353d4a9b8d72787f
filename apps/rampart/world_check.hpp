// The world's ground truth against the planner's verdict, for `rampart run` and `rampart batch`
// (docs/mission-log.md, verdict.world_check): a mission the planner declares completed must be so
// in the simulated world too.
#pragma once

#include <optional>
#include <string>

#include "rampart/planner/mission.hpp"
#include "rampart/sim/scenario.hpp"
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

/**
 * The verdict against the world (viz::LogVerdict::judgement): @p claimed is the planner's own
 * outcome, @p world_check the world's check of a "completed" (nullopt for other outcomes),
 * @p expect the scenario's stated answer. A "completed" the check contradicts is
 * `false_completed` whatever the scenario states; a "cannot" is `confirmed_cannot` or
 * `false_cannot` against `expect:`, `cannot_unchecked` without it.
 */
std::string JudgeVerdict(planner::Outcome claimed,
                         const std::optional<viz::LogWorldCheck>& world_check,
                         const std::optional<sim::Expectation>& expect);

}  // namespace rampart::cli
