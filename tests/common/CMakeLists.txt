rampart_add_test(common_tests
  SOURCES data_dir_test.cpp error_test.cpp file_test.cpp geometry_test.cpp random_test.cpp yaml_test.cpp
  DEPS rampart::common
  LABELS common)
