/** @file
 * The mission executor's gap measuring: front camera recalibration.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** The front camera's bias along its axis as @p m shows it against the near edge felt at
 * @p felt_m along @p axis: the camera's own near edge (CameraNearEdge) on the 13 lines -12..+12 cm
 * beside the axis, 2 cm apart, less the felt one (EstimateCameraAxisBias), or nullopt; @p lines,
 * when given, the number of lines the camera's near edge was seen on. */
std::optional<CameraAxisBias> Executor::CameraBiasAgainst(const map::ElevationMap& m,
                                                          const Pose2& axis, double felt_m,
                                                          std::size_t* lines) const {
  std::vector<double> edges;
  for (double lat = -0.12; lat <= 0.12 + 1e-9; lat += 0.02) {
    if (const auto e = CameraNearEdge(m, axis, lat)) edges.push_back(*e);
  }
  if (lines) *lines = edges.size();
  return EstimateCameraAxisBias(edges, felt_m);
}

/** Recovery (`recalibrate_camera`): no structure of the pieces serves a gap measured wider
 * than they allow, when the wheels felt its near edge. The front camera's mounting may be off
 * along its axis (§VI: features located not accurately enough): its map moves the far edge
 * while the working map keeps the near edge where the wheels felt it. The robot looks at the
 * gap from kGapView_m before its middle, along its axis, in kGapViewFrames fresh frames; the
 * camera's own near edge on them (median over 13 lines across it) less the felt edge is the
 * camera's bias along its axis (EstimateCameraAxisBias). Between 1.5 and 10 cm, the frames
 * are fused again with the camera's pose corrected by it (CorrectAlongOpticalAxis; every fresh
 * map from then on is corrected alike) and the structure chosen on that map, the feature and
 * regions kept. Only when the pieces would serve a gap kCameraDoubt_m narrower; at most twice
 * a mission. A gap truly too wide stays so: the camera then agrees with the felt edge.
 * @returns true when a structure was chosen and built on the corrected map. */
Result<bool> Executor::RecalibrateCamera(int snap, const Position2& goal,
                                         const std::string& color) {
  if (!CanRecover(RecoveryKind::kRecalibrateCamera) || unbridged_.empty()) return false;
  library::Materials have;
  have.blocks = Available(PieceKind::kBlock);
  have.wedges = Available(PieceKind::kWedge);
  have.geometry = setup_.library.pieces();
  std::optional<UnbridgedGap> gap;
  std::optional<double> felt;
  for (const UnbridgedGap& u : unbridged_) {
    const double narrower = u.width_m - kCameraDoubt_m;
    if (narrower <= 0 || setup_.structures.CandidatesFor("gap", narrower, have).empty())
      continue;  // the pieces fall short whatever the camera's error: not a camera matter
    felt = FeltNearEdge(u.pose, -u.width_m / 2);
    if (felt) {
      gap = u;
      break;
    }
  }
  if (!gap) return false;
  if (!Recover(RecoveryKind::kRecalibrateCamera,
               fmt::format("the gap at {} measures {:.3f} m, wider than the pieces serve, within "
                           "{:.2f} m of a width they do: compare the camera's near edge with "
                           "the one the wheels felt",
                           gap->pose.ToString(), gap->width_m, kCameraDoubt_m)))
    return false;
  RAMPART_ASSIGN_OR_END(const std::optional<int> fresh, LearnCameraBias(snap, gap->pose, *felt));
  if (!fresh) return false;
  NoPlan why;
  goal_color_ = color;
  RAMPART_ASSIGN_OR_END(const bool built, ChooseAndBuild(*fresh, goal, &why));
  goal_color_.reset();
  if (!built) Emit("note", "nothing to build on the corrected map either: " + why.text);
  return built;
}

