/** @file
 * Planar geometry in the world frame: positions in metres, angles in radians, counter-clockwise
 * positive, yaw measured from the world +x axis. Semantic aliases follow grid_map (Position,
 * Length).
 */
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

namespace rampart {

/** A point in the world's horizontal plane, metres. */
using Position2 = Eigen::Vector2d;
/** A 3D point in the world frame (z up), metres. */
using Position3 = Eigen::Vector3d;

inline constexpr double kPi = std::numbers::pi;

/** Wraps an angle to [-pi, pi). */
inline double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

/** Smallest signed difference a - b, in [-pi, pi). */
inline double AngleDifference(double a_rad, double b_rad) { return WrapAngle(a_rad - b_rad); }

/**
 * A rigid transform in SE(2): rotation by yaw_rad then translation by (x_m, y_m). As a pose it
 * places a body frame in the world: p_world = pose * p_body.
 */
class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x_m, double y_m, double yaw_rad) : x_(x_m), y_(y_m), yaw_(WrapAngle(yaw_rad)) {}
  Pose2(const Position2& p, double yaw_rad) : Pose2(p.x(), p.y(), yaw_rad) {}

  double x() const { return x_; }
  double y() const { return y_; }
  /** Heading in [-pi, pi). */
  double yaw() const { return yaw_; }
  Position2 translation() const { return {x_, y_}; }
  Eigen::Matrix2d rotation() const;

  /** Composition: (a * b) applies b first, then a. */
  Pose2 operator*(const Pose2& other) const;
  /** Transforms a point from the body frame to the world frame. */
  Position2 operator*(const Position2& p_body) const;
  Pose2 Inverse() const;
  /** Expresses @p p_world in this pose's body frame. */
  Position2 ToBody(const Position2& p_world) const { return Inverse() * p_world; }

  /** Unit vector of the heading. */
  Position2 Heading() const { return {std::cos(yaw_), std::sin(yaw_)}; }

  /** "(x, y, yaw)" in metres and radians, for messages. */
  std::string ToString() const;

 private:
  double x_ = 0.0;
  double y_ = 0.0;
  double yaw_ = 0.0;
};

/** True when translations differ by at most @p tol_m and yaws by at most @p tol_rad. */
bool IsApprox(const Pose2& a, const Pose2& b, double tol_m = 1e-9, double tol_rad = 1e-9);

/** Interpolates from @p a (t = 0) to @p b (t = 1), yaw along the shorter arc. */
Pose2 Interpolate(const Pose2& a, const Pose2& b, double t);

}  // namespace rampart
