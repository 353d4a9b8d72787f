# Core: Eigen, libpng and yaml-cpp only.
rampart_add_library(map
  SOURCES elevation_map.cpp grid_sampler.cpp io.cpp png.cpp point_cloud.cpp ceiling.cpp
  PUBLIC_DEPS rampart::common
  PRIVATE_DEPS PNG::PNG)

# Adapters (grid_map style): heavy dependencies stay out of the core.
set(convert_deps rampart::map)
if(RAMPART_WITH_PCL)
  rampart_add_library(map_pcl
    SOURCES pcl_adapter.cpp cloud_header.cpp
    PUBLIC_DEPS rampart::map
    PRIVATE_DEPS pcl_common pcl_io pcl_sample_consensus pcl_segmentation)
  target_include_directories(rampart_map_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(rampart_map_pcl PRIVATE ${PCL_DEFINITIONS})
  list(APPEND convert_deps rampart::map_pcl)
endif()
if(RAMPART_WITH_OCTOMAP)
  rampart_add_library(map_octomap
    SOURCES octomap_adapter.cpp
    PUBLIC_DEPS rampart::map
    PRIVATE_DEPS octomap)  # OctoMap's imported target (it brings octomath and the include path)
  list(APPEND convert_deps rampart::map_octomap)
endif()

# Every format through one call, chosen by extension.
rampart_add_library(map_convert
  SOURCES convert.cpp
  PUBLIC_DEPS ${convert_deps})
