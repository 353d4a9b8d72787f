# The abstract robot and sensor interfaces the planner consumes and the simulator implements.
rampart_add_library(planner_interfaces
  SOURCES interfaces.cpp
  PUBLIC_DEPS rampart::common)
