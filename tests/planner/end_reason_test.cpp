// How a mission ends: the typed reasons (EndReason) and their names, and missions run in the
// simulator that end in a known way reporting the matching reason.
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>

#include "rampart/planner/mission.hpp"
#include "rampart/sim/mission_setup.hpp"
#include "rampart/sim/simulator.hpp"
#include "support/test_support.hpp"

namespace rampart::planner {
namespace {

TEST(EndReason, EveryReasonHasItsOwnSnakeCaseName) {
  std::set<std::string> names;
  for (const EndReason r : kEndReasons) {
    const std::string name = EndReasonName(r);
    ASSERT_FALSE(name.empty());
    EXPECT_NE(name, "?") << static_cast<int>(r);
    for (const char c : name)
      EXPECT_TRUE(std::islower(static_cast<unsigned char>(c)) || c == '_') << name;
    EXPECT_TRUE(names.insert(name).second) << "two reasons named " << name;
  }
  EXPECT_EQ(names.size(), std::size(kEndReasons));
  EXPECT_STREQ(EndReasonName(EndReason::kDone), "done");
  EXPECT_STREQ(EndReasonName(EndReason::kTimeLimit), "time_limit");
}

MissionResult RunScenario(const std::string& scenario, std::uint64_t seed,
                          double time_limit_s = 0) {
  const sim::Scenario s = sim::LoadScenario(testing::SourceDir() / "data/scenarios" / scenario);
  const MissionSetup setup = sim::MissionSetupFor(s);
  sim::Simulator robot(s, seed);
  MissionOptions options = sim::MissionOptionsFor(s);
  if (time_limit_s > 0) options.time_limit_s = time_limit_s;
  return RunMission(robot, robot, setup, options);
}

TEST(EndReason, AGapTooWideForAnyStructureIsAGoalThatCannotBeReached) {
  const MissionResult r = RunScenario("gap-too-wide.yaml", 1);
  EXPECT_EQ(r.outcome, Outcome::kCannotComplete) << r.reason;
  EXPECT_EQ(r.end_reason, EndReason::kGoalUnreachable) << EndReasonName(r.end_reason);
  EXPECT_EQ(r.reason.rfind("the goal cannot be reached: ", 0), 0u) << r.reason;
  EXPECT_EQ(r.failure_category, "");
}

TEST(EndReason, AMissionPastItsTimeLimitFailsOnTheTimeLimit) {
  const MissionResult r = RunScenario("experiment2.yaml", 1, 5.0);
  EXPECT_EQ(r.outcome, Outcome::kFailed) << r.reason;
  EXPECT_EQ(r.end_reason, EndReason::kTimeLimit) << EndReasonName(r.end_reason);
  EXPECT_EQ(r.reason, "time limit of 5 s reached");
  EXPECT_EQ(r.failure_category, "navigation");
  EXPECT_GE(r.t_s, 5.0);
}

TEST(EndReason, ACompletedMissionIsDone) {
  const MissionResult r = RunScenario("small-ledge.yaml", 1);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_EQ(r.end_reason, EndReason::kDone);
  EXPECT_EQ(r.failure_category, "success");
}

}  // namespace
}  // namespace rampart::planner
