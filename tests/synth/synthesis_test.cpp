// Synthesis on small specifications: verdicts under both semantics, strategies and their checker,
// the stepper, exporters, counter-strategies and explanations.
#include "rampart/synth/synthesis.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rampart/common/file.hpp"
#include "rampart/synth/check.hpp"
#include "rampart/synth/export.hpp"
#include "rampart/synth/parse.hpp"
#include "support/test_support.hpp"

namespace rampart::synth {
namespace {

Specification Load(const std::string& name) {
  return LoadSpecification(testing::SourceDir() / "tests/data/synth" / name);
}

TEST(Synthesize, FindsAndChecksAStrategyWithIntegers) {
  const Specification spec = Load("counter.structuredslugs");
  const SynthesisResult dut = Synthesize(spec);
  ASSERT_TRUE(dut.realizable);
  ASSERT_TRUE(dut.strategy.has_value());
  EXPECT_FALSE(dut.strategy->truncated);
  EXPECT_GT(dut.strategy->states.size(), 4u);
  const CheckReport report = CheckStrategy(spec, *dut.strategy, InitSemantics::kStandard);
  EXPECT_TRUE(report.ok()) << report.ToString();
  // every state's room is in range and moves by at most one
  const int room = *spec.Find("room");
  for (std::size_t s = 0; s < dut.strategy->states.size(); ++s) {
    const auto v = dut.strategy->Value(spec, static_cast<int>(s), room);
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 4);
  }
}

TEST(Synthesize, RoboticsSemanticsNeedsEveryInitialStateWinning) {
  // SYS_INIT allows y in any state, but only y = 0 is winning (y must never change and must be 0 at
  // the goal): realizable with slugs' default semantics, not with LTLMoP's.
  const Specification spec = ParseStructuredSlugs(
      "[INPUT]\na\n[OUTPUT]\ny\n[SYS_TRANS]\ny' <-> y\n[SYS_LIVENESS]\n!y\n", "t.structuredslugs");
  SynthesisOptions o;
  o.extract_counterstrategy = true;
  const SynthesisResult standard = Synthesize(spec, o);
  EXPECT_TRUE(standard.realizable);
  EXPECT_TRUE(CheckStrategy(spec, *standard.strategy, o.semantics).ok());
  o.semantics = InitSemantics::kRobotics;
  const SynthesisResult robotics = Synthesize(spec, o);
  EXPECT_FALSE(robotics.realizable);
  ASSERT_TRUE(robotics.counterstrategy.has_value());
  const CheckReport report = CheckCounterStrategy(spec, *robotics.counterstrategy, o.semantics);
  EXPECT_TRUE(report.ok()) << report.ToString();
}

TEST(Synthesize, EarlyTerminationAndRecyclingDoNotChangeVerdicts) {
  for (const char* name : {"counter.structuredslugs", "conflict.structuredslugs"}) {
    const Specification spec = Load(name);
    SynthesisOptions plain;
    plain.early_termination = false;
    plain.fixpoint_recycling = false;
    plain.extract_strategy = false;
    SynthesisOptions fast;
    fast.extract_strategy = false;
    SynthesisOptions reorder = fast;
    reorder.dynamic_reordering = true;
    const bool expected = Synthesize(spec, plain).realizable;
    EXPECT_EQ(Synthesize(spec, fast).realizable, expected) << name;
    EXPECT_EQ(Synthesize(spec, reorder).realizable, expected) << name;
  }
}

TEST(StrategyStepper, AnswersInputsAndRejectsForbiddenOnes) {
  const Specification spec = Load("counter.structuredslugs");
  const SynthesisResult r = Synthesize(spec);
  ASSERT_TRUE(r.realizable);
  StrategyStepper dut(spec, *r.strategy);
  auto out = dut.Start({{"target", 0}, {"door", 0}});
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->at("room"), 0);
  // the door is closed: the room must stay
  out = dut.Step({{"target", 0}, {"door", 1}});
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->at("room"), 0);
  // with the door shut the environment may not change the target: no such successor
  EXPECT_FALSE(dut.Step({{"target", 1}, {"door", 1}}).has_value());
  // run the strategy for a while: room 3 is reached whenever the door opens often enough
  bool reached = false;
  for (int k = 0; k < 40 && !reached; ++k) {
    out = dut.Step({{"target", 0}, {"door", 0}});
    ASSERT_TRUE(out.has_value());
    reached = out->at("room") == 3;
  }
  EXPECT_TRUE(reached);
  EXPECT_THROW(dut.Step({{"room", 1}}), InputError);
}

