#include "rampart/common/geometry.hpp"

#include <fmt/format.h>

namespace rampart {

Eigen::Matrix2d Pose2::rotation() const {
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Pose2 Pose2::operator*(const Pose2& other) const {
  const Position2 t = (*this) * other.translation();
  return Pose2(t, yaw_ + other.yaw_);
}

Position2 Pose2::operator*(const Position2& p_body) const {
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  return {x_ + c * p_body.x() - s * p_body.y(), y_ + s * p_body.x() + c * p_body.y()};
}

Pose2 Pose2::Inverse() const {
  const double c = std::cos(yaw_), s = std::sin(yaw_);
  return Pose2(-c * x_ - s * y_, s * x_ - c * y_, -yaw_);
}

std::string Pose2::ToString() const {
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", x_, y_, yaw_);
}

bool IsApprox(const Pose2& a, const Pose2& b, double tol_m, double tol_rad) {
  return (a.translation() - b.translation()).norm() <= tol_m &&
         std::abs(AngleDifference(a.yaw(), b.yaw())) <= tol_rad;
}

Pose2 Interpolate(const Pose2& a, const Pose2& b, double t) {
  const Position2 p = (1.0 - t) * a.translation() + t * b.translation();
  return Pose2(p, a.yaw() + t * AngleDifference(b.yaw(), a.yaw()));
}

}  // namespace rampart
