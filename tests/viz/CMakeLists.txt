# The mission log's unit tests validate written logs against docs/mission-log.schema.json with Debian's
# python3-jsonschema (scripts/install-deps.sh): find a python3 that has it.
find_program(RAMPART_PYTHON3 python3)
set(rampart_schema_python "")
foreach(py /usr/bin/python3 ${RAMPART_PYTHON3})
  if(NOT rampart_schema_python AND EXISTS "${py}")
    execute_process(COMMAND "${py}" -c "import jsonschema" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(rampart_schema_python "${py}")
    endif()
  endif()
endforeach()

rampart_add_test(viz_mission_log_test
  SOURCES mission_log_test.cpp
  DEPS rampart::viz
  LABELS viz)
target_compile_definitions(viz_mission_log_test PRIVATE
  RAMPART_SCHEMA_PYTHON="${rampart_schema_python}")
