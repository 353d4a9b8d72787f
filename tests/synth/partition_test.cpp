// The engine's speed-ups must not change results: the partitioned transition relations against the
// monolithic products they replace, the word-interleaved variable order, the safety-game shortcut
// the order probe's in-place switch between the two static orders and its work limit, and every
// combination of them on suite specifications (verdicts and checked strategies).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "rampart/synth/check.hpp"
#include "rampart/synth/parse.hpp"
#include "rampart/synth/synthesis.hpp"
#include "support/test_support.hpp"
#include "synth/bdd_internal.hpp"

namespace rampart::synth {
namespace {

using internal::BddManager;
using internal::ConjunctivePartition;

// A random function of a few of the variables 0..n-1 (seeded): a small DNF.
bdd RandomFunction(std::mt19937* rng, int n, int vars) {
  std::uniform_int_distribution<int> var(0, n - 1), coin(0, 1);
  bdd f = bddfalse;
  for (int term = 0; term < 3; ++term) {
    bdd t = bddtrue;
    for (int k = 0; k < vars; ++k) t &= coin(*rng) ? bdd_ithvar(var(*rng)) : bdd_nithvar(var(*rng));
    f |= t;
  }
  return f;
}

TEST(ConjunctivePartition, QuantifiedProductsEqualTheMonolithicOnes) {
  constexpr int kVars = 16;
  BddManager mgr(kVars);
  std::mt19937 rng(7);
  bdd q = bddtrue;
  for (int v = 1; v < kVars; v += 2) q &= bdd_ithvar(v);  // the odd ("next") variables
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<bdd> conjuncts;
    bdd whole = bddtrue;
    for (int k = 0; k < 6; ++k) {
      conjuncts.push_back(!RandomFunction(&rng, kVars, 2));
      whole &= conjuncts.back();
    }
    const bdd t = RandomFunction(&rng, kVars, 4);
    for (int cluster_nodes : {0, 20, 1 << 30}) {
      const ConjunctivePartition dut(conjuncts, q, cluster_nodes);
      EXPECT_TRUE(dut.AndExists(t) == bdd_exist(t & whole, q)) << trial << " " << cluster_nodes;
      EXPECT_TRUE(dut.ImpliesForall(t) == bdd_forall(bdd_imp(whole, t), q))
          << trial << " " << cluster_nodes;
      EXPECT_TRUE(dut.Conjoin(t) == (t & whole));
      const bdd cube = bdd_ithvar(0) & bdd_nithvar(2);
      EXPECT_TRUE(dut.Restrict(cube) == bdd_restrict(whole, cube));
      if (cluster_nodes == 1 << 30) {
        EXPECT_LE(dut.clusters().size(), 1u);
      }
    }
  }
}

TEST(ConjunctivePartition, HandlesNoConjunctsAndFalse) {
  BddManager mgr(4);
  const bdd q = bdd_ithvar(1) & bdd_ithvar(3);
  const bdd t = bdd_ithvar(0) & bdd_ithvar(1);
  const ConjunctivePartition empty({}, q, 100);
  EXPECT_TRUE(empty.AndExists(t) == bdd_ithvar(0));
  EXPECT_TRUE(empty.ImpliesForall(t) == bddfalse);
  const ConjunctivePartition never({bdd_ithvar(2), bddfalse}, q, 100);
  EXPECT_TRUE(never.AndExists(t) == bddfalse);
  EXPECT_TRUE(never.ImpliesForall(t) == bddtrue);
}

TEST(WordInterleavedOrder, InterleavesTheBitsOfComparedIntegers) {
  // a < b compares two 3-bit integers; c stands alone
  const Specification spec = ParseStructuredSlugs(
      "[INPUT]\na: 0...7\nc: 0...7\n[OUTPUT]\nb: 0...7\n[SYS_TRANS]\na < b\nc' = c\n",
      "t.structuredslugs");
  std::vector<int> first_bit;
  int k = 0;
  for (const auto& v : spec.variables()) {
    first_bit.push_back(k);
    k += v.NumBits();
  }
  const std::vector<int> dut = internal::WordInterleavedOrder(spec, first_bit);
  ASSERT_EQ(dut.size(), 9u);
  EXPECT_EQ(std::set<int>(dut.begin(), dut.end()).size(), 9u);
  // a is bits 0..2, c bits 3..5, b bits 6..8: a and b alternate, most significant first
  std::vector<int> ab;
  for (int b : dut) {
    if (b < 3 || b >= 6) ab.push_back(b);
  }
  EXPECT_EQ(ab, (std::vector<int>{2, 8, 1, 7, 0, 6}));
}

TEST(WordInterleavedOrder, RegroupsSlugsBitsIntoWords) {
  // the .slugsin form of two 2-bit integers compared bit by bit: x@0.0.3 x@1 and y@0.0.3 y@1
  const Specification spec = ParseSlugsin(
      "[INPUT]\nx@0.0.3\nx@1\n[OUTPUT]\ny@0.0.3\ny@1\n[SYS_TRANS]\n& ! ^ x@0.0.3 y@0.0.3 ! ^ x@1 "
      "y@1\n",
      "t.slugsin");
  const std::vector<int> dut = internal::WordInterleavedOrder(spec, {0, 1, 2, 3});
  EXPECT_EQ(dut, (std::vector<int>{1, 3, 0, 2}));
}

// Moving every BDD to the other static order keeps each handle's function: the encoded
// transition formulas keep their models and equal their re-encoding in the new order.
TEST(OrderProbe, SwitchingOrdersKeepsFunctions) {
  const Specification spec = LoadSpecification(
      testing::SourceDir() / "tests/data/slugs/specs/moving_obstacle_8x8_0glitches.slugsin");
  internal::SymbolicGame sg(spec, false, true, true);
  ASSERT_TRUE(sg.HasAlternativeOrder());
  ASSERT_EQ(sg.order(), internal::SymbolicGame::Order::kInterleaved);
  std::vector<bdd> fs;
  std::vector<double> models;
  for (const Property& p : spec.section(Section::kSysTrans)) {
    fs.push_back(sg.Encode(p.formula));
    models.push_back(bdd_satcount(fs.back()));
  }
  const bdd z = sg.ToNext(fs.front());
  const std::vector<int> nodes_before = [&] {
    std::vector<int> n;
    for (const bdd& f : fs) n.push_back(bdd_nodecount(f));
    return n;
  }();
  sg.UseOrder(internal::SymbolicGame::Order::kGrouped);
  EXPECT_EQ(sg.order(), internal::SymbolicGame::Order::kGrouped);
  bool some_size_changed = false;
  for (std::size_t k = 0; k < fs.size(); ++k) {
    EXPECT_EQ(bdd_satcount(fs[k]), models[k]) << k;
    // a fresh encoder memoises nothing: the formula is built anew in the grouped order
    internal::FormulaEncoder fresh = sg.EncoderFor(spec);
    EXPECT_TRUE(fresh.Encode(spec.section(Section::kSysTrans)[k].formula) == fs[k]) << k;
    some_size_changed |= bdd_nodecount(fs[k]) != nodes_before[k];
  }
  EXPECT_TRUE(some_size_changed);           // the two orders differ on this spec's comparisons
  EXPECT_TRUE(sg.ToNext(fs.front()) == z);  // renaming pairs follow the reordering
  sg.UseOrder(internal::SymbolicGame::Order::kInterleaved);
  for (std::size_t k = 0; k < fs.size(); ++k) EXPECT_EQ(bdd_nodecount(fs[k]), nodes_before[k]) << k;
}

TEST(OrderProbe, WorkLimitStopsBetweenOperations) {
  BddManager mgr(8);
  internal::SetWorkLimit(BddManager::NodesProduced());
  EXPECT_NO_THROW(internal::CheckWorkLimit());  // nothing produced since
  const bdd f = bdd_ithvar(0) & bdd_ithvar(3) & bdd_nithvar(5);
  EXPECT_GT(bdd_nodecount(f), 0);
  EXPECT_THROW(internal::CheckWorkLimit(), internal::WorkLimitReached);
  const ConjunctivePartition part({bdd_ithvar(1) | bdd_ithvar(2)}, bdd_ithvar(1), 100);
  EXPECT_THROW(part.AndExists(f), internal::WorkLimitReached);
  internal::SetWorkLimit(0);
  EXPECT_NO_THROW(internal::CheckWorkLimit());
  EXPECT_TRUE(part.AndExists(f) == (f & bdd_exist(bdd_ithvar(1) | bdd_ithvar(2), bdd_ithvar(1))));
}

TEST(NodeTable, GrowsOnlyWhenACollectionFreesTooLittle) {
  using internal::GrowthTarget;
  // early on: a collection that freed more than half of the table needs no growth, else ×4
  EXPECT_EQ(GrowthTarget(65536, 40000, false, 0), 0);
  EXPECT_EQ(GrowthTarget(65536, 30000, false, 0), 4 * 65536);
  // late: one that freed up to three quarters grows too, ×4 and not straight to the cap
  EXPECT_EQ(GrowthTarget(262144, 150000, false, 0), 0);
  EXPECT_EQ(GrowthTarget(262144, 150000, true, 0), 4 * 262144);
  // one that freed nearly all of it does not, however late
  EXPECT_EQ(GrowthTarget(1 << 20, 960000, true, 0), 0);
  // ×4 up to 4 M nodes
  EXPECT_EQ(GrowthTarget(2 << 20, 0, true, 0), 4 << 20);
  // from there only late, by 4 M nodes a step, under the same three quarters, up to 16 M nodes
  EXPECT_EQ(GrowthTarget(4 << 20, 0, false, 0), 0);
  EXPECT_EQ(GrowthTarget((4 << 20) - 1000, 0, false, 0), 0);  // BuDDy's prime a little under it
  EXPECT_EQ(GrowthTarget(4 << 20, 2 << 20, true, 0), 8 << 20);
  EXPECT_EQ(GrowthTarget((4 << 20) - 1000, 0, true, 0), (8 << 20) - 1000);
  EXPECT_EQ(GrowthTarget(4 << 20, 7 << 19, true, 0), 0);  // freed seven eighths
  EXPECT_EQ(GrowthTarget(12 << 20, 0, true, 0), 16 << 20);
  EXPECT_EQ(GrowthTarget(16 << 20, 0, true, 0), 0);  // BuDDy's own rule from there
  EXPECT_EQ(GrowthTarget((16 << 20) - 1000, 0, true, 0), 0);
  EXPECT_EQ(GrowthTarget(4 << 20, 0, true, 6 << 20), 6 << 20);
  // and up to the memory bound
  EXPECT_EQ(GrowthTarget(1 << 20, 0, true, 1500000), 1500000);
  EXPECT_EQ(GrowthTarget(1500000, 0, true, 1500000), 0);
}

// Suite specs that are fast under every combination of the techniques.
const char* const kSpecs[] = {
    "simple_safety_example.slugsin",
    "firefighting.slugsin",
    "two_customer_waiter.slugsin",
    "baby_network.slugsin",
    "moving_obstacle_8x8_0glitches.slugsin",
    "factory_assembly_3x3_1_1errors.slugsin",
    "factory_assembly_5x3_1_4errors.slugsin",
};

TEST(Techniques, DoNotChangeVerdictsOrBreakStrategies) {
  for (const char* name : kSpecs) {
    const Specification spec =
        LoadSpecification(testing::SourceDir() / "tests/data/slugs/specs" / name);
    SynthesisOptions plain;
    plain.cluster_nodes = 1 << 30;
    plain.safety_shortcut = false;
    plain.interleave_words = false;
    plain.order_probe_nodes = 0;
    plain.extract_strategy = false;
    const bool expected = Synthesize(spec, plain).realizable;
    // the defaults; monolithic relations; no safety shortcut; every conjunct alone in declared
    // bit order; the order probe from the first cox on (then at doubling thresholds), from either
    // order, in the general loop and in the safety shortcut; the safety game in one fixpoint
    // instead of level by level of its non-decreasing word
    for (int variant = 0; variant < 8; ++variant) {
      SynthesisOptions o;
      if (variant == 1) o.cluster_nodes = 1 << 30;
      if (variant == 2) o.safety_shortcut = false;
      if (variant == 3) {
        o.cluster_nodes = 0;
        o.interleave_words = false;
      }
      if (variant >= 4) o.order_probe_nodes = 1;
      if (variant == 5) o.interleave_words = true;
      if (variant == 6) o.safety_shortcut = false;
      if (variant == 7) o.monotone_levels = false;
      o.extract_strategy = true;
      o.extract_counterstrategy = true;
      const SynthesisResult dut = Synthesize(spec, o);
      ASSERT_EQ(dut.realizable, expected) << name << " variant " << variant;
      const std::string spec_name = name;
      // factory_assembly's error counter (0...4: 3 bits) never decreases; the other specs have
      // no such word of 2 bits or more
      const bool counted = spec_name == "factory_assembly_5x3_1_4errors.slugsin";
      EXPECT_EQ(dut.stats.monotone_levels > 0,
                counted && variant != 2 && variant != 6 && variant != 7)
          << name << " variant " << variant;
      if (variant >= 4 &&
          (spec_name.rfind("moving", 0) == 0 || spec_name.rfind("factory", 0) == 0)) {
        EXPECT_GT(dut.stats.order_probes, 0) << name << " variant " << variant;
      }
      const CheckReport report =
          dut.realizable ? CheckStrategy(spec, *dut.strategy, o.semantics)
                         : CheckCounterStrategy(spec, *dut.counterstrategy, o.semantics);
      EXPECT_TRUE(report.ok()) << name << " variant " << variant << ": " << report.ToString();
    }
    // the verdict alone, with early termination (which the counter-strategy turns off)
    SynthesisOptions verdict_only;
    verdict_only.extract_strategy = false;
    EXPECT_EQ(Synthesize(spec, verdict_only).realizable, expected) << name;
  }
}

}  // namespace
}  // namespace rampart::synth
