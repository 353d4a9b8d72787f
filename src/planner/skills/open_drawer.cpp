/** @file
 * The mission executor's skill open_drawer.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** The drawers' label: where the drawers are (the only landmark the task names). */
Result<SeenLabel> Executor::DrawerLabel(const std::string& action) {
  auto l = belief_.Label("pink");
  if (!l)
    return End(Outcome::kFailed, EndReason::kLabelUnknown,
               fmt::format("{}: the drawers' label is not known", action), "perception");
  // after a relocalization the label is where it appeared then, in the estimate's frame now
  if (relocalized_label_) l->position.head<2>() = *relocalized_label_;
  return *l;
}

/** Unit vector from the robot to the label, horizontal (the robot faces the drawers' front). */
Position2 Executor::TowardLabel(const SeenLabel& l) const {
  const Position2 d = l.position.head<2>() - robot_.EstimatedPose().pose.translation();
  return d.norm() > 1e-6 ? Position2(d.normalized()) : Position2(1, 0);
}

/** Drives (on the floor: by the path planner to 0.45 m, then straight in) or only turns and
 * edges to the stance (on a drawer's contents) so that the drawer front under the label is
 * kDrawerReach_m ahead of the robot, facing it: a drive stopped (by a step, or by a drop and then
 * replanned) before its final turn is turned to face the front from where it stopped. */
MaybeEnd Executor::ApproachDrawerFront(const std::string& action) {
  RAMPART_ASSIGN_OR_END(SeenLabel l, DrawerLabel(action));
  if (approach_label_) l.position.head<2>() = *approach_label_;
  Position2 face = l.position.head<2>();
  Position2 dir = TowardLabel(l);
  const bool on_floor = robot_.EstimatedPose().z_m < 0.05;
  // the label on the map is the mean of sightings through the headings the look around had
  // then; each turn in place since added its error (a few degrees over a look around put a
  // label a metre away several centimetres off, and the arm grips only a front straight
  // ahead: a label near the desk's side edge leaves no more margin than that). Facing it from
  // where the robot stands (from where it was seen, beyond the camera's 0.6 m minimum range),
  // the label is sighted again in fresh frames: in the estimate's frame now, which the drive
  // that follows shares, so only that drive's own error is left
  const double away = (face - robot_.EstimatedPose().pose.translation()).norm();
  if (on_floor && !approach_label_ && away > 0.5 + kDrawerReach_m) {
    RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", action));
    const double toward = std::atan2(dir.y(), dir.x());
    bool facing = std::abs(AngleDifference(toward, robot_.EstimatedPose().pose.yaw())) <= 0.03;
    if (!facing) {
      RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(TurnInPlace{toward}, "turn", action));
      facing = st.succeeded();
    }
    if (facing) {
      if (const std::optional<Position2> label =
              LandmarkDrift(Position2(0, 0), SightLandmark(l.position), 2, 0.0, 1e9)) {
        approach_label_ = *label;
        Emit("perception",
             fmt::format("label sighted again before the approach at {:.3f}, {:.3f} ({:.3f} m "
                         "from the map's)",
                         label->x(), label->y(), (*label - face).norm()),
             "detected");
        face = *label;
        l.position.head<2>() = face;
        dir = TowardLabel(l);
      }
    }
  }
  if (on_floor && (face - robot_.EstimatedPose().pose.translation()).norm() > 0.5) {
    const Position2 near = face - 0.45 * dir;
    RAMPART_ASSIGN_OR_END(const Reach drove,
                          DriveTo(near, 0.04, std::atan2(dir.y(), dir.x()), action));
    if (drove != Reach::kArrived) {
      return End(Outcome::kFailed, EndReason::kDrawerFrontUnreachable,
                 fmt::format("{}: could not reach the drawers' front", action), "navigation");
    }
    dir = TowardLabel(l);
  }
  // the drawers' normal, as first faced from the floor: near the front (on a drawer's contents)
  // the direction to the label is no longer square to it
  if (on_floor && !drawer_normal_) drawer_normal_ = dir;
  if (drawer_normal_) dir = *drawer_normal_;
  const double yaw = std::atan2(dir.y(), dir.x());
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", action));
  if (std::abs(AngleDifference(yaw, robot_.EstimatedPose().pose.yaw())) > kDrawerFacing_rad) {
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(TurnInPlace{yaw}, "turn", action));
    if (!st.succeeded() && !Recover(RecoveryKind::kRetryTurn, st.message))
      return End(Outcome::kFailed, EndReason::kTurnFailed, "turn failed: " + st.message,
                 CategoryOfFailure(st.failure));
  }
  // the last centimetres straight in: the front is an obstacle on the robot's map
  const Position2 stance = face - kDrawerReach_m * dir;
  const Position2 here = robot_.EstimatedPose().pose.translation();
  if ((stance - here).norm() > 0.02) {
    DriveAlongPath cmd;
    cmd.waypoints = {stance};
    cmd.final_yaw_rad = yaw;
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, "drive", action));
    if (!st.succeeded() && st.failure != FailureReason::kBlockedByLedge) {
      RAMPART_ASSIGN_OR_END(const bool replanned,
                            RecoverReplan("drive to the drawer front failed: " + st.message));
      if (!replanned) {
        return End(Outcome::kFailed, EndReason::kDriveFailed,
                   "drive to the drawer front failed: " + st.message,
                   CategoryOfFailure(st.failure));
      }
    }
    // a drive stopped by a step or a drop (then replanned: looked around) stops where it is
    // met, before its last turn: straight in, a step is the front; met on a leg to the side (on
    // a drawer's contents, the robot off the label's line: the contents' edge beside a side
    // wall, the drawer's side), it leaves the robot facing along that leg, and the arm grips
    // only a front straight ahead. Face the front again from where it stopped.
    if (!st.succeeded() &&
        std::abs(AngleDifference(yaw, robot_.EstimatedPose().pose.yaw())) > kDrawerSideLeg_rad) {
      RAMPART_ASSIGN_OR_END(const BehaviourStatus turned,
                            Execute(TurnInPlace{yaw}, "turn", action));
      if (!turned.succeeded() && !Recover(RecoveryKind::kRetryTurn, turned.message))
        return End(Outcome::kFailed, EndReason::kTurnFailed, "turn failed: " + turned.message,
                   CategoryOfFailure(turned.failure));
    }
  }
  return {};
}

