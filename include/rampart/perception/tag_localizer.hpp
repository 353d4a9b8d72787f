/** @file
 * Drift correction on re-observed tags: the robot's stand-in for the SLAM of the paper's system
 * (§IV, RTAB-Map), which closed loops on what it had seen before.
 *
 * The first sighting of a tag stores where the robot then believed the tag was (a landmark: planar
 * x, y and yaw in the world of its estimate). A later sighting, measured relative to the robot,
 * implies a robot pose R' = L * (T_robot_tag)^-1; the estimate moves toward the mean implied pose
 * by a gain in [0, 1] (a fixed-gain filter: gain 1 trusts the landmark fully). A tag on a piece the
 * robot moves is forgotten when it picks the piece up and re-learnt at its next sighting.
 */
#pragma once

#include <map>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/perception/tag_detector.hpp"

namespace rampart::perception {

/** A tag seen from the robot: its planar pose in the robot frame (x forward, y left). */
struct TagObservation {
  int id = -1;
  Pose2 in_robot;
};

/** Planar pose of each detection in the robot frame, given the camera's pose on the robot. */
std::vector<TagObservation> ToRobotFrame(const std::vector<TagDetection>& detections,
                                         const Eigen::Isometry3d& robot_from_camera);

class TagLandmarks {
 public:
  TagLandmarks(double max_jump_m = 0.25, double max_jump_rad = 0.35)
      : max_jump_m_(max_jump_m), max_jump_rad_(max_jump_rad) {}
  /** Stores first sightings, and returns the corrected estimate of @p robot_estimate from the tags
   * seen before (unchanged if none). @p gain in [0, 1]. */
  Pose2 Update(const Pose2& robot_estimate, const std::vector<TagObservation>& observations,
               double gain, int* corrections = nullptr) {
    return Update(robot_estimate, observations, gain, gain, corrections);
  }
  /** The same with separate gains for the position and the heading (a filter's gains from the
   * estimate's and the measurement's variances). */
  Pose2 Update(const Pose2& robot_estimate, const std::vector<TagObservation>& observations,
               double gain_xy, double gain_yaw, int* corrections);
  /** Drops a landmark (its piece is being moved). */
  void Forget(int id) { landmarks_.erase(id); }
  bool Knows(int id) const { return landmarks_.count(id) > 0; }
  const std::map<int, Pose2>& landmarks() const { return landmarks_; }

 private:
  std::map<int, Pose2> landmarks_;
  double max_jump_m_;
  double max_jump_rad_;
};

}  // namespace rampart::perception
