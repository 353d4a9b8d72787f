/** @file
 * Two checks of Experiment I (paper §V-A) the executor makes before it carries a structure: whether
 * pieces already stand as a design's (the ramp was fetched assembled), and how far the robot's pose
 * estimate drifted since its map located the ledge (a landmark — the drawers' pink label — seen
 * again). Pure functions of what the robot perceived, so they are tested without a simulator.
 */
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "rampart/common/geometry.hpp"

namespace rampart::planner {

/** One slot of a design and the pose its piece is believed to have (world, estimate). */
struct SlotAndSighting {
  Pose2 slot;  ///< the slot's pose in the design's frame (bottom-face centre, +x up a wedge)
  Pose2 seen;  ///< where the piece in it is believed to be
  bool block = false;  ///< a block: square, its heading counts only modulo a quarter turn
};

/**
 * The design's frame in which every piece stands in its slot, within @p tol_m and @p tol_rad
 * (a block's heading modulo 90 degrees), taking the first slot's piece as the reference:
 * site = seen_0 * slot_0^-1, then |site * slot_k - seen_k| <= tol for every k.
 * @returns nullopt when fewer than two slots are given or any piece is off.
 */
inline std::optional<Pose2> StandsAsDesigned(const std::vector<SlotAndSighting>& slots,
                                             double tol_m, double tol_rad) {
  if (slots.size() < 2) return std::nullopt;
  const Pose2 site = slots[0].seen * slots[0].slot.Inverse();
  for (std::size_t k = 1; k < slots.size(); ++k) {
    const Pose2 want = site * slots[k].slot;
    const double dyaw = slots[k].block ? std::remainder(slots[k].seen.yaw() - want.yaw(), kPi / 2)
                                       : AngleDifference(slots[k].seen.yaw(), want.yaw());
    if ((slots[k].seen.translation() - want.translation()).norm() > tol_m ||
        std::abs(dyaw) > tol_rad)
      return std::nullopt;
  }
  return site;
}

/**
 * The drift of the pose estimate shown by a landmark fixed in the world: where it appears now
 * (one position per fresh frame, world, estimate) against where the map that located a feature
 * put it. The shift is the per-axis median of the sightings minus @p mapped (one frame with a
 * camera pose error or a reflection does not move it); a feature seen on that map moves by as
 * much. @returns nullopt with fewer than @p min_sightings sightings, or when the shift is under
 * @p min_m (noise) or over @p max_m (not a drift: another object).
 */
inline std::optional<Position2> LandmarkDrift(const Position2& mapped,
                                              const std::vector<Position2>& now, int min_sightings,
                                              double min_m, double max_m) {
  if (static_cast<int>(now.size()) < std::max(1, min_sightings)) return std::nullopt;
  std::vector<double> xs, ys;
  for (const Position2& p : now) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  const Position2 shift = Position2(median(xs), median(ys)) - mapped;
  if (shift.norm() < min_m || shift.norm() > max_m) return std::nullopt;
  return shift;
}

}  // namespace rampart::planner
