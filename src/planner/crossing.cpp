/** @file
 * The mission executor's crossing: climb, cross, back off.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

namespace {

/** Where a structure whose near piece's centre lies @p x_min along its axis begins: half a
 * piece before that centre. */
double NearEnd(double x_min) { return x_min - kBlockSide_m / 2; }

}  // namespace

/** Drives to the foot of a placed structure lying at @p lies (its near piece's centre at
 * @p x_min along its axis), facing along it, from where the robot starts onto it: 20 cm before
 * its near end. When that start cannot be reached on the robot's map (its cell blocked: the
 * robot's own footprint, an edge felt there, a piece seen near it), recovery tries starts
 * further back and nearer along the same axis (`alternative_stance`). @returns the run-up (the
 * start's distance before the near end) of the start reached, or nullopt. */
Result<std::optional<double>> Executor::ReachFoot(const Pose2& lies, double x_min,
                                                  const std::string& action) {
  const Pose2 nominal = lies * Pose2(NearEnd(x_min) - kRunUp_m, 0, 0);
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(nominal.translation(), 0.02, nominal.yaw(), action));
  if (drove == Reach::kArrived) return kRunUp_m;
  for (const double run_up : kAlternativeRunUps_m) {
    const Pose2 start = lies * Pose2(NearEnd(x_min) - run_up, 0, 0);
    if (!Recover(RecoveryKind::kAlternativeStance,
                 fmt::format("the start {} before the structure is out of reach; try {} "
                             "({:.2f} m before it)",
                             nominal.ToString(), start.ToString(), run_up)))
      return std::nullopt;
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(start.translation(), 0.02, start.yaw(), action));
    if (drove == Reach::kArrived) return run_up;
  }
  return std::nullopt;
}

/** After a crossing or climb stopped on the structure: drives straight back to @p start, the
 * way it came (the cells of a structure are not level ground on the robot's map, so no path is
 * planned over them), when the robot stands above the ground @p foot_z of the structure's foot.
 * Recovery (`back_off`). */
MaybeEnd Executor::BackOff(const Pose2& start, double foot_z, const std::string& action) {
  const PoseEstimate est = robot_.EstimatedPose();
  if (est.z_m - foot_z <= options_.navigation.level_tolerance_m) return {};  // DriveTo plans
  if (!Recover(RecoveryKind::kBackOff,
               fmt::format("stopped on the structure {:.3f} m above its foot; back "
                           "down to {}",
                           est.z_m - foot_z, start.ToString())))
    return {};
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", action));
  DriveAlongPath cmd;
  cmd.waypoints = {start.translation()};
  cmd.final_yaw_rad = start.yaw();
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, "drive", action));
  if (!st.succeeded() && st.failure != FailureReason::kDropAhead &&
      st.failure != FailureReason::kBlockedByLedge)
    Observe();
  return {};
}

/** After a crossing stopped on a bridge: reverses straight back along the robot's heading by
 * how far it came from @p start, when it stands above the ground @p foot_z of the bridge's
 * foot (recovery `back_off`). A drive to @p start would first turn in place on the bridge's
 * 8 cm top, and the wheels meet its edge there (a wheel slip of a few degrees during the
 * crossing stops it at the bridge's side; turned round on the block it reads the drop at the
 * wedge and never gets off). */
MaybeEnd Executor::BackOffBridge(const Pose2& start, double foot_z, const library::Behaviour& b,
                                 const std::string& action) {
  const PoseEstimate est = robot_.EstimatedPose();
  if (est.z_m - foot_z <= options_.navigation.level_tolerance_m) return {};  // DriveTo plans
  const Position2 heading(std::cos(est.pose.yaw()), std::sin(est.pose.yaw()));
  const double back = std::max(0.0, (est.pose.translation() - start.translation()).dot(heading));
  if (!Recover(RecoveryKind::kBackOff,
               fmt::format("stopped on the bridge {:.3f} m above its foot; reverse "
                           "{:.2f} m along it toward {}",
                           est.z_m - foot_z, back, start.ToString())))
    return {};
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                        Execute(CrossBridge{est.pose, -back}, b.name, action));
  if (!st.succeeded()) Observe();
  return {};
}

/** After a climb stopped on a ramp: reverses straight down it to @p start, facing up the ramp
 * as it was (turned round on a ramp's top, the robot reads the way down as a drop and stops),
 * when it stands above the ground @p foot_z of the ramp's foot. Recovery (`back_off`). */
