# The Python package's tests (pytest, python3-pytest), one CTest test per file, with the build tree's
# package on PYTHONPATH; they compare with the CLI, so they need it built too.
if(NOT RAMPART_PYTHON_BUILT)
  return()
endif()
execute_process(COMMAND "${RAMPART_PYTHON_EXECUTABLE}" -c "import pytest, matplotlib"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(STATUS "rampart: ${RAMPART_PYTHON_EXECUTABLE} lacks pytest or matplotlib "
                 "(python3-pytest, python3-matplotlib); the Python tests are not registered")
  return()
endif()

# Under the sanitizers (the asan preset) the extension module is instrumented but python3 is not:
# the sanitizer runtimes must be loaded first, so the tests preload them, and leak detection is off
# (the interpreter keeps its objects to the end by design; the CLI's leaks are checked by the C++
# CLI tests, which run it without the preload).
set(sanitizer_env "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(sanitizer_env ";LD_PRELOAD=${asan_runtime}:${ubsan_runtime};ASAN_OPTIONS=detect_leaks=0")
endif()

rampart_test_timeout(timeout 900)
foreach(name maps analysis synthesis missions example installed)
  add_test(NAME python_${name}
    COMMAND "${RAMPART_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python_${name} PROPERTIES
    LABELS python
    TIMEOUT ${timeout}
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;RAMPART_SOURCE_DIR=${PROJECT_SOURCE_DIR};RAMPART_CLI=$<TARGET_FILE:rampart_cli>;RAMPART_BINARY_DIR=${CMAKE_BINARY_DIR};RAMPART_PYTHON_INSTALL_DIR=${RAMPART_PYTHON_INSTALL_DIR}${sanitizer_env}")
endforeach()
