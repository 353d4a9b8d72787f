# Perception is tested on frames the simulator renders (the library itself never includes sim).
rampart_add_test(perception_tests
  SOURCES fusion_test.cpp blobs_test.cpp tags_test.cpp
  DEPS rampart::perception rampart::sim apriltag::apriltag
  LABELS perception)
