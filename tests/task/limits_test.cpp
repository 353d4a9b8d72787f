// Depth and size limits of the task compiler: nesting is refused past synth::kMaxFormulaDepth at
// the word that goes too deep, and a task at the limits compiles, exports and synthesizes.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "rampart/common/error.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"
#include "rampart/task/task.hpp"
#include "support/test_support.hpp"

namespace rampart::task {
namespace {

using ::testing::HasSubstr;

std::string Repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { CompileTask(text, "deep.task"); });
}

const std::string kHead = "sensors: s\nactions: a\n";
const std::string kTooDeep = "formula nested too deeply (limit 1000)";

// Compiles, exports in both formats, reads the exports back and synthesizes.
void ExpectUsable(const std::string& text) {
  const CompiledTask t = CompileTask(text, "deep.task");
  const std::string prefix = ToSlugsin(t.spec);
  const std::string infix = ToStructuredSlugs(t.spec);
  EXPECT_NO_THROW(synth::ParseSlugsin(prefix));
  EXPECT_NO_THROW(synth::ParseStructuredSlugs(infix));
  EXPECT_TRUE(synth::Synthesize(t.spec).realizable);
}

TEST(TaskLimits, RefusesDeepParenthesesAtTheParenthesis) {
  // "always " is 7 characters: parenthesis k is at column 7 + k, and level 1001 is reached at the
  // 1001st token of the formula
  EXPECT_EQ(ErrorOf(kHead + "always " + Repeat("(", 200000) + "a" + Repeat(")", 200000)),
            "deep.task:3:1008: " + kTooDeep);
  EXPECT_EQ(ErrorOf(kHead + "always " + Repeat("(", 1000) + "a" + Repeat(")", 1000)),
            "deep.task:3:1008: " + kTooDeep);
}

TEST(TaskLimits, RefusesEveryOtherWayAFormulaNests) {
  // 'not' chains: the operand after 1000 'not's is level 1001 (each "not " is 4 characters)
  EXPECT_EQ(ErrorOf(kHead + "always " + Repeat("not ", 1000) + "a"),
            "deep.task:3:4008: " + kTooDeep);
  EXPECT_EQ(ErrorOf(kHead + "always " + Repeat("! ", 100000) + "a"),
            "deep.task:3:2008: " + kTooDeep);
  // a left-associative chain: the 1000th 'and' (column 6 * 1000 + 4) would build depth 1001
  EXPECT_EQ(ErrorOf(kHead + "always " + Repeat("a and ", 1000) + "a"),
            "deep.task:3:6004: " + kTooDeep);
  for (const char* op : {" or ", " | ", " & ", " <-> ", " -> "}) {
    const std::string error =
        ErrorOf(kHead + "always " + Repeat(std::string("a") + op, 5000) + "a");
    EXPECT_THAT(error, HasSubstr("deep.task:3:")) << op;
    EXPECT_THAT(error, HasSubstr(kTooDeep)) << op;
  }
  // raw formulas and conditions go through the same parser
  EXPECT_THAT(ErrorOf(kHead + "[SYS_TRANS] " + Repeat("(", 5000) + "a'" + Repeat(")", 5000)),
              HasSubstr(kTooDeep));
  EXPECT_THAT(ErrorOf(kHead + "if " + Repeat("(", 5000) + "s" + Repeat(")", 5000) + " then do a"),
              HasSubstr(kTooDeep));
  EXPECT_THAT(ErrorOf(kHead + "memory: m\nm is set on " + Repeat("s or ", 5000) + "s"),
              HasSubstr("deep.task:4:"));
}

TEST(TaskLimits, AcceptsFormulasAtTheLimit) {
  // 999 parentheses: 1000 levels; 999 'not's: depth 1000; 1000 operands: depth 1000
  ExpectUsable(kHead + "always " + Repeat("(", 999) + "a" + Repeat(")", 999));
  ExpectUsable(kHead + "always " + Repeat("not not ", 499) + "not a");
  ExpectUsable(kHead + "always " + Repeat("a and ", 999) + "a");
  ExpectUsable(kHead + "always " + Repeat("(a or ", 499) + "a" + Repeat(")", 499));
}

TEST(TaskLimits, RefusesTooManyPropositionsAndRegions) {
  std::string names;
  for (int i = 0; i <= kMaxPropositions; ++i) names += (i ? ", s" : "s") + std::to_string(i);
  const std::string too_many = "sensors: " + names + "\nactions: a\nvisit a\n";
  EXPECT_EQ(ErrorOf(too_many),
            "deep.task:1:" + std::to_string(too_many.find("s1000") + 1) +
                ": too many propositions: 's1000' would be number 1001 (limit 1000)");
  std::string regions;
  for (int i = 0; i <= kMaxRegions; ++i) regions += (i ? ", r" : "r") + std::to_string(i);
  const std::string too_many_regions = "regions: " + regions + "\nvisit r0\n";
  EXPECT_EQ(ErrorOf(too_many_regions),
            "deep.task:1:" + std::to_string(too_many_regions.find("r256") + 1) +
                ": too many regions: 'r256' would be number 257 (limit 256)");
}

