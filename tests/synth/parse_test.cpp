// Parsers of both slugs formats: what they accept, and the errors they give (with line and column).
#include "rampart/synth/parse.hpp"

#include <gtest/gtest.h>

#include "rampart/common/error.hpp"
#include "rampart/synth/spec.hpp"
#include "support/test_support.hpp"

namespace rampart::synth {
namespace {

std::string ErrorOf(const std::function<void()>& f) { return testing::InputErrorOf(f); }

std::string SlugsinError(const std::string& text) {
  return ErrorOf([&] { ParseSlugsin(text, "t.slugsin"); });
}
std::string StructuredError(const std::string& text) {
  return ErrorOf([&] { ParseStructuredSlugs(text, "t.structuredslugs"); });
}

TEST(ParseSlugsin, ReadsSectionsVariablesAndFormulas) {
  const Specification dut = ParseSlugsin(
      "# comment\n[INPUT]\na\n\n[OUTPUT]\nb\nc\n[ENV_INIT]\n! a\n[SYS_TRANS]\n| ! a "
      "b'\n[SYS_LIVENESS]\n^ b c\n",
      "t.slugsin");
  ASSERT_EQ(dut.variables().size(), 3u);
  EXPECT_EQ(dut.variable(0).owner, Player::kEnvironment);
  EXPECT_EQ(dut.variable(2).owner, Player::kSystem);
  ASSERT_EQ(dut.section(Section::kSysTrans).size(), 1u);
  const Property& p = dut.section(Section::kSysTrans)[0];
  EXPECT_EQ(p.where.line, 11);
  EXPECT_EQ(p.text, "| ! a b'");
  EXPECT_EQ(ToString(p.formula, dut), "!a | b'");
  EXPECT_EQ(ToString(dut.section(Section::kSysLiveness)[0].formula, dut), "b ^ c");
}

TEST(ParseSlugsin, BuffersShareSubformulasAndStandForTheLastEntry) {
  // $ 3 a ? 0-negated ... : the value is the last entry; ? i refers to entries of the innermost
  // buffer
  const Specification dut =
      ParseSlugsin("[INPUT]\na\nb\n[ENV_INIT]\n$ 3 & a b ! ? 0 | ? 0 ? 1\n", "t.slugsin");
  const Formula& f = dut.section(Section::kEnvInit)[0].formula;
  EXPECT_EQ(ToString(f, dut), "a & b | !(a & b)");
  ASSERT_EQ(f.kind(), Formula::Kind::kOr);
  EXPECT_EQ(f.lhs().id(), f.rhs().lhs().id()) << "a buffer entry is shared, not copied";
}

TEST(ParseSlugsin, NestedBuffersReferToTheInnermost) {
  const Specification dut =
      ParseSlugsin("[INPUT]\na\nb\n[ENV_INIT]\n$ 2 a & ? 0 $ 2 b ? 0\n", "t.slugsin");
  EXPECT_EQ(ToString(dut.section(Section::kEnvInit)[0].formula, dut), "a & b");
}

TEST(ParseSlugsin, RejectsBadInputWithLineAndColumn) {
  EXPECT_EQ(SlugsinError(""),
            "t.slugsin:1:1: empty specification: no section, variable or formula");
  EXPECT_EQ(SlugsinError("# only a comment\n\n"),
            "t.slugsin:1:1: empty specification: no section, variable or formula");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[OUTPUT]\na\n"),
            "t.slugsin:4:1: variable 'a' is declared twice (first at t.slugsin:2:1)");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[ENV_INIT]\n& a b\n"),
            "t.slugsin:4:5: undeclared variable 'b'");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[ENV_INIT]\n a'\n"),
            "t.slugsin:4:2: the next value a' of input 'a' is not allowed in [ENV_INIT]");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\nb\n"),
            "t.slugsin:6:1: output 'b' is not allowed in [ENV_INIT] (only inputs are)");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[OUTPUT]\nb\n[ENV_TRANS]\n| a b'\n"),
            "t.slugsin:6:5: the next value b' of output 'b' is not allowed in [ENV_TRANS]");
  EXPECT_EQ(
      SlugsinError("[INPUTS]\na\n"),
      "t.slugsin:1:1: unknown section '[INPUTS]': expected one of [INPUT] [OUTPUT] [ENV_INIT] "
      "[SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] [SYS_LIVENESS]");
  EXPECT_EQ(SlugsinError("a\n"),
            "t.slugsin:1:1: a line outside any section: the file must start with a section such as "
            "[INPUT]");
  EXPECT_EQ(
      SlugsinError("[INPUT]\na\n[ENV_INIT]\n& a\n"),
      "t.slugsin:4:4: premature end of formula: expected an operator, a constant or a variable");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[ENV_INIT]\na a\n"),
            "t.slugsin:4:3: stray token 'a' after a complete prefix formula");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[ENV_INIT]\n? 0\n"),
            "t.slugsin:4:1: '?' outside a '$' buffer");
  EXPECT_EQ(
      SlugsinError("[INPUT]\na\n[ENV_INIT]\n$ 2 a ? 1\n"),
      "t.slugsin:4:9: '? 1' refers to an entry of the '$' buffer that is not defined yet (entries "
      "0..0 are)");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[ENV_INIT]\n$ x a\n"),
            "t.slugsin:4:3: '$' must be followed by a positive buffer size, got 'x'");
  EXPECT_EQ(SlugsinError("[INPUT]\na\n[ENV_INIT]\n$ 0 a\n"),
            "t.slugsin:4:3: '$' must be followed by a positive buffer size, got '0'");
  EXPECT_EQ(SlugsinError("[INPUT]\na b\n"),
            "t.slugsin:2:2: a variable declaration is one name per line, got 'a b'");
}

