#include "rampart/planner/task_controller.hpp"

#include <gtest/gtest.h>

#include "rampart/common/error.hpp"
#include "rampart/synth/strategy.hpp"

namespace rampart::planner {
namespace {

TEST(ParseTask, ReadsGoalsInOrderWithTheirPropositions) {
  const Task dut = ParseTask("# reach it\nfind pink zone\nvisit pink zone\n", "t.task");
  ASSERT_EQ(dut.goals.size(), 2u);
  EXPECT_EQ(dut.goals[0].kind, TaskGoal::Kind::kFind);
  EXPECT_EQ(dut.goals[0].action, "find_pink_zone");
  EXPECT_EQ(dut.goals[0].done, "seen_pink_zone");
  EXPECT_EQ(dut.goals[1].done, "at_pink_zone");
  EXPECT_EQ(dut.goals[1].line, 3);
}

TEST(ParseTask, NamesTheLineAndTheSentenceNotUnderstood) {
  try {
    ParseTask("find pink zone\nfly to the moon\n", "t.task");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("fly to the moon"), std::string::npos);
  }
  EXPECT_THROW(ParseTask("find green zone\n", "t.task"), InputError);
  EXPECT_THROW(ParseTask("# nothing\n", "t.task"), InputError);
  EXPECT_THROW(ParseTask("find pink zone\nalways not jump\n", "t.task"), InputError);
}

TEST(SynthesizeTask, AControllerDoesTheGoalsInTheOrderSensed) {
  const TaskController dut = SynthesizeTask(ParseTask("find pink zone\nvisit pink zone\n", "t"));
  ASSERT_TRUE(dut.realizable);
  synth::StrategyStepper stepper(dut.spec, *dut.strategy);
  auto out = stepper.Start({{"seen_pink_zone", 0}, {"at_pink_zone", 0}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("find_pink_zone"), 1);
  EXPECT_EQ(out->at("visit_pink_zone"), 0);
  out = stepper.Step({{"seen_pink_zone", 1}, {"at_pink_zone", 0}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("find_pink_zone"), 0);
  EXPECT_EQ(out->at("visit_pink_zone"), 1);
  out = stepper.Step({{"seen_pink_zone", 1}, {"at_pink_zone", 1}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("visit_pink_zone"), 0);
}

TEST(SynthesizeTask, AForbiddenNeededActionIsUnrealizableWithAnExplanation) {
  const TaskController dut = SynthesizeTask(
      ParseTask("find pink zone\nvisit pink zone\nalways not visit_pink_zone\n", "t"));
  EXPECT_FALSE(dut.realizable);
  EXPECT_NE(dut.explanation.find("visit_pink_zone"), std::string::npos) << dut.explanation;
}

}  // namespace
}  // namespace rampart::planner
