# A program outside the rampart tree, built against the installed package.
cmake_minimum_required(VERSION 3.25)
project(rampart_consumer C CXX)
find_package(rampart REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rampart::map_convert)
