/** @file
 * The mission executor's belief updates: observe, look around, characterize, working map.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** The belief's settings: the registration check is recovery (never on without it; on with
 * it only when MissionOptions::belief asks: with recovery alone it rejected frames of a world
 * that changed as a structure was built, and taller-ledge then failed). */
BeliefOptions Executor::BeliefFor(const MissionOptions& o, const MissionSetup& setup) {
  BeliefOptions b = o.belief;
  b.check_registration = b.check_registration && o.recovery;
  // the labels perceived: pink (the drawers' label) and every colour a binding names
  auto add = [&b](const BoundObject& obj) {
    if (!obj.color.empty() &&
        std::find(b.label_colors.begin(), b.label_colors.end(), obj.color) == b.label_colors.end())
      b.label_colors.push_back(obj.color);
  };
  for (const auto& [name, s] : setup.bindings.sensors) add(s.object);
  for (const auto& [name, a] : setup.bindings.actions) add(a.object);
  return b;
}

void Executor::Observe() {
  const int rejected = belief_.rejected_frames();
  belief_.Observe(sensors_, robot_.EstimatedPose());
  if (belief_.rejected_frames() > rejected) {
    budget_.Take(RecoveryKind::kRejectFrame);
    const FrameAgreement& a = belief_.last_agreement();
    Emit("recovery",
         fmt::format("recovery (reject_frame): a frame disagrees with the map in {} of {} "
                     "cells ({:.0f} %): not fused",
                     a.disagree, a.overlap, 100 * a.Share()),
         "reject_frame");
  }
}

/** Turns a full circle in @p steps, observing at each. Successive look-arounds turn in
 * alternate directions: a turn's scale error (a per-run odometry error) then cancels instead of
 * adding up over many circles where no tag corrects the heading. */
MaybeEnd Executor::LookAround(int steps) {
  const double yaw0 = robot_.EstimatedPose().pose.yaw();
  const double sense = look_sense_;
  look_sense_ = -look_sense_;
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", "look around"));
  for (int k = 0; k < steps; ++k) {
    Observe();
    RAMPART_ASSIGN_OR_END(
        const BehaviourStatus st,
        Execute(TurnInPlace{yaw0 + sense * 2 * kPi * (k + 1) / steps}, "turn", "look around"));
    if (!st.succeeded() && !Recover(RecoveryKind::kRetryTurn, st.message)) {
      return End(Outcome::kFailed, EndReason::kTurnFailed,
                 "could not turn to look around: " + st.message, CategoryOfFailure(st.failure));
    }
  }
  Observe();
  CorrectFeltDrop();
  Emit("perception",
       fmt::format("looked around: {} map cells known, {} pieces seen", belief_.KnownCells(),
                   belief_.pieces().size()),
       "map_fused");
  return {};
}

/** Recovery (`felt_edge_corrected`): a look-around where the robot stopped at a drop, turning in
 * place only, corrected the estimate's position by 2-15 cm along its heading (a tag came into
 * view): the drop was felt where the robot truly stood, so the felt edge moves with the estimate
 * (CorrectedFeltDrop, crossing_internal.hpp). A wheel slip unseen by odometry seconds before the
 * stop leaves the estimate several cm off; the felt near edge, uncorrected, is then as far short
 * and outweighs the camera's, and the bridge set by it goes as far short: its far half falls
 * into the gap at the release. Once per felt drop (the next look-around there finds the estimate
 * as corrected). */
void Executor::CorrectFeltDrop() {
  if (!felt_standing_) return;
  const std::size_t i = *felt_standing_;
  felt_standing_.reset();
  const Pose2 was = felt_drops_[i];
  const Position2 now = robot_.EstimatedPose().pose.translation();
  const std::optional<Pose2> moved = CorrectedFeltDrop(was, now);
  if (!moved ||
      !Recover(
          RecoveryKind::kFeltEdgeCorrected,
          fmt::format("the estimate moved {:.3f} m while the robot looked around where it "
                      "felt a drop at {:.2f}, {:.2f} (a tag corrected it): the felt edge "
                      "moves with it to {:.2f}, {:.2f}",
                      (now - was.translation()).norm(), was.x(), was.y(), moved->x(), moved->y())))
    return;
  felt_drops_[i] = *moved;
}

map::ElevationMap Executor::WorkingMap() const {
  map::ElevationMap m = belief_.map();
  ForgetFeltDrops(m, felt_);
  return Inpaint(m, options_.navigation.inpaint_radius_m, options_.navigation.inpaint_flatness_m);
}

