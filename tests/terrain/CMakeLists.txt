rampart_add_test(terrain_tests
  SOURCES regions_test.cpp ${PROJECT_SOURCE_DIR}/tests/characterize/scenes.cpp
  DEPS rampart::terrain
  LABELS terrain)
