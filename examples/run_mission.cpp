// Run a scenario and read its log: the mission set up from the scenario's files, run in the
// simulator, its events (what the robot did, as it happened) and the verdict printed.
//
//   run_mission [SCENARIO [SEED]]     (default: Experiment II, scenarios/experiment2.yaml of the
//                                      data rampart installs, or of data/ in the source tree)
//   run_mission data/scenarios/experiment2.yaml 2018
#include <cstdio>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/sim/mission_setup.hpp"
#include "rampart/sim/simulator.hpp"

int main(int argc, char** argv) {
  namespace planner = rampart::planner;
  if (argc > 3) {
    std::fprintf(stderr, "usage: %s [SCENARIO [SEED]]\n", argv[0]);
    return 2;
  }
  const std::string path =
      argc > 1 ? argv[1] : std::string(RAMPART_EXAMPLES_DATA_DIR) + "/scenarios/experiment2.yaml";
  try {
    std::printf("scenario: %s\n", path.c_str());
    // the mission in four lines: scenario, set-up, simulated robot, run
    const rampart::sim::Scenario scenario = rampart::sim::LoadScenario(path);
    const planner::MissionSetup setup = rampart::sim::MissionSetupFor(scenario);
    rampart::sim::Simulator robot(scenario, argc > 2 ? std::stoull(argv[2]) : scenario.seed);
    const planner::MissionResult result =
        planner::RunMission(robot, robot, setup, rampart::sim::MissionOptionsFor(scenario));

    // its log: the events, the structures built, the verdict
    for (const planner::MissionEvent& e : result.events)
      std::printf("[%7.1f s] %-18s %s\n", e.t_s, e.kind.c_str(), e.summary.c_str());
    for (const planner::BuiltStructure& b : result.structures)
      std::printf("built %s (%s) at %s%s\n", b.design.c_str(), b.kind.c_str(),
                  b.pose.ToString().c_str(), b.used ? ", used" : "");
    std::printf("verdict: %s: %s (%.1f s simulated)\n", planner::OutcomeName(result.outcome),
                result.reason.c_str(), result.t_s);
    return result.outcome == planner::Outcome::kCompleted ? 0 : 1;
  } catch (const rampart::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
