/** @file
 * The mission executor's gap measuring: edges, side room, remeasure.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** Where the gap's two edges cross the line @p lateral_m to the side of @p axis (along its x):
 * the last cell level with the robot's ground before the gap and the first level with the
 * region @p target's after it (either may be missing). */
std::pair<std::optional<double>, std::optional<double>> Executor::GapEdges(
    const CharacterizationSnapshot& s, const Pose2& axis, double lateral_m,
    std::int32_t target) const {
  const map::ElevationMap& m = s.map;
  const double z0 = robot_.EstimatedPose().z_m;
  const double zg = target >= 0 ? s.regions.regions[target].height_m : z0;
  auto level = [&](double x, double z) {
    const auto i = m.IndexAt(axis * Position2(x, lateral_m));
    if (!i) return false;
    if (felt_[m.LinearIndex(i->x(), i->y())]) return false;
    const float h = m.at(*i);
    return std::isfinite(h) && std::abs(h - z) < 0.03;
  };
  const double step = m.resolution() / 2;
  std::optional<double> x0, x1;
  for (double x = 0; x > -0.6 && !x0; x -= step) {
    if (level(x, z0)) x0 = x;
  }
  for (double x = 0; x < 0.6 && !x1; x += step) {
    if (level(x, zg)) x1 = x;
  }
  return {x0, x1};
}

/** @p axis turned so that its x is square to the gap's edges. Each edge's slope is fitted
 * (least squares, outliers dropped) to where it crosses lines beside the axis, within 16 cm
 * of it; an edge counts when it was found on at least 6 lines spanning 10 cm or more and fits
 * a straight line within 8 mm RMS (the robot's own side is often known only along the strip it
 * drove). Turned by at most 45 degrees, else left as it is. */
Pose2 Executor::SquareToEdges(const CharacterizationSnapshot& s, Pose2 axis,
                              std::int32_t target) const {
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> l0, e0, l1, e1;
    for (double lat = -0.16; lat <= 0.16 + 1e-9; lat += 0.02) {
      const auto [x0, x1] = GapEdges(s, axis, lat, target);
      if (x0) {
        l0.push_back(lat);
        e0.push_back(*x0);
      }
      if (x1) {
        l1.push_back(lat);
        e1.push_back(*x1);
      }
    }
    const auto b0 = FitEdgeSlope(l0, e0), b1 = FitEdgeSlope(l1, e1);
    if (!b0 && !b1) return axis;
    const double b = b0 && b1 ? 0.5 * (*b0 + *b1) : b0 ? *b0 : *b1;
    // an edge crossing (x(l), l) runs along (dx/dl, 1): its normal is turned by -atan(dx/dl)
    const double turn = -std::atan(b);
    if (std::abs(turn) > kPi / 4) return axis;
    axis = Pose2(axis.translation(), axis.yaw() + turn);
  }
  return axis;
}

/** How far the gap across @p axis continues toward the side @p sign (+1: +y, -1: -y) of it:
 * the largest lateral offset, in 2 cm steps up to kGapSideSearch_m, up to which the far edge is
 * found within 4 cm (and 5 % of the offset, for a turn of 3 deg) of where it crosses the axis
 * (one line missing is a hole, two are the end). It ends there only when the far side does:
 * beyond it, 2-8 cm further out and up to 10 cm past the far edge, no cell of the map is level
 * with the far side (there the table's side, or nothing seen past it); else (the edge is only
 * ragged or turned there on the map, as a first map fused from afar may show it) kGapSideSearch_m.
 */
double Executor::GapExtent(const CharacterizationSnapshot& s, const Pose2& axis,
                           std::int32_t target, double sign) const {
  const std::optional<double> f0 = GapEdges(s, axis, 0.0, target).second;
  if (!f0) return 0.0;
  double extent = 0.0;
  int missed = 0;
  for (double lat = 0.02; lat <= kGapSideSearch_m + 1e-9; lat += 0.02) {
    const std::optional<double> f = GapEdges(s, axis, sign * lat, target).second;
    if (f && std::abs(*f - *f0) < 0.04 + 0.05 * lat) {
      extent = lat;
      missed = 0;
    } else if (++missed >= 2) {
      break;
    }
  }
  if (extent >= kGapSideSearch_m - 1e-9) return kGapSideSearch_m;
  const map::ElevationMap& m = s.map;
  const double zg = target >= 0 ? s.regions.regions[target].height_m : robot_.EstimatedPose().z_m;
  int level = 0;
  for (double o = extent + 0.02; o <= extent + 0.08 + 1e-9; o += m.resolution() / 2) {
    for (double x = *f0; x <= *f0 + 0.10 + 1e-9; x += m.resolution() / 2) {
      const auto i = m.IndexAt(axis * Position2(x, sign * o));
      if (!i) continue;
      const float h = m.at(*i);
      if (!std::isfinite(h)) continue;
      level += std::abs(h - zg) < 0.03 ? 1 : 0;
    }
  }
  return level == 0 ? extent : kGapSideSearch_m;
}