/** open_drawer: stand before the drawers' front, resolve the action (the Arm's openDrawer),
 * pull open the drawer the binding names (`open_drawer: N`, its rank from the lowest front):
 * the arm grips fronts in its 2-18 cm band, so drawer 1 from the floor, drawer 2 from drawer
 * 1's contents; a drawer out of reach fails, naming it. */
MaybeEnd Executor::OpenDrawerSkill(const std::string& action, const library::ActionRequirement& req,
                                   const BoundObject& drawer) {
  RAMPART_RETURN_IF_ENDED(ApproachDrawerFront(action));
  RAMPART_ASSIGN_OR_END(const library::Behaviour& b, Ensure(req, req.environment, action));
  const double pull = robot_.EstimatedPose().z_m < 0.05 ? 0.25 : 0.08;
  bool felt_front = false;
  for (int attempt = 0;; ++attempt) {
    RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                          Execute(planner::OpenDrawer{pull, drawer.drawer}, b.name, action));
    if (st.succeeded()) break;
    if (!Recover(RecoveryKind::kRetryOpenDrawer, st.message) || attempt >= options_.max_retries)
      return End(Outcome::kFailed, EndReason::kOpenDrawerFailed,
                 fmt::format("drawer {} could not be opened: {}", drawer.drawer, st.message),
                 st.failure == FailureReason::kNothingInReach ? "navigation"
                                                              : CategoryOfFailure(st.failure));
    bool moved = false;
    if (st.failure == FailureReason::kNothingInReach && !felt_front &&
        robot_.EstimatedPose().z_m < 0.05) {
      RAMPART_ASSIGN_OR_END(moved, FeelDrawerFront(action));
    }
    if (moved) {
      felt_front = true;
      continue;
    }
    RAMPART_RETURN_IF_ENDED(ApproachDrawerFront(action));
  }
  opened_[drawer.drawer] = pull;
  RAMPART_ASSIGN_OR_END(SeenLabel swept, DrawerLabel(action));
  if (approach_label_) swept.position.head<2>() = *approach_label_;
  approach_label_.reset();
  ForgetSwept(swept, pull);
  Emit("perception", fmt::format("drawer {} pulled open {:.2f} m", drawer.drawer, pull),
       "detected");
  Observe();
  return {};
}

/** Recovery (`feel_front`, Experiment I): the arm found no drawer front in reach (2.5-17 cm
 * ahead) where the map put it kDrawerReach_m ahead: the front camera mounted off along its
 * axis shows the label and fronts up to 5 cm off, and a wheel slip before the label was first
 * seen adds as much (the front then up to 22 cm ahead, which no retry from the same stance
 * reaches). The
 * robot edges straight ahead along the drawers' normal, up to kFeelFront_m, until the wheels
 * meet the front (the simulator, like the hardware, stops at a step): the front is then
 * kStepFront_m ahead, within the arm's reach. Once per drawer opened from the floor.
 * @returns whether it moved (and so the drawer is to be tried again from here). */
Result<bool> Executor::FeelDrawerFront(const std::string& action) {
  RAMPART_ASSIGN_OR_END(const SeenLabel l, DrawerLabel(action));
  const Position2 dir = drawer_normal_.value_or(TowardLabel(l));
  const Pose2 here = robot_.EstimatedPose().pose;
  if (!Recover(RecoveryKind::kFeelFront,
               fmt::format("no drawer front in reach from {}: edge up to {:.2f} m straight "
                           "ahead until the wheels meet it",
                           here.ToString(), kFeelFront_m)))
    return false;
  RAMPART_RETURN_IF_ENDED(Ensure("drive", "flat", action));
  DriveAlongPath cmd;
  cmd.waypoints = {here.translation() + kFeelFront_m * dir};
  cmd.final_yaw_rad = std::atan2(dir.y(), dir.x());
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st, Execute(cmd, "drive", action));
  if (!st.succeeded() && st.failure != FailureReason::kBlockedByLedge) return false;
  Emit("perception",
       fmt::format("the wheels {} {:.3f} m on", st.succeeded() ? "met no front" : "met the front",
                   (robot_.EstimatedPose().pose.translation() - here.translation()).norm()),
       "detected");
  return true;
}

/** The drawer came out over the floor in front of it, where the robot stood (its footprint was
 * marked known ground): forget what the map held there so the drawer is perceived afresh. */
void Executor::ForgetSwept(const SeenLabel& l, double pull) {
  map::ElevationMap& m = belief_.mutable_map();
  const Position2 dir = TowardLabel(l);
  const Pose2 frame(l.position.head<2>(), std::atan2(dir.y(), dir.x()));
  for (double ax = -(pull + 0.08); ax <= 0.02; ax += m.resolution() / 2) {
    for (double ay = -0.30; ay <= 0.30; ay += m.resolution() / 2) {
      const auto i = m.IndexAt(frame * Position2(ax, ay));
      if (!i) continue;
      m.at(*i) = std::numeric_limits<float>::quiet_NaN();
      felt_[m.LinearIndex(i->x(), i->y())] = 0;
    }
  }
}

}  // namespace rampart::planner::internal
