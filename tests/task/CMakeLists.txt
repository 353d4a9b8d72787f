rampart_add_test(task_tests
  SOURCES task_test.cpp limits_test.cpp
  DEPS rampart::task
  LABELS task)

# the CLI: rampart task compile|synth
rampart_add_test(cli_task_tests
  SOURCES task_cli_test.cpp
  DEPS rampart::task
  LABELS task cli)
add_dependencies(cli_task_tests rampart_cli)
