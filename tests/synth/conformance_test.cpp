// The slugs conformance suite (tests/data/slugs): every .structuredslugs encodes exactly like the
// .slugsin slugs' compiler made of it, and rampart gives slugs' recorded verdict, with strategies
// and counter-strategies that pass the independent checker.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "rampart/synth/check.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"
#include "support/test_support.hpp"
#include "synth/bdd_internal.hpp"

namespace rampart::synth {
namespace {

struct Row {
  std::string slugsin, structured, verdict, from, seconds;
};

std::filesystem::path SuiteDir() { return testing::SourceDir() / "tests/data/slugs"; }

std::vector<Row> ReadExpected() {
  std::ifstream in(SuiteDir() / "expected.tsv");
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    Row r;
    std::getline(ls, r.slugsin, '\t');
    std::getline(ls, r.structured, '\t');
    std::getline(ls, r.verdict, '\t');
    std::getline(ls, r.from, '\t');
    std::getline(ls, r.seconds, '\t');
    rows.push_back(r);
  }
  return rows;
}

TEST(SlugsSuite, ListsSixtySixSpecifications) { EXPECT_EQ(ReadExpected().size(), 66u); }

// Same encoding bits in the same order, and the same BDD for every section (integer range limits
// included) and every liveness formula.
TEST(SlugsSuite, EveryStructuredSpecEncodesLikeItsSlugsin) {
  int compared = 0;
  for (const Row& r : ReadExpected()) {
    if (r.structured == "-") continue;
    SCOPED_TRACE(r.structured);
    const Specification structured = LoadSpecification(SuiteDir() / "specs" / r.structured);
    const Specification slugsin = LoadSpecification(SuiteDir() / "specs" / r.slugsin);
    const auto sb = EncodingBits(structured), pb = EncodingBits(slugsin);
    ASSERT_EQ(sb.size(), pb.size());
    for (std::size_t b = 0; b < sb.size(); ++b) {
      EXPECT_EQ(sb[b].name, pb[b].name);
      EXPECT_EQ(sb[b].owner, pb[b].owner) << sb[b].name;
    }
    internal::SymbolicGame game(slugsin);
    internal::FormulaEncoder other = game.EncoderFor(structured);
    // slugs' compiler translates line by line and appends the range limits to INIT and TRANS:
    // compare line by line (the conjunction of a whole section can be exponential in declaration
    // order), then the appended lines with our implicit limits
    struct {
      Section section;
      Player owner;
      bool next;
    } const safety[] = {{Section::kEnvInit, Player::kEnvironment, false},
                        {Section::kSysInit, Player::kSystem, false},
                        {Section::kEnvTrans, Player::kEnvironment, true},
                        {Section::kSysTrans, Player::kSystem, true}};
    for (const auto& s : safety) {
      const auto& expected = slugsin.section(s.section);
      const auto& actual = structured.section(s.section);
      ASSERT_GE(expected.size(), actual.size()) << SectionName(s.section);
      for (std::size_t i = 0; i < actual.size(); ++i) {
        EXPECT_TRUE(game.Encode(expected[i].formula) == other.Encode(actual[i].formula))
            << SectionName(s.section) << " line " << actual[i].where.line << ": " << actual[i].text;
      }
      bdd limits = bddtrue;
      for (std::size_t i = actual.size(); i < expected.size(); ++i)
        limits &= game.Encode(expected[i].formula);
      EXPECT_TRUE(limits == other.RangeLimits(s.owner, s.next))
          << SectionName(s.section) << " range limits";
    }
    for (Section s : {Section::kEnvLiveness, Section::kSysLiveness}) {
      ASSERT_EQ(slugsin.section(s).size(), structured.section(s).size()) << SectionName(s);
      for (std::size_t i = 0; i < slugsin.section(s).size(); ++i) {
        EXPECT_TRUE(game.Encode(slugsin.section(s)[i].formula) ==
                    other.Encode(structured.section(s)[i].formula))
            << SectionName(s) << " " << i << ": " << structured.section(s)[i].text;
      }
    }
    ++compared;
  }
  EXPECT_EQ(compared, 53);
}

TEST(SlugsSuite, EverySpecificationParses) {
  for (const Row& r : ReadExpected()) {
    SCOPED_TRACE(r.slugsin);
    const Specification s = LoadSpecification(SuiteDir() / "specs" / r.slugsin);
    EXPECT_FALSE(s.variables().empty());
  }
}

// Specs that take rampart more than a few seconds run in bench/synth_bench.cpp instead.
const std::set<std::string>& Slow() {
  // clang-format off
  static const std::set<std::string> slow = {
      "cinderella_stepmother_n6c1_14_by_5.slugsin",
      "cinderella_stepmother_n6c1_29_by_10.slugsin",
      "cinderella_stepmother_n7c1_33_by_10.slugsin",
      "factory_assembly_5x5_2_10errors.slugsin",
      "factory_assembly_5x5_2_11errors.slugsin",
      "factory_assembly_5x6_2_0errors.slugsin",
      "factory_assembly_7x5_2_10errors.slugsin",
      "factory_assembly_7x5_2_11errors.slugsin",
      "moving_obstacle_128x128_59glitches.slugsin",
      "moving_obstacle_128x128_60glitches.slugsin",
      "moving_obstacle_24x24_8glitches.slugsin",
      "moving_obstacle_32x32_11glitches.slugsin",
      "moving_obstacle_32x32_12glitches.slugsin",
      "moving_obstacle_48x48_19glitches.slugsin",
      "moving_obstacle_48x48_20glitches.slugsin",
      "moving_obstacle_64x64_27glitches.slugsin",
      "moving_obstacle_64x64_28glitches.slugsin",
      "moving_obstacle_96x96_43glitches.slugsin",
      "moving_obstacle_96x96_44glitches.slugsin",
  };
  // clang-format on
  return slow;
}

// Specs whose explicit strategies have 10^5+ transitions: verdict only here (extraction is timed in
// the benchmark).
const std::set<std::string>& VerdictOnly() {
  static const std::set<std::string> big = {
      "cinderella_stepmother_n5c2_6_by_4.slugsin",
      "cinderella_stepmother_n5c2_7_by_4.slugsin",
      "moving_obstacle_16x16_3glitches.slugsin",
      "moving_obstacle_16x16_4glitches.slugsin",
      "cinderella_stepmother_n6c3_10_by_6.slugsin",
      "cinderella_stepmother_n6c3_11_by_6.slugsin",
      "factory_assembly_5x3_1_4errors.slugsin",
      "factory_assembly_5x3_1_5errors.slugsin",
      "factory_assembly_5x4_1_0errors.slugsin",
      // fast since the partitioned relations and the interleaved order (docs/PERFORMANCE.md)
      "cinderella_stepmother_n5c3_12_by_9.slugsin",
      "cinderella_stepmother_n5c3_13_by_9.slugsin",
      "cinderella_stepmother_n6c1_15_by_5.slugsin",
      "cinderella_stepmother_n6c2_13_by_6.slugsin",
      "cinderella_stepmother_n6c2_14_by_6.slugsin",
      "factory_assembly_5x5_2_0errors.slugsin",
      "factory_assembly_5x5_2_1errors.slugsin",
      "factory_assembly_7x3_1_0errors.slugsin",
      "factory_assembly_7x5_2_0errors.slugsin",
      "moving_obstacle_24x24_7glitches.slugsin",
      // a verdict rampart found (expected.tsv: `rampart`); the strategy of 174 172 states passes
      // the checker, which takes over a minute on it (docs/PERFORMANCE.md)
      "EvasionOnGrid_basicEvasion.slugsin",
  };
  return big;
}

// A verdict no other engine gave (`rampart` in expected.tsv) stays under test: its spec is not left
// to the benchmark.
TEST(SlugsSuite, EveryVerdictRampartFoundIsChecked) {
  int found = 0;
  for (const Row& r : ReadExpected()) {
    if (r.from != "rampart") continue;
    SCOPED_TRACE(r.slugsin);
    ++found;
    EXPECT_TRUE(r.verdict == "realizable" || r.verdict == "unrealizable");
    EXPECT_EQ(Slow().count(r.slugsin), 0u);
  }
  EXPECT_GE(found, 1);
}

void PrintTo(const Row& r, std::ostream* os) { *os << r.slugsin; }

class SuiteSpec : public ::testing::TestWithParam<Row> {};

TEST_P(SuiteSpec, GivesSlugsVerdictWithCheckedStrategies) {
  const Row& r = GetParam();
  if (r.verdict == "unknown") GTEST_SKIP() << "nobody knows the verdict";
  if (Slow().count(r.slugsin)) GTEST_SKIP() << "slow: run by bench_synth";
  const Specification spec = LoadSpecification(SuiteDir() / "specs" / r.slugsin);
  SynthesisOptions o;
  const bool extract = !VerdictOnly().count(r.slugsin);
  o.extract_strategy = extract;
  o.extract_counterstrategy = extract;
  const SynthesisResult dut = Synthesize(spec, o);
  EXPECT_EQ(dut.realizable ? "realizable" : "unrealizable", r.verdict);
  if (!extract) return;
  if (dut.realizable) {
    ASSERT_TRUE(dut.strategy.has_value());
    const CheckReport report = CheckStrategy(spec, *dut.strategy, o.semantics);
    EXPECT_TRUE(report.ok()) << report.ToString();
    EXPECT_TRUE(report.notes.empty()) << report.ToString();
  } else {
    ASSERT_TRUE(dut.counterstrategy.has_value());
    const CheckReport report = CheckCounterStrategy(spec, *dut.counterstrategy, o.semantics);
    EXPECT_TRUE(report.ok()) << report.ToString();
  }
  // LTLMoP's semantics: whatever the verdict, what is extracted must pass the checker
  o.semantics = InitSemantics::kRobotics;
  const SynthesisResult robotics = Synthesize(spec, o);
  if (robotics.realizable) {
    const CheckReport report = CheckStrategy(spec, *robotics.strategy, o.semantics);
    EXPECT_TRUE(report.ok()) << report.ToString();
  } else {
    const CheckReport report = CheckCounterStrategy(spec, *robotics.counterstrategy, o.semantics);
    EXPECT_TRUE(report.ok()) << report.ToString();
  }
}

TEST_P(SuiteSpec, StructuredVersionGivesTheSameVerdict) {
  const Row& r = GetParam();
  if (r.structured == "-" || r.verdict == "unknown") GTEST_SKIP();
  if (Slow().count(r.slugsin)) GTEST_SKIP() << "slow: run by bench_synth";
  SynthesisOptions o;
  o.extract_strategy = false;
  const SynthesisResult dut = Synthesize(LoadSpecification(SuiteDir() / "specs" / r.structured), o);
  EXPECT_EQ(dut.realizable ? "realizable" : "unrealizable", r.verdict);
}

std::string RowName(const ::testing::TestParamInfo<Row>& info) {
  std::string n = info.param.slugsin.substr(0, info.param.slugsin.size() - 8);
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Slugs, SuiteSpec, ::testing::ValuesIn(ReadExpected()), RowName);

}  // namespace
}  // namespace rampart::synth
