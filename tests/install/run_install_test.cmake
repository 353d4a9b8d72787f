cmake_minimum_required(VERSION 3.25)  # the policies of the project (IN_LIST, …)
# cmake -P script: install rampart to a scratch prefix, check the exported targets name no absolute path,
# build a consumer linking every exported target against the installed package, and run it: it reads a
# map and runs a shipped scenario (installed under share/rampart/scenarios), whose verdict must be the
# one the installed `rampart run` gives for the same seed; then build examples/ against the package and
# run one.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(seed 2018)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
set(config_dir "${prefix}/lib/cmake/rampart")
foreach(f rampartConfig.cmake rampartTargets.cmake FindBuDDy.cmake)
  if(NOT EXISTS "${config_dir}/${f}")
    message(FATAL_ERROR "install did not produce lib/cmake/rampart/${f}")
  endif()
endforeach()

# the exported targets: imported targets of dependencies, never a library file by absolute path
file(GLOB target_files "${config_dir}/rampartTargets*.cmake")
foreach(f ${target_files})
  file(STRINGS "${f}" lines REGEX "INTERFACE_LINK_LIBRARIES|INTERFACE_INCLUDE_DIRECTORIES")
  foreach(line ${lines})
    if(line MATCHES "\"/|;/")
      message(FATAL_ERROR "${f} names an absolute path: ${line}")
    endif()
  endforeach()
endforeach()
file(STRINGS "${config_dir}/rampartTargets.cmake" decls REGEX "^add_library\\(rampart::")
set(targets "")
foreach(d ${decls})
  string(REGEX REPLACE "^add_library\\((rampart::[a-z_]+) .*" "\\1" t "${d}")
  list(APPEND targets ${t})
endforeach()
foreach(required rampart::planner rampart::sim rampart::sim_mission rampart::map_convert)
  if(NOT required IN_LIST targets)
    message(FATAL_ERROR "the package does not export ${required} (exports: ${targets})")
  endif()
endforeach()
message(STATUS "exported targets: ${targets}")

string(REPLACE ";" "," target_csv "${targets}")  # one argument through run()'s ARGN
run(${CMAKE_COMMAND} -S "${CONSUMER_SRC}" -B "${WORK_DIR}/consumer-build" -G "${GENERATOR}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release "-DRAMPART_TARGETS=${target_csv}")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/consumer-build")

set(scenario "${prefix}/share/rampart/scenarios/experiment2.yaml")
run("${WORK_DIR}/consumer-build/consumer" "${SOURCE_DIR}/data/real/freiburg1_360.bt" "${scenario}" ${seed})
set(consumer_output "${last_output}")
string(FIND "${consumer_output}" "consumer: map 354 x 380" found)
if(found EQUAL -1)
  message(FATAL_ERROR "unexpected consumer output: ${consumer_output}")
endif()
string(REGEX MATCH "verdict: [^\n]*" consumer_verdict "${consumer_output}")
if(NOT consumer_verdict MATCHES "^verdict: completed: ")
  message(FATAL_ERROR "the consumer's mission did not complete: ${consumer_output}")
endif()
run("${prefix}/bin/rampart" --quiet run "${scenario}" --seed ${seed} --quiet)
string(REGEX MATCH "verdict: [^\n]*" cli_verdict "${last_output}")
if(NOT consumer_verdict STREQUAL cli_verdict)
  message(FATAL_ERROR "consumer and rampart run differ:\n  ${consumer_verdict}\n  ${cli_verdict}")
endif()
message(STATUS "${consumer_output}")

# examples/ builds on its own against the installed package too (docs/examples.md)
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/examples-build" -G "${GENERATOR}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/examples-build")
run("${WORK_DIR}/examples-build/example_synthesize_and_step" "${prefix}/share/rampart/tasks/experiment2.task"
    "goal_seen=0,in_goal_zone=0" "goal_seen=0,in_goal_zone=0")
if(NOT last_output MATCHES "step 1: goal_seen=0 in_goal_zone=0 -> state [0-9]+: explore=1 go_to_goal=0")
  message(FATAL_ERROR "unexpected output of the standalone example: ${last_output}")
endif()
