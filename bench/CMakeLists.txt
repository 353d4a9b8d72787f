# Google Benchmark programs, one per topic: rampart_add_benchmark(<name> SOURCES … DEPS …) builds
# build/bin/bench_<name>. scripts/run-benchmarks.sh runs them all.
function(rampart_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(bench_${name} PRIVATE RAMPART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  rampart_set_warnings(bench_${name})
endfunction()

rampart_add_benchmark(characterize
  SOURCES characterize_bench.cpp ${PROJECT_SOURCE_DIR}/tests/characterize/scenes.cpp
  DEPS rampart::characterize)
target_include_directories(bench_characterize PRIVATE ${PROJECT_SOURCE_DIR}/tests)

rampart_add_benchmark(sim SOURCES sim_bench.cpp DEPS rampart::sim rampart::perception)

# tag poses: the detector's own estimate beside libapriltag's estimate_tag_pose (docs/PERFORMANCE.md)
rampart_add_benchmark(perception SOURCES perception_bench.cpp
  DEPS rampart::perception rampart::sim apriltag::apriltag)

# GR(1) synthesis over the slugs suite, beside slugs' recorded times (docs/PERFORMANCE.md)
rampart_add_benchmark(synth SOURCES synth_bench.cpp DEPS rampart::synth)

# The planner's calibration / recovery benchmark (docs/RESULTS.md): whole missions in the simulator.
rampart_add_benchmark(planner
  SOURCES planner_bench.cpp ${PROJECT_SOURCE_DIR}/apps/rampart/run_commands.cpp
          ${PROJECT_SOURCE_DIR}/apps/rampart/batch.cpp ${PROJECT_SOURCE_DIR}/apps/rampart/batch_no_mpi.cpp
          ${PROJECT_SOURCE_DIR}/apps/rampart/world_check.cpp
          ${PROJECT_SOURCE_DIR}/apps/rampart/verdicts.cpp
          ${PROJECT_SOURCE_DIR}/apps/rampart/generate_commands.cpp
  DEPS rampart::planner rampart::sim rampart::sim_mission rampart::sim_generate rampart::viz CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(bench_planner PRIVATE ${PROJECT_SOURCE_DIR}/apps/rampart)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)

if(RAMPART_WITH_PCL AND RAMPART_WITH_OCTOMAP)
  rampart_add_benchmark(map SOURCES map_bench.cpp DEPS rampart::map_convert octomap)
endif()