/** Recovery (`recalibrate_camera`, before building): the bridge of @p plan would rest less than
 * kTightSupport_m beyond the library's minimum support on each side of its gap as measured,
 * the camera's bias along its axis is not learnt yet and the wheels felt the near edge: a
 * camera mounted long reads the gap up to 5 cm wide, and the bridge, centred on that gap from
 * the felt near edge, goes half that too far (a 0.16 m gap read 0.20 m leaves the near wedge
 * 5 mm onto the table, and the bridge falls at its release). The camera is checked against
 * the felt edge as for a gap read too wide (LearnCameraBias); with a bias b learnt the gap is
 * taken b narrower and the bridge moves b / 2 nearer (its near edge stays where it was felt).
 * A camera mounted short (b negative) reads the gap |b| narrow: the gap is taken |b| wider and
 * the bridge moves |b| / 2 further; when the chosen bridge does not span that gap, the structure
 * is chosen again for it on the same map (a bridge-80 chosen for a gap read 0.12 m that is
 * 0.154 m wide falls in), and with none of the pieces that spans it the
 * plan stays as chosen. Shares recalibrate_camera's bound (twice a mission). @returns the
 * snapshot to build on. */
int Executor::RecalibrateBeforeBuilding(int snap, const Position2& goal, Plan* plan) {
  if (!CanRecover(RecoveryKind::kRecalibrateCamera) || camera_bias_m_ || !plan->design ||
      plan->design->kind != "bridge")
    return snap;
  if (FeltAndFreshBeforeBuilding(snap, goal, plan)) return snap;
  if (!BridgeAtItsLimit(plan->design->length_m, plan->size_m, library::kMinBridgeSupport_m,
                        kTightSupport_m))
    return snap;
  const double support = (plan->design->length_m - plan->size_m) / 2;
  const std::optional<double> felt = FeltNearEdge(plan->pose, -plan->size_m / 2);
  if (!felt || !gap_look_) return snap;
  if (!Recover(RecoveryKind::kRecalibrateCamera,
               fmt::format("the {} would rest {:.3f} m on each side of the gap at {} measured "
                           "{:.3f} m, less than {:.3f} m: compare the camera's near edge with "
                           "the one the wheels felt before building",
                           plan->design->name, support, plan->pose.ToString(), plan->size_m,
                           library::kMinBridgeSupport_m + kTightSupport_m)))
    return snap;
  // the camera's own near edge on remeasure_gap's fresh frames against the felt one (no drive,
  // no frames of its own: a second look moved the robot and re-rolled the rest of the mission)
  std::size_t lines = 0;
  const std::optional<CameraAxisBias> est =
      CameraBiasAgainst(*gap_look_, plan->pose, *felt, &lines);
  if (est && est->bias_m <= -kCameraBiasMin_m && est->bias_m >= -kCameraBiasMax_m)
    return ShortCameraBeforeBuilding(snap, goal, *est, plan);
  if (!est || est->bias_m < kCameraBiasMin_m || est->bias_m > kCameraBiasMax_m) {
    Emit("note", est ? fmt::format("the camera puts the near edge {:+.3f} m from where it was "
                                   "felt ({} lines): the gap is as measured",
                                   est->bias_m, est->lines)
                     : fmt::format("the camera's near edge was seen on {} lines, too few or "
                                   "too ragged to compare with the felt one",
                                   lines));
    return snap;
  }
  // the near edge is where the wheels felt it, the far edge where the camera put it: the camera
  // mapping surfaces b too far read the gap b wider. The bridge, centred from the felt edge on
  // the gap as measured, goes b / 2 nearer and the gap is taken b narrower (not chosen again on
  // a corrected map: one fused from few frames can read the gap wider than first measured)
  const double b = std::clamp(est->bias_m, 0.0, plan->size_m / 2);
  const CorrectedGap g = CorrectGapForCameraBias(plan->size_m, b);
  Emit("note", fmt::format("the far edge was mapped {:+.3f} m too far (near edge {:+.3f} m from "
                           "the felt one on {} lines): the gap taken {:.3f} m wide (was {:.3f} "
                           "m), the {} {:.3f} m nearer",
                           b, est->bias_m, est->lines, g.width_m, plan->size_m, plan->design->name,
                           -g.shift_m));
  plan->pose = plan->pose * Pose2(g.shift_m, 0.0, 0.0);
  plan->narrowed_m = plan->size_m - g.width_m;
  plan->size_m = g.width_m;
  // learnt as recalibrate_camera learns it: the later fresh maps (relook_gap's) and the working
  // map's later frames are corrected, and relook_gap takes its fresh gap as it sees it
  camera_bias_m_ = est->bias_m;
  belief_.SetFrontCameraAxisBias(camera_bias_m_);
  return snap;
}

