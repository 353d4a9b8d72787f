/** @file
 * The mission executor's drawer relocalization.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** The landmark (the drawers' label) seen now, in three fresh front frames (not the belief's
 * mean of all its sightings): its blob within 0.3 m of @p near in each frame that shows it. */
std::vector<Position2> Executor::SightLandmark(const Eigen::Vector3d& near) {
  std::vector<Position2> seen;
  const perception::ColorClass pink = perception::PinkClass();
  for (int k = 0; k < 3; ++k) {
    const RgbdFrame f = sensors_.CaptureFront();
    for (const perception::Blob& b :
         perception::DetectBlobs(f, {pink}, options_.belief.min_blob_px)) {
      if (!b.position_world || (b.position_world->head<2>() - near.head<2>()).norm() > kMaxDrift_m)
        continue;
      seen.push_back(b.position_world->head<2>());
      break;
    }
  }
  return seen;
}

/** The drawers seen now in up to three fresh front frames: the label's blob within 0.3 m of
 * @p near and the line of the fronts around it (depth pixels 0.24-0.68 m up, above the open
 * lowest drawer and below the desk's top, within 0.22 m of the label: FitFrontLine). @returns
 * the per-axis median of the label's positions and the median of the fronts' normals, from
 * frames that showed both (at least two), else nullopt. */
std::optional<DrawerSighting> Executor::SightDrawers(const Eigen::Vector3d& near) {
  std::vector<Position2> labels;
  std::vector<double> yaws, offsets;
  const perception::ColorClass pink = perception::PinkClass();
  for (int k = 0; k < 3; ++k) {
    const RgbdFrame f = sensors_.CaptureFront();
    std::optional<Position2> label;
    for (const perception::Blob& b :
         perception::DetectBlobs(f, {pink}, options_.belief.min_blob_px)) {
      if (!b.position_world || (b.position_world->head<2>() - near.head<2>()).norm() > kMaxDrift_m)
        continue;
      label = b.position_world->head<2>();
      break;
    }
    if (!label) continue;
    std::vector<Position2> pts;
    for (int v = 0; v < f.depth.height; v += 2) {
      for (int u = 0; u < f.depth.width; u += 2) {
        const float d = f.depth.at(u, v);
        if (!std::isfinite(d) || d <= 0) continue;
        const Eigen::Vector3d w = f.world_from_camera * (d * f.intrinsics.Ray(u, v));
        if (w.z() < 0.24 || w.z() > 0.68 || (w.head<2>() - *label).norm() > 0.22) continue;
        pts.push_back(w.head<2>());
      }
    }
    const Position2 toward = *label - f.world_from_camera.translation().head<2>();
    const std::optional<FrontLine> line = FitFrontLine(pts, toward, 40, 0.2);
    if (!line || line->rms_m > 0.01) continue;
    labels.push_back(*label);
    yaws.push_back(std::atan2(line->normal.y(), line->normal.x()));
    offsets.push_back((*label - line->point).dot(line->normal));  // label before the line
  }
  if (labels.size() < 2) return std::nullopt;
  const std::optional<Position2> median = LandmarkDrift(Position2(0, 0), labels, 2, 0.0, 1e9);
  if (!median) return std::nullopt;
  std::sort(offsets.begin(), offsets.end());
  const double yaw = MedianHeading(yaws);
  const Position2 n(std::cos(yaw), std::sin(yaw));
  return DrawerSighting{*median, yaw, *median - offsets[offsets.size() / 2] * n};
}

/** Recovery (`face_label`, Experiment I): the drawers' fronts were not seen around the label
 * from the relocalization's viewpoint, reached by an estimate that drifted (a lost command can
 * leave it 26 cm and 14 degrees off; the label alone then moves the ledge, not turns it, and
 * the ramp goes beside the drawer on every try). When the label itself is seen (two of
 * three fresh frames), the robot turns to face it where it appears and sights the drawers
 * again (SightDrawers): the fronts' line then gives the heading as well. Once per
 * relocalization. @returns the sighting, or nullopt. */
