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
# the batch table's rows from given runs (no mission run): the ending codes
rampart_add_test(cli_batch_table_tests
  SOURCES batch_table_test.cpp ${PROJECT_SOURCE_DIR}/apps/rampart/batch_no_mpi.cpp
  DEPS rampart_run
  LABELS cli)
# rampart batch over two MPI ranks (docs/batch.md): the same table as --jobs, a killed rank reported
if(RAMPART_WITH_MPI AND MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli.BatchOverTwoMpiRanks
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch_mpi_test.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:rampart_cli>
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-tmp/batch_mpi)
  rampart_test_timeout(timeout 600)
  set_tests_properties(cli.BatchOverTwoMpiRanks PROPERTIES LABELS "cli;mpi" TIMEOUT ${timeout}
    PASS_REGULAR_EXPRESSION "(^|\n)PASS" FAIL_REGULAR_EXPRESSION "FAIL:")
  # Under the sanitizers the ranks run without LeakSanitizer: at MPI_Finalize Open MPI leaves blocks
  # allocated by its components and then unloads them, so those leaks have no symbol to attribute or
  # suppress them by (docs/RELIABILITY.md, Sanitizers). AddressSanitizer and UBSan stay on in the
  # ranks, and the same batches run with --jobs 2 in this test keep leak detection.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    set_property(TEST cli.BatchOverTwoMpiRanks APPEND PROPERTY ENVIRONMENT
                 "RAMPART_MPI_ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
