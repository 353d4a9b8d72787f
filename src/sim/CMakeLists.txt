# The simulated world, robot, sensors and faults (docs/simulation.md).
rampart_add_library(sim
  SOURCES world.cpp scenario.cpp render.cpp simulator.cpp scripted_faults.cpp drawers.cpp sensing.cpp
  PUBLIC_DEPS rampart::planner_interfaces rampart::map
  PRIVATE_DEPS rampart::perception apriltag::apriltag apriltag::apriltag-utils)

# A scenario's mission set up for the planner (rampart/sim/mission_setup.hpp): beside the simulator,
# not in it, since the simulator itself uses only the planner's interfaces.
rampart_add_library(sim_mission
  SOURCES mission_setup.cpp
  PUBLIC_DEPS rampart::sim rampart::planner)
# the shipped scenarios, beside the tasks they name (../tasks/…)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rampart/scenarios
        FILES_MATCHING PATTERN "*.yaml")
