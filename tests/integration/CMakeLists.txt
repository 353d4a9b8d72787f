# Scenario runs end to end through `rampart run` / `rampart batch` (fixed seeds).
rampart_add_test(integration_scenarios
  SOURCES scenarios_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_scenarios rampart_cli)
# Experiment II's perception-side recovery (session 5): recalibrate_camera end to end.
rampart_add_test(integration_gap_recovery
  SOURCES gap_recovery_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(integration_gap_recovery rampart_cli)