TEST(ParseStructured, ReadsIntegersPrecedenceAndNext) {
  const Specification dut = ParseStructuredSlugs(
      "[INPUT]\nx: 0...5\nd\n[OUTPUT]\ny:2...9\n[SYS_TRANS]\nd & !d' | x' + 1 <= y -> next(d | y = "
      "3)\n"
      "[SYS_LIVENESS]\nX(y) != 4\n",
      "t.structuredslugs");
  ASSERT_EQ(dut.variables().size(), 3u);
  EXPECT_EQ(dut.variable(0).kind, Variable::Kind::kInteger);
  EXPECT_EQ(dut.variable(0).NumBits(), 3);
  EXPECT_EQ(dut.variable(2).lo, 2);
  EXPECT_EQ(dut.variable(2).BitNames(), (std::vector<std::string>{"y@0.2.9", "y@1", "y@2"}));
  EXPECT_EQ(ToString(dut.section(Section::kSysTrans)[0].formula, dut),
            "d & !d' | x'+1 <= y -> d' | y' = 3");
  EXPECT_EQ(ToString(dut.section(Section::kSysLiveness)[0].formula, dut), "y' != 4");
}

TEST(ParseStructured, PassesPrefixLinesThroughLikeSlugsCompiler) {
  const Specification dut =
      ParseStructuredSlugs("[INPUT]\na\nb\n[ENV_TRANS]\n| ! a ! b'\n", "t.structuredslugs");
  EXPECT_EQ(ToString(dut.section(Section::kEnvTrans)[0].formula, dut), "!a | !b'");
}

TEST(ParseStructured, ZeroWidthIntegersAreConstants) {
  const Specification dut = ParseStructuredSlugs("[INPUT]\ng: 0...0\n[ENV_TRANS]\ng' >= g\n", "t");
  EXPECT_EQ(dut.variable(0).NumBits(), 0);
  EXPECT_TRUE(dut.variable(0).BitNames().empty());
}

