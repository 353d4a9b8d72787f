# The installed package works: install rampart to a scratch prefix, then configure, build and run a tiny
# program that finds it with find_package(rampart) (OMPL's habit).
add_test(NAME install.FindPackageBuildsAConsumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${PROJECT_BINARY_DIR}/test-tmp/install
    -DGENERATOR=${CMAKE_GENERATOR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install.FindPackageBuildsAConsumer PROPERTIES LABELS install TIMEOUT 1200)