/** Recovery (`gap_side_room`): the gap feature at @p pose (its middle, squared to the edges) is
 * slid along the edges to keep kGapSideRoom_m between the bridge's axis and where the gap ends
 * to either side (SideRoomShift, crossing_internal.hpp), when the gap is measured there as well
 * (within 5 cm of its width). @returns the slid pose and the width measured there, or nullopt. */
std::optional<std::pair<Pose2, double>> Executor::AwayFromSideEdges(
    const CharacterizationSnapshot& s, const Pose2& pose, std::int32_t target,
    const std::string& name) {
  if (!CanRecover(RecoveryKind::kGapSideRoom)) return std::nullopt;
  const auto m0 = MeasureGap(s, pose, target);
  if (!m0) return std::nullopt;
  const double neg = GapExtent(s, pose, target, -1.0), pos = GapExtent(s, pose, target, 1.0);
  const double shift = SideRoomShift(neg, pos);
  if (shift == 0.0) return std::nullopt;
  const Pose2 slid = pose * Pose2(0.0, shift, 0.0);
  // the far edge where the bridge goes; the near one there, else where it crosses the axis (the
  // axis is square to the edges; a fresh map from 0.8 m knows the robot's table only near it)
  const auto [n, f] = GapEdges(s, slid, 0.0, target);
  const std::optional<double> n0 = GapEdges(s, pose, 0.0, target).first;
  if (!f || (!n && !n0)) return std::nullopt;
  const double near = n ? *n : *n0, width = *f - near;
  if (std::abs(width - m0->first) > 0.05) return std::nullopt;
  if (!Recover(RecoveryKind::kGapSideRoom,
               fmt::format("the {} at {} lies {:.2f} m and {:.2f} m from where the gap ends to "
                           "either side: slide it {:+.2f} m along the edges ({:.3f} m wide there)",
                           name, pose.ToString(), neg, pos, shift, width)))
    return std::nullopt;
  return std::make_pair(Pose2(slid * Position2(0.5 * (near + *f), 0.0), slid.yaw()), width);
}

/** Width of the gap along @p axis and the offset of its middle from the axis origin. */
std::optional<std::pair<double, double>> Executor::MeasureGap(const CharacterizationSnapshot& s,
                                                              const Pose2& axis,
                                                              std::int32_t target) const {
  const auto [x0, x1] = GapEdges(s, axis, 0.0, target);
  if (!x0 || !x1) return std::nullopt;
  return std::make_pair(*x1 - *x0, 0.5 * (*x0 + *x1));
}

/** Confirmation before building (`remeasure_gap`, always on): drives to kGapView_m before the
 * gap of @p plan, facing across it, and fuses kGapViewFrames fresh front frames into a map of
 * their own (the belief's geometry, nothing else in it): from one viewpoint both edges are seen
 * in the same frames, so an error of the pose estimate moves both alike and the width stays.
 * @returns the index of a new characterization snapshot: that of @p snap with the fresh map
 * (its regions and features kept), or nullopt (the viewpoint not reached). */
