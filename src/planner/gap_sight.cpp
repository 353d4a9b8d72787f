/** @file
 * The mission executor's gap measuring: the gap seen again around a released or held bridge.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** How far along its axis a fresh look (sight_gap, relook_gap) must show the gap from where the
 * bridge was sent before it counts: kGapAlongCalibrated_m once the front camera's bias along its
 * axis is learnt (the fresh frames corrected by it) and lies within kCalibratedBiasMax_m, the
 * camera's mounting error's bound, or the camera was found to agree with the felt near edge before
 * building (camera_agrees_: its error under 1.5 cm); @p uncalibrated_m, as for an unknown mounting
 * error, when no bias is learnt or the one learnt exceeds that bound (a slip unseen by odometry
 * between the feel of the edge and the look it was read on went into it, and the tags take it out
 * of the estimate later, not out of the bias). */
double Executor::FreshAlongTolerance(double uncalibrated_m) const {
  const bool calibrated = camera_bias_m_ && std::abs(*camera_bias_m_) <= kCalibratedBiasMax_m;
  return calibrated || camera_agrees_ ? kGapAlongCalibrated_m : uncalibrated_m;
}

/** Confirmation after the release (`relook_gap`, always on): the bridge @p d was released and
 * landed where it was sent, at @p lies (its axis, estimate's frame) on the gap @p feature as the
 * map located it minutes before. Since then the estimate may have drifted (turns' scale errors, a
 * wheel slip of 5-16 deg unseen by odometry, no tag of the world in view): the bridge then
 * lies where the map's gap is, not where the gap is. The
 * robot backs to kGapView_m before the gap along its axis and sees both, now, in the same
 * estimate: the gap's two edges fitted as lines in kGapViewFrames fresh front frames
 * (FitGapEdges on lines 7-19 cm beside the bridge, which hides the gap between), the bridge
 * as its pieces' tags were seen from the stance right after the release. The fresh look's gap
 * is moved by @p camera_shift_m along its axis: where felt_edge found the wheels' edge against
 * the camera's map (a front camera mounted 5 cm off shows the fresh gap as far off, and
 * unshifted the look would move a bridge that lies right). The bridge is off when
 * its axis is turned more than kRelookGapTurn from the gap's normal, or its middle lies more than
 * kRelookGapAlong_m from the gap's middle along it (more than the front camera's 5 cm mounting
 * error could show). Only with a confident fit (each edge on 8 lines or more, 1 cm RMS, parallel
 * within 3 deg); at most twice a mission. @returns the gap's middle as seen now (the pose to
 * place the bridge on again) when the bridge is off it, else nullopt (it stays). */
Result<std::optional<Pose2>> Executor::RelookGap(const Design& d, const Pose2& lies,
                                                 const Pose2& feature, double camera_shift_m) {
  RAMPART_ASSIGN_OR_END(
      const std::optional<map::ElevationMap> seen,
      LookAtGap(
          feature, ConfirmKind::kRelookGap, relooked_gap_,
          fmt::format("the {} is down at {}: check it against the gap's edges seen again from "
                      "{:.2f} m before the gap",
                      d.name, lies.ToString(), kGapView_m),
          "look at the bridge",
          "no way back to the viewpoint before the gap: the bridge stays as it is"));
  if (!seen) return std::nullopt;
  const map::ElevationMap& fresh = *seen;
  // the bridge as its tags were seen from the stance right after the release (from the
  // viewpoint they are at the downward camera's far border, their headings off by 10 deg and
  // more)
  const Pose2 bridge = lies;
  const double z0 = robot_.EstimatedPose().z_m;
  std::vector<double> beside;
  for (double o = 0.07; o <= 0.19 + 1e-9; o += 0.02) {
    beside.push_back(o);
    beside.push_back(-o);
  }
  std::string why;
  const std::optional<GapEdgeFit> fit =
      FitGapEdges(fresh, feature, z0, z0, beside, 8, 0.01, DegToRad(3.0), 0.30, &why);
  if (!fit) {
    Emit("note", fmt::format("the gap's edges were not fitted confidently in the fresh frames "
                             "({}): the bridge stays as it is",
                             why));
    return std::nullopt;
  }
  const Pose2 gap = fit->Middle(feature) * Pose2(camera_shift_m, 0, 0);
  double x0 = 1e9, x1 = -1e9;
  for (const Design::Piece& p : d.pieces) {
    x0 = std::min(x0, p.pose.x());
    x1 = std::max(x1, p.pose.x());
  }
  const Pose2 mid = bridge * Pose2(0.5 * (x0 + x1), 0, 0);
  const Pose2 rel = gap.Inverse() * mid;
  const double turn = AngleDifference(bridge.yaw(), gap.yaw());
  const double along_tol = FreshAlongTolerance(kRelookGapAlong_m);
  const bool off = std::abs(turn) > kRelookGapTurn || std::abs(rel.x()) > along_tol;
  Emit("perception",
       fmt::format("gap seen again: {:.3f} m wide, middle {} ({} and {} lines, {:.3f} m RMS); "
                   "the {} lies {:+.1f} deg and {:+.3f} m along from it: {}",
                   fit->far_m - fit->near_m, gap.ToString(), fit->near_lines, fit->far_lines,
                   fit->rms_m, d.name, RadToDeg(turn), rel.x(),
                   off ? "off the gap, place it again" : "on the gap"),
       "detected");
  if (!off) return std::nullopt;
  // the goal zone was located in the map's frame, as the gap was: it has drifted alike (the
  // turn about the gap's middle and the shift along its axis; along the edges nothing shows)
  const Pose2 drift = gap * feature.Inverse();
  belief_.MoveLabels(drift);
  Emit("perception",
       fmt::format("the estimate drifted {:+.1f} deg and {:.3f} m at the gap since it was "
                   "mapped: the labels seen before move with the gap",
                   RadToDeg(drift.yaw()), (gap.translation() - feature.translation()).norm()),
       "detected");
  return gap;
}

