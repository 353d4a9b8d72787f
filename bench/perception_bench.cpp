// Tag poses: the tag detector's own estimate (src/perception/tag_pose_internal.hpp) beside the one
// it replaces, libapriltag 3.3's estimate_tag_pose, on the same detections of one downward frame
// (Experiment II's start, 640 x 480: the wedges' and the block's tags). docs/PERFORMANCE.md, ## Tag
// poses.
#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <vector>

#include "perception/tag_pose_internal.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"

namespace rampart {
namespace {

/** The detections of Experiment II's first downward frame, and the frame's intrinsics. */
struct Detections {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  zarray_t* found = nullptr;
  planner::CameraIntrinsics K;
  planner::GreyImage grey;

  Detections() {
    sim::Simulator sim(
        sim::LoadScenario(std::string(RAMPART_SOURCE_DIR) + "/data/scenarios/experiment2.yaml"));
    const planner::DownFrame frame = sim.CaptureDown();
    K = frame.intrinsics;
    grey = perception::ToGrey(frame.color);
    apriltag_detector_add_family(detector, family);
    detector->refine_edges = 1;
    detector->quad_sigma = 0.0f;
    image_u8_t im{grey.width, grey.height, grey.width, grey.pixels.data()};
    found = apriltag_detector_detect(detector, &im);
  }
  ~Detections() {
    apriltag_detections_destroy(found);
    apriltag_detector_destroy(detector);
    tag36h11_destroy(family);
  }
  apriltag_detection_t* at(int i) const {
    apriltag_detection_t* det;
    zarray_get(found, i, &det);
    return det;
  }
};

void BM_LibraryEstimateTagPose(benchmark::State& state) {
  const Detections d;
  const int n = zarray_size(d.found);
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) {
      apriltag_detection_info_t info{d.at(i), 0.056, d.K.fx, d.K.fy, d.K.cx, d.K.cy};
      apriltag_pose_t pose;
      benchmark::DoNotOptimize(estimate_tag_pose(&info, &pose));
      std::free(pose.R);  // Debian's 3.3 exports no matd_destroy; a matd_t is one calloc'd block
      std::free(pose.t);
    }
  }
  state.counters["tags"] = n;
  state.counters["poses/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LibraryEstimateTagPose)->Unit(benchmark::kMicrosecond);

void BM_DetectorEstimateTagPose(benchmark::State& state) {
  const Detections d;
  const int n = zarray_size(d.found);
  std::vector<std::array<Eigen::Vector2d, 4>> corners(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) corners[i][k] = {d.at(i)->p[k][0], d.at(i)->p[k][1]};
  }
  for (auto _ : state) {
    for (int i = 0; i < n; ++i)
      benchmark::DoNotOptimize(perception::internal::EstimateTagPose(corners[i], d.K, 0.056, 50));
  }
  state.counters["tags"] = n;
  state.counters["poses/s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DetectorEstimateTagPose)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rampart

BENCHMARK_MAIN();
