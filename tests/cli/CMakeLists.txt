rampart_add_test(cli_map_tests
  SOURCES map_cli_test.cpp
  DEPS rampart::map nlohmann_json::nlohmann_json
  LABELS cli)
# the tests run the tool: build it first
add_dependencies(cli_map_tests rampart_cli)
rampart_add_test(cli_run_tests
  SOURCES run_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(cli_run_tests rampart_cli)
rampart_add_test(cli_limits_tests
  SOURCES limits_cli_test.cpp
  DEPS rampart::common
  LABELS cli)
add_dependencies(cli_limits_tests rampart_cli)
rampart_add_test(cli_batch_tests
  SOURCES batch_cli_test.cpp
  DEPS rampart::common nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(cli_batch_tests rampart_cli)
# rampart batch over two MPI ranks (docs/batch.md): the same table as --jobs, a killed rank reported
if(RAMPART_WITH_MPI AND MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli.BatchOverTwoMpiRanks
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch_mpi_test.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:rampart_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-tmp/batch_mpi)
  rampart_test_timeout(timeout 600)
  set_tests_properties(cli.BatchOverTwoMpiRanks PROPERTIES LABELS "cli;mpi" TIMEOUT ${timeout}
    PASS_REGULAR_EXPRESSION "(^|\n)PASS" FAIL_REGULAR_EXPRESSION "FAIL:")
endif()
