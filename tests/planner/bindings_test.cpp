// The scenario's `bindings:` of a task's propositions to perception and skills (bindings.hpp),
// and the shipped tasks (data/tasks compiled by rampart::task, synthesized and stepped as the
// executor does).
#include "rampart/planner/bindings.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "rampart/library/design_library.hpp"
#include "rampart/planner/mission.hpp"
#include "rampart/synth/strategy.hpp"
#include "support/test_support.hpp"

namespace rampart::planner {
namespace {

const char* kTask = R"(sensors: goal_seen, in_goal_zone
actions: explore, go_to_goal
Env starts with false
Robot starts with false
Do explore if and only if you are not sensing goal_seen
Do go_to_goal if and only if you are sensing goal_seen and you are not sensing in_goal_zone
visit in_goal_zone
[ENV_TRANS] goal_seen -> goal_seen'
[ENV_TRANS] in_goal_zone -> in_goal_zone'
assume infinitely often goal_seen or not explore
assume infinitely often in_goal_zone or not go_to_goal
)";

const char* kBindings = R"(bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
)";

Bindings Parse(const std::string& yaml, const std::string& task_text = kTask) {
  const task::CompiledTask t = task::CompileTask(task_text, "t.task");
  const YAML::Node root = YAML::Load(yaml);
  return ParseBindings(root["bindings"], "s.yaml", t);
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParseBindings, BindsEverySensorAndActionOfTheTask) {
  const Bindings dut = Parse(kBindings);
  ASSERT_EQ(dut.sensors.size(), 2u);
  EXPECT_EQ(dut.sensors.at("goal_seen").kind, SensorBinding::Kind::kSeen);
  EXPECT_EQ(dut.sensors.at("goal_seen").object.kind, BoundObject::Kind::kZone);
  EXPECT_EQ(dut.sensors.at("goal_seen").object.color, "pink");
  EXPECT_EQ(dut.sensors.at("in_goal_zone").kind, SensorBinding::Kind::kInside);
  EXPECT_EQ(dut.actions.at("go_to_goal").kind, ActionBinding::Kind::kGoTo);
  EXPECT_EQ(dut.actions.at("go_to_goal").where.line, 7);
}

TEST(ParseBindings, ReadsDrawersAndDoneSensors) {
  const std::string task = R"(sensors: pink_drawer, drawer_open
actions: explore, open_drawer, climb_drawer
Env starts with false
Robot starts with false
Do explore if and only if you are not sensing pink_drawer
Do open_drawer if and only if you are sensing pink_drawer and you are not sensing drawer_open
Do climb_drawer if and only if you are sensing drawer_open
visit climb_drawer
)";
  const std::string yaml = R"(bindings:
  sensors: {pink_drawer: {seen: pink label}, drawer_open: {done: open_drawer}}
  actions: {explore: {explore: pink label}, open_drawer: {open_drawer: 1},
            climb_drawer: {climb_onto: drawer 1}}
)";
  const Bindings dut = Parse(yaml, task);
  EXPECT_EQ(dut.sensors.at("pink_drawer").object.kind, BoundObject::Kind::kLabel);
  EXPECT_EQ(dut.sensors.at("drawer_open").action, "open_drawer");
  EXPECT_EQ(dut.actions.at("open_drawer").object.drawer, 1);
  EXPECT_EQ(dut.actions.at("climb_drawer").object.kind, BoundObject::Kind::kDrawer);
}

