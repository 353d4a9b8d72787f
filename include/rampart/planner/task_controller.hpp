/** @file
 * The task controller (paper §III-C): a high-level task as a sequence of goals the robot senses
 * the completion of, compiled to a GR(1) specification (environment: the sensed completion
 * propositions; system: one action proposition per goal) and synthesized into a finite-state
 * controller that the executor steps.
 *
 * The task module (issue 5) will compile structured English to specifications; until it lands the
 * planner reads a small sentence set itself, one goal per line:
 * @code
 *   find pink zone        # explore until a pink label on a horizontal surface is seen
 *   visit pink zone       # reach it
 *   find pink label       # a pink label on a vertical face (the drawers)
 *   open drawer 1         # the drawer under the label, counted from the floor
 *   climb drawer 1        # onto its contents
 *   open drawer 2
 *   inspect drawer 2
 * @endcode
 * Lines may also be raw `always not ACTION` (forbids an action: an unrealizable task) and comments.
 */
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rampart/synth/spec.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::planner {

/** One goal of a task. */
struct TaskGoal {
  enum class Kind { kFind, kVisit, kOpenDrawer, kClimbDrawer, kInspectDrawer };
  Kind kind = Kind::kFind;
  std::string color = "pink";  ///< kFind / kVisit: the label's colour class
  bool zone = true;            ///< kFind / kVisit: on a horizontal surface (else a vertical label)
  int drawer = 1;              ///< drawer goals: counted from the floor, 1-based
  std::string action;          ///< system proposition, e.g. "visit_pink_zone"
  std::string done;            ///< environment proposition, e.g. "at_pink_zone"
  std::string text;            ///< the sentence
  int line = 0;
};

struct Task {
  std::string source;
  std::vector<TaskGoal> goals;
  std::vector<std::string> forbidden;  ///< actions under `always not`
};

/** Parses a task. @throws InputError naming source:line and the words not understood. */
Task ParseTask(const std::string& text, const std::string& source);
Task LoadTask(const std::filesystem::path& path);

/** The specification of @p task: env init all false, completions stay true and come in order,
 * each action is on exactly while its goal is the first not yet done, env liveness: an action held
 * on completes, sys liveness: the last goal is done. */
synth::Specification TaskSpecification(const Task& task);

/** A synthesized task controller. */
struct TaskController {
  synth::Specification spec;
  std::optional<synth::Strategy> strategy;
  bool realizable = false;
  std::string explanation;  ///< unrealizable: why (synth::Explain)
};

TaskController SynthesizeTask(const Task& task);

}  // namespace rampart::planner