void Executor::FeelEdge(bool step_up) {
  // the robot stopped at an edge or a step: the cells just ahead are not driveable
  const Pose2 p = robot_.EstimatedPose().pose;
  const map::ElevationMap& m = belief_.map();
  for (double ax = 0.05; ax <= 0.13; ax += 0.01) {
    for (double ay = -0.10; ay <= 0.10; ay += 0.01) {
      const auto i = m.IndexAt(p * Position2(ax, ay));
      if (i) felt_[m.LinearIndex(i->x(), i->y())] = step_up ? 2 : 1;
    }
  }
  if (!step_up) {
    felt_drops_.push_back(p);
    felt_standing_ = felt_drops_.size() - 1;
  }
  Emit("perception", "felt an edge ahead: marked it not driveable", "detected");
}

/** Characterizes the working map (or @p fresh, a map of fresh frames) for @p goal; regions
 * smaller than @p min_region_area_m2 (the terrain default: 0.01 m^2) are dropped. @returns the
 * snapshot's index. */
int Executor::Characterize(const std::string& caption, const Position2& goal,
                           const map::ElevationMap* fresh,
                           std::optional<double> min_region_area_m2) {
  CharacterizationSnapshot snap;
  snap.t_s = robot_.Now();
  snap.caption = caption;
  if (fresh) {
    snap.map = *fresh;
    ForgetFeltDrops(snap.map, felt_);
    snap.map = Inpaint(snap.map, options_.navigation.inpaint_radius_m,
                       options_.navigation.inpaint_flatness_m);
  } else {
    snap.map = WorkingMap();
  }
  terrain::RobotCapability cap;
  if (min_region_area_m2) cap.min_region_area_m2 = *min_region_area_m2;
  // regions and features of the terrain without the loose pieces on it (LevelLyingPieces), each
  // levelled to its base (PieceBaseZ); the disc of 7 cm covers an 80 mm piece at any yaw (half its
  // diagonal, 57 mm) and the centre's error of a tag's sightings (about a centimetre); 15 mm, the
  // steps the wheels drive over, tells the piece from the ground under it
  std::vector<LyingPiece> lying;
  for (const auto& [tag, p] : belief_.pieces()) {
    if (p.carried || p.used) continue;
    lying.push_back({p.pose.translation(), PieceBaseZ(p)});
  }
  map::ElevationMap terrain_map = snap.map;
  LevelLyingPieces(terrain_map, lying, 0.07, 0.015);
  snap.regions = terrain::SegmentRegions(terrain_map, cap);
  if (!snap.regions.regions.empty()) {
    snap.result =
        characterize::Characterize(terrain_map, snap.regions, setup_.templates, options_.search);
  }
  snap.robot_region = RegionNear(snap.regions, robot_.EstimatedPose().pose.translation(), 0.08);
  if (snap.robot_region == terrain::kNoRegion) {
    // the floor right around the robot is nearer than the camera's minimum range (a raised
    // camera sees it from further still): the nearest region level with the robot's ground
    // the region the ground under the robot leads to (its trail, level with it), not merely
    // the nearest: at a gap's edge the far table is nearer than the robot's own table's
    // region, which starts where the camera's minimum range let it see
    snap.robot_region =
        RegionAlongGround(terrain_map, snap.regions, robot_.EstimatedPose().pose.translation(),
                          robot_.EstimatedPose().z_m, 0.9);
  }
  if (snap.robot_region == terrain::kNoRegion) {
    snap.robot_region = RegionNear(snap.regions, robot_.EstimatedPose().pose.translation(), 0.9,
                                   robot_.EstimatedPose().z_m);
  }
  snap.goal_region = RegionNear(snap.regions, goal, 0.15);
  // a map of a few fresh frames holds the far side only where their rays met it densely
  if (fresh && snap.goal_region == terrain::kNoRegion)
    snap.goal_region = RegionNear(snap.regions, goal, 0.45);
  Emit("perception",
       fmt::format("characterized the map: {} regions, {} features ({} groups); robot in "
                   "region {}, goal in region {}",
                   snap.regions.regions.size(), snap.result.features.size(),
                   snap.result.groups.size(), snap.robot_region, snap.goal_region),
       "characterized");
  result_.characterizations.push_back(std::move(snap));
  return static_cast<int>(result_.characterizations.size()) - 1;
}

