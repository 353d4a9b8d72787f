/** @file
 * The mission executor's recovery budget: whether a recovery is allowed, and taking one.
 */
#include "planner/executor_internal.hpp"

namespace rampart::planner::internal {

/** Whether a recovery of @p kind would be accepted now (recovery on, under its cap), without
 * taking it: a recovery that only acts through another (felt_ledge through replace_ramp) is
 * logged only when that one will act. */
bool Executor::CanRecover(RecoveryKind kind) const { return budget_.Allows(kind); }

bool Executor::Recover(RecoveryKind kind, const std::string& why) {
  if (!budget_.TryTake(kind)) return false;
  EmitRecovery(kind, why);
  return true;
}

void Executor::EmitRecovery(RecoveryKind kind, const std::string& why) {
  const std::string name(PolicyOf(kind).name);
  Emit("recovery", fmt::format("recovery ({}): {}", name, why), name);
}

Result<bool> Executor::RecoverReplan(const std::string& why) {
  if (!Recover(RecoveryKind::kReplan, why)) return false;
  RAMPART_RETURN_IF_ENDED(LookAround(6));  // re-perceive before planning again
  return true;
}

Result<bool> Executor::CorrectReplan(const std::string& why, bool within_bound) {
  if (!Correct(RecoveryKind::kReplan, why, within_bound)) return false;
  RAMPART_RETURN_IF_ENDED(LookAround(6));  // re-perceive before planning again
  return true;
}

bool Executor::Correct(RecoveryKind kind, const std::string& why, bool within_bound) {
  switch (budget_.Correct(kind, within_bound)) {
    case RecoveryBudget::Correction::kRefused:
      return false;
    case RecoveryBudget::Correction::kRecovery:
      EmitRecovery(kind, why);
      return true;
    case RecoveryBudget::Correction::kCorrection:
      Emit("note", fmt::format("correction ({}): {}", PolicyOf(kind).name, why));
      return true;
  }
  return false;
}

void Executor::Confirm(ConfirmKind kind, const std::string& why) {
  Emit("perception", fmt::format("confirm ({}): {}", PolicyOf(kind).name, why), "detected");
}

}  // namespace rampart::planner::internal
