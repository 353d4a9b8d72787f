# Environment characterization: feature templates and the exhaustive pose search (paper §III-A).
rampart_add_library(characterize
  SOURCES template.cpp search.cpp refine.cpp report.cpp
  PUBLIC_DEPS rampart::terrain
  PRIVATE_DEPS Threads::Threads)
target_compile_definitions(rampart_characterize PRIVATE
  RAMPART_SOURCE_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/data/templates"
  RAMPART_INSTALLED_TEMPLATE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rampart/templates")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rampart/templates
        FILES_MATCHING PATTERN "*.yaml")
