// Reads a map and runs a scenario's mission in the simulator with the installed rampart.
//   consumer MAP SCENARIO SEED
#include <cstdio>
#include <string>

#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/config.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/sim/mission_setup.hpp"
#include "rampart/sim/simulator.hpp"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  try {
    const rampart::map::ElevationMap m = rampart::map::LoadMap(argv[1]);
    std::printf("consumer: map %d x %d at %g m (rampart %s)\n", m.size_x(), m.size_y(),
                m.resolution(), RAMPART_VERSION);
    // where the libraries find the shipped data (the package's share/rampart, wherever it is)
    std::printf("data: templates %s\ndata: library %s\ndata: structures %s\n",
                rampart::characterize::ShippedTemplateDir().c_str(),
                rampart::library::DesignLibrary::ShippedDir().c_str(),
                rampart::library::StructureLibrary::ShippedDir().c_str());
    const rampart::sim::Scenario scenario = rampart::sim::LoadScenario(argv[2]);
    const rampart::planner::MissionSetup setup = rampart::sim::MissionSetupFor(scenario);
    rampart::sim::Simulator robot(scenario, std::stoull(argv[3]));
    const rampart::planner::MissionResult r = rampart::planner::RunMission(
        robot, robot, setup, rampart::sim::MissionOptionsFor(scenario));
    // the same line as `rampart run`
    std::printf("verdict: %s: %s (%.1f s simulated)\n", rampart::planner::OutcomeName(r.outcome),
                r.reason.c_str(), r.t_s);
  } catch (const rampart::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
