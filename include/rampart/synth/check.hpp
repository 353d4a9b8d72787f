/** @file
 * An explicit-state checker for strategies, independent of the BDD engine that produced them.
 *
 * It evaluates the specification's formula trees directly on the strategy's states (three-valued,
 * with integer intervals for partly assigned variables) and never uses BDDs. A system strategy
 * passes when
 *  1. every initial state satisfies ENV_INIT ∧ SYS_INIT, and the initial states cover the initial
 * condition (kStandard: every input valuation allowed by ENV_INIT has an initial state; kRobotics:
 * every valuation allowed by ENV_INIT ∧ SYS_INIT is an initial state);
 *  2. every transition satisfies ENV_TRANS and SYS_TRANS (and the integer range limits);
 *  3. every state answers every next input that ENV_TRANS allows (it has a successor with those
 * inputs);
 *  4. on every infinite run on which each environment goal A_i holds infinitely often, each system
 * goal G_j holds infinitely often. Checked exactly: for each j, no strongly connected component of
 * the graph without G_j-transitions contains, for every i, a transition satisfying A_i. "Every
 * input" in 1 and 3 is checked by a search over input bits that prunes by three-valued evaluation.
 *
 * A counter-strategy passes when its initial states are allowed by ENV_INIT and answer every
 * initial output SYS_INIT allows (kStandard) or lie in ENV_INIT ∧ SYS_INIT (kRobotics); every
 * environment move satisfies ENV_TRANS; every system answer SYS_TRANS allows is a successor (a
 * `system_stuck` state has none); and on every cycle each A_i holds somewhere while some G_j holds
 * nowhere in the cycle's component (a sufficient condition for winning that the extraction
 * guarantees).
 */
#pragma once

#include <string>
#include <vector>

#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"
#include "rampart/synth/synthesis.hpp"

namespace rampart::synth {

struct CheckReport {
  std::vector<std::string> problems;  ///< violations, each naming the state and the rule
  std::vector<std::string>
      notes;  ///< parts that could not be checked (a truncated strategy, a budget)
  bool ok() const { return problems.empty(); }
  /** Problems and notes, one per line. */
  std::string ToString() const;
};

/** Checks a system strategy against @p spec. */
CheckReport CheckStrategy(const Specification& spec, const Strategy& strategy,
                          InitSemantics semantics);

/** Checks an environment counter-strategy against @p spec. */
CheckReport CheckCounterStrategy(const Specification& spec, const Strategy& counterstrategy,
                                 InitSemantics semantics);

}  // namespace rampart::synth