/** Recovery (`recalibrate_camera`, before building, first): the gap of @p plan as the felt edge
 * and one fresh look show it together. The wheels felt its near edge (truth, up to the estimate's
 * drift since); remeasure_gap's fresh frames, from one viewpoint by one camera, show both edges
 * shifted alike by the camera's mounting error along its axis (up to 5 cm), so their width is
 * the gap's whatever that error. The working map mixes the two (its near edge partly felt, partly
 * the camera's) and reads neither. When both edges fit confidently on the fresh frames
 * (FitGapEdges: 9 lines each, 1 cm RMS, parallel within kFreshWidthDisagree: only the two edges'
 * crossings of the axis count, not their direction), the gap is taken as wide as they
 * show it, its near edge where it was felt: the bridge goes to that middle, chosen again for that
 * width on the same map when the chosen one does not span it (none that does: the plan stays).
 * The camera's own near edge on those frames less the felt one (EstimateCameraAxisBias), when
 * 1.5-10 cm either way, is learnt as its bias (camera_bias_m_: later fresh frames and the working
 * map's later frames corrected, and sight_gap and relook_gap take their fresh gap as they see it).
 * @returns whether the plan was set from the felt edge and the fresh look. */
bool Executor::FeltAndFreshBeforeBuilding(int snap, const Position2& goal, Plan* plan) {
  const std::optional<double> felt = FeltNearEdge(plan->pose, -plan->size_m / 2);
  if (!felt || !gap_look_) return false;
  const double z0 = robot_.EstimatedPose().z_m;
  const std::optional<GapEdgeFit> fit =
      FitGapEdges(*gap_look_, plan->pose, z0, z0, {}, 9, 0.01, kFreshWidthDisagree, 0.30);
  if (!fit) return false;
  const double width = fit->far_m - fit->near_m;
  if (width < 0.5 * plan->size_m || width > plan->size_m + kSightGapWidth_m) return false;
  const std::optional<CameraAxisBias> est = CameraBiasAgainst(*gap_look_, plan->pose, *felt);
  if (!Recover(RecoveryKind::kRecalibrateCamera,
               fmt::format("the gap at {} measured {:.3f} m: the wheels felt its near edge "
                           "{:+.3f} m along its axis and the fresh look shows it {:.3f} m wide: "
                           "place the {} from both",
                           plan->pose.ToString(), plan->size_m, *felt, width, plan->design->name)))
    return false;
  Plan at = *plan;
  std::string was;
  if (!BridgeSpans(plan->design->length_m, width, library::kMinBridgeSupport_m)) {
    min_gap_m_ = width;
    NoPlan no;
    const std::optional<Plan> longer = Choose(snap, goal, &no);
    min_gap_m_.reset();
    if (longer && longer->design && longer->design->kind == "bridge" &&
        BridgeSpans(longer->design->length_m, width, library::kMinBridgeSupport_m)) {
      was = fmt::format(", the {} instead of the {}", longer->design->name, plan->design->name);
      at = *longer;
    } else {
      was = fmt::format(", keeping the {} (no bridge of the pieces spans it)", plan->design->name);
    }
  }
  at.pose = plan->pose * Pose2(*felt + width / 2, 0.0, 0.0);
  at.size_m = width;
  at.narrowed_m = 0.0;
  const bool learn =
      est && std::abs(est->bias_m) >= kCameraBiasMin_m && std::abs(est->bias_m) <= kCameraBiasMax_m;
  Emit("note", fmt::format("the gap taken {:.3f} m wide (was {:.3f} m), its middle {:+.3f} m "
                           "along from the map's{}; {}",
                           width, plan->size_m, *felt + width / 2, was,
                           learn ? fmt::format("the camera puts the near edge {:+.3f} m from the "
                                               "felt one ({} lines): its bias is learnt",
                                               est->bias_m, est->lines)
                                 : std::string("the camera agrees with the felt edge")));
  *plan = at;
  if (learn) {
    camera_bias_m_ = est->bias_m;
    belief_.SetFrontCameraAxisBias(camera_bias_m_);
  }
  // a camera that puts the near edge where the wheels felt it is checked too: its error along
  // its axis is under the 1.5 cm a bias is learnt from
  camera_agrees_ = est && std::abs(est->bias_m) < kCameraBiasMin_m;
  return true;
}

