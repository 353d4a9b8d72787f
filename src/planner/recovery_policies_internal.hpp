/** @file
 * The registry of the executor's recovery policies (internal to the planner): every recovery,
 * normal-loop correction and confirmation step the executor takes, by a typed key, with its
 * name (the kind string of the mission log), where it acts in the loop, the situation it
 * handles, its per-mission cap and its named parameters, each with the error model it is
 * derived from. RecoveryBudget (recovery_internal.hpp) enforces the caps; docs/planner.md
 * ("The policy registry") shows the table as PolicyTableMarkdown renders it.
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rampart::planner::internal {

/** A recovery or a correction, counted in MissionResult::recoveries by its policy's name. The
 * only way to ask the budget (Executor::Recover, Correct, RecoveryBudget), so every kind the
 * executor takes is in the table. Declared in the table's order. */
enum class RecoveryKind : std::uint8_t {
  kRetryTurn,
  kRetryReconfigure,
  kRetryOpenDrawer,
  kRetryClimb,
  kRetryPickup,
  kRetryPlace,
  kRampBackOff,
  kRetryCrossBridge,
  kRetryClimbRamp,
  kRetryBackOff,
  kReplan,
  kTurnedStance,
  kAcceptJoint,
  kCarryJoined,
  kCoveredJoint,
  kPartialAssembly,
  kRelookPieces,
  kRejoin,
  kLookBehind,
  kReplaceRamp,
  kFeltLedge,
  kTrialSetDown,
  kRelookDrawer,
  kEarlierLedge,
  kFeelFront,
  kFaceLabel,
  kTurnedFronts,
  kFarLabel,
  kReperceive,
  kFreshMap,
  kSearchMaterial,
  kFreeGround,
  kRejectFrame,
  kFeltEdge,
  kFeltEdgeCorrected,
  kRecalibrateCamera,
  kGapSideRoom,
  kReplaceBridge,
  kBackOff,
  kAlternativeStance,
  kStraightToZone,
};
inline constexpr std::size_t kRecoveryKinds = 41;

/** A confirmation step of the normal loop (a look after or before acting, on with recovery off
 * too): logged as a perception event "confirm (name): …", not counted as a recovery. */
enum class ConfirmKind : std::uint8_t {
  kConfirmZone,
  kResightZone,
  kSeeZoneWhole,
  kRemeasureGap,
  kRelookGap,
  kSightGap,
  kStack,
  kLookOnArrival,
  kDrift,
  kRampAtLedge,
};
inline constexpr std::size_t kConfirmKinds = 10;

/** How a policy is taken. */
enum class PolicyUse : std::uint8_t {
  kRecovery,      ///< only with MissionOptions::recovery on, counted and capped
  kCorrection,    ///< the normal loop's: with recovery on as a recovery (counted, capped); off,
                  ///< while the caller's bound allows, logged as a note
  kConfirmation,  ///< always on, never counted; its cap is the executor's count
};

/** Where in the loop (paper §III-C) a policy acts. */
enum class LoopStep : std::uint8_t { kPerceive, kDecide, kAct, kConfirm };

/** A named parameter of a policy: its value and the error model it is derived from (which
 * error, which bound, why). The executor uses the constant of that name (constants_internal.hpp,
 * crossing_internal.hpp, gap_perception_internal.hpp) or, where the name is not a constant, the
 * policy's own literal of that value. */
struct PolicyParameter {
  std::string_view name;
  double value = 0;
  std::string_view unit;  ///< m, rad, m^2, or count
  std::string_view error_model;
};

/** The cap of a policy with no tighter bound a mission than the budget's shared one,
 * MissionOptions::max_retries * 4 of each kind. */
inline constexpr int kSharedCap = 0;

struct RecoveryPolicy {
  std::string_view name;  ///< the kind string of the mission log (recoveries, event names)
  PolicyUse use = PolicyUse::kRecovery;
  LoopStep step = LoopStep::kAct;
  std::string_view situation;  ///< one line: what was observed, what is done
  /** At most this many a mission, or kSharedCap. For a recovery or correction the budget
   * enforces the smaller of it and the shared cap; for a confirmation the executor's count
   * (kSharedCap: bounded per occasion only, by its parameters). */
  int cap = kSharedCap;
  std::span<const PolicyParameter> parameters;
};

/** The table, indexed by RecoveryKind (size kRecoveryKinds). */
std::span<const RecoveryPolicy> RecoveryPolicies();
/** The confirmation steps, indexed by ConfirmKind (size kConfirmKinds). */
std::span<const RecoveryPolicy> ConfirmPolicies();
const RecoveryPolicy& PolicyOf(RecoveryKind kind);
const RecoveryPolicy& PolicyOf(ConfirmKind kind);
/** The recovery or correction of the mission log's kind @p name, if any. */
std::optional<RecoveryKind> RecoveryKindNamed(std::string_view name);
/** The retry of a failed traverse of a structure by its traverse action (climbRamp,
 * crossBridge: library::Placement::traverse_action): retry_climbRamp, retry_crossBridge.
 * @throws std::invalid_argument for another action. */
RecoveryKind RetryOfTraverse(std::string_view action);

const char* PolicyUseName(PolicyUse use);  ///< recovery, correction, confirmation
const char* LoopStepName(LoopStep step);   ///< perceive, decide, act, confirm

/** The registry as a Markdown table (one row a policy: kind, use, step, cap, situation,
 * parameters with their error models), as docs/planner.md shows it. */
std::string PolicyTableMarkdown();

}  // namespace rampart::planner::internal
