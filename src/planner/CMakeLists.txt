# The high-level planner (paper §III-C): the robot's belief, navigation, the task controller's
# executor, action resolution against the design library, structure choice and assembly.
rampart_add_library(planner
  SOURCES belief.cpp navigation.cpp bindings.cpp mission.cpp
  PUBLIC_DEPS rampart::planner_interfaces rampart::perception rampart::characterize rampart::synth
    rampart::task rampart::library rampart::terrain rampart::map)