Result<std::optional<DrawerSighting>> Executor::SightDrawersFacingLabel(
    const Eigen::Vector3d& near) {
  if (!options_.recovery) return std::nullopt;
  const std::optional<Position2> label =
      LandmarkDrift(Position2(0, 0), SightLandmark(near), 2, 0.0, 1e9);
  if (!label) return std::nullopt;
  const Position2 d = *label - robot_.EstimatedPose().pose.translation();
  const double yaw = std::atan2(d.y(), d.x());
  if (!Recover(RecoveryKind::kFaceLabel,
               fmt::format("the drawers' fronts not seen around the label at {:.3f}, {:.3f}: "
                           "turn {:+.1f} deg to face it and look again",
                           label->x(), label->y(),
                           RadToDeg(AngleDifference(yaw, robot_.EstimatedPose().pose.yaw())))))
    return std::nullopt;
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", "placeStructure"));
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                        Execute(TurnInPlace{yaw}, "turn", "placeStructure"));
  if (!st.succeeded()) return std::nullopt;
  return SightDrawers(Eigen::Vector3d(label->x(), label->y(), near.z()));
}

/** Recovery (`far_label`, Experiment I): neither the drawers nor their label were seen within
 * kMaxDrift_m of the map's label @p near from the relocalization's viewpoint: the estimate
 * drifted further than that (a wheel slip of 20 deg unseen by odometry, or a lost command,
 * can leave it 54-56 cm and 18-38 deg off while the ramp was carried; the label was
 * then at the edge of the camera's view or out of it, and the ramp was set by the map, in the
 * middle of the floor). The robot turns in place to kFarLabelYaws about its heading, looking
 * in three fresh frames each time for a pink label at the label's height (within 0.1 m)
 * within kFarLabel_m of the map's; seen in two of them (FarLabelSeen), it faces it and sights
 * the drawers around it (SightDrawers): the label and the fronts, turned at most
 * kFarLabelTurnRad from their reference sighting, give the drift. Twice a mission.
 * @returns the sighting, or nullopt. */
Result<std::optional<DrawerSighting>> Executor::SightFarDrawers(const Eigen::Vector3d& near) {
  if (!CanRecover(RecoveryKind::kFarLabel) || !ledge_ref_) return std::nullopt;
  if (!Recover(RecoveryKind::kFarLabel,
               fmt::format("neither the drawers nor their label seen within {:.2f} m of the "
                           "map's label at {:.3f}, {:.3f}: look for it up to {:.2f} m off, "
                           "turning in place",
                           kMaxDrift_m, near.x(), near.y(), kFarLabel_m)))
    return std::nullopt;
  const double yaw0 = robot_.EstimatedPose().pose.yaw();
  const perception::ColorClass pink = perception::PinkClass();
  std::optional<Position2> label;
  for (const double dyaw : kFarLabelYaws) {
    if (dyaw != 0.0) {
      RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", "placeStructure"));
      RAMPART_ASSIGN_OR_END(const BehaviourStatus turned,
                            Execute(TurnInPlace{yaw0 + dyaw}, "turn", "placeStructure"));
      if (!turned.succeeded()) continue;
    }
    std::vector<std::vector<Eigen::Vector3d>> frames;
    for (int k = 0; k < 3; ++k) {
      const RgbdFrame f = sensors_.CaptureFront();
      std::vector<Eigen::Vector3d> blobs;
      for (const perception::Blob& b :
           perception::DetectBlobs(f, {pink}, options_.belief.min_blob_px))
        if (b.position_world) blobs.push_back(*b.position_world);
      frames.push_back(std::move(blobs));
    }
    label = FarLabelSeen(frames, near, kFarLabel_m, 0.10, 2);
    if (label) break;
  }
  if (!label) {
    Emit("note", "the drawers' label was not seen turning in place: placing by the map");
    return std::nullopt;
  }
  const Position2 d = *label - robot_.EstimatedPose().pose.translation();
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", "placeStructure"));
  RAMPART_ASSIGN_OR_END(const BehaviourStatus turned,
                        Execute(TurnInPlace{std::atan2(d.y(), d.x())}, "turn", "placeStructure"));
  if (!turned.succeeded()) return std::nullopt;
  const std::optional<DrawerSighting> now =
      SightDrawers(Eigen::Vector3d(label->x(), label->y(), near.z()));
  if (!now || (now->label - ledge_ref_->label).norm() > kFarLabel_m ||
      std::abs(AngleDifference(now->front_yaw, ledge_ref_->front_yaw)) > kFarLabelTurnRad) {
    Emit("note", fmt::format("the label seen at {:.3f}, {:.3f}, but not the drawers' fronts "
                             "around it (or turned too far): placing by the map",
                             label->x(), label->y()));
    return std::nullopt;
  }
  return now;
}

