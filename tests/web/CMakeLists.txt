# The mission viewer, end to end: npm build, `rampart view`, Debian's Chromium headless (tests/web/e2e.mjs).
#
# The mission it views: a real Experiment II run by `rampart run … --seed 1 --out` (the hand-made log,
# web/fixtures/experiment2-handmade.json, is for `--log` and the unit tests).
set(RAMPART_E2E_MISSION --run ${PROJECT_SOURCE_DIR}/data/scenarios/experiment2.yaml)

add_test(NAME web.viewer_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-e2e.sh $<TARGET_FILE:rampart_cli> ${CMAKE_BINARY_DIR}
          ${RAMPART_E2E_MISSION})
rampart_test_timeout(timeout 300)
set_tests_properties(web.viewer_e2e PROPERTIES TIMEOUT ${timeout} LABELS web SKIP_RETURN_CODE 77)

# rampart view's bad input and its HTTP server (standard-library Python, no npm or browser needed)
find_program(RAMPART_PYTHON3 python3)
add_test(NAME web.view_cli
  COMMAND ${RAMPART_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view_cli_test.py $<TARGET_FILE:rampart_cli>
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-tmp/web-view-cli)
rampart_test_timeout(timeout 120)
set_tests_properties(web.view_cli PROPERTIES TIMEOUT ${timeout} LABELS "web;cli")

# the log a real `rampart run` writes (schema, modules, controller states, structure phases, goal zone)
# and the world's check of the verdict (a "completed" the world contradicts is a perception failure)
add_test(NAME web.run_log
  COMMAND ${RAMPART_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_log_test.py $<TARGET_FILE:rampart_cli>
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-tmp/web-run-log)
rampart_test_timeout(timeout 300)
set_tests_properties(web.run_log PROPERTIES TIMEOUT ${timeout} LABELS "web;cli")

# the viewer's log decoding and graph layout, with node's test runner (no npm install needed)
add_test(NAME web.viewer_unit
  COMMAND sh -c "command -v node >/dev/null || { echo 'SKIPPED: node is not installed'; exit 77; }; exec node --test \"$0\""
          ${CMAKE_CURRENT_SOURCE_DIR}/viewer_unit.test.mjs)
rampart_test_timeout(timeout 60)
set_tests_properties(web.viewer_unit PROPERTIES TIMEOUT ${timeout} LABELS web SKIP_RETURN_CODE 77)
