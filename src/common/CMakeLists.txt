rampart_add_library(common
  SOURCES data_dir.cpp error.cpp file.cpp geometry.cpp log.cpp random.cpp text.cpp yaml.cpp
  PUBLIC_DEPS Eigen3::Eigen fmt::fmt spdlog::spdlog yaml-cpp)
# dladdr (data_dir.cpp): in libc since glibc 2.34, libdl before
target_link_libraries(rampart_common PRIVATE ${CMAKE_DL_LIBS})
