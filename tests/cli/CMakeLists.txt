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