TEST(ParseBindings, AnUnknownPropositionNamesTheNearestSensor) {
  const std::string e = ErrorOf(R"(bindings:
  sensors:
    goal_sen: {seen: pink zone}
)");
  EXPECT_NE(e.find("s.yaml:3:5"), std::string::npos) << e;
  EXPECT_NE(e.find("'goal_sen' is not a sensor"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'goal_seen'"), std::string::npos) << e;
}

TEST(ParseBindings, AnUnknownSkillNamesTheNearestOne) {
  const std::string e = ErrorOf(R"(bindings:
  sensors: {goal_seen: {seen: pink zone}, in_goal_zone: {inside: pink zone}}
  actions: {explore: {explore: pink zone}, go_to_goal: {goto: pink zone}}
)");
  EXPECT_NE(e.find("s.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown skill 'goto'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'go_to'"), std::string::npos) << e;
}

TEST(ParseBindings, AnUnboundActionIsAnError) {
  const std::string e = ErrorOf(R"(bindings:
  sensors: {goal_seen: {seen: pink zone}, in_goal_zone: {inside: pink zone}}
  actions: {explore: {explore: pink zone}}
)");
  EXPECT_NE(e.find("action 'go_to_goal' of the task t.task is not bound"), std::string::npos) << e;
}

TEST(ParseBindings, MalformedObjectsAndPredicatesAreErrors) {
  EXPECT_NE(ErrorOf(R"(bindings:
  sensors: {goal_seen: {seen: blue zone}}
)")
                .find("knows the colours pink, green only"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"(bindings:
  sensors: {goal_seen: {seen: pink zoen}}
)")
                .find("expected '<colour> zone', '<colour> label' or 'drawer N'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"(bindings:
  sensors: {in_goal_zone: {inside: pink label}}
)")
                .find("'inside' takes a zone"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"(bindings:
  sensors: {goal_seen: {sees: pink zone}}
)")
                .find("did you mean 'seen'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"(bindings:
  sensor: {}
)")
                .find("did you mean 'sensors'"),
            std::string::npos);
}

TEST(ParseBindings, AMissingSectionNamesTheTasksPropositions) {
  const task::CompiledTask t = task::CompileTask(kTask, "t.task");
  try {
    ParseBindings(YAML::Node(), "s.yaml", t);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing field 'bindings'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("goal_seen, in_goal_zone"), std::string::npos);
  }
}

// The shipped task's controller does its goals in the order they are sensed.
TEST(SynthesizeTask, TheExperiment2ControllerExploresThenGoesToTheGoalThenIsDone) {
  const task::CompiledTask t = task::LoadTask(testing::SourceDir() / "data/tasks/experiment2.task");
  const TaskController dut = SynthesizeTask(t);
  ASSERT_TRUE(dut.realizable);
  synth::StrategyStepper step(dut.spec, *dut.strategy);
  // "Robot starts with false": the actions come on from the first step
  auto out = step.Start({{"goal_seen", 0}, {"in_goal_zone", 0}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("explore"), 0);
  out = step.Step({{"goal_seen", 0}, {"in_goal_zone", 0}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("explore"), 1);
  EXPECT_EQ(out->at("go_to_goal"), 0);
  out = step.Step({{"goal_seen", 1}, {"in_goal_zone", 0}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("explore"), 0);
  EXPECT_EQ(out->at("go_to_goal"), 1);
  out = step.Step({{"goal_seen", 1}, {"in_goal_zone", 1}});
  ASSERT_TRUE(out);
  EXPECT_EQ(out->at("go_to_goal"), 0);
}

TEST(SynthesizeTask, AForbiddenNeededActionIsUnrealizableWithAnExplanation) {
  task::CompileOptions o;
  o.impossible_actions = {"go_to_goal"};
  const TaskController dut = SynthesizeTask(task::CompileTask(kTask, "t.task", o));
  EXPECT_FALSE(dut.realizable);
  EXPECT_NE(dut.explanation.find("go_to_goal"), std::string::npos) << dut.explanation;
}

TEST(LoadMissionSetup, ForbidsTheActionsTheLibraryCannotSatisfy) {
  const std::string yaml = std::string(kBindings);
  auto lib = library::DesignLibrary::Parse(R"(name: tiny
configurations:
  - {name: Car, modules: 3, footprint_m: [0.33, 0.10], max_step_m: 0.015, max_slope_deg: 20,
     max_gap_m: 0.03}
behaviours:
  - {name: drive, configuration: Car, properties: [drive, explore], environment: {type: flat}}
)",
                                           "tiny.yaml");
  const auto path = testing::TempDir() / "t.task";
  { std::ofstream(path) << kTask; }
  const MissionSetup dut = LoadMissionSetup(path, YAML::Load(yaml)["bindings"], "s.yaml", lib);
  EXPECT_EQ(dut.task.forbidden_actions, (std::vector<std::string>{"go_to_goal"}));
  EXPECT_FALSE(dut.structures.structures().empty());
  EXPECT_FALSE(dut.templates.empty());
}

}  // namespace
}  // namespace rampart::planner