/** RecalibrateBeforeBuilding for a camera mounted short (@p est: a bias of -1.5 to -10 cm): the
 * far edge was mapped |b| too near, so the gap is |b| wider than measured and its middle |b| / 2
 * further (CorrectGapForCameraBias). A bridge of @p plan that does not span that gap
 * (BridgeSpans) is replaced by the structure chosen again for it on snapshot @p snap
 * (min_gap_m_, as for a fresh look that reads the gap wider); with none, the plan stays as
 * chosen. Otherwise the plan moves onto the corrected gap. The bias is not learnt (felt_edge and
 * relook_gap's shift handle a camera mounted short already). @returns @p snap. */
int Executor::ShortCameraBeforeBuilding(int snap, const Position2& goal, const CameraAxisBias& est,
                                        Plan* plan) {
  const CorrectedGap g = CorrectGapForCameraBias(plan->size_m, est.bias_m);
  std::string was;
  if (!BridgeSpans(plan->design->length_m, g.width_m, library::kMinBridgeSupport_m)) {
    min_gap_m_ = g.width_m;
    NoPlan why;
    const std::optional<Plan> longer = Choose(snap, goal, &why);
    min_gap_m_.reset();
    if (!longer || !longer->design || longer->design->kind != "bridge" ||
        !BridgeSpans(longer->design->length_m, g.width_m, library::kMinBridgeSupport_m)) {
      Emit("note", fmt::format("the far edge was mapped {:.3f} m too near (near edge {:+.3f} m "
                               "from the felt one on {} lines): the gap is {:.3f} m wide, and no "
                               "bridge of the pieces spans it ({}): keeping the {}",
                               -est.bias_m, est.bias_m, est.lines, g.width_m,
                               longer ? "none longer" : why.text, plan->design->name));
      return snap;
    }
    was = fmt::format(", the {} instead of the {}", longer->design->name, plan->design->name);
    *plan = *longer;  // chosen on the same map for the same gap: its middle is the first's
  }
  Emit("note", fmt::format("the far edge was mapped {:.3f} m too near (near edge {:+.3f} m from "
                           "the felt one on {} lines): the gap taken {:.3f} m wide (was {:.3f} "
                           "m){}, {:.3f} m further",
                           -est.bias_m, est.bias_m, est.lines, g.width_m, g.width_m + est.bias_m,
                           was, g.shift_m));
  plan->pose = plan->pose * Pose2(g.shift_m, 0.0, 0.0);
  plan->size_m = g.width_m;
  return snap;
}

/** For recovery `recalibrate_camera`: looks at the gap along @p gap_pose (its middle, x across
 * it) from kGapView_m before its middle in kGapViewFrames fresh frames and compares the
 * camera's own near edge on them (median over 13 lines across it) with the one the wheels
 * felt at @p felt (metres along the axis): the difference is the camera's bias along its axis
 * (EstimateCameraAxisBias). Between 1.5 and 10 cm (the sign of a camera that maps surfaces too
 * far, which reads a gap too wide) it is learnt (camera_bias_m_, the working map's later frames
 * corrected too) and @returns a new snapshot of @p snap on the working map overlaid with the
 * frames fused again corrected (CorrectedWorkingMap); nullopt when no bias is learnt. */
