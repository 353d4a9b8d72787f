rampart_add_test(sim_tests
  SOURCES scenario_test.cpp render_test.cpp simulator_test.cpp
  DEPS rampart::sim
  LABELS sim)

# the accelerated renderer bit for bit against the brute-force one (World::CastBruteForce)
rampart_add_test(sim_fast_render_tests
  SOURCES fast_render_test.cpp
  DEPS rampart::sim
  LABELS sim)

rampart_add_test(sim_cli_tests
  SOURCES sim_cli_test.cpp
  DEPS rampart::map
  LABELS "sim;cli")
# the tests run the tool: build it first
add_dependencies(sim_cli_tests rampart_cli)