Result<std::optional<int>> Executor::RemeasureGap(const Plan& plan, int snap,
                                                  const Position2& goal) {
  const Pose2 view = plan.pose * Pose2(-kGapView_m, 0, 0);
  Confirm(ConfirmKind::kRemeasureGap,
          fmt::format("measure the {:.3f} m gap at {} again in fresh frames "
                      "from {:.2f} m before it",
                      plan.size_m, plan.pose.ToString(), kGapView_m));
  ++remeasured_;
  // facing the goal across the gap, else along the feature's axis (which a map that misled
  // the measurement may have turned off the gap's normal), else as the robot faces now
  const Position2 c = plan.pose.translation();
  const double to_goal = std::atan2(goal.y() - c.y(), goal.x() - c.x());
  // then (near a table's corner none of those may stand on the table) turned from the goal's
  // direction by up to 45 degrees: the gap is still in view across the camera's 60 degrees
  const std::vector<double> yaws{to_goal,
                                 view.yaw(),
                                 robot_.EstimatedPose().pose.yaw(),
                                 to_goal + DegToRad(15),
                                 to_goal - DegToRad(15),
                                 to_goal + DegToRad(30),
                                 to_goal - DegToRad(30),
                                 to_goal + DegToRad(45),
                                 to_goal - DegToRad(45)};
  bool arrived = false;
  for (int round = 0; round < 2 && !arrived; ++round) {
    for (const double yaw : yaws) {
      const Position2 at = c - kGapView_m * Position2(std::cos(yaw), std::sin(yaw));
      if (!IsStandable(at)) continue;
      RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(at, 0.05, yaw, "look at the gap"));
      if (drove == Reach::kArrived) {
        arrived = true;
        break;
      }
    }
    // the robot hemmed in where it stands (at a table's edge): step out, then try again
    if (!arrived && round == 0) {
      RAMPART_ASSIGN_OR_END(
          const bool stepped,
          StepOntoFreeGround(Grid(WorkingMap()), robot_.EstimatedPose().pose.translation(),
                             "a viewpoint before the gap", "look at the gap"));
      if (!stepped) break;
    }
  }
  if (!arrived) {
    Emit("note", "no free viewpoint before the gap: its width stays as measured");
    return std::nullopt;
  }
  map::ElevationMap fresh = FreshFrontMap(kGapViewFrames, /*own_ground=*/false);
  gap_look_ = fresh;
  Observe();
  CharacterizationSnapshot copy = result_.characterizations[snap];
  copy.t_s = robot_.Now();
  copy.caption = fmt::format("t = {:.0f} s: the gap seen again in {} fresh frames", robot_.Now(),
                             kGapViewFrames);
  copy.map = std::move(fresh);
  copy.chosen_feature = -1;
  result_.characterizations.push_back(std::move(copy));
  return static_cast<int>(result_.characterizations.size()) - 1;
}

/** Recovery (`felt_edge`): the bridge of @p plan goes where the near edge the robot felt with
 * its wheels (a drive stopped at the drop, its front kFeltFront_m ahead of the pose) says,
 * not only where the front camera's map put it: the pose estimate comes from odometry and the
 * downward camera's tags, the map from the front camera, whose mounting may be off by
 * centimetres along its axis (a per-run mis-calibration) and shifts the whole gap by as much
 * while its width stays. The feature moves along its axis so that its near edge (half the
 * measured width before its middle) is where the robot felt it, when a felt drop lies within
 * kFeltEdgeWindow_m (10 cm: the camera's mounting error and the map's widening put the near edge
 * up to 8 cm off, and a felt edge missed leaves the bridge that much short, its far half over
 * the gap) of it, beside it by less than
 * 0.35 m, and the robot faced along the axis (30 deg); less than 1.5 cm is noise
 * (FeltEdgeShift). @returns the feature's pose to place on. */
Pose2 Executor::AlongFeltEdge(const Plan& plan) {
  const std::optional<double> best =
      FeltEdgeShift(plan.pose, plan.size_m, felt_drops_, kFeltFront_m);
  if (!best) return plan.pose;
  if (!Recover(RecoveryKind::kFeltEdge,
               fmt::format("the near edge was felt {:+.3f} m along the gap's axis "
                           "from where the map puts it: the bridge moves with it",
                           *best)))
    return plan.pose;
  return plan.pose * Pose2(*best, 0.0, 0.0);
}

/** The look at a gap from kGapView_m before it along @p feature's axis that relook_gap and
 * sight_gap share: a confirmation step of the normal loop (on with recovery off too: the
 * estimate's drift between the map's look and the release is noise, not a fault), at most
 * twice a mission each (@p count against @p kind's cap), logged as perception @p kind with
 * @p reason; the robot
 * drives to the viewpoint (@p drive_label) and takes kGapViewFrames fresh front frames.
 * @returns their map, or nullopt when the bound is reached, the viewpoint is not standable, or
 * it is not reached (then @p unreached is noted). */
Result<std::optional<map::ElevationMap>> Executor::LookAtGap(const Pose2& feature, ConfirmKind kind,
                                                             int& count, const std::string& reason,
                                                             const char* drive_label,
                                                             const char* unreached) {
  if (count >= PolicyOf(kind).cap) return std::nullopt;
  const Pose2 view = feature * Pose2(-kGapView_m, 0, 0);
  if (!IsStandable(view.translation())) return std::nullopt;
  Confirm(kind, reason);
  ++count;
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(view.translation(), 0.05, view.yaw(), drive_label));
  if (drove != Reach::kArrived) {
    Emit("note", unreached);
    return std::nullopt;
  }
  return FreshFrontMap(kGapViewFrames, /*own_ground=*/false);
}

}  // namespace rampart::planner::internal