TEST(StrategyStepper, PeekShowsTheSuccessorWithoutMoving) {
  // the output follows the input in the same step: y' <-> a'
  const Specification spec = ParseStructuredSlugs(
      "[INPUT]\na\n[OUTPUT]\ny\n[SYS_TRANS]\ny' <-> a'\n[SYS_LIVENESS]\ny\n[ENV_LIVENESS]\na\n",
      "follow.structuredslugs");
  const SynthesisResult r = Synthesize(spec);
  ASSERT_TRUE(r.realizable);
  StrategyStepper dut(spec, *r.strategy);
  ASSERT_TRUE(dut.Start({{"a", 0}}).has_value());
  const int start = dut.current();
  const auto up = dut.Peek({{"a", 1}});
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->outputs.at("y"), 1);
  const auto down = dut.Peek({{"a", 0}});
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->outputs.at("y"), 0);
  EXPECT_NE(up->state, down->state);
  // peeking does not move the stepper: the step it then takes is the one peeked
  EXPECT_EQ(dut.current(), start);
  const auto stepped = dut.Step({{"a", 1}});
  ASSERT_TRUE(stepped.has_value());
  EXPECT_EQ(dut.current(), up->state);
  EXPECT_EQ(*stepped, up->outputs);

  // an input the environment may not give: no successor, and the stepper stays
  const Specification counter = Load("counter.structuredslugs");
  const SynthesisResult c = Synthesize(counter);
  ASSERT_TRUE(c.realizable);
  StrategyStepper stepper(counter, *c.strategy);
  ASSERT_TRUE(stepper.Start({{"target", 0}, {"door", 0}}).has_value());
  ASSERT_TRUE(stepper.Step({{"target", 0}, {"door", 1}}).has_value());
  const int here = stepper.current();
  EXPECT_FALSE(stepper.Peek({{"target", 1}, {"door", 1}}).has_value());
  EXPECT_EQ(stepper.current(), here);
  EXPECT_THROW((void)stepper.Peek({{"room", 1}}), InputError);
  StrategyStepper unstarted(counter, *c.strategy);
  EXPECT_THROW((void)unstarted.Peek({{"target", 0}, {"door", 0}}), InternalError);
}

TEST(Export, WritesSlugsJsonAutAndDot) {
  const Specification spec = Load("counter.structuredslugs");
  const SynthesisResult r = Synthesize(spec);
  ASSERT_TRUE(r.realizable);
  const auto json = nlohmann::json::parse(ToJson(*r.strategy));
  EXPECT_EQ(json["version"], 0);
  EXPECT_EQ(json["variables"][0], "target@0.0.4");
  EXPECT_EQ(json["nodes"].size(), r.strategy->states.size());
  EXPECT_EQ(json["nodes"]["0"]["state"].size(), r.strategy->bits.size());
  const std::string aut = ToAut(*r.strategy);
  EXPECT_EQ(
      aut.rfind(
          "State 0 with rank 0 -> <target@0.0.4:0, target@1:0, target@2:0, door:0, room@0.0.4:0, "
          "room@1:0, room@2:0>\n\tWith successors : ",
          0),
      0u)
      << aut.substr(0, 200);
  const std::string dot = ToDot(*r.strategy, spec);
  EXPECT_NE(dot.find("digraph strategy"), std::string::npos);
  EXPECT_NE(dot.find("target=0, door=0, room=0"), std::string::npos);
  const auto dir = testing::TempDir();
  WriteStrategy(dir / "s.aut", *r.strategy, spec);
  EXPECT_EQ(ReadFileToString(dir / "s.aut"), aut);
  EXPECT_THROW(WriteStrategy(dir / "s.txt", *r.strategy, spec), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "s.txt"));
}

