rampart_add_test(map_tests
  SOURCES elevation_map_test.cpp grid_sampler_test.cpp native_io_test.cpp point_cloud_test.cpp
    ceiling_test.cpp
  DEPS rampart::map
  LABELS map)

rampart_add_test(map_real_data_tests
  SOURCES real_data_test.cpp
  DEPS rampart::map_convert
  LABELS "map;real-data")

if(RAMPART_WITH_PCL)
  rampart_add_test(map_pcl_tests
    SOURCES pcl_adapter_test.cpp
    DEPS rampart::map_pcl
    LABELS map)
endif()

if(RAMPART_WITH_OCTOMAP)
  rampart_add_test(map_octomap_tests
    SOURCES octomap_adapter_test.cpp
    DEPS rampart::map_octomap
    LABELS map)
endif()
