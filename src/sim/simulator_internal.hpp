// The simulator's shared parameters, private to src/sim (simulator.cpp and the files beside it).
#pragma once

#include <cmath>

#include "rampart/common/geometry.hpp"
#include "rampart/common/units.hpp"
#include "rampart/sim/simulator.hpp"

namespace rampart::sim::internal {

inline constexpr double kDt = 1.0 / paper::kCommandRate_hz;
inline constexpr double kBump_m = 0.015;       // steps any cluster drives over
inline constexpr double kWheelSpan_m = 0.015;  // half the span the wheels bridge
inline constexpr double kEasySlope_rad = 12.0 * kPi / 180.0;
inline constexpr double kRampAlign_rad = 15.0 * kPi / 180.0;
inline constexpr double kMaxDescent_m = 0.12;
inline constexpr double kSensorFront_m = paper::kSensorBodyLength_m / 2.0;
inline constexpr double kSetUpClearance_m = 0.003;  // a misplaced piece set down next to another

// Whether the pose (in the robot frame) of a target is in the arm's reach.
inline bool InReach(const Position2& p_robot) {
  return p_robot.x() >= kSensorFront_m - 0.01 && p_robot.x() <= kSensorFront_m + 0.40 &&
         std::abs(p_robot.y()) <= 0.20;
}

}  // namespace rampart::sim::internal
