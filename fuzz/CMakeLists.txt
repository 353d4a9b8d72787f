# libFuzzer targets (configure with the `fuzz` preset: clang, RAMPART_BUILD_FUZZERS=ON). `make fuzz` runs
# each for FUZZ_SECONDS. A target is one file fuzz/<name>_fuzz.cpp defining LLVMFuzzerTestOneInput; its
# seed corpus is fuzz/corpus/<name>/ (optional).
add_custom_target(fuzzers)  # `make fuzz` builds just these, not the tool and the tests

function(rampart_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
  add_dependencies(fuzzers fuzz_${name})
endfunction()

# map readers
rampart_add_fuzzer(map_png DEPS rampart::map)
rampart_add_fuzzer(map_yaml DEPS rampart::map)
if(RAMPART_WITH_PCL)
  rampart_add_fuzzer(map_pcd DEPS rampart::map_pcl)
  rampart_add_fuzzer(map_ply DEPS rampart::map_pcl)
endif()
if(RAMPART_WITH_OCTOMAP)
  rampart_add_fuzzer(map_octomap DEPS rampart::map_octomap)     # .bt
  rampart_add_fuzzer(map_octomap_ot DEPS rampart::map_octomap)  # .ot
endif()

# feature templates (characterization)
rampart_add_fuzzer(characterize_template DEPS rampart::characterize)

# simulator scenarios
rampart_add_fuzzer(scenario DEPS rampart::sim)

# mission logs (`rampart view --log`)
rampart_add_fuzzer(mission_log DEPS rampart::viz)

# task language and libraries
rampart_add_fuzzer(task_parser DEPS rampart::task)
rampart_add_fuzzer(library_yaml DEPS rampart::library)
rampart_add_fuzzer(library_structure DEPS rampart::library)

# GR(1) specification readers
rampart_add_fuzzer(synth_slugsin DEPS rampart::synth)
rampart_add_fuzzer(synth_structured DEPS rampart::synth)