MaybeEnd Executor::BackDownRamp(const Pose2& start, double foot_z, const std::string& action) {
  const PoseEstimate est = robot_.EstimatedPose();
  if (est.z_m - foot_z <= options_.navigation.level_tolerance_m) return {};  // DriveTo plans
  const double back = (est.pose.translation() - start.translation()).norm();
  if (!Recover(RecoveryKind::kBackOff,
               fmt::format("stopped on the ramp {:.3f} m above its foot; reverse "
                           "{:.2f} m down it to {}",
                           est.z_m - foot_z, back, start.ToString())))
    return {};
  RAMPART_ASSIGN_OR_END(const library::Behaviour& b,
                        Ensure(Requirement(action), Env("ramp", "incline_deg", 45.0), action));
  RAMPART_ASSIGN_OR_END(BehaviourStatus st, Execute(ClimbRamp{est.pose, -back}, b.name, action));
  // recovery: a command lost on the way down leaves the robot on the ramp (the ramp would then
  // be lifted from on top of it: no room to reach its piece); reverse the rest of the way from
  // where it now is, at most max_retries times
  for (int attempt = 0; !st.succeeded() && st.failure == FailureReason::kLostCommand &&
                        attempt < options_.max_retries;
       ++attempt) {
    const PoseEstimate now = robot_.EstimatedPose();
    if (now.z_m - foot_z <= options_.navigation.level_tolerance_m) break;
    const double rest = (now.pose.translation() - start.translation()).norm();
    if (!Recover(RecoveryKind::kRetryBackOff,
                 fmt::format("{} on the way down, {:.3f} m above the foot: "
                             "reverse the remaining {:.2f} m",
                             st.message, now.z_m - foot_z, rest)))
      break;
    RAMPART_ASSIGN_OR_END(st, Execute(ClimbRamp{now.pose, -rest}, b.name, action));
  }
  if (!st.succeeded()) Observe();
  return {};
}

/** Climbs the ledge of @p plan without building (paper §III-C: a behaviour of the library
 * satisfies the action in this environment, possibly after reconfiguring): drives to 0.25 m
 * before its edge, square to it, and runs the behaviour (ClimbLedge) 0.35 m forward. */
MaybeEnd Executor::ClimbUnaided(const Plan& plan, int snap) {
  const std::string& feature =
      result_.characterizations[snap].result.features[plan.feature].template_name;
  const library::Environment env = Env("ledge", "height_m", plan.size_m);
  Emit("note", fmt::format("{} of {:.3f} m at {}: the library climbs it unaided ({}); nothing is "
                           "built",
                           feature, plan.size_m, plan.pose.ToString(), env.ToString()));
  const Pose2 start = plan.pose * Pose2(-0.25, 0, 0);
  for (int attempt = 0;; ++attempt) {
    // drive there as a configuration that drives, then become the one that climbs
    RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", "climb"));
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(start.translation(), 0.02, start.yaw(), "climb"));
    if (drove != Reach::kArrived) {
      RAMPART_ASSIGN_OR_END(const bool replanned,
                            CorrectReplan("could not reach the ledge's foot", attempt < kReplans));
      if (!replanned || attempt >= options_.max_retries)
        return End(Outcome::kFailed, EndReason::kFootUnreachable,
                   "could not reach the ledge's foot", "navigation");
      continue;
    }
    RAMPART_ASSIGN_OR_END(const library::Behaviour& b, Ensure(Requirement("climb"), env, "climb"));
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                          Execute(ClimbLedge{robot_.EstimatedPose().pose, 0.35}, b.name, "climb"));
    if (st.succeeded()) break;
    if (!Recover(RecoveryKind::kRetryClimb, st.message) || attempt >= options_.max_retries)
      return End(Outcome::kFailed, EndReason::kClimbFailed,
                 fmt::format("climbing the ledge failed: {}", st.message),
                 CategoryOfFailure(st.failure));
    Observe();
  }
  Emit("note", fmt::format("climbed the {:.3f} m ledge unaided", plan.size_m));
  Observe();
  return {};
}

namespace {

/** The height of @p d's top above its foot: a bridge leads to ground level with its foot, a
 * ramp to its top piece's top face. */
double RiseOf(const Design& d) {
  if (d.kind == "bridge") return 0.0;
  int levels = 0;
  for (const Design::Piece& p : d.pieces) levels = std::max(levels, p.level + 1);
  return levels * kBlockSide_m;
}

}  // namespace

