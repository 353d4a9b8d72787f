// The tag detector's pose estimate (tag_detector.cpp), internal: for its benchmark beside
// libapriltag's estimate_tag_pose (bench/perception_bench.cpp).
#pragma once

#include <Eigen/Core>
#include <array>

#include "rampart/planner/sensor_interface.hpp"

namespace rampart::perception::internal {

/** A tag's pose in the camera frame (x right, y down, z forward) and its object-space error. */
struct TagPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double error = 0.0;  ///< sum over the corners of |(I - F_i)(R p_i + t)|^2 (Lu et al. 2000), m^2
};

/**
 * The pose of a tag of side @p tag_size_m from its four corners in pixels (AprilTag 3's order), as
 * libapriltag's estimate_tag_pose computes it but without writing to stderr: the plane homography's
 * pose refined by @p iterations of orthogonal iteration (Lu, Hager, Mjolsness 2000), then the
 * planar ambiguity's other tilt (the tag's normal mirrored about the line of sight, Schweighofer
 * and Pinz 2006) refined the same way; the one of lower object-space error wins.
 */
TagPose EstimateTagPose(const std::array<Eigen::Vector2d, 4>& corners_px,
                        const planner::CameraIntrinsics& K, double tag_size_m, int iterations);

}  // namespace rampart::perception::internal
