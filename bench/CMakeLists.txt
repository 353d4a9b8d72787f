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
