add_executable(rampart_cli
  main.cpp
  sim_commands.cpp
  view_commands.cpp
  map_commands.cpp
  characterize_commands.cpp
  task_commands.cpp
  library_commands.cpp
  synth_commands.cpp
  run_commands.cpp
  world_check.cpp
  verdicts.cpp
  generate_commands.cpp)
set_target_properties(rampart_cli PROPERTIES OUTPUT_NAME rampart)
target_include_directories(rampart_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rampart_cli PRIVATE rampart::common rampart::map_convert rampart::viz CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_link_libraries(rampart_cli PRIVATE rampart::synth)
target_link_libraries(rampart_cli PRIVATE rampart::characterize)
target_link_libraries(rampart_cli PRIVATE rampart::task rampart::library)
target_link_libraries(rampart_cli PRIVATE rampart::planner rampart::sim)
target_link_libraries(rampart_cli PRIVATE rampart::sim rampart::perception)
target_link_libraries(rampart_cli PRIVATE rampart::sim_generate)
rampart_set_warnings(rampart_cli)
install(TARGETS rampart_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