TEST(TaskLimits, CompilesATaskAtTheCountLimits) {
  // 256 regions: "exactly one region" has depth 512 and 2 x 256² literals
  std::string regions;
  for (int i = 0; i < kMaxRegions; ++i) regions += (i ? ", r" : "r") + std::to_string(i);
  const CompiledTask t =
      CompileTask("regions: " + regions + "\nRobot starts in r0\nvisit r255\n", "deep.task");
  EXPECT_EQ(t.Names(PropositionKind::kRegion).size(), static_cast<std::size_t>(kMaxRegions));
  EXPECT_FALSE(ToSlugsin(t.spec).empty());
  // 1000 propositions and an invariant over the last one
  std::string sensors;
  for (int i = 0; i < kMaxPropositions - 1; ++i) sensors += (i ? ", s" : "s") + std::to_string(i);
  const CompiledTask u =
      CompileTask("sensors: " + sensors + "\nactions: a\nalways a\nvisit a\n", "deep.task");
  EXPECT_EQ(u.propositions.size(), static_cast<std::size_t>(kMaxPropositions));
}

std::string Sensors(int n) {
  std::string s = "sensors: ";
  for (int i = 0; i < n; ++i) s += (i ? ", s" : "s") + std::to_string(i);
  return s + "\n";
}

TEST(TaskLimits, ContradictionCheckCostsNothingForPropositionsAFormulaDoesNotMention) {
  // 999 initial values: each is a literal, fixed without a search
  for (const char* values : {"false", "true"}) {
    const CompiledTask t = CompileTask(
        Sensors(999) + "actions: a\nEnv starts with " + values + "\nvisit a\n", "t.task");
    EXPECT_EQ(t.spec.section(synth::Section::kEnvInit).size(), 999u) << values;
  }
  // a contradiction over one action beside 999 sensors (a search over every variable would take
  // 2^999 steps)
  EXPECT_EQ(ErrorOf(Sensors(999) + "actions: a\nEnv starts with false\nalways a and not a\n"),
            "deep.task:4:1: contradiction: 'always a and not a' can never hold");
  EXPECT_EQ(ErrorOf(Sensors(999) + "actions: a\nalways a <-> not a\nEnv starts with true\n"),
            "deep.task:3:1: contradiction: 'always a <-> not a' can never hold");
  // unrelated satisfiable constraints around a contradiction do not multiply its search
  std::string spread = Sensors(998) + "actions: a, b\n";
  for (int i = 0; i + 1 < 998; i += 2)
    spread += "always s" + std::to_string(i) + " or s" + std::to_string(i + 1) + "\n";
  EXPECT_EQ(ErrorOf(spread + "always (a or b) and (not a or b) and (a or not b)\nalways not b\n"),
            "deep.task:503:1: contradiction: 'always not b' cannot hold together with 'always (a "
            "or b) and (not a or b) and (a or not b)' (deep.task:502:1): no initial state "
            "satisfies both");
}

TEST(TaskLimits, ContradictionCheckNamesTheFirstInvariantThatCannotHold) {
  // pairwise consistent, contradictory together
  EXPECT_EQ(ErrorOf("actions: a, b\nalways a or b\nalways not a\nalways not b\n"),
            "deep.task:4:1: contradiction: 'always not b' cannot hold together with the initial "
            "conditions and invariants before it");
  // a formula that cannot hold on its own is named alone, whatever came before it
  EXPECT_EQ(ErrorOf("actions: a\nalways a\nalways not (a -> a)\n"),
            "deep.task:3:1: contradiction: 'always not (a -> a)' can never hold");
  // 256 regions and no start: "exactly one region" is searched over all of them
  std::string regions;
  for (int i = 0; i < kMaxRegions; ++i) regions += (i ? ", r" : "r") + std::to_string(i);
  EXPECT_NO_THROW(CompileTask("regions: " + regions + "\nvisit r255\n", "t.task"));
  EXPECT_EQ(ErrorOf("regions: " + regions +
                    "\nalways not r0\nalways r1 -> r0\nalways r2 or r1\n"
                    "always not r2 or r3\n"),
            "deep.task:1:10: contradiction: 'the robot is in exactly one region' cannot hold "
            "together with the initial conditions and invariants before it");
}

TEST(TaskLimits, ContradictionCheckStopsAtItsBudget) {
  // parity of 40 sensors equivalent to its negation: three-valued evaluation cannot see the
  // contradiction before all 40 are set, so the search would visit 2^40 assignments
  std::string parity = "s0";
  for (int i = 1; i < 40; ++i) parity = "(s" + std::to_string(i) + " <-> " + parity + ")";
  const std::string text =
      Sensors(40) + "actions: a\nvisit a\nalways " + parity + " <-> not " + parity + "\n";
  EXPECT_EQ(
      ErrorOf(text),
      fmt::format("deep.task:4:1: contradiction check: 'always {} <-> not {}' and the initial "
                  "conditions and invariants sharing its propositions take more than "
                  "100000000 steps to check (limit 100000000, task::kMaxContradictionSteps)",
                  parity, parity));
  static_assert(kMaxContradictionSteps == 100'000'000);
}

}  // namespace
}  // namespace rampart::task
