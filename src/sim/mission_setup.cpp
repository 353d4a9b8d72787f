#include "rampart/sim/mission_setup.hpp"

#include "rampart/library/design_library.hpp"

namespace rampart::sim {

planner::MissionSetup MissionSetupFor(const Scenario& scenario) {
  // the task in the task language, compiled against the design library (actions no behaviour
  // can satisfy are forbidden), its propositions bound by the scenario's `bindings:`
  planner::MissionSetup setup = planner::LoadMissionSetup(
      scenario.task_file, scenario.bindings, scenario.file.string(),
      scenario.library_file.empty() ? library::DesignLibrary::LoadShipped()
                                    : library::DesignLibrary::Load(scenario.library_file));
  // the robot knows which tag is on which of its augmentation modules, not where they are
  for (const std::string& name : scenario.materials) {
    for (const PieceSpec& p : scenario.world.pieces) {
      if (p.name != name || p.tag_id < 0) continue;
      setup.known_tags[p.tag_id] =
          p.kind == SolidKind::kWedge ? planner::PieceKind::kWedge : planner::PieceKind::kBlock;
    }
  }
  return setup;
}

planner::MissionOptions MissionOptionsFor(const Scenario& scenario) {
  planner::MissionOptions options;
  options.time_limit_s = scenario.time_limit_s;
  return options;
}

}  // namespace rampart::sim