/** Confirmation before the release (`sight_gap`, always on): the bridge @p d, carried, is about to
 * be set on the gap
 * @p feature as the map located it minutes before (and the felt edge moved it). Meanwhile the
 * estimate drifts (the lift's and the carry's turns, their scale errors; a wheel slip unseen by
 * odometry; no tag of the world in view while carrying): the bridge then goes where the map's
 * gap is, turned off the gap or short of it, and may fall into it at its release (a turn of 9-12
 * deg drops a bridge-160 off a 16 cm gap's edges). Before the release the robot looks at the gap
 * from kGapView_m before it, holding the bridge (which hides part of the view: the lines beside it
 * are fitted), fits its edges (FitGapEdges), and, when the gap seen now is turned more than
 * kSightGapTurn or shifted along its axis more than kSightGapAlong_m from the mapped one, places on
 * the gap as seen, moved by @p camera_shift_m as relook_gap moves it; else, for a bridge centred
 * from the felt edge (@p felt) on a gap whose width as measured (@p width_m, plus the @p narrowed_m
 * recalibrate_camera took off it before building) is more than kSightGapNarrower_m wider than
 * the fresh frames, nearer by half of what the centring still lacks (SightGapNarrower). Either
 * way it is slid along the edges to keep kGapSideRoom_m from where the gap ends on the fresh
 * frames (SideRoomShift), and the labels move with the whole move. Not confident: the target
 * stays. At most twice a mission. @returns the gap to place on, or nullopt (the target stays). */
