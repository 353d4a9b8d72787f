/** @file
 * The mission executor's skill inspect.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** inspect drawer N: resolve the action (a configuration with inspect in a drawer
 * environment), face the drawers, look with the front camera. */
void Executor::Inspect(const std::string& action, const library::ActionRequirement& req,
                       const BoundObject& drawer) {
  if (inspected_) return;
  const library::Behaviour& b = Ensure(req, req.environment, action);
  const SeenLabel l = DrawerLabel(action);
  const Position2 dir = TowardLabel(l);
  const BehaviourStatus st = Execute(TurnInPlace{std::atan2(dir.y(), dir.x())}, "turn", action);
  if (!st.succeeded() && !Recover("retry_turn", st.message))
    End(Outcome::kFailed, "turn failed: " + st.message, CategoryOfFailure(st.failure));
  const std::size_t before = belief_.KnownCells();
  Observe();
  Observe();
  inspected_ = true;
  Emit("perception",
       fmt::format("inspected drawer {} with {} ({}): {} map cells known ({} new)", drawer.drawer,
                   b.name, b.configuration, belief_.KnownCells(), belief_.KnownCells() - before),
       "detected");
}

}  // namespace rampart::planner::internal
