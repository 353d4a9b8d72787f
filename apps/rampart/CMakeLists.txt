# The end-to-end runs of `rampart run` and `rampart batch` (run_mission.hpp, world_check.hpp) as a
# library, for the CLI and the Python bindings (python/). The MPI half of `batch` is not in it:
# each consumer adds batch_mpi.cpp (the CLI, when an MPI was found) or batch_no_mpi.cpp.
add_library(rampart_run STATIC run_commands.cpp world_check.cpp batch.cpp verdicts.cpp
  generate_commands.cpp)
set_target_properties(rampart_run PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(rampart_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rampart_run PUBLIC rampart::planner rampart::sim rampart::sim_mission rampart::sim_generate rampart::viz
  rampart::library CLI11::CLI11 nlohmann_json::nlohmann_json)
rampart_set_warnings(rampart_run)

add_executable(rampart_cli
  main.cpp
  sim_commands.cpp
  view_commands.cpp
  map_commands.cpp
  characterize_commands.cpp
  task_commands.cpp
  library_commands.cpp
  synth_commands.cpp)
set_target_properties(rampart_cli PROPERTIES OUTPUT_NAME rampart)
target_include_directories(rampart_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rampart_cli PRIVATE rampart::common rampart::map_convert rampart::viz CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_link_libraries(rampart_cli PRIVATE rampart::synth)
target_link_libraries(rampart_cli PRIVATE rampart::characterize)
target_link_libraries(rampart_cli PRIVATE rampart::task rampart::library)
target_link_libraries(rampart_cli PRIVATE rampart_run rampart::planner rampart::sim rampart::sim_mission)
target_link_libraries(rampart_cli PRIVATE rampart::sim rampart::perception)
# `rampart batch` over MPI ranks when an MPI was found (docs/batch.md); one process otherwise
if(RAMPART_WITH_MPI AND MPI_C_FOUND)
  target_sources(rampart_cli PRIVATE batch_mpi.cpp)
  target_link_libraries(rampart_cli PRIVATE MPI::MPI_C)
  message(STATUS "rampart batch: MPI ${MPI_C_VERSION} (mpirun -np N rampart batch …)")
else()
  target_sources(rampart_cli PRIVATE batch_no_mpi.cpp)
endif()
target_link_libraries(rampart_cli PRIVATE rampart::sim_generate)
rampart_set_warnings(rampart_cli)
install(TARGETS rampart_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# rampart-synth: `rampart synth` alone, without the libraries of the other modules (fast start-up)
add_executable(rampart_synth_cli synth_main.cpp synth_commands.cpp)
set_target_properties(rampart_synth_cli PROPERTIES OUTPUT_NAME rampart-synth)
target_include_directories(rampart_synth_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rampart_synth_cli PRIVATE rampart::common rampart::synth CLI11::CLI11)
rampart_set_warnings(rampart_synth_cli)
install(TARGETS rampart_synth_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
