/** @file
 * Checks of Experiment II's execution side (paper §V-B: the bridge is placed across the gap, then
 * crossed) that the executor makes from what the robot sensed: where the wheels felt the gap's
 * near edge against where the front camera's map put it. Pure functions of the robot's own
 * estimates (world frame of the pose estimate), so they are tested without a simulator.
 */
#pragma once

#include <algorithm>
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

/**
 * The smallest sideways shift of a crossing line, among @p candidates_m (tried nearest zero
 * first), such that every line of @p lateral_m (offsets beside the gap's axis, metres) within
 * @p half_width_m of the shifted axis has both of the gap's edges on the map (@p spanned, one per
 * line): a bridge set there rests on both tables with its width and a margin, not over a table's
 * side. @returns nullopt when no candidate has every line within its half-width spanned (or no
 * line at all). @pre lateral_m.size() == spanned.size().
 */
inline std::optional<double> LateralShiftToSpan(const std::vector<double>& lateral_m,
                                                const std::vector<bool>& spanned,
                                                double half_width_m,
                                                std::vector<double> candidates_m) {
  std::stable_sort(candidates_m.begin(), candidates_m.end(),
                   [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (const double c : candidates_m) {
    int lines = 0;
    bool all = true;
    for (std::size_t k = 0; k < lateral_m.size() && all; ++k) {
      if (std::abs(lateral_m[k] - c) > half_width_m + 1e-9) continue;
      ++lines;
      all = spanned[k];
    }
    if (all && lines > 0) return c;
  }
  return std::nullopt;
}

/**
 * Whether the gap seen again in fresh frames at @p fresh (the current estimate's frame) moves
 * the gap mapped earlier at @p mapped: by more than @p min_m or @p min_rad (less is the fresh
 * look's own sampling noise), and by no more than @p max_m and @p max_rad (more is not the
 * estimate's drift but another edge). @returns @p fresh when it does, else nullopt.
 */
inline std::optional<Pose2> RelocatedGap(const Pose2& mapped, const Pose2& fresh, double min_m,
                                         double min_rad, double max_m, double max_rad) {
  const double d = (fresh.translation() - mapped.translation()).norm();
  const double a = std::abs(AngleDifference(fresh.yaw(), mapped.yaw()));
  if (d > max_m || a > max_rad) return std::nullopt;
  if (d < min_m && a < min_rad) return std::nullopt;
  return fresh;
}

}  // namespace rampart::planner
