# Short programs using rampart as a library (docs/examples.md). Built by the main build
# (RAMPART_BUILD_EXAMPLES, on by default), or on their own against an installed rampart:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(rampart_examples C CXX)  # C: PCL's config loads VTK's, which needs MPI::MPI_C
  find_package(rampart REQUIRED)
  set(RAMPART_EXAMPLES_DATA_DIR "${rampart_DATA_DIR}")  # PREFIX/share/rampart
else()
  set(RAMPART_EXAMPLES_DATA_DIR "${PROJECT_SOURCE_DIR}/data")
endif()

function(rampart_add_example name)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE ${ARGN})
  # where the programs find their default inputs: the package's share/rampart, or data/ in-tree
  target_compile_definitions(example_${name} PRIVATE
    RAMPART_EXAMPLES_DATA_DIR="${RAMPART_EXAMPLES_DATA_DIR}")
  set_target_properties(example_${name} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
  if(COMMAND rampart_set_warnings)
    rampart_set_warnings(example_${name})
  endif()
endfunction()

rampart_add_example(characterize_scan rampart::map_convert rampart::characterize)
rampart_add_example(synthesize_and_step rampart::task rampart::synth)
rampart_add_example(run_mission rampart::sim_mission rampart::sim rampart::planner)