/** The first region reached from @p p over known cells of @p m level with @p z (within 3 cm),
 * breadth first, within @p radius; kNoRegion if none. */
std::int32_t Executor::RegionAlongGround(const map::ElevationMap& m, const terrain::RegionMap& r,
                                         const Position2& p, double z, double radius) {
  const auto start = m.IndexAt(p);
  if (!start) return terrain::kNoRegion;
  const int n = static_cast<int>(std::ceil(radius / m.resolution()));
  std::vector<std::uint8_t> seen(m.num_cells(), 0);
  std::deque<map::Index> open{*start};
  seen[m.LinearIndex(start->x(), start->y())] = 1;
  while (!open.empty()) {
    const map::Index c = open.front();
    open.pop_front();
    const std::int32_t id = r.RegionAt(c.x(), c.y());
    if (id != terrain::kNoRegion && std::abs(r.regions[id].height_m - z) <= 0.03) return id;
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const map::Index q(c.x() + dx, c.y() + dy);
      if (!m.IsInside(q) || std::abs(q.x() - start->x()) > n || std::abs(q.y() - start->y()) > n)
        continue;
      const std::size_t i = m.LinearIndex(q.x(), q.y());
      if (seen[i] || !std::isfinite(m.at(q)) || std::abs(m.at(q) - z) > 0.03) continue;
      seen[i] = 1;
      open.push_back(q);
    }
  }
  return terrain::kNoRegion;
}

/** The region nearest @p p within @p radius; with @p level, only regions whose height is
 * within 3 cm of it. */
std::int32_t Executor::RegionNear(const terrain::RegionMap& r, const Position2& p, double radius,
                                  std::optional<double> level) {
  std::int32_t best = terrain::kNoRegion;
  double best_d = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(std::ceil(radius / r.resolution_m));
  const int cx = static_cast<int>(std::floor((p.x() - r.origin_m.x()) / r.resolution_m));
  const int cy = static_cast<int>(std::floor((p.y() - r.origin_m.y()) / r.resolution_m));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const std::int32_t id = r.RegionAt(cx + dx, cy + dy);
      if (id == terrain::kNoRegion) continue;
      if (level && std::abs(r.regions[id].height_m - *level) > 0.03) continue;
      const double d = std::hypot(dx, dy);
      if (d < best_d) {
        best_d = d;
        best = id;
      }
    }
  }
  return best;
}

/** A map of the belief's geometry holding @p frames fresh front frames and nothing older (frames
 * fused minutes apart, with the drift between, smear edges). With @p own_ground the robot's
 * footprint is set to its own ground: the camera sees nothing nearer than 0.6 m. */
map::ElevationMap Executor::FreshFrontMap(int frames, bool own_ground) {
  const map::ElevationMap& b = belief_.map();
  map::ElevationMap fresh(b.size_x(), b.size_y(), b.resolution(), b.origin());
  {
    perception::ElevationFusion fusion(&fresh);
    for (int k = 0; k < frames; ++k) {
      RgbdFrame f = sensors_.CaptureFront();
      // the camera's bias along its axis, once recalibrate_camera learnt it
      if (camera_bias_m_)
        f.world_from_camera = CorrectAlongOpticalAxis(f.world_from_camera, *camera_bias_m_);
      fusion.Fuse(f);
    }
  }
  if (!own_ground) return fresh;
  const PoseEstimate est = robot_.EstimatedPose();
  const double r = options_.belief.footprint_radius_m;
  const map::Index c = fresh.UncheckedIndexAt(est.pose.translation());
  const int n = static_cast<int>(std::ceil(r / fresh.resolution()));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      const map::Index i(c.x() + dx, c.y() + dy);
      if (fresh.IsInside(i) && (fresh.CellCenter(i) - est.pose.translation()).norm() <= r)
        fresh.at(i) = static_cast<float>(est.z_m);
    }
  }
  return fresh;
}

/** Recovery when no feature links the robot's region to the goal's (paper §III-C: the map is
 * re-perceived and re-characterized): the camera sees nothing nearer than 0.6 m, so the edge
 * the robot stopped at is seen from 0.75 m back, facing the goal, frame after frame (fresh
 * measurements take over cells a wrong frame corrupted: the fusion's multi-height rule). */
