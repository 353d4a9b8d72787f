/** @file
 * Value types shared by the robot and sensor interfaces (rampart/planner/robot_interface.hpp,
 * rampart/planner/sensor_interface.hpp): images, camera intrinsics, poses with their uncertainty.
 *
 * Frames and units:
 *  - world: z up, metres, the frame of the robot's own map (its estimate; never the simulator's
 * truth);
 *  - camera: OpenCV convention, x right, y down, z forward along the optical axis, metres;
 *  - pixel (u, v): u right, v down, the centre of the top-left pixel is (0, 0).
 *
 * These headers depend on Eigen and rampart::common only, so that a hardware backend can implement
 * the interfaces without the simulator.
 */
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "rampart/common/geometry.hpp"

namespace rampart::planner {

/** A pinhole camera without distortion: pixel = (fx * x / z + cx, fy * y / z + cy). */
struct CameraIntrinsics {
  int width = 0;    ///< pixels
  int height = 0;   ///< pixels
  double fx = 0.0;  ///< focal length along u, pixels
  double fy = 0.0;  ///< focal length along v, pixels
  double cx = 0.0;  ///< principal point u, pixels
  double cy = 0.0;  ///< principal point v, pixels

  /** Unit-free ray direction through pixel (u, v) in the camera frame, with z = 1. */
  Eigen::Vector3d Ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  /** Projects a camera-frame point; @pre p.z() > 0. */
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
};

/** 8-bit RGB image, row 0 at the top, row-major, 3 bytes a pixel. */
struct ColorImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int u, int v) const {
    return &rgb[(static_cast<std::size_t>(v) * width + u) * 3];
  }
  std::uint8_t* at(int u, int v) { return &rgb[(static_cast<std::size_t>(v) * width + u) * 3]; }
};

/** 8-bit grey image (AprilTag's input), row 0 at the top, row-major. */
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
  std::uint8_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
  std::uint8_t& at(int u, int v) { return pixels[static_cast<std::size_t>(v) * width + u]; }
};

/** Depth image: per pixel the camera-frame z of the surface seen, metres; NaN where there is no
 * return (out of range, nothing hit). */
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth_m;
  float at(int u, int v) const { return depth_m[static_cast<std::size_t>(v) * width + u]; }
  float& at(int u, int v) { return depth_m[static_cast<std::size_t>(v) * width + u]; }
};

/**
 * A depth sensor's published accuracy: the standard deviation of a depth reading at depth z,
 * sigma(z) = a + b * (z - c)^2 metres (the axial noise model of Nguyen, Izadi and Lovell, 3DIMPVT
 * 2012, for structured-light sensors such as the Kinect and the Orbbec Astra), valid for z in
 * [min_m, max_m].
 */
struct DepthNoiseModel {
  double a_m = 0.0012;
  double b_per_m = 0.0019;
  double c_m = 0.4;
  double min_m = 0.6;  ///< closest depth returned
  double max_m = 5.0;  ///< farthest depth returned
  double Sigma(double z_m) const { return a_m + b_per_m * (z_m - c_m) * (z_m - c_m); }
};

/**
 * The robot's own estimate of where it is: the planar pose (x, y, yaw) in the world frame of its
 * map, the height of the surface it stands on, and the covariance of (x, y, yaw). On the SMORES-EP
 * system this came from visual SLAM; in the simulator from odometry with drift, corrected on
 * re-observed tags.
 */
struct PoseEstimate {
  Pose2 pose;        ///< world frame, metres and radians
  double z_m = 0.0;  ///< height of the robot's base (its ground)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of (x, y, yaw), m^2 and rad^2
  double stamp_s = 0.0;                                  ///< time of the estimate, seconds
};

}  // namespace rampart::planner
