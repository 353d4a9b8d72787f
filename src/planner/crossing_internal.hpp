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
#include "rampart/planner/belief.hpp"

namespace rampart::planner {

/** Where the wheels may feel a gap's near edge relative to where the camera's map puts it: a
 * front camera mounted up to 5 cm off along its axis shifts both edges by as much, and the map
 * measures the gap up to 2 cm wider on top of that (the near edge up to 7-8 cm off; the window
 * keeps 2 cm beyond). */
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

/** The least correction of the estimate's position along the robot's heading, while the robot
 * stood where it felt a drop, that moves the felt drop with it (recovery `felt_edge_corrected`):
 * an in-place turn moves the estimate by under a centimetre of odometry noise; more is a tag's
 * correction. Across the heading a correction moves the felt edge along itself, which no use of
 * it reads: it is left as it is. */
constexpr double kFeltCorrectionMin_m = 0.02;
/** The most: a larger correction is taken for a wrong tag sighting, not the estimate's. */
constexpr double kFeltCorrectionMax_m = 0.15;

/**
 * Where a drop felt with the robot's estimate at @p felt (the pose where the drive stopped) lies
 * once that estimate was corrected, while the robot only turned in place, to the position @p now
 * (recovery `felt_edge_corrected`). The wheels felt the edge where the robot truly stood; an
 * estimate off by d then put the felt edge d off, and a tag seen while the robot looks around
 * there corrects the estimate by (most of) d. The felt pose moves by the position's correction,
 * its heading kept (a correction of the heading cannot be told from the commanded turn).
 * @returns the moved pose, or nullopt when the correction along the felt heading is under
 * @p min_m or the whole correction over @p max_m.
 */
inline std::optional<Pose2> CorrectedFeltDrop(const Pose2& felt, const Position2& now,
                                              double min_m = kFeltCorrectionMin_m,
                                              double max_m = kFeltCorrectionMax_m) {
  const Position2 d = now - felt.translation();
  const double along = d.x() * std::cos(felt.yaw()) + d.y() * std::sin(felt.yaw());
  if (std::abs(along) < min_m || d.norm() > max_m) return std::nullopt;
  return Pose2(felt.translation() + d, felt.yaw());
}

/** How far a placed bridge's near end may lie beyond the edge the wheels felt before the
 * crossing is taken to have met the gap rather than the bridge (the wheels bridge ~1 cm). */
constexpr double kBridgeBeyondEdge_m = 0.01;
/** What a re-placed bridge rests on the near table at least (its near end this far before the
 * felt edge): the 24 cm bridge-160 over the 16 cm gap rests 4 cm on each side. */
constexpr double kBridgeMinRest_m = 0.02;

/**
 * A crossing that stopped at a drop before the bridge (recovery `replace_bridge`): the bridge
 * @p lies as seen now (its frame, +x along it toward the far side), its near end @p near_end_m
 * and far end @p far_end_m along +x, over a gap @p gap_m wide on the robot's map; the wheels felt
 * the edge at @p felt_edge (world, estimate) while facing @p facing_yaw. When the felt edge lies
 * more than @p beyond_m before the near end (the bridge lies on the far side, not across the
 * gap), less than 0.2 m beside the axis, and the robot faced along it (within 30 degrees):
 * @returns the shift along +x (negative: toward the robot) that puts the near end before the
 * felt edge by half what the bridge is longer than the gap (at least @p min_rest_m), else
 * nullopt.
 */
inline std::optional<double> BridgeShiftToFeltEdge(const Pose2& lies, double near_end_m,
                                                   double far_end_m, double gap_m,
                                                   const Position2& felt_edge, double facing_yaw,
                                                   double beyond_m = kBridgeBeyondEdge_m,
                                                   double min_rest_m = kBridgeMinRest_m) {
  if (std::abs(AngleDifference(facing_yaw, lies.yaw())) > kPi / 6) return std::nullopt;
  const Position2 q = lies.Inverse() * felt_edge;
  if (std::abs(q.y()) > 0.2 || q.x() > near_end_m - beyond_m) return std::nullopt;
  const double rest = std::max(min_rest_m, 0.5 * ((far_end_m - near_end_m) - gap_m));
  return (q.x() - rest) - near_end_m;
}

/** How far a bridge's axis is kept from where the gap's edges end to either side (the tables'
 * side edges): the estimate drifts 4-9 cm and up to 9 deg between mapping the gap and setting
 * the bridge down, and the robot (8.5 cm wide) crosses along where the bridge lies (a feature
 * chosen 9 cm from the side edges may have the bridge set truly at the edge and the crossing
 * off its side). */
constexpr double kGapSideRoom_m = 0.20;

/**
 * The shift along +y of a gap's axis (lateral, metres) that leaves the axis at least @p room_m
 * from where the gap ends to each side: the gap's two edges were measured from the axis to
 * @p extent_neg_m toward -y and @p extent_pos_m toward +y (both >= 0). Only when one side has less
 * than @p room_m and the other more: the axis moves toward the other side until it has
 * @p room_m, at most to the middle of the two extents. Shifts under @p noise_m are nil.
 * @returns the shift (0 when both sides have room or neither has more than room_m).
 */
inline double SideRoomShift(double extent_neg_m, double extent_pos_m,
                            double room_m = kGapSideRoom_m, double noise_m = 0.02) {
  double s = 0.0;
  if (extent_neg_m < room_m && extent_pos_m > room_m) {
    s = std::min(room_m - extent_neg_m, 0.5 * (extent_pos_m - extent_neg_m));
  } else if (extent_pos_m < room_m && extent_neg_m > room_m) {
    s = -std::min(room_m - extent_pos_m, 0.5 * (extent_neg_m - extent_pos_m));
  }
  return std::abs(s) < noise_m ? 0.0 : s;
}

/** How far a goal zone seen again before crossing may lie from where it was located minutes
 * before: the estimate's heading drifts by up to 11 degrees meanwhile, which moves a zone 1 m
 * away by up to 0.2 m, and its position drifts by more (a zone seen again 0.33 m from the old
 * centre is the same zone; a tighter bound keeps the old centre and the robot stops outside the
 * true zone). */
constexpr double kZoneResightShift_m = 0.5;
/** How much each side of the zone's extent seen again may differ from the old extent's: a
 * false blob (a pink reflection, a part of the zone cut off) does not measure the same. */
constexpr double kZoneResightSize_m = 0.08;

/**
 * Whether the robot at @p here, on ground @p ground_z_m high, may drive straight into @p zone
 * when the map blocks every cell of it (recovery straight_to_zone): the zone's centre lies within
 * @p blind_m of the robot (the front camera's minimum range: no frame from here sees the cells
 * between again, so cells seen minutes before from afar stay as they were) and on the robot's
 * level within @p level_m (the zone is on the surface the robot stands on). A zone without a
 * complete sighting (no extent) does not count.
 */
inline bool ZoneWithinBlindReach(const SeenLabel& zone, const Position2& here, double ground_z_m,
                                 double blind_m, double level_m) {
  if (!zone.extent) return false;
  return (zone.Center() - here).norm() <= blind_m &&
         std::abs(zone.position.z() - ground_z_m) <= level_m;
}

/** confirm_zone: a downward sighting of the zone whose centre lies nearer than this to the
 * believed centre changes nothing worth a drive (the goal test's margin is 3 cm). */
constexpr double kConfirmZoneShift_m = 0.03;

/**
 * Whether a zone's extent @p now, seen again in fresh frames, is the zone of extent @p before
 * located earlier: its centre within @p max_shift_m of the old one (the estimate's drift since)
 * and both sides within @p size_tol_m of the old extent's (the same zone, seen whole).
 */
inline bool ZoneSeenAgain(const Extent2& before, const Extent2& now,
                          double max_shift_m = kZoneResightShift_m,
                          double size_tol_m = kZoneResightSize_m) {
  if ((now.Center() - before.Center()).norm() > max_shift_m) return false;
  const Position2 d = now.Size() - before.Size();
  return std::abs(d.x()) <= size_tol_m && std::abs(d.y()) <= size_tol_m;
}

/**
 * confirm_zone: whether the downward camera's sighting @p seen of a zone believed at @p before
 * corrects it: the same zone (ZoneSeenAgain: within kZoneResightShift_m, each side within
 * kZoneResightSize_m) and its centre more than @p min_shift_m from the believed centre.
 */
inline bool ZoneSightingCorrects(const Extent2& before, const Extent2& seen,
                                 double min_shift_m = kConfirmZoneShift_m) {
  return ZoneSeenAgain(before, seen) && (seen.Center() - before.Center()).norm() > min_shift_m;
}

}  // namespace rampart::planner
