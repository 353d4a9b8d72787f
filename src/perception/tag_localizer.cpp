#include "rampart/perception/tag_localizer.hpp"

#include <cmath>

namespace rampart::perception {

std::vector<TagObservation> ToRobotFrame(const std::vector<TagDetection>& detections,
                                         const Eigen::Isometry3d& robot_from_camera) {
  std::vector<TagObservation> out;
  for (const TagDetection& d : detections) {
    const Eigen::Isometry3d T = robot_from_camera * d.camera_from_tag;
    const Eigen::Vector3d x = T.linear().col(0);
    out.push_back(
        {d.id, Pose2(T.translation().x(), T.translation().y(), std::atan2(x.y(), x.x()))});
  }
  return out;
}

Pose2 TagLandmarks::Update(const Pose2& robot_estimate,
                           const std::vector<TagObservation>& observations, double gain_xy,
                           double gain_yaw, int* corrections) {
  // re-observed tags: their stored world positions and where they are seen from the robot
  std::vector<Position2> world, body;
  double sc = 0, ss = 0;
  for (const TagObservation& o : observations) {
    const auto it = landmarks_.find(o.id);
    if (it == landmarks_.end()) {
      landmarks_[o.id] = robot_estimate * o.in_robot;
      continue;
    }
    world.push_back(it->second.translation());
    body.push_back(o.in_robot.translation());
    const Pose2 implied = it->second * o.in_robot.Inverse();
    sc += std::cos(implied.yaw());
    ss += std::sin(implied.yaw());
  }
  const int n = static_cast<int>(world.size());
  if (corrections) *corrections = n;
  if (n == 0) return robot_estimate;
  // one tag: its small image fixes its position better than its orientation, so its heading counts
  // half
  double yaw =
      robot_estimate.yaw() + 0.5 * AngleDifference(std::atan2(ss, sc), robot_estimate.yaw());
  // two or more tags: the heading from their positions (2D Kabsch), which a tag's own small image
  // measures less well than the spread between tags
  Position2 cw(0, 0), cb(0, 0);
  for (int i = 0; i < n; ++i) {
    cw += world[i];
    cb += body[i];
  }
  cw /= n;
  cb /= n;
  if (n >= 2) {
    double sxx = 0, sxy = 0;
    for (int i = 0; i < n; ++i) {
      const Position2 a = body[i] - cb, b = world[i] - cw;
      sxx += a.dot(b);
      sxy += a.x() * b.y() - a.y() * b.x();
    }
    double spread = 0;
    for (int i = 0; i < n; ++i) spread += (body[i] - cb).squaredNorm();
    if (spread > 0.05 * 0.05) yaw = std::atan2(sxy, sxx);
  }
  const Eigen::Matrix2d R = Pose2(0, 0, yaw).rotation();
  const Position2 t = cw - R * cb;
  const Pose2 implied(t, yaw);
  // a correction larger than drift can explain is a misdetection: ignore it
  if ((implied.translation() - robot_estimate.translation()).norm() > max_jump_m_ ||
      std::abs(AngleDifference(implied.yaw(), robot_estimate.yaw())) > max_jump_rad_) {
    if (corrections) *corrections = 0;
    return robot_estimate;
  }
  const Position2 p = robot_estimate.translation() +
                      gain_xy * (implied.translation() - robot_estimate.translation());
  return Pose2(
      p, robot_estimate.yaw() + gain_yaw * AngleDifference(implied.yaw(), robot_estimate.yaw()));
}

}  // namespace rampart::perception
