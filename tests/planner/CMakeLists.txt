rampart_add_test(planner_tests
  SOURCES bindings_test.cpp navigation_test.cpp belief_test.cpp relocalize_test.cpp
    crossing_test.cpp gap_perception_test.cpp ledge_edge_test.cpp gap_edges_test.cpp
    hidden_blocks_test.cpp first_top_test.cpp assembly_test.cpp drawer_shadow_test.cpp
    piece_bumps_test.cpp
    assembly_plan_test.cpp recovery_policies_test.cpp
  DEPS rampart::planner
  LABELS planner)
# Missions that end in known ways, in the simulator: their typed end reasons.
rampart_add_test(planner_end_reason_tests
  SOURCES end_reason_test.cpp felt_front_test.cpp
  DEPS rampart::sim_mission rampart::sim rampart::planner
  LABELS planner)
