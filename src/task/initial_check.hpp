// Satisfiability of the initial-state constraints of a task (the task compiler's contradiction
// check), with a bounded amount of work. Internal to the task module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rampart/synth/spec.hpp"

namespace rampart::task::detail {

/** One constraint: a formula over current values, or "exactly one of these variables is true"
 * (the robot's regions), which the check evaluates in time linear in the variables rather than
 * through its formula of 2·R² literals. */
struct Constraint {
  const synth::Formula* formula = nullptr;  ///< when exactly_one is empty
  std::vector<int> exactly_one;
};

/** Thrown when a check would take more than its budget of steps. */
struct CheckBudgetExhausted {
  std::size_t constraint;  ///< index (into the constraints checked) of the first constraint of
                           ///< the group whose search ran out of steps
};

/**
 * Decides whether constraints over the current values of Boolean variables can hold together.
 *
 * Each formula is split into its top-level conjuncts (`a & b`, `!(a | b)`, `!(a -> b)`, `!!a`).
 * Literal conjuncts fix their variable at once (two opposite ones are a contradiction found in
 * linear time); the other conjuncts fall into groups that share no variable, and each group is
 * searched on its own by backtracking over only the variables it mentions, with three-valued
 * evaluation (unknown variables) pruning a branch as soon as a conjunct is false. So a formula
 * never costs work for variables it does not mention, and unrelated constraints do not multiply
 * each other's search.
 *
 * Satisfiability is NP-complete, so the search is bounded: a step is one formula node evaluated or
 * visited, and the steps of all calls on one checker count together. A call that would take the
 * total past the budget throws CheckBudgetExhausted. Comparisons of integers (which task files do
 * not produce) count as unknown and are assumed satisfiable.
 */
class InitialStateCheck {
 public:
  InitialStateCheck(std::size_t num_variables, std::int64_t budget);

  /** Whether some assignment of the variables satisfies every constraint.
   * @throws CheckBudgetExhausted. */
  bool Satisfiable(const std::vector<const Constraint*>& constraints);

  /** Steps taken so far by all calls. */
  std::int64_t steps() const { return steps_; }

 private:
  struct Conjunct {
    const synth::Formula* f;              // or, when null:
    const std::vector<int>* exactly_one;  // exactly one of these is true
    bool negated;
    std::size_t from;  // index of the constraint it came from
    std::vector<int> vars;
  };

  void Step();
  int Eval(const synth::Formula& f);
  int Eval(const Conjunct& c);
  int ExactlyOne(const std::vector<int>& vars);
  bool Search(const std::vector<const Conjunct*>& group, const std::vector<int>& vars,
              std::size_t i);

  std::vector<int> value_;  // per variable: 0, 1, or -1 (unknown)
  std::int64_t budget_;
  std::int64_t steps_ = 0;
  std::size_t blame_ = 0;  // the formula named if the budget runs out now
};

}  // namespace rampart::task::detail