/** Closed loop before the carried ramp is set down (Experiment I; always on, not recovery):
 * the estimate drifts 3-12 cm and up to 11 degrees while the ramp is carried (no tag is in view),
 * so the ledge is located again in the estimate's frame now. The robot looks at the drawers from
 * kDrawerView_m before the label, square to their fronts, in three fresh frames: the label and
 * the fronts' line (SightDrawers). The drift since the ledge was mapped is the rigid motion that
 * takes the label and the fronts' normal as seen then to as seen now (LandmarkPoseDrift); the
 * ledge @p mapped moves with it, and its edge along the normal is put where the drawer's open
 * end is: the fronts' line less the pull (DrawerEdge), which the camera sees within millimetres
 * where the map's edge cells are 2 cm. With only the label seen, its shift alone moves the
 * ledge. Logged as a `relocalized` perception event. @returns the ledge's pose now, or nullopt
 * when the drawers were not seen (then the map's). */
Result<std::optional<Pose2>> Executor::RelocalizeLedge(const Pose2& mapped) {
  if (!ledge_landmark_) return std::nullopt;
  // the camera's depth starts at 0.6 m: the placing stance is nearer than that to the label;
  // the label is looked at square to the drawers' front, from as far as when the ledge was
  // mapped (the same view: the same systematic errors)
  const Position2 n = drawer_normal_.value_or(mapped.Heading());
  const Position2 mapped_label = ledge_ref_ ? ledge_ref_->label : ledge_landmark_->head<2>();
  // after far_label moved the map, the drawers are looked for where it saw them
  const Position2 expect = far_drift_ ? *far_drift_ * mapped_label : mapped_label;
  const Position2 view = expect - kDrawerView_m * n;
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(view, 0.05, std::atan2(n.y(), n.x()), "placeStructure"));
  if (drove != Reach::kArrived) return std::nullopt;
  std::optional<Pose2> drift;
  std::optional<DrawerSighting> now;
  const Eigen::Vector3d near(expect.x(), expect.y(), ledge_landmark_->z());
  const double expect_yaw =
      ledge_ref_ ? ledge_ref_->front_yaw + far_drift_.value_or(Pose2()).yaw() : 0.0;
  if (ledge_ref_) {
    now = SightDrawers(near);
    if (!now) {
      RAMPART_ASSIGN_OR_END(now, SightDrawersFacingLabel(near));  // recovery: face_label
    }
    const DrawerMatch match =
        now ? MatchDrawerSighting(expect, expect_yaw, now->label, now->front_yaw, kMaxDrift_m,
                                  kMaxDriftRad, kMaxTurnedFrontsRad)
            : DrawerMatch::kOther;
    if (match == DrawerMatch::kDrift ||
        (match == DrawerMatch::kTurned &&
         Recover(RecoveryKind::kTurnedFronts,
                 fmt::format("the drawers' fronts, seen around the label, face {:+.1f} deg "
                             "from their reference sighting (more than the {:.0f} deg of a "
                             "drift alone): the estimate's heading drifted before and since; "
                             "relocalize by them",
                             RadToDeg(AngleDifference(now->front_yaw, expect_yaw)),
                             RadToDeg(kMaxDriftRad))))) {
      drift =
          LandmarkPoseDrift(ledge_ref_->label, ledge_ref_->front_yaw, now->label, now->front_yaw);
    } else {
      now.reset();
    }
  }
  if (!drift) {
    // the label alone: its shift, no turn
    const std::optional<Position2> shift =
        LandmarkDrift(expect, SightLandmark(near), 2, 0.0, kMaxDrift_m);
    if (shift) drift = Pose2(*shift, 0.0) * far_drift_.value_or(Pose2());
  }
  if (!drift && ledge_ref_) {
    // recovery (far_label): nothing within kMaxDrift_m of the map's label
    RAMPART_ASSIGN_OR_END(const std::optional<DrawerSighting> far, SightFarDrawers(near));
    if (far) {
      now = far;
      drift =
          LandmarkPoseDrift(ledge_ref_->label, ledge_ref_->front_yaw, now->label, now->front_yaw);
      // what the map holds moves with the drift: the drawers, the floor and the edges felt
      // as the robot would see them now (its stance and the ramp's foot are planned there)
      const Pose2 move = *drift * far_drift_.value_or(Pose2()).Inverse();
      const std::vector<std::ptrdiff_t> src = MovedCellSources(belief_.map(), move);
      belief_.MoveAll(move);
      std::vector<std::uint8_t> felt(felt_.size(), 0);
      for (std::size_t k = 0; k < felt.size() && k < src.size(); ++k)
        if (src[k] >= 0) felt[k] = felt_[static_cast<std::size_t>(src[k])];
      felt_ = std::move(felt);
      far_drift_ = *drift;
    }
  }
  if (!drift) return std::nullopt;
  Pose2 ledge = *drift * mapped;
  if (now && ledge_pull_ > 0)
    ledge = DrawerEdge(now->front_point, now->front_yaw, ledge_pull_, ledge.translation());
  const Position2 shift = *drift * mapped_label - mapped_label;
  Emit("perception",
       fmt::format("relocalized by the drawers' label{}: it appears ({:+.3f}, {:+.3f}) m and "
                   "{:+.1f} deg from where the map that located the ledge saw it; the ledge, "
                   "mapped at {}, is now at {}{}",
                   now ? " and fronts" : "", shift.x(), shift.y(), RadToDeg(drift->yaw()),
                   mapped.ToString(), ledge.ToString(),
                   now ? fmt::format(" (the drawer's open end {:.2f} m before the fronts; "
                                     "moved with the map's edge: {})",
                                     ledge_pull_, (*drift * mapped).ToString())
                       : std::string()),
       "detected");
  // the drawers, too, are where they appear now (opening drawer 2, inspecting)
  relocalized_label_ = *drift * mapped_label;
  // the drift is since the reference sighting, not since the last relocalization: it turns the
  // normal as it was then (recovery re-places a ramp up to three times; turned by each drift in
  // turn, the normal was 36 degrees off the fronts by the fourth, and drawer 2 out of reach)
  if (drawer_normal_)
    drawer_normal_ = Pose2(0, 0, drift->yaw()) * normal_at_ref_.value_or(*drawer_normal_);
  return ledge;
}

