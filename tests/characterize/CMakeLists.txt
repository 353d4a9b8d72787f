rampart_add_test(characterize_tests
  SOURCES search_test.cpp scenes.cpp
  DEPS rampart::characterize
  LABELS characterize)