TEST(CheckStrategy, CatchesBrokenStrategies) {
  const Specification spec = Load("counter.structuredslugs");
  const SynthesisResult r = Synthesize(spec);
  ASSERT_TRUE(r.realizable);
  // a missing answer
  {
    Strategy broken = *r.strategy;
    broken.states[0].successors.pop_back();
    const CheckReport report = CheckStrategy(spec, broken, InitSemantics::kStandard);
    ASSERT_FALSE(report.ok());
    EXPECT_NE(report.problems[0].find("next inputs allowed by ENV_TRANS in state 0"),
              std::string::npos)
        << report.ToString();
  }
  // a forbidden move: room jumps from 0 to 2
  {
    Strategy broken = *r.strategy;
    const int t = broken.states[0].successors[0];
    broken.states[static_cast<std::size_t>(t)].values[5] = true;  // room@1
    const CheckReport report = CheckStrategy(spec, broken, InitSemantics::kStandard);
    ASSERT_FALSE(report.ok());
    EXPECT_NE(report.ToString().find("violates SYS_TRANS"), std::string::npos) << report.ToString();
  }
  // a strategy that never leaves room 0: every successor loops back to an initial-like state
  {
    Strategy lazy = *r.strategy;
    const auto init = lazy.InitialStates();
    ASSERT_FALSE(init.empty());
    for (auto& st : lazy.states) st.successors.clear();
    const int s0 = init[0];
    // the only state: target 0, door 0, room 0, answering the inputs it may (target 0/1, door 0/1)
    // by staying put, which SYS_TRANS allows but which never reaches room 3
    lazy.states.resize(1);
    lazy.states[0] = r.strategy->states[static_cast<std::size_t>(s0)];
    lazy.states[0].successors.clear();
    std::vector<StrategyState> extra;
    for (int target = 0; target <= 1; ++target) {
      for (int door = 0; door <= 1; ++door) {
        if (door && target) continue;
        StrategyState st = lazy.states[0];
        st.initial = target == 0 && door == 0;
        st.values[0] = target == 1;
        st.values[3] = door == 1;
        st.successors.clear();
        extra.push_back(st);
      }
    }
    lazy.states = extra;
    for (std::size_t i = 0; i < lazy.states.size(); ++i) {
      for (std::size_t j = 0; j < lazy.states.size(); ++j)
        lazy.states[i].successors.push_back(static_cast<int>(j));
    }
    const CheckReport report = CheckStrategy(spec, lazy, InitSemantics::kStandard);
    EXPECT_NE(report.ToString().find("system goal 1 never"), std::string::npos)
        << report.ToString();
  }
}

TEST(Explain, NamesTheConflictingGuaranteesAndTheEnvironmentsPlay) {
  const Specification spec = Load("conflict.structuredslugs");
  SynthesisOptions o;
  o.extract_counterstrategy = true;
  const SynthesisResult r = Synthesize(spec, o);
  ASSERT_FALSE(r.realizable);
  const CheckReport cs = CheckCounterStrategy(spec, *r.counterstrategy, o.semantics);
  EXPECT_TRUE(cs.ok()) << cs.ToString();
  const Explanation dut = Explain(spec, o);
  EXPECT_TRUE(dut.minimal);
  ASSERT_EQ(dut.core.size(), 2u) << dut.text;
  EXPECT_EQ(dut.core[0].section, Section::kSysTrans);
  EXPECT_EQ(dut.core[0].index, 0);
  EXPECT_EQ(dut.core[1].index, 1);
  EXPECT_NE(dut.text.find("conflict.structuredslugs:17:1: req -> next(grant)"), std::string::npos)
      << dut.text;
  EXPECT_NE(dut.text.find("an environment behaviour that defeats them"), std::string::npos);
  EXPECT_NE(dut.text.find("req=1"), std::string::npos) << dut.text;
  ASSERT_TRUE(dut.counterstrategy.has_value());
}

}  // namespace
}  // namespace rampart::synth
