# The simulated world, robot, sensors and faults (docs/simulation.md).
rampart_add_library(sim
  SOURCES world.cpp scenario.cpp render.cpp simulator.cpp scripted_faults.cpp drawers.cpp sensing.cpp
  PUBLIC_DEPS rampart::planner_interfaces rampart::map
  PRIVATE_DEPS rampart::perception apriltag::apriltag apriltag::apriltag-utils)
