/** @file
 * The executor's recovery budget (internal to the planner): the one store of the recoveries a
 * mission took, by kind (MissionResult::recoveries, reported in the mission log), and the cap
 * every kind shares.
 */
#pragma once

#include <map>
#include <string>

#include "rampart/planner/mission.hpp"

namespace rampart::planner::internal {

/** Counts the recoveries taken, by kind, in the mission result's store, and says whether one more
 * of a kind is allowed: none with MissionOptions::recovery off, else at most
 * MissionOptions::max_retries * 4 of each kind a mission. The kinds' own tighter bounds (two
 * confirm_zone views a mission, ...) are the executor's, on top of this one. */
class RecoveryBudget {
 public:
  RecoveryBudget(const MissionOptions& options, std::map<std::string, int>& store)
      : options_(options), store_(store) {}

  /** Whether a recovery of @p kind would be accepted now, without taking it. */
  bool Allows(const std::string& kind) const {
    if (!options_.recovery) return false;
    const auto it = store_.find(kind);
    return it == store_.end() || it->second < options_.max_retries * 4;
  }
  /** Counts one recovery of @p kind as taken. */
  void Take(const std::string& kind) { ++store_[kind]; }

 private:
  const MissionOptions& options_;
  std::map<std::string, int>& store_;
};

}  // namespace rampart::planner::internal
