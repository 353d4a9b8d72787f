/** @file
 * An ideal builder: executes a structure's assembly plan controller (synthesized from
 * Structure::AssemblyPlan()) as the planner would, with perfect pick-and-place, and checks that
 * every piece is placed in the plan's order, of the kind the action names, resting on the ground
 * or on a block and joined to what is already built, from the stock available. Used by the tests
 * to show that generated plans build what they claim, and by `rampart structures design --verify`.
 */
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rampart/library/structure.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::library {

/**
 * A: the assembly plan's controller (paper §III-C: "itself a high-level task controller"),
 * synthesized from Structure::AssemblyPlan() with LTLMoP's robotics semantics. Run it with
 * synth::StrategyStepper: give `done`, read `step` (an index into Structure::Steps()) and the
 * active construction action. @throws InputError if the plan is unrealizable (a bug in the plan
 * generator).
 */
synth::Strategy SynthesizeAssemblyPlan(const Structure& structure,
                                       const synth::Specification& plan);

/** What the ideal builder did. */
struct BuildReport {
  bool complete = false;              ///< the controller reached `complete` with every piece placed
  std::vector<std::string> problems;  ///< each problem, naming the controller step and the piece
  std::vector<int> placed;            ///< piece indices in the order they were placed
  std::vector<std::string> actions;   ///< the construction actions carried out, in order
  int controller_steps = 0;           ///< transitions of the controller taken
  int strategy_states = 0;            ///< states of the synthesized controller
  bool ok() const { return complete && problems.empty(); }
};

/**
 * Synthesizes @p structure's assembly plan (robotics semantics, as LTLMoP), then steps its
 * controller: each period the builder finishes the current action with probability
 * @p p_finish (seeded by @p seed; otherwise the environment input `done` stays false and the
 * controller must wait), carrying it out on an ideal model of the build site.
 * @throws InputError if the plan is unrealizable (a bug in the plan generator would show here).
 */
BuildReport BuildWithIdealBuilder(const Structure& structure, const Materials& stock,
                                  std::uint64_t seed = 1, double p_finish = 0.6,
                                  const DesignOptions& options = {});

}  // namespace rampart::library
