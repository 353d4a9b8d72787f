/** @file
 * The mission executor's recovery budget: whether a recovery is allowed, and taking one.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** Whether a recovery of @p kind would be accepted now (recovery on, under its cap), without
 * taking it: a recovery that only acts through another (felt_ledge through replace_ramp) is
 * logged only when that one will act. */
bool Executor::CanRecover(const std::string& kind) const { return budget_.Allows(kind); }

bool Executor::Recover(const std::string& kind, const std::string& why) {
  if (!CanRecover(kind)) return false;
  budget_.Take(kind);
  Emit("recovery", fmt::format("recovery ({}): {}", kind, why), kind);
  return true;
}

Result<bool> Executor::RecoverReplan(const std::string& why) {
  if (!Recover("replan", why)) return false;
  RAMPART_RETURN_IF_ENDED(LookAround(6));  // re-perceive before planning again
  return true;
}

Result<bool> Executor::CorrectReplan(const std::string& why, bool within_bound) {
  if (!Correct("replan", why, within_bound)) return false;
  RAMPART_RETURN_IF_ENDED(LookAround(6));  // re-perceive before planning again
  return true;
}

bool Executor::Correct(const std::string& kind, const std::string& why, bool within_bound) {
  if (options_.recovery) return Recover(kind, why);
  if (!within_bound) return false;
  Emit("note", fmt::format("correction ({}): {}", kind, why));
  return true;
}

void Executor::Confirm(const std::string& kind, const std::string& why) {
  Emit("perception", fmt::format("confirm ({}): {}", kind, why), "detected");
}

}  // namespace rampart::planner::internal
