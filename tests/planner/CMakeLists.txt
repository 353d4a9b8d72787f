rampart_add_test(planner_tests
  SOURCES task_controller_test.cpp design_test.cpp navigation_test.cpp belief_test.cpp
  DEPS rampart::planner
  LABELS planner)
