# A program outside the rampart tree, built against the installed package. It links every target the
# package exports (RAMPART_TARGETS, comma-separated, read from the installed rampartTargets.cmake by the
# test), so a target whose dependencies the package config does not find again fails here.
cmake_minimum_required(VERSION 3.25)
project(rampart_consumer C CXX)
find_package(rampart REQUIRED)
add_executable(consumer main.cpp)
if(RAMPART_TARGETS)
  string(REPLACE "," ";" RAMPART_TARGETS "${RAMPART_TARGETS}")
else()
  set(RAMPART_TARGETS rampart::map_convert rampart::planner rampart::sim rampart::sim_mission)
endif()
target_link_libraries(consumer PRIVATE ${RAMPART_TARGETS})
