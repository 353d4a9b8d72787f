/** @file
 * The mission executor's skill explore/find.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** Looks for the robot's unseen pieces beside the ones it has seen (the ramp's pieces are stored
 * together; one set up a little apart, a wedge whose tag faces away from every viewpoint so far,
 * is seen from another side): the seen pieces' centre viewed from 0.55 m on four sides, a
 * quarter turn apart starting from the robot's, until every known tag has been seen. */
MaybeEnd Executor::CircleKnownPieces() {
  Position2 c(0, 0);
  int n = 0;
  for (const auto& [tag, p] : belief_.pieces()) {
    if (p.carried || p.used) continue;
    c += p.pose.translation();
    ++n;
  }
  if (n == 0) return {};
  c /= n;
  const Position2 d = robot_.EstimatedPose().pose.translation() - c;
  const double a0 = std::atan2(d.y(), d.x());
  for (int k = 1; k <= 4; ++k) {
    if (belief_.pieces().size() >= belief_.known_tags().size()) return {};
    const double a = a0 + k * kPi / 2;
    const Position2 view = c + 0.55 * Position2(std::cos(a), std::sin(a));
    Emit("note",
         fmt::format("looking for the unseen pieces beside the seen ones from {:.2f}, {:.2f}",
                     view.x(), view.y()),
         "explore");
    RAMPART_ASSIGN_OR_END(const Reach drove, DriveTo(view, 0.08, a + kPi, "explore"));
    if (drove != Reach::kArrived) continue;
    Observe();
    Observe();
  }
  return {};
}

/** Explores (half-metre moves, looking around after each) until some of the robot's own
 * augmentation modules are seen; bounded by MissionOptions::max_explorations. */
MaybeEnd Executor::FindMaterial(bool all) {
  const Position2 from = robot_.EstimatedPose().pose.translation();
  for (int k = 0; k < options_.max_explorations; ++k) {
    if (!all && Available(PieceKind::kWedge) + Available(PieceKind::kBlock) > 0) return {};
    if (all && belief_.pieces().size() >= belief_.known_tags().size()) return {};
    const double a = robot_.EstimatedPose().pose.yaw() + kPi / 2 + k * 2.1;
    const Position2 target = from + 0.5 * Position2(std::cos(a), std::sin(a));
    Emit("note",
         fmt::format("looking for augmentation modules towards {:.2f}, {:.2f}", target.x(),
                     target.y()),
         "explore");
    RAMPART_RETURN_IF_ENDED(DriveTo(target, 0.1, std::nullopt, "explore"));
    RAMPART_RETURN_IF_ENDED(LookAround(8));
  }
  return {};
}

MaybeEnd Executor::Find(const TaskGoal& g) {
  if (belief_.Label(g.color)) return {};
  RAMPART_RETURN_IF_ENDED(LookAround(16));
  // a zone seen only nearer than the camera's minimum range (no depth): seen from further back
  if (const auto n = belief_.Near(g.color); g.zone && !belief_.Label(g.color) && n)
    RAMPART_RETURN_IF_ENDED(SeeZoneWhole(g.color, n->position, "explore"));
  for (int k = 0; k < options_.max_explorations && !belief_.Label(g.color); ++k) {
    // still unseen: the controller may have moved on (after a look around)
    RAMPART_RETURN_IF_ENDED(Checkpoint("explore: before an exploration drive"));
    // explore: drive half a metre where the map is least known, then look around
    const Pose2 p = robot_.EstimatedPose().pose;
    const Position2 target = p * Position2(0.5 * std::cos(k * 2.1), 0.5 * std::sin(k * 2.1));
    Emit("note", fmt::format("exploring towards {:.2f}, {:.2f}", target.x(), target.y()),
         "explore");
    RAMPART_RETURN_IF_ENDED(DriveTo(target, 0.1, std::nullopt, "explore"));
    RAMPART_RETURN_IF_ENDED(LookAround(12));
  }
  if (!belief_.Label(g.color)) {
    return End(Outcome::kFailed, EndReason::kGoalNotFound,
               fmt::format("the {} {} was never seen", g.color, g.zone ? "zone" : "label"),
               "perception");
  }
  const auto l = belief_.Label(g.color);
  Emit("perception",
       fmt::format("{} {} seen at {:.2f}, {:.2f}, {:.2f}", g.color, g.zone ? "zone" : "label",
                   l->position.x(), l->position.y(), l->position.z()),
       "detected");
  return {};
}

}  // namespace rampart::planner::internal
