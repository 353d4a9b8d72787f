# The installed package works: install rampart to a scratch prefix, then configure, build and run a tiny
# program that finds it with find_package(rampart) (OMPL's habit).
add_test(NAME install.FindPackageBuildsAConsumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${PROJECT_BINARY_DIR}/test-tmp/install
    -DGENERATOR=${CMAKE_GENERATOR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
rampart_test_timeout(timeout 1200)
set_tests_properties(install.FindPackageBuildsAConsumer PROPERTIES LABELS install TIMEOUT ${timeout})
