rampart_add_library(common
  SOURCES error.cpp file.cpp geometry.cpp log.cpp random.cpp text.cpp yaml.cpp
  PUBLIC_DEPS Eigen3::Eigen fmt::fmt spdlog::spdlog yaml-cpp)