Result<std::optional<int>> Executor::LearnCameraBias(int snap, const Pose2& gap_pose, double felt) {
  const Position2 c = gap_pose.translation();
  const Position2 at =
      c - kGapView_m * Position2(std::cos(gap_pose.yaw()), std::sin(gap_pose.yaw()));
  bool viewed = IsStandable(at);
  if (viewed) {
    RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(at, 0.05, gap_pose.yaw(), "look at the gap"));
    viewed = drove == Reach::kArrived;
  }
  if (!viewed) {
    Emit("note", "no free viewpoint before the gap: the camera is not recalibrated");
    return std::nullopt;
  }
  std::vector<RgbdFrame> frames;
  for (int k = 0; k < kGapViewFrames; ++k) frames.push_back(sensors_.CaptureFront());
  Observe();
  const map::ElevationMap& b = belief_.map();
  auto fuse = [&](double bias_m) {
    map::ElevationMap m(b.size_x(), b.size_y(), b.resolution(), b.origin());
    perception::ElevationFusion fusion(&m);
    for (RgbdFrame f : frames) {
      f.world_from_camera = CorrectAlongOpticalAxis(f.world_from_camera, bias_m);
      fusion.Fuse(f);
    }
    return m;
  };
  const double prior = camera_bias_m_.value_or(0.0);
  const map::ElevationMap seen = fuse(prior);
  std::size_t lines = 0;
  const std::optional<CameraAxisBias> est = CameraBiasAgainst(seen, gap_pose, felt, &lines);
  // a second look with the bias learnt before: the corrected camera agrees with the felt edge,
  // so the bias stands and the gap is chosen on the corrected map again (a first corrected
  // map may hold too little of the near table to measure the gap, and the working map, fused
  // before the bias was learnt, still reads it wide)
  const bool confirmed =
      prior >= kCameraBiasMin_m && est && std::abs(est->bias_m) < kCameraBiasMin_m;
  // only a camera that maps surfaces too far explains a gap read too wide (one that maps them
  // too near makes the far edge nearer still): a shift the other way is the pose estimate's
  // (a tag's frame off by degrees moves every frame alike), not the camera's
  if (!confirmed && (!est || est->bias_m < kCameraBiasMin_m || est->bias_m > kCameraBiasMax_m)) {
    Emit("note", est ? fmt::format("the camera puts the near edge {:+.3f} m from where it was "
                                   "felt ({} lines): no bias that explains the width, the gap "
                                   "is as measured",
                                   est->bias_m, est->lines)
                     : fmt::format("the camera's near edge was seen on {} lines, too few or "
                                   "too ragged to compare with the felt one",
                                   lines));
    return std::nullopt;
  }
  camera_bias_m_ = prior + est->bias_m;
  // the working map too, from now on (else only the fresh maps are corrected)
  belief_.SetFrontCameraAxisBias(camera_bias_m_);
  Emit("perception",
       fmt::format("front camera {} by the felt edge: it maps {:+.3f} m along its axis "
                   "(near edge {:+.3f} m from the felt one on {} lines, spread {:.3f} m)",
                   confirmed ? "calibration confirmed" : "recalibrated", *camera_bias_m_,
                   est->bias_m, est->lines, est->spread_m),
       "detected");
  CharacterizationSnapshot copy = result_.characterizations[snap];
  copy.t_s = robot_.Now();
  copy.caption = fmt::format(
      "t = {:.0f} s: the gap seen again, the front camera corrected by {:+.3f} m along its axis",
      robot_.Now(), -*camera_bias_m_);
  copy.map = CorrectedWorkingMap(fuse(*camera_bias_m_));
  copy.chosen_feature = -1;
  result_.characterizations.push_back(std::move(copy));
  return static_cast<int>(result_.characterizations.size()) - 1;
}

}  // namespace rampart::planner::internal
