# The task language (paper §III-C): structured English compiled to GR(1) specifications.
rampart_add_library(task
  SOURCES task.cpp names.cpp write.cpp initial_check.cpp
  PUBLIC_DEPS rampart::synth)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/tasks/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rampart/tasks
        FILES_MATCHING PATTERN "*.task")
