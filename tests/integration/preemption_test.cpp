// Sensing during skills (docs/planner.md, "Sensing during skills") on a scripted world event: in
// data/scenarios/divert.yaml the green zone appears 5 s into the robot's first drive, on its way
// to the pink zone. The mission runs in process (rampart::sim_mission, as `rampart run` sets it
// up), every random fault off (the sensor and odometry noise only), and the world itself says
// where the robot ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rampart/planner/mission.hpp"
#include "rampart/sim/mission_setup.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

struct DivertRun {
  planner::MissionResult result;
  std::vector<std::string> inside;      ///< the world's zones the robot truly ends in
  std::optional<double> appeared_s;     ///< when the green zone appeared
  std::optional<double> first_drive_s;  ///< when the first drive command started
};

std::filesystem::path Divert() { return testing::SourceDir() / "data/scenarios/divert.yaml"; }

/** Runs @p scenario with every random fault off; the green zone appears as its world_events say
 * unless @p appear is false (its drive then never comes). */
DivertRun RunDivert(sim::Scenario scenario, bool appear) {
  sim::ScaleFaultRates(scenario, 0.0);
  if (!appear)
    for (sim::WorldEvent& e : scenario.world_events) e.drive = 1000000;
  const planner::MissionSetup setup = sim::MissionSetupFor(scenario);
  const planner::MissionOptions options = sim::MissionOptionsFor(scenario);
  sim::Simulator robot(scenario);
  DivertRun r;
  r.result = planner::RunMission(robot, robot, setup, options);
  for (const sim::Label& l : scenario.world.labels)
    if (l.is_goal_zone && robot.RobotInside(l)) r.inside.push_back(l.name);
  if (!robot.world_changes().empty()) r.appeared_s = robot.world_changes().front().time_s;
  for (const planner::MissionEvent& e : r.result.events) {
    if (e.kind == "behaviour" && e.status == "started" &&
        e.summary.find(" (drive) ") != std::string::npos) {
      r.first_drive_s = e.t_s;
      break;
    }
  }
  return r;
}

std::vector<const planner::MissionEvent*> ActionEvents(const planner::MissionResult& r,
                                                       const std::string& action,
                                                       const std::string& status) {
  std::vector<const planner::MissionEvent*> out;
  for (const planner::MissionEvent& e : r.events)
    if (e.kind == "action" && e.name == action && e.status == status) out.push_back(&e);
  return out;
}

// The green zone appears 5 s into the drive to the pink zone's viewpoint: the checkpoint after
// the viewpoint's look finds green_seen true, the controller's successor no longer asks for
// go_pink, so go_pink stops there (logged as preempted, naming the sensor) and go_green takes the
// robot into the green zone. The task is done and the robot truly stands in the green zone.
TEST(Preemption, AZoneSeenDuringTheDriveStopsItAndTheControllerMovesOn) {
  const DivertRun r = RunDivert(sim::LoadScenario(Divert()), true);
  ASSERT_TRUE(r.appeared_s.has_value());
  ASSERT_TRUE(r.first_drive_s.has_value());
  EXPECT_NEAR(*r.appeared_s - *r.first_drive_s, 5.0, 0.05);
  EXPECT_EQ(r.result.outcome, planner::Outcome::kCompleted) << r.result.reason;
  EXPECT_EQ(r.inside, std::vector<std::string>{"green_zone"});

  const auto preempted = ActionEvents(r.result, "go_pink", "preempted");
  ASSERT_EQ(preempted.size(), 1u);
  EXPECT_NE(preempted[0]->detail.find("green_seen became true"), std::string::npos)
      << preempted[0]->detail;
  EXPECT_GT(preempted[0]->t_s, *r.appeared_s);
  EXPECT_TRUE(ActionEvents(r.result, "go_pink", "completed").empty());
  ASSERT_EQ(ActionEvents(r.result, "go_green", "started").size(), 1u);
  EXPECT_EQ(ActionEvents(r.result, "go_green", "completed").size(), 1u);
  // logged after the preemption (at the same time: the controller steps where the skill stopped)
  EXPECT_GT(ActionEvents(r.result, "go_green", "started")[0] - r.result.events.data(),
            preempted[0] - r.result.events.data());

  // the change is recorded where it was found: during go_pink, as a preemption
  ASSERT_FALSE(r.result.sensing_changes.empty());
  const planner::SensingChange& c = r.result.sensing_changes.front();
  EXPECT_EQ(c.action, "go_pink");
  EXPECT_TRUE(c.preempted);
  EXPECT_EQ(c.changed, std::vector<std::string>{"green_seen became true"});
  EXPECT_NEAR(c.t_s, preempted[0]->t_s, 1e-9);
}

// Without the appearance the same run goes to the pink zone: nothing is preempted, no sensing
// change is found during a skill, and the robot truly ends in the pink zone.
TEST(Preemption, WithoutTheAppearanceNothingIsPreempted) {
  const DivertRun r = RunDivert(sim::LoadScenario(Divert()), false);
  EXPECT_FALSE(r.appeared_s.has_value());
  EXPECT_EQ(r.result.outcome, planner::Outcome::kCompleted) << r.result.reason;
  EXPECT_EQ(r.inside, std::vector<std::string>{"pink_zone"});
  for (const planner::MissionEvent& e : r.result.events)
    EXPECT_NE(e.status, "preempted") << e.summary;
  EXPECT_EQ(ActionEvents(r.result, "go_pink", "completed").size(), 1u);
  EXPECT_TRUE(ActionEvents(r.result, "go_green", "started").empty());
  EXPECT_TRUE(r.result.sensing_changes.empty());
}

