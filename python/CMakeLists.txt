# The Python package `rampart` (docs/python.md): the extension module rampart._rampart (pybind11,
# numpy arrays through pybind11's runtime numpy API, no numpy headers) and the pure-Python files of
# python/rampart/, laid out together in ${CMAKE_BINARY_DIR}/python/rampart so that
# `PYTHONPATH=build/python python3 -c 'import rampart'` works from the build tree.

# An interpreter that has numpy (Debian's /usr/bin/python3 with python3-numpy; a python3 earlier on
# PATH, e.g. pyenv's, may lack it). The tests and the example run with the same one.
if(NOT DEFINED Python_EXECUTABLE)
  find_program(rampart_path_python3 python3)
  foreach(py /usr/bin/python3 ${rampart_path_python3})
    if(NOT Python_EXECUTABLE AND EXISTS "${py}")
      execute_process(COMMAND "${py}" -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(Python_EXECUTABLE "${py}" CACHE FILEPATH "The Python the bindings are built for")
      endif()
    endif()
  endforeach()
endif()
if(NOT Python_EXECUTABLE)
  message(STATUS "rampart: no python3 with numpy found; the Python bindings are not built")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "rampart: pybind11 not found (pybind11-dev); the Python bindings are not built")
  return()
endif()
message(STATUS "rampart: Python bindings for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# Where `cmake --install` puts the package, relative to the prefix: the site-packages layout of
# venvs and of Python's own `sysconfig` scheme (prefix/lib/python3.X/site-packages).
set(RAMPART_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Install directory of the Python package rampart, relative to the prefix")

set(package_dir "${CMAKE_BINARY_DIR}/python/rampart")
pybind11_add_module(rampart_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/maps.cpp
  src/analysis.cpp
  src/features.cpp
  src/synthesis.cpp
  src/strategy.cpp
  src/missions.cpp
  src/reference.cpp
  ${PROJECT_SOURCE_DIR}/apps/rampart/batch_no_mpi.cpp)  # rampart_run's batch in one process
set_target_properties(rampart_python PROPERTIES
  OUTPUT_NAME _rampart
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}")
# pybind11's headers through its SYSTEM include path (pybind11::headers): no warnings from them
target_link_libraries(rampart_python PRIVATE rampart_run rampart::map_convert rampart::characterize
  rampart::synth rampart::task rampart::library rampart::viz rampart::planner rampart::sim
  nlohmann_json::nlohmann_json)
target_include_directories(rampart_python PRIVATE ${PROJECT_SOURCE_DIR}/apps/rampart)
rampart_set_warnings(rampart_python)

# the pure-Python part of the package, copied beside the extension at build time
set(py_sources __init__.py errors.py)
set(py_outputs "")
foreach(f ${py_sources})
  add_custom_command(OUTPUT "${package_dir}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/rampart/${f}"
            "${package_dir}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rampart/${f}")
  list(APPEND py_outputs "${package_dir}/${f}")
endforeach()
add_custom_target(rampart_python_files ALL DEPENDS ${py_outputs})
add_dependencies(rampart_python rampart_python_files)

install(TARGETS rampart_python LIBRARY DESTINATION "${RAMPART_PYTHON_INSTALL_DIR}/rampart")
foreach(f ${py_sources})
  install(FILES "rampart/${f}" DESTINATION "${RAMPART_PYTHON_INSTALL_DIR}/rampart")
endforeach()

set(RAMPART_PYTHON_BUILT ON PARENT_SCOPE)
set(RAMPART_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" PARENT_SCOPE)
set(RAMPART_PYTHON_INSTALL_DIR "${RAMPART_PYTHON_INSTALL_DIR}" PARENT_SCOPE)

