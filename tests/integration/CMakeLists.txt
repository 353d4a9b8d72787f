# Scenario runs end to end through `rampart run` / `rampart batch`.
rampart_add_test(integration_scenarios
  SOURCES scenarios_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_scenarios rampart_cli)
# Experiment II: a gap truly too wide for the pieces stays cannot (recalibrate_camera finds no bias).
rampart_add_test(integration_gap_recovery
  SOURCES gap_recovery_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_gap_recovery rampart_cli)
# Scripted situations (`script:`, docs/simulation.md): one stated error each, no random fault.
rampart_add_test(integration_scripted
  SOURCES scripted_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_scripted rampart_cli)
# Recovery policies of the registry, each on the scripted situation it is for.
rampart_add_test(integration_scripted_policies
  SOURCES scripted_policies_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_scripted_policies rampart_cli)
# The assembly plan's controller drives construction and shows in mission.json.
rampart_add_test(integration_assembly_plan
  SOURCES assembly_plan_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_assembly_plan rampart_cli)
# The normal loop's corrections with recovery off, on scripted situations.
rampart_add_test(integration_closed_loop
  SOURCES closed_loop_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_closed_loop rampart_cli)
# The registration check (reject_frame) on a scripted situation, in process (no CLI switch for it).
rampart_add_test(integration_scripted_registration
  SOURCES registration_test.cpp
  DEPS rampart::sim_mission rampart::sim rampart::planner nlohmann_json::nlohmann_json
  LABELS integration)
# Sensing during skills: a scripted world event preempts a skill (data/scenarios/divert.yaml).
rampart_add_test(integration_preemption
  SOURCES preemption_test.cpp
  DEPS rampart::sim_mission rampart::sim rampart::planner
  LABELS integration planner)