// The same world and appearance under a task whose go_pink does not depend on green_seen: the
// checkpoint finds the change (recorded, not preempted), the drive goes on, nothing is logged as
// preempted, and the robot ends in the pink zone.
TEST(Preemption, AChangeTheActionDoesNotDependOnDoesNotStopIt) {
  std::ifstream in(Divert());
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml = yaml.substr(0, yaml.find("bindings:"));
  const std::string task =
      (testing::SourceDir() / "tests/integration/data/divert-ignore-green.task").string();
  yaml.replace(yaml.find("task: ../tasks/divert.task"),
               std::string("task: ../tasks/divert.task").size(), "task: " + task);
  yaml += R"(bindings:
  sensors:
    pink_seen: {seen: pink zone}
    green_seen: {seen: green zone}
    in_pink: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_pink: {go_to: pink zone}
)";
  const std::filesystem::path file = testing::TempDir() / "divert-ignore-green.yaml";
  std::ofstream(file) << yaml;
  const DivertRun r = RunDivert(sim::LoadScenario(file), true);
  ASSERT_TRUE(r.appeared_s.has_value());
  EXPECT_EQ(r.result.outcome, planner::Outcome::kCompleted) << r.result.reason;
  EXPECT_EQ(r.inside, std::vector<std::string>{"pink_zone"});
  for (const planner::MissionEvent& e : r.result.events)
    EXPECT_NE(e.status, "preempted") << e.summary;
  EXPECT_EQ(ActionEvents(r.result, "go_pink", "started").size(), 1u);
  EXPECT_EQ(ActionEvents(r.result, "go_pink", "completed").size(), 1u);
  ASSERT_EQ(r.result.sensing_changes.size(), 1u);
  const planner::SensingChange& c = r.result.sensing_changes.front();
  EXPECT_EQ(c.action, "go_pink");
  EXPECT_FALSE(c.preempted);
  EXPECT_EQ(c.changed, std::vector<std::string>{"green_seen became true"});
  EXPECT_GT(c.t_s, *r.appeared_s);
  // found before go_pink was done: during the skill, not after it
  EXPECT_LT(c.t_s, ActionEvents(r.result, "go_pink", "completed")[0]->t_s);
}

// Experiment I's world and task under a green zone that takes precedence (tests/integration/data/
// drawer-divert.*): the zone appears on the floor behind the robot just after the drawer is
// opened. climb_drawer's look around at the open drawer sees it, and the checkpoint there, before
// a ramp is chosen, stops climb_drawer; the controller sends the robot to the green zone, where the
// world says it ends, with no piece moved for a ramp.
TEST(Preemption, AZoneSeenWhileClimbOntoLooksStopsItBeforeARampIsChosen) {
  const std::filesystem::path file =
      testing::SourceDir() / "tests/integration/data/drawer-divert.yaml";
  // when the drawer is open, on the run in which the zone never appears (stopped soon after)
  sim::Scenario first = sim::LoadScenario(file);
  first.time_limit_s = 120;
  const DivertRun opening = RunDivert(first, false);
  const auto opened = ActionEvents(opening.result, "open_drawer", "completed");
  ASSERT_EQ(opened.size(), 1u) << opening.result.reason;
  const double t_open = opened[0]->t_s;

  sim::Scenario scenario = sim::LoadScenario(file);
  ASSERT_EQ(scenario.world_events.size(), 1u);
  scenario.world_events[0].at_s = t_open + 0.5;
  const DivertRun r = RunDivert(scenario, true);
  ASSERT_TRUE(r.appeared_s.has_value());
  EXPECT_NEAR(*r.appeared_s, t_open + 0.5, 0.1);
  EXPECT_EQ(r.result.outcome, planner::Outcome::kCompleted) << r.result.reason;
  EXPECT_EQ(r.inside, std::vector<std::string>{"green_zone"});
  const auto preempted = ActionEvents(r.result, "climb_drawer", "preempted");
  ASSERT_EQ(preempted.size(), 1u);
  EXPECT_NE(preempted[0]->detail.find("green_seen became true (at climb_onto: looked around"),
            std::string::npos)
      << preempted[0]->detail;
  EXPECT_TRUE(ActionEvents(r.result, "climb_drawer", "completed").empty());
  EXPECT_EQ(ActionEvents(r.result, "go_green", "completed").size(), 1u);
  // nothing picked up or placed: the skill stopped before the choice of a ramp
  for (const planner::MissionEvent& e : r.result.events) {
    EXPECT_NE(e.status, "picked_up") << e.summary;
    EXPECT_EQ(e.summary.find("pickUp"), std::string::npos) << e.summary;
  }
  ASSERT_EQ(r.result.sensing_changes.size(), 1u);
  EXPECT_EQ(r.result.sensing_changes[0].action, "climb_drawer");
  EXPECT_TRUE(r.result.sensing_changes[0].preempted);
}

}  // namespace
}  // namespace rampart
