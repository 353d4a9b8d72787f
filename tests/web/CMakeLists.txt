# The mission viewer, end to end: npm build, `rampart view`, Debian's Chromium headless (tests/web/e2e.mjs).
#
# The mission it views. Until the planner (issue 7) writes real logs this is the hand-made Experiment II;
# then it becomes the one line
#   set(RAMPART_E2E_MISSION --run ${PROJECT_SOURCE_DIR}/data/scenarios/experiment2.yaml)
set(RAMPART_E2E_MISSION --log ${PROJECT_SOURCE_DIR}/web/fixtures/experiment2-handmade.json)

add_test(NAME web.viewer_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-e2e.sh $<TARGET_FILE:rampart_cli> ${CMAKE_BINARY_DIR}
          ${RAMPART_E2E_MISSION})
set_tests_properties(web.viewer_e2e PROPERTIES TIMEOUT 300 LABELS web SKIP_RETURN_CODE 77)