MaybeEnd Executor::Reperceive(const Position2& goal) {
  const Position2 here = robot_.EstimatedPose().pose.translation();
  const Position2 to_goal = (goal - here).normalized();
  const Position2 view = here - 0.75 * to_goal;
  const double yaw = std::atan2(to_goal.y(), to_goal.x());
  RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(view, 0.06, yaw, "look again"));
  if (drove != Reach::kArrived) {
    RAMPART_RETURN_IF_ENDED(DriveTo(here - 0.45 * to_goal, 0.06, yaw, "look again"));
  }
  for (int k = 0; k < 6; ++k) Observe();
  return {};
}

/** Recovery `fresh_map` (re-perceive, paper §III-C): when the belief's map still shows no
 * feature between the robot's region and the goal's after `reperceive` (frames fused with a
 * wrong camera pose smear a table's edge over cells that are no table: the templates then
 * match nothing), the way is characterized on a map of fresh frames alone: 0.75 m back from
 * where the robot is, facing the goal, kGapViewFrames front frames fused into a map of the
 * belief's geometry, with the robot's own footprint (it stands there) and nothing else.
 * @returns the snapshot's index, or -1 when the viewpoint is not reached. */
Result<int> Executor::FreshCharacterization(const Position2& goal) {
  const Position2 here = robot_.EstimatedPose().pose.translation();
  const Position2 to_goal = (goal - here).normalized();
  const double yaw = std::atan2(to_goal.y(), to_goal.x());
  RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(here - 0.75 * to_goal, 0.06, yaw, "look again"));
  if (drove != Reach::kArrived) {
    RAMPART_ASSIGN_OR_END(const Reach nearer,
                          DriveTo(here - 0.45 * to_goal, 0.06, yaw, "look again"));
    if (nearer != Reach::kArrived) return -1;
  }
  map::ElevationMap fresh = FreshFrontMap(kGapViewFrames, /*own_ground=*/true);
  Observe();
  return Characterize(fmt::format("t = {:.0f} s: the way seen again in {} fresh frames alone",
                                  robot_.Now(), kGapViewFrames),
                      goal, &fresh);
}

/** Where the near edge of the gap along @p axis was felt (metres along it), from the drives
 * that stopped at a drop (the edge kFeltFront_m ahead of the pose): the felt drop nearest
 * @p near_edge_m by FeltEdgeShift's rule (within kFeltEdgeWindow_m of it, less than 0.35 m
 * beside the axis, the robot facing along it within 30 degrees), without its noise floor (a
 * felt edge where the map has it is a measurement too). */
std::optional<double> Executor::FeltNearEdge(const Pose2& axis, double near_edge_m) const {
  const std::optional<double> shift =
      FeltEdgeShift(axis, -2 * near_edge_m, felt_drops_, kFeltFront_m, kFeltEdgeWindow_m, 0.0);
  if (!shift) return std::nullopt;
  return near_edge_m + *shift;
}

/** Where the robot's own table ends along the line @p lateral_m beside @p axis on @p m (metres
 * along the axis): the last known cell level with the robot's ground, scanning back from the
 * axis origin (the gap's middle). Unlike GapEdges, cells marked as felt count: on a fresh
 * map of the camera alone they are where the camera put its table. */
std::optional<double> Executor::CameraNearEdge(const map::ElevationMap& m, const Pose2& axis,
                                               double lateral_m) const {
  const double z0 = robot_.EstimatedPose().z_m;
  for (double x = 0; x > -0.6; x -= m.resolution() / 2) {
    const auto i = m.IndexAt(axis * Position2(x, lateral_m));
    if (!i) return std::nullopt;
    const float h = m.at(*i);
    if (std::isfinite(h) && std::abs(h - z0) < 0.03) return x;
  }
  return std::nullopt;
}

/** The working map with every cell @p corrected (fresh frames fused with the camera's learnt
 * bias corrected) knows put in its place: the robot's own table, which the fresh frames from
 * kGapView_m barely reach (the camera sees nothing nearer than 0.6 m, and the cells at the near
 * edge are marked as felt), stays as the working map has it, its edge where the wheels felt
 * it; the gap and the far side are as the corrected camera sees them now. */
map::ElevationMap Executor::CorrectedWorkingMap(const map::ElevationMap& corrected) const {
  map::ElevationMap m = belief_.map();
  const std::span<const float> c = corrected.heights();
  const std::span<float> h = m.heights();
  for (std::size_t i = 0; i < h.size() && i < c.size(); ++i) {
    if (std::isfinite(c[i])) h[i] = c[i];
  }
  return m;
}

}  // namespace rampart::planner::internal
