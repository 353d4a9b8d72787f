rampart_add_library(viz
  SOURCES canvas.cpp font.cpp map_render.cpp
  PUBLIC_DEPS rampart::map)