/** A ledge with no landmark (a platform's side, not Experiment I's drawers), located again
 * before the carried ramp is set against it: no tag is in view while the ramp is carried, and
 * the estimate drifts 3-10 cm in the minutes since the map located the ledge (the ramp's top
 * was set 8 cm short of a platform, and the climb met the drop). The robot looks at the edge
 * from kLedgeView_m before it along the feature's axis, in kLedgeViewFrames fresh front frames
 * fused into a map of their own (FreshFrontMap), and fits the edge there (FitLedgeEdge) at the
 * top's height (the robot's ground plus the ledge's measured height @p height_m): the edge as
 * it lies in the estimate's frame now. Logged as a `perception` event. @returns the ledge's
 * pose now, or nullopt (viewpoint not reached, the edge not fitted, or fitted more than
 * kLedgeRelookMax_m / 12 deg from @p mapped: then the map's). */
Result<std::optional<Pose2>> Executor::RelookLedge(const Pose2& mapped, double height_m) {
  if (ledge_landmark_) return std::nullopt;
  const Pose2 view = mapped * Pose2(-kLedgeView_m, 0, 0);
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(view.translation(), 0.05, view.yaw(), "placeStructure"));
  if (drove != Reach::kArrived) return std::nullopt;
  const map::ElevationMap fresh = FreshFrontMap(kLedgeViewFrames, /*own_ground=*/false);
  const double top = robot_.EstimatedPose().z_m + height_m;
  const std::optional<Pose2> edge = FitLedgeEdge(fresh, mapped, top);
  if (!edge) {
    Emit("note", fmt::format("the ledge at {} was not fitted in {} fresh frames: placing by the "
                             "map",
                             mapped.ToString(), kLedgeViewFrames));
    return std::nullopt;
  }
  const Pose2 moved = mapped.Inverse() * *edge;
  if (moved.translation().norm() > kLedgeRelookMax_m || std::abs(moved.yaw()) > DegToRad(12.0)) {
    Emit("note", fmt::format("the ledge fitted at {} in fresh frames is too far from the map's "
                             "{}: placing by the map",
                             edge->ToString(), mapped.ToString()));
    return std::nullopt;
  }
  Emit("perception",
       fmt::format("ledge seen again in {} fresh frames from {:.2f} m: its edge at {} "
                   "({:+.3f} m along, {:+.3f} m across, {:+.1f} deg from the map's {})",
                   kLedgeViewFrames, kLedgeView_m, edge->ToString(), moved.x(), moved.y(),
                   RadToDeg(moved.yaw()), mapped.ToString()),
       "detected");
  return edge;
}

}  // namespace rampart::planner::internal
