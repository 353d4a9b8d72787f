/** @file
 * The mission executor's crossing: climb, cross, back off.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** Drives to the foot of a placed structure lying at @p lies (its near piece's centre at
 * @p x_min along its axis), facing along it, from where the robot starts onto it: 20 cm before
 * its near end. When that start cannot be reached on the robot's map (its cell blocked: the
 * robot's own footprint, an edge felt there, a piece seen near it), recovery tries starts
 * further back and nearer along the same axis (`alternative_stance`). @returns the run-up (the
 * start's distance before the near end) of the start reached, or nullopt. */
Result<std::optional<double>> Executor::ReachFoot(const Pose2& lies, double x_min,
                                                  const std::string& action) {
  const Pose2 nominal = lies * Pose2(x_min - 0.04 - kRunUp_m, 0, 0);
  RAMPART_ASSIGN_OR_END(const Reach drove,
                        DriveTo(nominal.translation(), 0.02, nominal.yaw(), action));
  if (drove == Reach::kArrived) return kRunUp_m;
  for (const double run_up : kAlternativeRunUps_m) {
    const Pose2 start = lies * Pose2(x_min - 0.04 - run_up, 0, 0);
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

}  // namespace rampart::planner::internal
