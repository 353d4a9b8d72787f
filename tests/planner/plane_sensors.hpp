// A fake front camera for planner tests: a camera 5 cm above a table, rendered exactly (each
// pixel's ray against the table's plane, no noise), with a pink square zone on the table.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rampart/planner/belief.hpp"

namespace rampart::planner::fakes {

/** The front camera at (@p camera_x, 0, 0.79) looking along world +x over a table at 0.74 m, a
 * pink square of half side @p zone_half centred at (@p zone_x, 0) on it; depth only within the
 * sensor's 0.6-5 m range. Each frame reports the camera @p reported_bias_m further along its
 * optical axis than it is (perception.camera_miscalibration's translation); 0: exact. */
class PlaneSensors : public SensorInterface {
 public:
  PlaneSensors(double camera_x, double zone_x, double zone_half, double reported_bias_m = 0.0)
      : camera_x_(camera_x), zone_x_(zone_x), zone_half_(zone_half), bias_m_(reported_bias_m) {}
  RgbdFrame CaptureFront() override {
    RgbdFrame f;
    f.intrinsics = {320, 240, 277.1, 277.1, 159.5, 119.5};
    // camera: z forward = world +x, x right = world -y, y down = world -z
    Eigen::Matrix3d r;
    r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
    truth.linear() = r;
    truth.translation() = Eigen::Vector3d(camera_x_, 0, 0.79);
    f.world_from_camera = truth * Eigen::Translation3d(0.0, 0.0, bias_m_);
    f.color = {320, 240, std::vector<std::uint8_t>(320 * 240 * 3, 160)};
    f.depth = {320, 240, std::vector<float>(320 * 240, std::nanf(""))};
    for (int v = 0; v < 240; ++v) {
      for (int u = 0; u < 320; ++u) {
        const Eigen::Vector3d d = r * f.intrinsics.Ray(u, v);
        if (d.z() >= -1e-9) continue;
        const double t = (0.74 - 0.79) / d.z();  // the ray has camera z = 1: t is the depth
        const Eigen::Vector3d p = truth.translation() + t * d;
        if (t >= 0.6 && t <= 5.0) f.depth.at(u, v) = static_cast<float>(t);
        if (std::abs(p.x() - zone_x_) <= zone_half_ && std::abs(p.y()) <= zone_half_) {
          std::uint8_t* c = f.color.at(u, v);
          c[0] = 230;
          c[1] = 80;
          c[2] = 170;
        }
      }
    }
    return f;
  }
  DownFrame CaptureDown() override {
    DownFrame f;
    f.intrinsics = {64, 48, 30, 30, 31.5, 23.5};
    f.color = {64, 48, std::vector<std::uint8_t>(64 * 48 * 3, 120)};
    return f;
  }

 private:
  double camera_x_, zone_x_, zone_half_, bias_m_;
};

}  // namespace rampart::planner::fakes
