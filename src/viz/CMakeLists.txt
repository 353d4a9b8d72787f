rampart_add_library(viz
  SOURCES canvas.cpp font.cpp map_render.cpp mission_log.cpp region_render.cpp feature_render.cpp
  PUBLIC_DEPS rampart::map nlohmann_json::nlohmann_json rampart::terrain rampart::characterize)
