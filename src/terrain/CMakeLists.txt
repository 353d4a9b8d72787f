# Traversable regions and the region adjacency graph (paper §III-A preprocessing).
rampart_add_library(terrain
  SOURCES regions.cpp report.cpp
  PUBLIC_DEPS rampart::map nlohmann_json::nlohmann_json)
