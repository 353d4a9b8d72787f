# Traversable regions and the region adjacency graph (paper §III-A preprocessing).
rampart_add_library(terrain
  SOURCES regions.cpp
  PUBLIC_DEPS rampart::map)
