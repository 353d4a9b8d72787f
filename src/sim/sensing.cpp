// The simulator's pose estimate and cameras: localisation on tags, the estimate, the frames.
#include <algorithm>
#include <cmath>

#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/perception/tag_localizer.hpp"
#include "rampart/sim/simulator.hpp"
#include "simulator_internal.hpp"

namespace rampart::sim {

using namespace internal;

void Simulator::Localise() {
  since_localise_s_ = 0.0;
  if (!localisation_on_ || !tag_detector_) return;
  // a robot that has not moved since the last look learns nothing new
  if (last_localised_ && (pose_.translation() - last_localised_->translation()).norm() < 0.03 &&
      std::abs(AngleDifference(pose_.yaw(), last_localised_->yaw())) < 0.05 &&
      world_version_ == last_localised_version_) {
    return;
  }
  last_localised_ = pose_;
  last_localised_version_ = world_version_;
  // the localiser reads the webcam at half resolution (as AprilTag's quad_decimate = 2 would),
  // without anti-aliasing: a quarter of the planner's frame and a sixteenth of its rays
  DownCameraSpec spec = scenario_.sensors.down;
  spec.width = std::max(16, spec.width / 2);
  spec.height = std::max(12, spec.height / 2);
  spec.supersample = 1;
  const planner::CameraIntrinsics K = DownIntrinsics(spec);
  const Eigen::Isometry3d robot_from_camera = DownCameraInRobot(spec);
  planner::ColorImage image;
  Render(world_, K, RobotInWorld(pose_, z_) * robot_from_camera, {}, spec.color_noise, rng_sensor_,
         {}, &image, nullptr, 1);
  const auto detections = tag_detector_->Detect(perception::ToGrey(image), K,
                                                RobotInWorld(est_pose_, z_) * robot_from_camera);
  ++localisation_frames_;
  std::vector<perception::TagObservation> obs =
      perception::ToRobotFrame(detections, robot_from_camera);
  // tags of carried pieces move with the robot: they say nothing about drift
  obs.erase(std::remove_if(obs.begin(), obs.end(),
                           [&](const perception::TagObservation& o) {
                             const int p = world_.PieceWithTag(o.id);
                             return p >= 0 && world_.state().pieces[p].carried;
                           }),
            obs.end());
  // a filter's gains: the estimate's variance against the measurement's (a tag's position to about
  // 1 cm; the heading to about 1 degree from two tags' spread, 4 degrees from one tag's image),
  // capped by the scenario's correction gain
  int known = 0;
  for (const auto& o : obs) known += landmarks_->Knows(o.id) ? 1 : 0;
  const double cap = scenario_.sensors.odometry.correction_gain;
  const double r_xy = 1e-4, r_yaw = std::pow(DegToRad(known >= 2 ? 1.0 : 4.0), 2);
  const double p_xy = 0.5 * (est_cov_(0, 0) + est_cov_(1, 1)), p_yaw = est_cov_(2, 2);
  const double g_xy = std::min(cap, p_xy / (p_xy + r_xy));
  const double g_yaw = std::min(cap, p_yaw / (p_yaw + r_yaw));
  int n = 0;
  est_pose_ = landmarks_->Update(est_pose_, obs, g_xy, g_yaw, &n);
  if (n > 0) {
    ++corrections_;
    est_cov_.topLeftCorner<2, 2>() *= (1.0 - g_xy);
    est_cov_(2, 2) *= (1.0 - g_yaw);
  }
}

planner::PoseEstimate Simulator::EstimatedPose() const {
  planner::PoseEstimate e;
  e.pose = est_pose_;
  e.z_m = z_ + est_z_bias_;
  e.covariance = est_cov_;
  e.stamp_s = time_s_;
  return e;
}

planner::RobotState Simulator::State() const {
  planner::RobotState s;
  s.configuration = configuration_;
  s.module_count = modules_;
  if (carried_assembly_ >= 0) {
    for (std::size_t i = 0; i < world_.state().pieces.size(); ++i) {
      if (world_.state().pieces[i].carried) {
        s.carried_tag = scenario_.world.pieces[i].tag_id;
        break;
      }
    }
  }
  return s;
}

// --- sensors --------------------------------------------------------------------------------

Eigen::Isometry3d Simulator::PerturbedEstimate(const Eigen::Isometry3d& T, const char* camera) {
  double magnitude = 1.0;
  if (!Fault(FaultKind::kFeaturePoseError, &magnitude)) return T;
  const double yaw = rng_fault_.Normal(0, DegToRad(3.0) * magnitude);
  const double pitch = rng_fault_.Normal(0, DegToRad(2.0) * magnitude);
  const Eigen::Vector3d dt(rng_fault_.Normal(0, 0.02 * magnitude),
                           rng_fault_.Normal(0, 0.02 * magnitude), 0.0);
  Eigen::Isometry3d out = T;
  out.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                     .toRotationMatrix() *
                 T.linear();
  out.translation() += dt;
  LogFault(FaultKind::kFeaturePoseError,
           fmt::format("{} frame's pose off by {:.1f} deg yaw, {:.1f} deg pitch, {:.3f} m", camera,
                       RadToDeg(yaw), RadToDeg(pitch), dt.norm()));
  return out;
}

RenderEffects Simulator::FrameEffects(bool front, int width, int height) {
  RenderEffects fx;
  if (Fault(FaultKind::kMissedDetection)) {
    const auto& m = scenario_.world;
    const std::size_t n = m.labels.size() + m.pieces.size();
    if (n > 0) {
      const auto k =
          static_cast<std::size_t>(rng_fault_.UniformInt(0, static_cast<std::int64_t>(n) - 1));
      if (k < m.labels.size()) {
        fx.glare_labels.push_back(static_cast<int>(k));
        LogFault(FaultKind::kMissedDetection,
                 fmt::format("glare over label '{}'", m.labels[k].name));
      } else {
        const int tag = m.pieces[k - m.labels.size()].tag_id;
        fx.glare_tags.push_back(tag);
        LogFault(FaultKind::kMissedDetection, fmt::format("glare over tag {}", tag));
      }
    }
  }
  ScriptGlare(&fx);
  if (front && Fault(FaultKind::kFalseDetection)) {
    RenderEffects::Patch p;
    p.w = std::max(4, width / 25);
    p.h = std::max(3, height / 25);
    p.u0 = static_cast<int>(rng_fault_.UniformInt(0, std::max(0, width - p.w)));
    p.v0 = static_cast<int>(rng_fault_.UniformInt(0, std::max(0, height - p.h)));
    p.color = {255, 105, 180};
    fx.patches.push_back(p);
    LogFault(FaultKind::kFalseDetection,
             fmt::format("a pink reflection at pixel ({}, {}) of the front camera", p.u0, p.v0));
  }
  return fx;
}

planner::RgbdFrame Simulator::CaptureFront() {
  const FrontCameraSpec& spec = scenario_.sensors.front;
  planner::RgbdFrame f;
  f.stamp_s = time_s_;
  f.intrinsics = FrontIntrinsics(spec);
  f.noise = spec.noise;
  const Eigen::Isometry3d mount = FrontCameraInRobot(spec);
  const RenderEffects fx = FrameEffects(true, spec.width, spec.height);
  Render(world_, f.intrinsics, RobotInWorld(pose_, z_) * mount, spec.noise, spec.color_noise,
         rng_sensor_, fx, &f.color, &f.depth);
  f.world_from_camera = ScriptFramePose(PerturbedEstimate(
      RobotInWorld(est_pose_, z_ + est_z_bias_) * mount * front_mount_error_, "front"));
  return f;
}

planner::DownFrame Simulator::CaptureDown() {
  const DownCameraSpec& spec = scenario_.sensors.down;
  planner::DownFrame f;
  f.stamp_s = time_s_;
  f.intrinsics = DownIntrinsics(spec);
  const Eigen::Isometry3d mount = DownCameraInRobot(spec);
  const RenderEffects fx = FrameEffects(false, spec.width, spec.height);
  Render(world_, f.intrinsics, RobotInWorld(pose_, z_) * mount, {}, spec.color_noise, rng_sensor_,
         fx, &f.color, nullptr, spec.supersample);
  f.world_from_camera =
      PerturbedEstimate(RobotInWorld(est_pose_, z_ + est_z_bias_) * mount, "down");
  return f;
}

}  // namespace rampart::sim