/** Confirmation after a traverse of @p d (lying at @p lies, its near piece's centre at @p x_min
 * along its axis, its foot on ground @p foot_z) stopped: the robot stands where the traverse was
 * going when its pose is past the structure's far end by the sensor module's front half (the
 * wheels' support point off the structure) and level with the ground the structure leads to. The
 * structure is 24-56 cm long and the estimate drifts a few cm over one crossing, so a robot still
 * on or before it is never taken for past it. */
bool Executor::PastFarEnd(const Design& d, const Pose2& lies, double x_min, double foot_z) const {
  const PoseEstimate est = robot_.EstimatedPose();
  const double along = (lies.Inverse() * est.pose).x();
  const double far_end = NearEnd(x_min) + d.length_m;
  return along >= far_end + kSensorFrontHalf_m &&
         std::abs(est.z_m - (foot_z + RiseOf(d))) <= options_.navigation.level_tolerance_m;
}

/** Uses the structure of belief link @p i (placed by Build): resolves its use action against
 * the library in the structure's environment (a bridge of its length, a ramp of its incline),
 * drives to its foot and crosses or climbs it. Before a bridge towards @p goal_color's zone,
 * the zone is seen again (resight_zone). A crossing that stops on the structure backs off the
 * way it came and goes on along where the structure is seen to lie; a ramp the wheels found
 * short of its ledge, or a bridge found beyond its gap's edge, is set down again first. */
