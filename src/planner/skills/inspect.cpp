/** @file
 * The mission executor's skill inspect.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** inspect drawer N: resolve the action (a configuration with inspect in a drawer
 * environment), face the drawers, look with the front camera. */
MaybeEnd Executor::Inspect(const std::string& action, const library::ActionRequirement& req,
                           const BoundObject& drawer) {
  if (inspected_) return {};
  RAMPART_ASSIGN_OR_END(const library::Behaviour& b, Ensure(req, req.environment, action));
  RAMPART_ASSIGN_OR_END(const SeenLabel l, DrawerLabel(action));
  const Position2 dir = TowardLabel(l);
  RAMPART_ASSIGN_OR_END(const BehaviourStatus st,
                        Execute(TurnInPlace{std::atan2(dir.y(), dir.x())}, "turn", action));
  if (!st.succeeded() && !Recover(RecoveryKind::kRetryTurn, st.message))
    return End(Outcome::kFailed, EndReason::kTurnFailed, "turn failed: " + st.message,
               CategoryOfFailure(st.failure));
  const std::size_t before = belief_.KnownCells();
  Observe();
  Observe();
  inspected_ = true;
  Emit("perception",
       fmt::format("inspected drawer {} with {} ({}): {} map cells known ({} new)", drawer.drawer,
                   b.name, b.configuration, belief_.KnownCells(), belief_.KnownCells() - before),
       "detected");
  return {};
}

}  // namespace rampart::planner::internal