TEST(ParseStructured, RejectsBadInputWithLineAndColumn) {
  EXPECT_EQ(StructuredError("[INPUT]\nx: 0...3\n[ENV_INIT]\nx = 7\n"),
            "t.structuredslugs:4:5: 7 is out of the range 0...3 of 'x'");
  EXPECT_EQ(StructuredError("[INPUT]\nx: 5...3\n"),
            "t.structuredslugs:2:1: integer variable 'x': empty range 5...3 (lo must be <= hi)");
  EXPECT_EQ(StructuredError("[INPUT]\nx: 0..3\n"),
            "t.structuredslugs:2:3: integer declaration must read 'name: lo...hi', got 'x: 0..3'");
  EXPECT_EQ(StructuredError("[INPUT]\na\n[ENV_INIT]\n(a & a\n"),
            "t.structuredslugs:4:1: unbalanced '(': no matching ')'");
  EXPECT_EQ(StructuredError("[INPUT]\na\n[ENV_INIT]\na & a)\n"),
            "t.structuredslugs:4:6: unbalanced ')': no matching opening parenthesis");
  EXPECT_EQ(StructuredError("[INPUT]\na\n[ENV_INIT]\nnext(a)\n"),
            "t.structuredslugs:4:1: next(...) is not allowed in [ENV_INIT]");
  EXPECT_EQ(StructuredError("[INPUT]\na\n[ENV_INIT]\na'\n"),
            "t.structuredslugs:4:1: the next value a' of input 'a' is not allowed in [ENV_INIT]");
  EXPECT_EQ(StructuredError("[INPUT]\na\n[SYS_TRANS]\na & q\n"),
            "t.structuredslugs:4:5: undeclared variable 'q'");
  EXPECT_EQ(
      StructuredError("[INPUT]\na\n[SYS_TRANS]\nnext(a')\n"),
      "t.structuredslugs:4:6: 'a'' is primed inside next(...): a value cannot be two steps ahead");
  EXPECT_EQ(
      StructuredError("[INPUT]\na\n[SYS_LIVENESS]\n[]<> a\n"),
      "t.structuredslugs:4:1: temporal operator '[]' is not allowed inside a GR(1) formula (the "
      "section says whether it is initial, safety or liveness)");
  EXPECT_EQ(
      StructuredError("[INPUT]\nx: 0...3\n[SYS_TRANS]\nx' - 1 = x\n"),
      "t.structuredslugs:4:4: subtraction is not supported (slugs does not support it either)");
  EXPECT_EQ(
      StructuredError("[INPUT]\nx: 0...3\n[OUTPUT]\nx\n"),
      "t.structuredslugs:4:1: variable 'x' is declared twice (first at t.structuredslugs:2:1)");
  EXPECT_EQ(StructuredError("[INPUT]\na\n[SYS_TRANS]\na $ a\n"),
            "t.structuredslugs:4:3: unexpected character '$'");
  EXPECT_EQ(StructuredError(""),
            "t.structuredslugs:1:1: empty specification: no section, variable or formula");
}

TEST(Specification, ValidatesFormulasBuiltInCode) {
  Specification dut;
  const int door = dut.AddBoolean("door", Player::kEnvironment);
  const int room = dut.AddInteger("room", Player::kSystem, 0, 4);
  dut.Add(Section::kSysTrans,
          Formula::Implies(
              Formula::Var(door),
              Formula::Compare(CompareOp::kEq, IntExpr::Var(room, true), IntExpr::Const(2))));
  EXPECT_NO_THROW(dut.Validate());
  EXPECT_EQ(dut.section(Section::kSysTrans)[0].text, "door -> room' = 2");
  dut.Add(Section::kEnvTrans,
          Formula::Compare(CompareOp::kEq, IntExpr::Var(room, true), IntExpr::Const(1)));
  EXPECT_EQ(
      ErrorOf([&] { dut.Validate(); }),
      "[ENV_TRANS] room' = 1: the next value room' of output 'room' is not allowed in [ENV_TRANS]");
  EXPECT_EQ(ErrorOf([&] { dut.AddBoolean("door", Player::kSystem); }),
            "variable 'door' is declared twice");
}

}  // namespace
}  // namespace rampart::synth
