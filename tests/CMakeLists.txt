# Test support: a main() whose listener fails any test that logs an unexpected warning (MuJoCo's habit),
# and helpers to find test data.
add_library(rampart_test_support STATIC support/test_main.cpp support/test_support.cpp support/run_cli.cpp)
target_include_directories(rampart_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rampart_test_support PUBLIC rampart::common GTest::gtest)
target_compile_definitions(rampart_test_support PUBLIC
  RAMPART_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RAMPART_BINARY_DIR="${PROJECT_BINARY_DIR}")
rampart_set_warnings(rampart_test_support)

add_subdirectory(common)
add_subdirectory(map)
add_subdirectory(terrain)
add_subdirectory(characterize)
add_subdirectory(synth)
add_subdirectory(task)
add_subdirectory(library)
add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(sim_generate)
add_subdirectory(viz)
add_subdirectory(planner)
add_subdirectory(integration)
add_subdirectory(web)
add_subdirectory(cli)
add_subdirectory(install)
add_subdirectory(python)  # the Python package (python/), when it is built
if(RAMPART_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
