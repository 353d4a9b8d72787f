/** @file
 * The sensor module of the paper (§IV): a front-facing Orbbec Astra Mini RGB-D camera and a
 * downward webcam on a 40 cm stem seeing the 1 m x 0.75 m in front of the module. Frames carry the
 * camera pose the robot *estimates* (from its pose estimate and the camera mount), never the true
 * one.
 */
#pragma once

#include <Eigen/Geometry>

#include "rampart/planner/types.hpp"

namespace rampart::planner {

/** One front RGB-D frame: colour and depth registered to the same pinhole (depth pixel (u, v) is
 * the colour pixel (u, v)). */
struct RgbdFrame {
  double stamp_s = 0.0;
  CameraIntrinsics intrinsics;
  /** Estimated pose of the camera in the world: p_world = world_from_camera * p_camera. */
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  ColorImage color;
  DepthImage depth;
  DepthNoiseModel noise;  ///< the sensor's accuracy, for fusion
};

/** One downward-camera frame (AprilTag tracking). */
struct DownFrame {
  double stamp_s = 0.0;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  ///< estimated
  ColorImage color;
};

/** The robot's cameras. Capturing takes no simulated time. */
class SensorInterface {
 public:
  virtual ~SensorInterface() = default;
  virtual RgbdFrame CaptureFront() = 0;
  virtual DownFrame CaptureDown() = 0;
};

}  // namespace rampart::planner
