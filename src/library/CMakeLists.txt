# Robot design library and structure library (paper §III-C): configurations, behaviours, matching,
# reconfigurations; structures with templates, assembly plans and generated ramps and bridges.
rampart_add_library(library
  SOURCES design_library.cpp structure.cpp builder.cpp
  PUBLIC_DEPS rampart::characterize rampart::synth)
target_compile_definitions(rampart_library PRIVATE
  RAMPART_SOURCE_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/data/library"
  RAMPART_INSTALLED_LIBRARY_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rampart/library"
  RAMPART_SOURCE_STRUCTURE_DIR="${PROJECT_SOURCE_DIR}/data/structures"
  RAMPART_INSTALLED_STRUCTURE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rampart/structures")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/library/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rampart/library
        FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/structures/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rampart/structures
        FILES_MATCHING PATTERN "*.yaml")
