/** @file
 * AprilTag detection on the downward camera (paper §IV: the webcam on the sensor module's stem
 * tracks AprilTag fiducials on modules, blocks and wedges) with Debian's libapriltag (AprilTag 3,
 * family tag36h11, 8-bit grey input), and each tag's pose computed here as the library's
 * estimate_tag_pose does (orthogonal iteration from the homography's pose and from the planar
 * ambiguity's other tilt, the better of the two) but without the library writing to stderr.
 *
 * Tag frame (AprilTag 3): origin at the tag centre, x to the right of the tag image, y down the
 * image, z into the tag. A tag seen lying face up has z pointing down.
 */
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "rampart/planner/sensor_interface.hpp"

namespace rampart::perception {

struct TagDetectorOptions {
  double tag_size_m =
      0.056;  ///< side of the black square (the simulator's 80 mm faces carry 56 mm)
  float quad_decimate = 1.0f;
  int threads = 1;
  double min_decision_margin = 20.0;  ///< weaker detections are dropped
};

struct TagDetection {
  int id = -1;
  int hamming = 0;
  double decision_margin = 0.0;
  Eigen::Vector2d center_px{0, 0};
  std::array<Eigen::Vector2d, 4> corners_px;
  Eigen::Isometry3d camera_from_tag = Eigen::Isometry3d::Identity();
  /** world_from_camera (the frame's estimate) * camera_from_tag. */
  Eigen::Isometry3d world_from_tag = Eigen::Isometry3d::Identity();
  double pose_error = 0.0;  ///< object-space error of the pose (Lu et al. 2000), m^2
  /** Heading of the tag's x axis in the world's horizontal plane, radians. */
  double yaw_rad() const {
    const Eigen::Vector3d x = world_from_tag.linear().col(0);
    return std::atan2(x.y(), x.x());
  }
};

/** Owns an apriltag detector; not copyable; one per thread. */
class TagDetector {
 public:
  explicit TagDetector(TagDetectorOptions options = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /** Tags in a grey image seen through @p K from @p world_from_camera. */
  std::vector<TagDetection> Detect(const planner::GreyImage& image,
                                   const planner::CameraIntrinsics& K,
                                   const Eigen::Isometry3d& world_from_camera) const;
  /** Tags in a downward frame (its colour image converted to grey). */
  std::vector<TagDetection> Detect(const planner::DownFrame& frame) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TagDetectorOptions options_;
};

/** Luma (BT.601) of an RGB image. */
planner::GreyImage ToGrey(const planner::ColorImage& image);

}  // namespace rampart::perception
