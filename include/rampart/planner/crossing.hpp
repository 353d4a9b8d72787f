/** @file
 * Checks of Experiment II's execution side (paper §V-B: the bridge is placed across the gap, then
 * crossed) that the executor makes from what the robot sensed: where the wheels felt the gap's
 * near edge against where the front camera's map put it. Pure functions of the robot's own
 * estimates (world frame of the pose estimate), so they are tested without a simulator.
 */
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "rampart/common/geometry.hpp"

namespace rampart::planner {

/** Where the wheels may feel a gap's near edge relative to where the camera's map puts it: a
 * front camera mounted up to 5 cm off along its axis shifts both edges by as much, and the map
 * measured the gap up to 2 cm wider on top of that (the near edge 7-8 cm off: seeds 26, 37, 84,
 * 90 of Experiment II at the session-4 rates). */
constexpr double kFeltEdgeWindow_m = 0.10;

/**
 * How far the gap @p gap (its middle, +x across it toward the far side; @p width_m wide on the
 * robot's map) must move along its axis so that its near edge (@p width_m / 2 before the middle)
 * is where a drive stopped at a drop says it is: each pose of @p felt_drops stopped with the edge
 * @p front_m ahead of it. Only drops felt facing along the axis (within 30 degrees), less than
 * 0.35 m beside it and within @p window_m of the mapped near edge count; the nearest decides.
 * @returns the shift (metres along +x of @p gap), or nullopt when no felt drop counts or the
 * shift is under @p noise_m.
 */
inline std::optional<double> FeltEdgeShift(const Pose2& gap, double width_m,
                                           const std::vector<Pose2>& felt_drops, double front_m,
                                           double window_m = kFeltEdgeWindow_m,
                                           double noise_m = 0.015) {
  const double near_edge = -width_m / 2;
  std::optional<double> best;
  for (const Pose2& f : felt_drops) {
    if (std::abs(AngleDifference(f.yaw(), gap.yaw())) > kPi / 6) continue;
    const Position2 q = gap.Inverse() * (f * Position2(front_m, 0.0));
    if (std::abs(q.y()) > 0.35 || std::abs(q.x() - near_edge) > window_m) continue;
    if (!best || std::abs(q.x() - near_edge) < std::abs(*best)) best = q.x() - near_edge;
  }
  if (!best || std::abs(*best) < noise_m) return std::nullopt;
  return best;
}

}  // namespace rampart::planner
