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
                           const std::vector<TagObservation>& observations, double gain,
                           int* corrections) {
  double sx = 0, sy = 0, sc = 0, ss = 0;
  int n = 0;
  for (const TagObservation& o : observations) {
    const auto it = landmarks_.find(o.id);
    if (it == landmarks_.end()) {
      landmarks_[o.id] = robot_estimate * o.in_robot;
      continue;
    }
    const Pose2 implied = it->second * o.in_robot.Inverse();
    sx += implied.x();
    sy += implied.y();
    sc += std::cos(implied.yaw());
    ss += std::sin(implied.yaw());
    ++n;
  }
  if (corrections) *corrections = n;
  if (n == 0) return robot_estimate;
  const Pose2 mean(sx / n, sy / n, std::atan2(ss, sc));
  return Interpolate(robot_estimate, mean, gain);
}

}  // namespace rampart::perception
