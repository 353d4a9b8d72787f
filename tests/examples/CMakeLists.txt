# Each program of examples/ runs and prints what it should (docs/examples.md).
# example_test(NAME -D… …): cmake -D… -P run_example.cmake (the -D settings must come before -P)
function(example_test name)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
  rampart_test_timeout(timeout 300)
  set_tests_properties(${name} PROPERTIES LABELS examples TIMEOUT ${timeout})
endfunction()
set(ex ${PROJECT_BINARY_DIR}/examples)
set(src ${PROJECT_SOURCE_DIR})

# the real office scan with a ledge template for its 0.75 m desks: several desk ledges, each from the
# floor region up 0.6-0.9 m
example_test(examples.CharacterizeScanFindsTheDeskLedges
  "-DCOMMAND=${ex}/example_characterize_scan^^${src}/data/real/freiburg1_360.bt^^${src}/tests/characterize/data/ledge-750.yaml"
  "-DEXPECT=^map [0-9]+ x [0-9]+ cells at 0.02 m"
  "-DCOUNT=^ledge-750: region [0-9]+ -> [0-9]+ \\(step 0\\.[6-8][0-9] m\\), [0-9]+ poses" -DMIN_COUNT=4)
example_test(examples.CharacterizeScanNamesAMissingFile
  "-DCOMMAND=${ex}/example_characterize_scan^^${src}/data/real/no-such-scan.bt" -DEXIT=2)

# Experiment II's task: explore until the goal is seen, then go to it, then nothing
example_test(examples.SynthesizeAndStepFollowsTheSensors
  "-DCOMMAND=${ex}/example_synthesize_and_step^^${src}/data/tasks/experiment2.task^^goal_seen=0,in_goal_zone=0^^goal_seen=0,in_goal_zone=0^^goal_seen=1,in_goal_zone=0^^goal_seen=1,in_goal_zone=1"
  "-DEXPECT=^realizable: [0-9]+ states^^step 1: goal_seen=0 in_goal_zone=0 -> state [0-9]+: explore=1 go_to_goal=0^^step 2: goal_seen=1 in_goal_zone=0 -> state [0-9]+: explore=0 go_to_goal=1^^step 3: goal_seen=1 in_goal_zone=1 -> state [0-9]+: explore=0 go_to_goal=0")
# without a task (the first argument is a reading): the shipped Experiment II task, as above
example_test(examples.SynthesizeAndStepDefaultsToTheShippedTask
  "-DCOMMAND=${ex}/example_synthesize_and_step^^goal_seen=0,in_goal_zone=0^^goal_seen=1,in_goal_zone=0"
  "-DEXPECT=^realizable: [0-9]+ states^^step 1: goal_seen=1 in_goal_zone=0 -> state [0-9]+: explore=0 go_to_goal=1")
# the task assumes a seen goal stays seen: losing it violates the environment assumptions
example_test(examples.SynthesizeAndStepRejectsAReadingTheTaskAssumesAway
  "-DCOMMAND=${ex}/example_synthesize_and_step^^${src}/data/tasks/experiment2.task^^goal_seen=0,in_goal_zone=0^^goal_seen=1,in_goal_zone=0^^goal_seen=0,in_goal_zone=0"
  -DEXIT=1 "-DEXPECT=step 2: goal_seen=0 in_goal_zone=0 violates the environment assumptions")

# Experiment II at its own seed: the bridge is built and used, and the verdict is rampart run's
example_test(examples.RunMissionBuildsTheBridgeAsRampartRunDoes
  "-DCOMMAND=${ex}/example_run_mission^^${src}/data/scenarios/experiment2.yaml^^2018"
  "-DEXPECT=structure_decision^^built bridge-[0-9]+ \\(bridge\\) at .*, used^^verdict: completed: "
  "-DSAME_VERDICT=$<TARGET_FILE:rampart_cli>^^--quiet^^run^^${src}/data/scenarios/experiment2.yaml^^--seed^^2018^^--quiet")
