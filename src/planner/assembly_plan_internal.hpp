/** @file
 * A structure's assembly plan running (paper §III-C: s_n = {F_n, A_n}, A_n a controller of
 * construction actions): the GR(1) controller synthesized from library::Structure::AssemblyPlan(),
 * whose state says which construction action comes next. The assembly executor (assembly.cpp)
 * performs that action, confirms it by perception, and only then reports `done`, so the controller
 * moves on exactly when a piece is seen where the plan put it.
 */
#pragma once

#include <memory>
#include <optional>

#include "rampart/library/structure.hpp"
#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::planner::internal {

class AssemblyPlanRun {
 public:
  /** Synthesizes @p structure's assembly plan (robotics semantics, as the task's) and enters its
   * initial state. Throws InternalError if the plan is unrealizable or has no initial state (the
   * library's own check, library::CheckStructure, makes every plan realizable). */
  explicit AssemblyPlanRun(const library::Structure& structure);

  /** The construction action the controller is at, or nullopt once it is `complete`. */
  std::optional<library::AssemblyStep> Current() const;
  /** The current action is done (performed and confirmed): the controller moves to the next. */
  void Done();

  int state() const { return stepper_->current(); }
  const synth::Specification& spec() const { return *spec_; }
  const synth::Strategy& strategy() const { return *strategy_; }

 private:
  std::vector<library::AssemblyStep> steps_;
  std::unique_ptr<synth::Specification> spec_;
  std::unique_ptr<synth::Strategy> strategy_;
  std::unique_ptr<synth::StrategyStepper> stepper_;
  synth::Assignment outputs_;
};

}  // namespace rampart::planner::internal