Result<std::optional<Pose2>> Executor::SightGap(const Design& d, const Pose2& feature,
                                                double width_m, double narrowed_m,
                                                double camera_shift_m, bool felt) {
  RAMPART_ASSIGN_OR_END(
      const std::optional<map::ElevationMap> seen,
      LookAtGap(
          feature, ConfirmKind::kSightGap, sighted_gap_,
          fmt::format("before setting the {} down, see the gap at {} again from {:.2f} m before it",
                      d.name, feature.ToString(), kGapView_m),
          "look at the gap",
          "no way to the viewpoint before the gap: the bridge goes where it was sent"));
  if (!seen) return std::nullopt;
  map::ElevationMap fresh = *seen;
  const double z0 = robot_.EstimatedPose().z_m;
  std::vector<double> beside;
  for (double o = -0.25; o <= 0.25 + 1e-9; o += 0.02) beside.push_back(o);
  std::string why;
  std::optional<GapEdgeFit> rough;
  std::optional<GapEdgeFit> fit = FitGapEdges(fresh, feature, z0, z0, beside, 8, kSightGapRms_m,
                                              kSightGapDisagree, 0.30, &why, &rough);
  // the axis the fresh frames were aimed along: the gap's middle kGapView_m ahead
  Pose2 aim = feature;
  // perceive again: both edges found but not confidently, the gap's middle well along the axis
  // from where the look was aimed (a slip unseen by odometry moved the estimate by as much), the
  // far edge lies that much further from the camera (or the near one that much nearer) than the
  // viewpoint was chosen for; or the edges roughly turned from the axis more than kSightGapTurn
  // (the estimate's heading drifted: the look, aimed askew, sees the near edge on fewer lines and
  // slanted across the frames' sparse near end). The gap is looked at again from kGapView_m
  // before where it roughly lies, square to its rough edges when they were turned
  const double rough_along = rough ? 0.5 * (rough->near_m + rough->far_m) : 0.0;
  const double rough_turn = rough ? rough->turn_rad : 0.0;
  const bool off_along =
      std::abs(rough_along) > kSightGapAlong_m && std::abs(rough_along) <= kSightGapFar_m;
  const bool off_turn = std::abs(rough_turn) > kSightGapTurn &&
                        std::abs(rough_turn) <= kSightGapFarTurn &&
                        std::abs(rough_along) <= kSightGapFar_m;
  if (!fit && rough && (off_along || off_turn)) {
    const Pose2 again = feature * Pose2(rough_along, 0, off_turn ? rough_turn : 0.0);
    Emit("note", fmt::format("the gap's edges were not fitted confidently ({}), the gap roughly "
                             "{:+.3f} m along and turned {:+.1f} deg from where the look was "
                             "aimed: look again from {:.2f} m before it{}",
                             why, rough_along, RadToDeg(rough_turn), kGapView_m,
                             off_turn ? ", square to its edges" : ""));
    RAMPART_ASSIGN_OR_END(
        const std::optional<map::ElevationMap> second,
        LookAtGap(again, ConfirmKind::kSightGap, sighted_gap_,
                  fmt::format("before setting the {} down, see the gap at {} again from {:.2f} m "
                              "before it",
                              d.name, again.ToString(), kGapView_m),
                  "look at the gap",
                  "no way to the viewpoint before the gap: the bridge goes where it was sent"));
    if (second) {
      fresh = *second;
      aim = again;
      fit =
          FitGapEdges(fresh, aim, z0, z0, beside, 8, kSightGapRms_m, kSightGapDisagree, 0.30, &why);
    }
  }
  if (!fit) {
    Emit("note", fmt::format("the gap's edges were not fitted confidently ({}): the {} goes "
                             "where it was sent",
                             why, d.name));
    return std::nullopt;
  }
  const double width = fit->far_m - fit->near_m;
  const double along = (feature.Inverse() * fit->Middle(aim)).x() + camera_shift_m;
  // the edges' turn from where the bridge was sent (the second look may have been aimed turned)
  const double fit_turn = AngleDifference(aim.yaw() + fit->turn_rad, feature.yaw());
  if (std::abs(width - width_m) > kSightGapWidth_m || std::abs(along) > kSightGapFar_m) {
    Emit("note", fmt::format("the gap's edges fitted {:.3f} m apart, {:+.3f} m along from where "
                             "the {} was sent, not the {:.3f} m gap mapped: it goes there",
                             width, along, d.name, width_m));
    return std::nullopt;
  }
  // along the edges nothing shows but where the gap ends to the sides (the tables' side
  // edges): the bridge keeps kGapSideRoom_m from them as gap_side_room keeps it on the map
  const Pose2 square(aim.translation(), aim.yaw() + fit->turn_rad);
  const double neg = FreshGapExtent(fresh, square, fit->near_m, fit->far_m, z0, -1.0);
  const double pos = FreshGapExtent(fresh, square, fit->near_m, fit->far_m, z0, 1.0);
  const double side = SideRoomShift(neg, pos);
  // the turn and the shift along the axis count beyond what the front camera's mounting (3 deg
  // of yaw, 5 cm along its axis) shows alone
  const double turn = std::abs(fit_turn) > kSightGapTurn ? fit_turn : 0.0;
  // a bridge centred from the felt near edge on the working map's width (the felt near edge,
  // the camera's far one: a camera mounted long reads it wide) goes half the excess too far;
  // the fresh frames show both edges by the one camera, its width unbiased by the mounting
  // A camera bias read before building against the felt edge (@p narrowed_m: the gap taken that
  // much narrower, the bridge half that nearer) is checked too: the felt edge was felt minutes
  // before, in another estimate, so the bias may be under-read. The trigger is the width as
  // measured, the shift what the bridge's centring still lacks (SightGapNarrower)
  const double narrower =
      felt ? SightGapNarrower(width_m, narrowed_m, width, kSightGapNarrower_m) : 0.0;
  const double along_tol = FreshAlongTolerance(kSightGapAlong_m);
  const double shift = std::abs(along) > along_tol ? along : narrower > 0.0 ? -0.5 * narrower : 0.0;
  if (narrowed_m > 0 && narrower > 0 && std::abs(along) <= along_tol &&
      width_m - width <= kSightGapNarrower_m)
    Emit("note", fmt::format("the gap measured {:.3f} m on the map, taken {:.3f} m for the "
                             "camera's bias read against the felt edge, is seen {:.3f} m: the "
                             "bias was under-read, the {} goes {:.3f} m nearer",
                             width_m + narrowed_m, width_m, width, d.name, 0.5 * narrower));
  const Pose2 gap = feature * Pose2(shift, 0, turn) * Pose2(0, side, 0);
  const bool moved = turn != 0.0 || shift != 0.0 || side != 0.0;
  Emit("perception",
       fmt::format("gap seen again: {:.3f} m wide ({} and {} lines, {:.3f} m RMS), turned "
                   "{:+.1f} deg and {:+.3f} m along from where the {} was sent, ending {:.2f} m "
                   "and {:.2f} m to either side: {}",
                   width, fit->near_lines, fit->far_lines, fit->rms_m, RadToDeg(fit_turn), along,
                   d.name, neg, pos,
                   moved ? fmt::format("set it at {} (turned {:+.1f} deg, {:+.3f} m along, "
                                       "slid {:+.2f} m)",
                                       gap.ToString(), RadToDeg(turn), shift, side)
                         : std::string("it goes there")),
       "detected");
  if (!moved) return std::nullopt;
  // the labels move by the whole move, the slide and the width's shift included (relook_gap
  // moves them by the turn and the along shift only): measured as it is, left (RESULTS.md)
  const Pose2 drift = gap * feature.Inverse();
  belief_.MoveLabels(drift);
  return gap;
}

}  // namespace rampart::planner::internal
