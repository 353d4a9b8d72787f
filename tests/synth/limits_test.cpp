// Depth and size limits of the specification readers: every way a formula nests is refused past
// kMaxFormulaDepth with the location, and a formula at the limit survives every later pass
// (validation, printing, BDD encoding, synthesis, destruction).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "rampart/common/error.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/spec.hpp"
#include "rampart/synth/synthesis.hpp"
#include "support/test_support.hpp"

namespace rampart::synth {
namespace {

using ::testing::HasSubstr;

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::string SlugsinError(const std::string& text) {
  return testing::InputErrorOf([&] { ParseSlugsin(text, "t.slugsin"); });
}
std::string StructuredError(const std::string& text) {
  return testing::InputErrorOf([&] { ParseStructuredSlugs(text, "t.structuredslugs"); });
}

const std::string kTooDeep = "formula nested too deeply (limit 1000)";

// Parses, validates, prints, synthesizes and destroys: the passes that recurse over a formula.
void ExpectUsable(const Specification& spec) {
  spec.Validate();
  for (const Property& p : spec.section(Section::kSysTrans)) {
    EXPECT_FALSE(ToString(p.formula, spec).empty());
  }
  const SynthesisResult r = Synthesize(spec);
  EXPECT_TRUE(r.realizable);
}

TEST(SpecLimits, FactoriesRefuseToBuildPastTheLimit) {
  Formula f = Formula::Var(0);
  for (int i = 1; i < kMaxFormulaDepth; ++i) f = Formula::Not(f);
  EXPECT_EQ(f.depth(), kMaxFormulaDepth);
  EXPECT_THROW(Formula::Not(f), FormulaTooDeep);
  EXPECT_THROW(Formula::And(Formula::True(), f), FormulaTooDeep);
  EXPECT_EQ(Formula::And(Formula::True(), Formula::Var(1)).depth(), 2);
  IntExpr e = IntExpr::Const(0);
  for (int i = 1; i < kMaxFormulaDepth; ++i) e = IntExpr::Add(e, IntExpr::Const(1));
  EXPECT_EQ(e.depth(), kMaxFormulaDepth);
  EXPECT_THROW(IntExpr::Add(IntExpr::Const(1), e), FormulaTooDeep);
  EXPECT_THROW(Formula::Compare(CompareOp::kEq, e, IntExpr::Const(1)), FormulaTooDeep);
}

TEST(SlugsinLimits, RefusesDeepPrefixOperatorsAtTheToken) {
  // 300 000 prefix '|' would overflow a recursive reader's stack; the first refused operand is
  // token 1001
  const std::string line = Repeat("| ", 300000) + Repeat("b' ", 300001);
  EXPECT_EQ(SlugsinError("[OUTPUT]\nb\n[SYS_TRANS]\n" + line), "t.slugsin:4:2001: " + kTooDeep);
  EXPECT_EQ(SlugsinError("[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("! ", 300000) + "b'"),
            "t.slugsin:4:2001: " + kTooDeep);
}

TEST(SlugsinLimits, AcceptsAndUsesAFormulaAtTheLimit) {
  // left-nested: 999 operators, 1000 operands, depth 1000
  const Specification left = ParseSlugsin(
      "[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("| ", 999) + Repeat("b' ", 1000), "t.slugsin");
  EXPECT_EQ(left.section(Section::kSysTrans)[0].formula.depth(), kMaxFormulaDepth);
  ExpectUsable(left);
  // right-nested: | b' | b' … b'
  const Specification right =
      ParseSlugsin("[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("| b' ", 999) + "b'", "t.slugsin");
  EXPECT_EQ(right.section(Section::kSysTrans)[0].formula.depth(), kMaxFormulaDepth);
  ExpectUsable(right);
  const Specification nots =
      ParseSlugsin("[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("! ", 999) + "b'", "t.slugsin");
  EXPECT_EQ(nots.section(Section::kSysTrans)[0].formula.depth(), kMaxFormulaDepth);
  ExpectUsable(nots);
}

TEST(SlugsinLimits, BufferEntriesCannotGrowPastTheLimit) {
  // entry i is ! entry i-1: the buffer nests one level of recursion but i+1 levels of formula
  std::string line = "$ 1001 b'";
  for (int i = 0; i < 1000; ++i) line += " ! ? " + std::to_string(i);
  const std::size_t last = line.rfind("! ? 999");
  EXPECT_EQ(SlugsinError("[OUTPUT]\nb\n[SYS_TRANS]\n" + line),
            "t.slugsin:4:" + std::to_string(last + 1) + ": " + kTooDeep);
  std::string ok = "$ 1000 b'";
  for (int i = 0; i < 999; ++i) ok += " ! ? " + std::to_string(i);
  ExpectUsable(ParseSlugsin("[OUTPUT]\nb\n[SYS_TRANS]\n" + ok, "t.slugsin"));
}

TEST(SlugsinLimits, NestedBuffersAreBoundedWithoutDeepeningTheFormula) {
  EXPECT_EQ(SlugsinError("[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("$ 1 ", 2000) + "b'"),
            "t.slugsin:4:4001: " + kTooDeep);
}

TEST(SlugsinLimits, SharedSubformulasAreVisitedOnce) {
  // a DAG of depth 41 that stands for a tree of 2^41 nodes: validation and encoding must follow
  // the sharing, not the tree
  std::string line = "$ 41 b'";
  for (int i = 0; i < 40; ++i) line += " & ? " + std::to_string(i) + " ? " + std::to_string(i);
  const Specification spec = ParseSlugsin("[OUTPUT]\nb\n[SYS_TRANS]\n" + line, "t.slugsin");
  EXPECT_EQ(spec.section(Section::kSysTrans)[0].formula.depth(), 41);
  spec.Validate();
  EXPECT_TRUE(Synthesize(spec).realizable);
}

TEST(SlugsinLimits, RefusesAMillionVariablesAtTheFirstOnePastTheLimit) {
  std::string text = "[INPUT]\n";
  text.reserve(9'000'000);
  for (int i = 0; i < 1'000'000; ++i) text += "v" + std::to_string(i) + "\n";
  EXPECT_EQ(SlugsinError(text),
            "t.slugsin:10002:1: too many variables: 'v10000' would be number 10001 (limit 10000)");
}

TEST(StructuredLimits, RefusesEveryWayAFormulaNests) {
  const std::string head = "[OUTPUT]\nb\nx: 0...3\n[SYS_TRANS]\n";
  // parentheses: level 1001 is reached at the operand (column 1001)
  EXPECT_EQ(StructuredError(head + Repeat("(", 1000) + "b'" + Repeat(")", 1000)),
            "t.structuredslugs:5:1001: " + kTooDeep);
  EXPECT_EQ(StructuredError(head + Repeat("(", 200000) + "b'" + Repeat(")", 200000)),
            "t.structuredslugs:5:1001: " + kTooDeep);
  // prefix negation
  EXPECT_EQ(StructuredError(head + Repeat("!", 300000) + "b'"),
            "t.structuredslugs:5:1001: " + kTooDeep);
  // a left-associative chain: the 1000th '&' would make depth 1001 ("b' & " is 5 characters)
  EXPECT_EQ(StructuredError(head + Repeat("b' & ", 1000) + "b'"),
            "t.structuredslugs:5:4999: " + kTooDeep);
  for (const char* op : {" | ", " ^ ", " -> ", " <-> "}) {
    EXPECT_THAT(StructuredError(head + Repeat(std::string("b'") + op, 100000) + "b'"),
                HasSubstr(": " + kTooDeep))
        << op;
  }
  // next(…) around parentheses, and sums
  EXPECT_THAT(StructuredError(head + "next(" + Repeat("(", 100000) + "b" + Repeat(")", 100001)),
              HasSubstr(kTooDeep));
  EXPECT_THAT(StructuredError(head + "x' = " + Repeat("0 + ", 100000) + "0"), HasSubstr(kTooDeep));
  EXPECT_THAT(StructuredError(head + "x' = " + Repeat("(", 100000) + "0" + Repeat(")", 100000)),
              HasSubstr(kTooDeep));
}

TEST(StructuredLimits, AcceptsAndUsesFormulasAtTheLimit) {
  const std::string head = "[OUTPUT]\nb\nx: 0...3\n[SYS_TRANS]\n";
  // 999 parentheses: 1000 levels of recursion
  ExpectUsable(ParseStructuredSlugs(head + Repeat("(", 999) + "b'" + Repeat(")", 999)));
  // a chain of 1000 operands has depth 1000
  const Specification chain = ParseStructuredSlugs(head + Repeat("b' | ", 999) + "b'");
  EXPECT_EQ(chain.section(Section::kSysTrans)[0].formula.depth(), kMaxFormulaDepth);
  ExpectUsable(chain);
  ExpectUsable(ParseStructuredSlugs(head + Repeat("!", 999) + "b'"));
  // a sum of 998 terms compared with a constant: depth 999 + the comparison
  ExpectUsable(ParseStructuredSlugs(head + "x' = " + Repeat("0 + ", 997) + "0 | b'"));
}

TEST(StructuredLimits, RefusesIntegersPastTheEncodingBitLimit) {
  // each variable 0...2^40 takes 41 bits: the 244th brings the encoding to 10004 bits
  std::string text = "[INPUT]\n";
  for (int i = 0; i < 300; ++i) text += "n" + std::to_string(i) + ": 0...1099511627776\n";
  EXPECT_EQ(StructuredError(text),
            "t.structuredslugs:245:1: too many variables: integer 'n243' (41 bits) would bring "
            "the encoding to 10004 bits (limit 10000)");
}

// A game whose BDDs outgrow SynthesisOptions::max_memory_mb stops with MemoryLimitError, and the
// BDD package is usable again afterwards: the next synthesis in the process gives the right
// verdict.
TEST(MemoryLimit, StopsAGameThatDoesNotFitAndLeavesTheEngineUsable) {
  const Specification big = LoadSpecification(
      testing::SourceDir() / "tests/data/slugs/specs/moving_obstacle_16x16_4glitches.slugsin");
  SynthesisOptions o;
  o.extract_strategy = false;
  o.max_memory_mb = 16;
  try {
    Synthesize(big, o);
    ADD_FAILURE() << "no MemoryLimitError";
  } catch (const MemoryLimitError& e) {
    EXPECT_EQ(e.limit_mb(), 16);
    EXPECT_THAT(e.what(), HasSubstr("memory limit of 16 MiB"));
  }
  const Specification small =
      LoadSpecification(testing::SourceDir() / "tests/data/slugs/specs/unrealizable1.slugsin");
  o.extract_counterstrategy = true;
  const SynthesisResult r = Synthesize(small, o);
  EXPECT_FALSE(r.realizable);
  EXPECT_TRUE(r.counterstrategy.has_value());
  // and without a limit the big game is solved
  o.max_memory_mb = 0;
  o.extract_counterstrategy = false;
  EXPECT_FALSE(Synthesize(big, o).realizable);
}

}  // namespace
}  // namespace rampart::synth
