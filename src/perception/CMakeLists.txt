# Perception on rendered (or real) images: depth fusion into the elevation map, colour blobs, AprilTags.
# It sees only images and the robot's pose estimate, never the simulator's world (docs/simulation.md).
rampart_add_library(perception
  SOURCES elevation_fusion.cpp color_blobs.cpp tag_detector.cpp tag_localizer.cpp
  PUBLIC_DEPS rampart::planner_interfaces rampart::map
  PRIVATE_DEPS apriltag::apriltag apriltag::apriltag-utils)
