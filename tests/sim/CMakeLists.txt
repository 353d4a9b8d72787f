rampart_add_test(sim_tests SOURCES scenario_test.cpp render_test.cpp simulator_test.cpp DEPS
                     rampart::sim LABELS sim)
