/** @file
 * The executor's recovery budget (internal to the planner): the one store of the recoveries a
 * mission took, by kind (MissionResult::recoveries, reported in the mission log), and each
 * kind's cap from the policy registry (recovery_policies_internal.hpp).
 */
#pragma once

#include <algorithm>
#include <map>
#include <string>

#include "planner/recovery_policies_internal.hpp"
#include "rampart/planner/mission.hpp"

namespace rampart::planner::internal {

/** Counts the recoveries taken, by kind, in the mission result's store (by the policy's name),
 * and says whether one more of a kind is allowed: none with MissionOptions::recovery off, none of
 * a kind MissionOptions::without names (nor as a correction), else
 * fewer than the kind's cap: its policy's own (RecoveryPolicy::cap) where the registry has one,
 * never more than MissionOptions::max_retries * 4 of each kind a mission (the shared cap). */
class RecoveryBudget {
 public:
  /** What Correct decided. */
  enum class Correction {
    kRefused,     ///< not taken
    kRecovery,    ///< taken as a recovery (recovery on): counted in the store
    kCorrection,  ///< taken as the normal loop's correction (recovery off): not counted
  };

  RecoveryBudget(const MissionOptions& options, std::map<std::string, int>& store)
      : options_(options), store_(store) {}

  /** The most recoveries of @p kind a mission: the smaller of its policy's cap and the shared
   * one. */
  int Cap(RecoveryKind kind) const {
    const int shared = options_.max_retries * 4;
    const int own = PolicyOf(kind).cap;
    return own == kSharedCap ? shared : std::min(own, shared);
  }
  /** How many recoveries of @p kind were taken so far. */
  int Taken(RecoveryKind kind) const {
    const auto it = store_.find(std::string(PolicyOf(kind).name));
    return it == store_.end() ? 0 : it->second;
  }
  /** Whether MissionOptions::without names @p kind: then it is never taken. */
  bool Withheld(RecoveryKind kind) const {
    return std::find(options_.without.begin(), options_.without.end(), PolicyOf(kind).name) !=
           options_.without.end();
  }
  /** Whether a recovery of @p kind would be accepted now, without taking it. */
  bool Allows(RecoveryKind kind) const {
    return options_.recovery && !Withheld(kind) && Taken(kind) < Cap(kind);
  }
  /** Counts one recovery of @p kind as taken (also past its cap: for one the belief took
   * itself, reject_frame). */
  void Take(RecoveryKind kind) { ++store_[std::string(PolicyOf(kind).name)]; }
  /** Takes one recovery of @p kind when Allows. @returns whether it was taken. */
  bool TryTake(RecoveryKind kind) {
    if (!Allows(kind)) return false;
    Take(kind);
    return true;
  }
  /** A correction of the normal loop: with recovery on, the recovery @p kind (TryTake); with
   * it off, taken while @p within_bound (the caller's count against its own bound) when the
   * kind is a correction (PolicyUse::kCorrection), never counted. */
  Correction Correct(RecoveryKind kind, bool within_bound) {
    if (options_.recovery) return TryTake(kind) ? Correction::kRecovery : Correction::kRefused;
    return within_bound && !Withheld(kind) && PolicyOf(kind).use == PolicyUse::kCorrection
               ? Correction::kCorrection
               : Correction::kRefused;
  }

 private:
  const MissionOptions& options_;
  std::map<std::string, int>& store_;
};

}  // namespace rampart::planner::internal
