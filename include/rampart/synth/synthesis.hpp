/** @file
 * GR(1) realizability and strategy extraction (Piterman, Pnueli, Sa'ar: "Synthesis of Reactive(1)
 * Designs", VMCAI 2006; Bloem et al., JCSS 2012), in the transition-based form slugs uses:
 *
 *     W = νZ. ⋀_j μY. ⋁_i νX. cox( (G_j ∧ Z') ∨ Y' ∨ (¬A_i ∧ X') )
 *     cox(T) = ∀in'. ( ρ_e → ∃out'. (ρ_s ∧ T) )
 *
 * where primes move a state set to next-state variables and G_j, A_i may mention next values. W is
 * the set of states from which the system wins. The specification is realizable when
 *  - kStandard (slugs' default): ∀in. θ_e → ∃out. θ_s ∧ W — every allowed initial input has an
 * initial output satisfying SYS_INIT from which the system wins;
 *  - kRobotics (LTLMoP, slugs --sysInitRoboticsSemantics): ∀in, out. (θ_e ∧ θ_s) → W — every state
 * allowed by ENV_INIT ∧ SYS_INIT is winning.
 *
 * The environment's dual fixpoint
 *     ¬W = μZ. ⋁_j νY. ⋀_i μX. cpre_env( (¬G_j ∨ Z') ∧ Y' ∧ (A_i ∨ X') ),
 *     cpre_env(T) = ∃in'. ( ρ_e ∧ ∀out'. (ρ_s → T) )
 * gives the counter-strategy of an unrealizable specification.
 *
 * BDDs (BuDDy) stay inside the implementation: results are explicit. BuDDy has one manager per
 * process, so calls into this module are serialised by a process-wide lock.
 */
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::synth {

enum class InitSemantics { kStandard, kRobotics };

struct SynthesisOptions {
  InitSemantics semantics = InitSemantics::kStandard;
  bool extract_strategy = true;          ///< realizable: build the explicit strategy
  bool extract_counterstrategy = false;  ///< unrealizable: build the explicit counter-strategy
  /** Stop the fixpoint as soon as the initial condition fails for an over-approximation of W (only
   * the verdict is then needed; ignored when a counter-strategy is requested, which has its own
   * fixpoint). */
  bool early_termination = true;
  /** Start each innermost νX from its value in the previous outer iteration (sound because Z only
   * shrinks); see docs/PERFORMANCE.md. */
  bool fixpoint_recycling = true;
  /** Order the BDD variables by the FORCE heuristic (variables of one formula close together)
   * instead of declaration order. */
  bool static_variable_order = true;
  /** With the static order: start in the interleaved order (the bits of related integers of equal
   * width interleaved, those pairs ordered by FORCE; docs/synth.md) instead of the grouped one
   * (each word's bits together). The order probe may move to the other one either way. */
  bool interleave_words = false;
  /** Order probe (docs/synth.md): once the system's fixpoint has created this many BDD nodes, its
   * next cox is computed in the static order it runs in and again in the other one (interleaved /
   * grouped), and the fixpoint goes on in the order that needed fewer new nodes; later probes at
   * growing thresholds. 0 turns the probe off. Only with the static order and without dynamic
   * reordering. */
  long order_probe_nodes = 250000;
  /** Transition relations are kept as clusters of conjuncts of at most this many BDD nodes, with
   * early quantification of next values (docs/synth.md); a huge value builds them whole, ≤ 0
   * keeps every conjunct alone. */
  int cluster_nodes = 5000;
  /** With one system goal and one environment assumption, both TRUE (or missing), solve the
   * safety game W = νZ. cox(Z') directly instead of the three nested fixpoints. */
  bool safety_shortcut = true;
  /** In a safety game, when a word never decreases (some conjunct of ρ_e or ρ_s implies c' ≥ c,
   * e.g. a counter of errors), solve it level by level of that word, the highest first
   * (docs/synth.md). */
  bool monotone_levels = true;
  /** BuDDy dynamic variable reordering (sifting over current/next pairs kept adjacent). */
  bool dynamic_reordering = false;
  /** Explicit extraction stops (Strategy::truncated) beyond this many states. */
  int max_strategy_states = 2000000;
  /** Counter-strategy: at most this many system answers are enumerated per state. */
  int max_answers_per_state = 4096;
  bool progress = false;  ///< progress lines on stderr
  /** Bound on the BDD node table and its caches, in MiB (0: none). Synthesize and Explain throw
   * MemoryLimitError when the game does not fit. */
  long max_memory_mb = 0;
};

/** The BDDs of a game did not fit in SynthesisOptions::max_memory_mb. */
class MemoryLimitError : public std::runtime_error {
 public:
  explicit MemoryLimitError(long limit_mb)
      : std::runtime_error("the BDDs need more than the memory limit of " +
                           std::to_string(limit_mb) + " MiB"),
        limit_mb_(limit_mb) {}
  long limit_mb() const { return limit_mb_; }

 private:
  long limit_mb_;
};

struct SynthesisStats {
  double seconds = 0;
  int outer_iterations = 0;  ///< iterations of νZ
  bool terminated_early = false;
  int bdd_vars = 0;
  long peak_nodes = 0;     ///< BuDDy nodes in use at the end
  long cox_calls = 0;      ///< controllable-predecessor computations of the system's fixpoint
  int trans_clusters = 0;  ///< clusters of ρ_s
  /** The static order the system's fixpoint ended in: "interleaved", "grouped", or "" when there
   * was no choice (declaration order, dynamic reordering, or both static orders the same). */
  std::string variable_order;
  int order_probes = 0;  ///< how many times the order probe ran
  /** Levels of the non-decreasing word the safety game was solved by (SynthesisOptions::
   * monotone_levels), 0 if it was solved in one fixpoint. */
  int monotone_levels = 0;
};

struct SynthesisResult {
  bool realizable = false;
  std::optional<Strategy> strategy;         ///< realizable and requested
  std::optional<Strategy> counterstrategy;  ///< unrealizable and requested
  SynthesisStats stats;
};

/** Decides realizability of @p spec and extracts what the options ask for.
 * @throws InputError if the specification fails Specification::Validate() or bit names clash. */
SynthesisResult Synthesize(const Specification& spec, const SynthesisOptions& options = {});

/** Which guarantees cannot be met together, and how the environment wins. */
struct Explanation {
  /** A minimal subset of the system formulas (SYS_INIT, SYS_TRANS, SYS_LIVENESS; the implicit
   * integer range limits are always kept) that is still unrealizable with all environment
   * assumptions: dropping any one of them makes the specification realizable. */
  struct Culprit {
    Section section;
    int index;  ///< into spec.section(section)
  };
  std::vector<Culprit> core;
  bool minimal =
      true;  ///< false when the search hit its time budget (the core is then an over-approximation)
  /** The counter-strategy of the core specification. */
  std::optional<Strategy> counterstrategy;
  /** A few lines of human-readable text: the core formulas with their source lines, and a run of
   * the environment that defeats them. */
  std::string text;
};

/** Explains why @p spec is unrealizable. @pre !Synthesize(spec, options).realizable
 * @param budget_seconds time for the core search before it gives up minimality. */
Explanation Explain(const Specification& spec, const SynthesisOptions& options = {},
                    double budget_seconds = 60.0);

}  // namespace rampart::synth
