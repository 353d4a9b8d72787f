/** @file
 * The task language (paper §III-C; LTLMoP's structured English, Kress-Gazit et al.): what a user
 * writes to give the robot a high-level task, compiled to a GR(1) specification
 * (rampart/synth/spec.hpp) whose environment propositions are what the robot senses and whose
 * system propositions are its actions, its memory and its regions.
 *
 * One sentence a line; `#` starts a comment; keywords are case-insensitive, proposition names are
 * case-sensitive words of letters, digits and '_'. docs/task-language.md has the full grammar;
 * in short (C, D are conditions, A an action or memory, E a sensor, F a condition):
 *
 *  | sentence                                   | GR(1)                                         |
 *  |--------------------------------------------|-----------------------------------------------|
 *  | `sensors: a, b` / `actions: …` / `memory: …` / `regions: …` | declarations (env / sys / sys /
 * sys, one region at a time) | | `Env starts with false` / `… with a, not b` | ENV_INIT: the listed
 * values, every other sensor false (`true`: all true) | | `Robot starts with false` / `… with a` |
 * SYS_INIT, the same over actions and memory    | | `Robot starts in r`                        |
 * SYS_INIT: region r                            | | `visit F` / `infinitely often F`           |
 * SYS_LIVENESS F                                | | `visit all G` / `visit any G`              |
 * one SYS_LIVENESS per member / their disjunction | | `do A if and only if C`                    |
 * SYS_TRANS A' ↔ C'                             | | `if C then do A` / `… then do not A` / `… then
 * F` | SYS_TRANS C' → A' (→ ¬A', → F')         | | `always F` / `always not A` / `never A`    |
 * SYS_TRANS F' (and SYS_INIT F when F speaks only of the present) | | `A is set on C and reset on
 * D`             | memory: SYS_TRANS A' ↔ (C ∨ (A ∧ ¬D)) (set wins) | | `group G is a, b, c` |
 * names a set of propositions                   | | `assume always F` / `assume infinitely often F`
 * | ENV_TRANS F / ENV_LIVENESS F               | | `[SYS_TRANS] formula`                      | a
 * raw GR(1) formula in slugs infix (`!`, `&`, `\|`, `->`, `<->`, `x'`, `next(…)`) |
 *
 * Conditions combine `you are sensing E`, `you are activating A` (or `doing A`), `you are in r`
 * (present tense: the next state's value in SYS_TRANS), `you were sensing E` / `you were
 * activating A` / `you were in r` (past tense: the current state's value), bare proposition names
 * (present tense), `true`, `false`, `not`, `and`, `or` and parentheses, with `not` binding
 * tightest and `and` tighter than `or`.
 *
 * Errors (rampart::InputError) name the file, the line and column, the word not understood, what
 * was expected, and for an unknown proposition the nearest known one ("did you mean
 * 'pink_drawer'?"). A contradiction the compiler can see without synthesis (the initial conditions,
 * or the `always` invariants with them, cannot hold together) is an error naming both lines. An
 * unrealizable task is not an error: it is the synthesis verdict.
 *
 * Limits: a formula nests at most synth::kMaxFormulaDepth levels (parentheses, `not`, `->` chains,
 * `and`/`or` chains and groups all count); a task declares at most kMaxPropositions propositions,
 * of which at most kMaxRegions regions. Beyond them the compiler stops with an InputError at the
 * offending word ("formula nested too deeply (limit 1000)", "too many propositions …").
 */
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "rampart/common/error.hpp"
#include "rampart/synth/spec.hpp"

namespace rampart::task {

/** The most propositions (sensors, actions, memory and regions together) a task declares. The
 * contradiction check backtracks over those an invariant mentions, one recursion level each;
 * LTLMoP tasks have tens. */
inline constexpr int kMaxPropositions = 1000;
/** The most steps (formula nodes evaluated or visited) the contradiction check of a task's initial
 * state takes: 10^8, about 2 s. The check is a satisfiability search, exponential in the worst case
 * (a formula whose falsity shows only once all of its propositions are set); the shipped tasks take
 * 8–35 steps, 999 initial values 999, "exactly one region" over 256 regions 66 560. Past the budget
 * the compiler stops with an InputError naming the invariant whose search ran out. */
inline constexpr std::int64_t kMaxContradictionSteps = 100'000'000;
/** The most regions a task declares: "exactly one region at a time" is a formula of R² literals
 * and depth 2R, which must stay within synth::kMaxFormulaDepth. */
inline constexpr int kMaxRegions = 256;

/** What a proposition stands for. */
enum class PropositionKind {
  kSensor,  ///< environment input: something the robot senses
  kAction,  ///< system output the executor carries out with a behaviour
  kMemory,  ///< system output the specification itself sets and resets
  kRegion,  ///< system output: the robot is in this region (exactly one at a time)
};

/** "sensor", "action", "memory", "region". */
const char* PropositionKindName(PropositionKind kind);

/** A declared proposition and where it was declared. */
struct Proposition {
  std::string name;
  PropositionKind kind = PropositionKind::kSensor;
  SourceLocation where;
  int variable = -1;  ///< index into CompiledTask::spec.variables()
};

/** Options of the compiler. */
struct CompileOptions {
  /**
   * Actions no entry of the robot design library can ever satisfy (DESIGN.md: "an action no entry
   * satisfies becomes `always not action` in the specification"); each gets SYS_INIT ¬A and
   * SYS_TRANS ¬A'. The task module does not read libraries (it may only use synth): the caller
   * (the CLI, the planner) asks rampart::library which actions are impossible. Names that are not
   * actions of the task are ignored.
   */
  std::set<std::string> impossible_actions;
};

/** A compiled task: the specification and what its propositions mean. Value type. */
struct CompiledTask {
  synth::Specification spec;
  std::vector<Proposition> propositions;  ///< in declaration order
  std::map<std::string, std::vector<std::string>> groups;
  /** Actions that CompileOptions::impossible_actions forbade. */
  std::vector<std::string> forbidden_actions;
  std::string source;  ///< file name or description

  /** Names of the propositions of one kind, in declaration order. */
  std::vector<std::string> Names(PropositionKind kind) const;
  /** The proposition called @p name, or nullptr. */
  const Proposition* Find(const std::string& name) const;
};

/** Compiles task text; @p source names it in messages. @throws InputError (see the file comment).
 */
CompiledTask CompileTask(const std::string& text, const std::string& source,
                         const CompileOptions& options = {});

/** Reads and compiles a task file. @throws InputError naming the file if it is unreadable. */
CompiledTask LoadTask(const std::filesystem::path& path, const CompileOptions& options = {});

/** Action names a task file declares, without compiling the rest (for callers that must consult the
 * design library before compiling). @throws InputError as LoadTask. */
std::vector<std::string> DeclaredActions(const std::string& text, const std::string& source);

/**
 * The specification in slugs' `.slugsin` format (prefix notation, Boolean variables only), which
 * synth::ParseSlugsin and slugs itself read. @throws InputError if the specification has integer
 * variables (tasks compile to Booleans only).
 */
std::string ToSlugsin(const synth::Specification& spec);

/** The specification in slugs' `.structuredslugs` format (infix, as synth::ToString prints). */
std::string ToStructuredSlugs(const synth::Specification& spec);

/** Damerau-free Levenshtein edit distance, for "did you mean" suggestions. */
int EditDistance(const std::string& a, const std::string& b);

/** The candidate nearest to @p word (edit distance at most max(2, |word| / 3)), or "" if none. */
std::string Nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rampart::task