MaybeEnd Executor::UseStructure(std::size_t i, const std::optional<std::string>& goal_color) {
  const StructureLink& link = belief_.links()[i];
  const PlacedStructure& ps = placed_[i];
  const Plan& plan = ps.plan;
  const Design& d = *plan.design;
  const std::size_t si = ps.si;
  const int near_tag = ps.near_tag;
  const int ref_tag = ps.ref_tag;
  const Pose2& axis = ps.axis;
  const double x_min = ps.x_min;
  const bool single = ps.single;
  // the way over it: its use resolved against the library in its environment
  RAMPART_ASSIGN_OR_END(const library::Behaviour& b,
                        Ensure(Requirement(d.use_action),
                               d.kind == "bridge" ? Env("bridge", "length_m", d.length_m)
                                                  : Env("ramp", "incline_deg", d.incline_deg),
                               d.use_action));
  // drive on along the structure as it lies, as the robot last saw it
  Pose2 lies = link.pose;
  const double foot_z = link.near_z_m;
  if (d.kind == "bridge" && goal_color) {
    RAMPART_RETURN_IF_ENDED(ResightZone(*goal_color, lies, d));
  }
  for (int attempt = 0;; ++attempt) {
    RAMPART_ASSIGN_OR_END(const std::optional<double> run_up, ReachFoot(lies, x_min, d.use_action));
    if (!run_up) {
      RAMPART_ASSIGN_OR_END(
          const bool replanned,
          CorrectReplan("could not reach the structure's foot", attempt < kReplans));
      if (!replanned || attempt >= options_.max_retries)
        return End(Outcome::kFailed, EndReason::kFootUnreachable,
                   "could not reach the structure's foot", "navigation");
      RAMPART_ASSIGN_OR_END(
          const auto again,
          ReplaceRamp(d, plan, near_tag, ref_tag, axis, ps.ref_built, x_min, FailureReason::kNone));
      if (again) lies = *again;
      continue;
    }
    const Pose2 start = lies * Pose2(NearEnd(x_min) - *run_up, 0, 0);
    const double dist = *run_up + d.length_m + (d.kind == "bridge" ? 0.20 : 0.12);
    BehaviourStatus st;
    if (d.kind == "bridge") {
      RAMPART_ASSIGN_OR_END(st, Execute(CrossBridge{start, dist}, b.name, d.use_action));
    } else {
      RAMPART_ASSIGN_OR_END(st, Execute(ClimbRamp{start, dist}, b.name, d.use_action));
    }
    if (st.succeeded()) break;
    if (PastFarEnd(d, lies, x_min, foot_z)) {
      Emit("note", fmt::format("{} stopped ({}) with the robot past the {}'s far end, level with "
                               "the ground it leads to: the traverse is done",
                               d.use_action, st.message, d.name));
      break;
    }
    if (!Recover(RetryOfTraverse(d.use_action), st.message) || attempt >= options_.max_retries) {
      return End(
          Outcome::kFailed, EndReason::kTraverseFailed,
          fmt::format("{} failed: {}", d.use_action, st.message),
          st.failure == FailureReason::kTooSteep ? "navigation" : CategoryOfFailure(st.failure));
    }
    // stopped on the structure (or before it): back down the way it came, look at the
    // structure again and go on along where it now lies
    const Pose2 stopped = robot_.EstimatedPose().pose;
    const double stopped_z = robot_.EstimatedPose().z_m;
    if (d.kind == "ramp") {
      RAMPART_RETURN_IF_ENDED(BackDownRamp(start, foot_z, d.use_action));
    } else if (d.kind == "bridge") {
      RAMPART_RETURN_IF_ENDED(BackOffBridge(start, foot_z, b, d.use_action));
    } else {
      RAMPART_RETURN_IF_ENDED(BackOff(start, foot_z, d.use_action));
    }
    if (st.failure == FailureReason::kDropAhead || st.failure == FailureReason::kBlockedByLedge) {
      RAMPART_ASSIGN_OR_END(
          const auto again,
          ReplaceRamp(d, plan, near_tag, ref_tag, axis, ps.ref_built, x_min, st.failure,
                      stopped * Position2(kStepFront_m, 0.0), stopped_z - foot_z));
      if (again) {
        lies = *again;
        // a ramp set down again is climbed afresh: a command lost on its climb is retried
        // as on the first placement's (a lost command is as likely on any climb), the
        // whole bounded by replace_ramp's three and the recovery cap (the loop's ++ makes
        // this attempt 0)
        attempt = -1;
        continue;
      }
    }
    Observe();
    Observe();
    const std::optional<Pose2> seen = single ? std::nullopt : FitFresh(d, plan.tags);
    if (seen) {
      lies = *seen;
    } else if (single) {
      const SeenPiece& p = belief_.pieces().at(ref_tag);
      if (robot_.Now() - p.seen_s <= 0.5) lies = p.pose * d.pieces[0].pose.Inverse();
    }
    // stopped at the gap's edge before the bridge, seen now lying beyond it: lift it and set it
    // across the edge the wheels felt
    if (seen && d.kind == "bridge" && st.failure == FailureReason::kDropAhead &&
        stopped_z - foot_z <= options_.navigation.level_tolerance_m) {
      RAMPART_ASSIGN_OR_END(const auto again,
                            ReplaceBridge(d, plan, near_tag, ref_tag, lies, stopped, foot_z));
      if (again) lies = *again;
    }
  }
  result_.structures[si].used = true;
  belief_.mutable_links()[i].pose = lies;
  belief_.mutable_links()[i].used = true;
  if (d.kind == "bridge") crossed_bridge_ = true;
  Emit("structure", fmt::format("{} {}", d.kind == "bridge" ? "crossed" : "climbed", d.name),
       d.name, d.kind == "bridge" ? "crossed" : "climbed");
  Observe();
  // perceive (`look_on_arrival`): the ground the structure led to was seen only by the front
  // camera, from below its edge; the tags are read by the downward camera alone, 4-79 cm ahead,
  // so pieces lying there are unseen until the robot stands on it (a wedge's tag, on its incline,
  // only from its low side). Some of the robot's own pieces still unseen, it looks around where
  // it arrived before deciding anything there. Not on a drawer's contents (no room to turn,
  // and nothing is built from there).
  if (!ledge_landmark_ && belief_.pieces().size() < belief_.known_tags().size()) {
    Confirm(ConfirmKind::kLookOnArrival,
            fmt::format("on the region {} led to, {} of the robot's {} pieces unseen: look around "
                        "here",
                        d.name, belief_.known_tags().size() - belief_.pieces().size(),
                        belief_.known_tags().size()));
    RAMPART_RETURN_IF_ENDED(LookAround(kArrivalLookSteps));
  }
  return {};
}

/** The paper's loop after augmenting: the next action is resolved against the environment the
 * belief now holds. When a structure placed for the way lies unused, entered from the ground
 * the robot stands on, the way is over it (UseStructure). @returns whether one was used. */
Result<bool> Executor::UseJoinedWay(const std::string& action,
                                    const std::optional<std::string>& goal_color) {
  const double z = robot_.EstimatedPose().z_m;
  for (std::size_t i = 0; i < belief_.links().size(); ++i) {
    const StructureLink& link = belief_.links()[i];
    if (link.used || std::abs(z - link.near_z_m) > options_.navigation.level_tolerance_m) continue;
    Emit("note", fmt::format("resolve {}: the belief joins the robot's region to the one {} leads "
                             "to: the way is a {} ({} = {:.3f})",
                             action, link.structure, link.kind, link.parameter, link.size));
    RAMPART_RETURN_IF_ENDED(UseStructure(i, goal_color));
    return true;
  }
  return false;
}

}  // namespace rampart::planner::internal
