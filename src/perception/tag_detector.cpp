#include "rampart/perception/tag_detector.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/matd.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>

#include <cmath>
#include <cstdlib>

#include "rampart/common/error.hpp"

namespace rampart::perception {

namespace {
// Debian's libapriltag 3.3 does not export matd_destroy; a matd_t is one calloc'd block (a flexible
// array member), which is what matd_destroy frees.
void FreeMatd(matd_t* m) { std::free(m); }
}  // namespace

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;
};

TagDetector::TagDetector(TagDetectorOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  impl_->family = tag36h11_create();
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family(impl_->detector, impl_->family);
  impl_->detector->quad_decimate = options.quad_decimate;
  impl_->detector->nthreads = options.threads;
  impl_->detector->refine_edges = 1;
  impl_->detector->quad_sigma = 0.0f;
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(impl_->detector);
  tag36h11_destroy(impl_->family);
}

planner::GreyImage ToGrey(const planner::ColorImage& image) {
  planner::GreyImage g;
  g.width = image.width;
  g.height = image.height;
  g.pixels.resize(static_cast<std::size_t>(g.width) * g.height);
  for (std::size_t i = 0; i < g.pixels.size(); ++i) {
    const double y =
        0.299 * image.rgb[3 * i] + 0.587 * image.rgb[3 * i + 1] + 0.114 * image.rgb[3 * i + 2];
    g.pixels[i] = static_cast<std::uint8_t>(std::lround(std::min(255.0, y)));
  }
  return g;
}

std::vector<TagDetection> TagDetector::Detect(const planner::GreyImage& image,
                                              const planner::CameraIntrinsics& K,
                                              const Eigen::Isometry3d& world_from_camera) const {
  RAMPART_THROW_IF(image.pixels.size() != std::size_t(image.width) * image.height,
                   SourceLocation{"downward frame"}, "grey image has {} pixels, not {}x{}",
                   image.pixels.size(), image.width, image.height);
  // apriltag reads through a stride; the image is contiguous, and the library does not write to it
  image_u8_t im{image.width, image.height, image.width,
                const_cast<std::uint8_t*>(image.pixels.data())};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &im);
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det;
    zarray_get(found, i, &det);
    if (det->decision_margin < options_.min_decision_margin) continue;
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    d.center_px = {det->c[0], det->c[1]};
    for (int k = 0; k < 4; ++k) d.corners_px[k] = {det->p[k][0], det->p[k][1]};
    apriltag_detection_info_t info;
    info.det = det;
    info.tagsize = options_.tag_size_m;
    info.fx = K.fx;
    info.fy = K.fy;
    info.cx = K.cx;
    info.cy = K.cy;
    apriltag_pose_t pose;
    d.pose_error = estimate_tag_pose(&info, &pose);
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R(r, c) = MATD_EL(pose.R, r, c);
    }
    d.camera_from_tag.linear() = R;
    d.camera_from_tag.translation() =
        Eigen::Vector3d(MATD_EL(pose.t, 0, 0), MATD_EL(pose.t, 1, 0), MATD_EL(pose.t, 2, 0));
    FreeMatd(pose.R);
    FreeMatd(pose.t);
    d.world_from_tag = world_from_camera * d.camera_from_tag;
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  return out;
}

std::vector<TagDetection> TagDetector::Detect(const planner::DownFrame& frame) const {
  return Detect(ToGrey(frame.color), frame.intrinsics, frame.world_from_camera);
}

}  // namespace rampart::perception
