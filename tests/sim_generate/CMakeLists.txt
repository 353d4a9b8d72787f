rampart_add_test(sim_generate_tests
  SOURCES generate_test.cpp
  DEPS rampart::sim_generate
  LABELS sim)

# `rampart scenario generate` as a user runs it
rampart_add_test(sim_generate_cli_tests
  SOURCES generate_cli_test.cpp
  DEPS rampart::sim
  LABELS "sim;cli")
add_dependencies(sim_generate_cli_tests rampart_cli)
