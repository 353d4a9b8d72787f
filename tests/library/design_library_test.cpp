#include "rampart/library/design_library.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/common/error.hpp"
#include "rampart/common/units.hpp"
#include "support/test_support.hpp"

namespace rampart::library {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

Environment Env(const std::string& type, std::map<std::string, Value> params = {}) {
  Environment e;
  e.type = Value::Word(type);
  e.parameters = std::move(params);
  return e;
}

std::string ErrorOf(const std::string& yaml) {
  try {
    DesignLibrary::Parse(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return "";
}

constexpr const char* kSmall = R"(name: small
configurations:
  - {name: Car, modules: 3, footprint_m: [0.3, 0.1]}
  - {name: Arm, modules: 4, footprint_m: [0.3, 0.1]}
behaviours:
  - {name: drive, configuration: Car, properties: [drive], environment: {type: flat}}
reconfigurations:
  - {from: Car, to: Arm, cost_s: 30}
)";

TEST(Matching, NumbersAndRangesCoverByContainment) {
  EXPECT_TRUE(Covers(Value::Range(0, 0.07), Value::Number(0.05)));
  EXPECT_FALSE(Covers(Value::Range(0, 0.07), Value::Number(0.16)));
  EXPECT_TRUE(Covers(Value::Range(0, 45), Value::Range(10, 45)));
  EXPECT_FALSE(Covers(Value::Range(0, 45), Value::Range(10, 50)));
  EXPECT_TRUE(Covers(Value::Number(3), Value::Number(3)));
  EXPECT_FALSE(Covers(Value::Number(3), Value::Range(2, 3)));
}

TEST(Matching, WordsAndChoicesCoverBySuperset) {
  EXPECT_TRUE(Covers(Value::Word("flat"), Value::Word("flat")));
  EXPECT_FALSE(Covers(Value::Word("flat"), Value::Word("ramp")));
  EXPECT_TRUE(Covers(Value::Choice({"flat", "ramp"}), Value::Word("ramp")));
  EXPECT_TRUE(Covers(Value::Choice({"flat", "ramp", "drawer"}), Value::Choice({"flat", "ramp"})));
  EXPECT_FALSE(Covers(Value::Choice({"flat"}), Value::Choice({"flat", "ramp"})));
  EXPECT_FALSE(Covers(Value::Range(0, 1), Value::Word("flat")));
  EXPECT_FALSE(Covers(Value::Word("flat"), Value::Number(1)));
}

TEST(Matching, AnEnvironmentMustCoverEveryRequiredValue) {
  const Environment entry = Env("ledge", {{"height_m", Value::Range(0, 0.07)}});
  EXPECT_TRUE(Covers(entry, Env("ledge", {{"height_m", Value::Number(0.05)}})));
  EXPECT_FALSE(Covers(entry, Env("ledge", {{"height_m", Value::Number(0.16)}})));
  EXPECT_FALSE(Covers(entry, Env("ledge", {{"width_m", Value::Number(0.05)}})));  // no promise
  EXPECT_TRUE(Covers(entry, Environment{}));                                      // any environment
  EXPECT_FALSE(Covers(Environment{}, Env("flat")));
}

TEST(DesignLibrary, ShippedLibraryHasTheSmoresConfigurationsAndIsConsistent) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  EXPECT_EQ(dut.name(), "smores-ep");
  EXPECT_DOUBLE_EQ(dut.module().side_m, 0.08);
  EXPECT_DOUBLE_EQ(dut.module().mass_kg, 0.473);
  EXPECT_DOUBLE_EQ(dut.module().magnet_force_n, 90);
  EXPECT_DOUBLE_EQ(dut.pieces().block_mass_kg, 0.162);
  EXPECT_DOUBLE_EQ(dut.pieces().wedge_mass_kg, 0.142);
  for (const char* c :
       {"Car", "Tank", "Proboscis", "StairsClimber", "Scorpion", "Arm", "ShortSnake"}) {
    EXPECT_NE(dut.FindConfiguration(c), nullptr) << c;
  }
  // the only notes: the two actions that need augmentation
  const auto notes = dut.Check();
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_THAT(notes[0], HasSubstr("climb_drawer"));
  EXPECT_THAT(notes[1], HasSubstr("cross_gap"));
  EXPECT_THAT(dut.Describe(), HasSubstr("Proboscis"));
}

TEST(DesignLibrary, NoConfigurationClimbsTheDrawerLedgeSoThePlannerMustAugment) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  const ActionRequirement climb = dut.Requirement("climb_drawer");
  const Environment drawer_ledge = Env("ledge", {{"height_m", Value::Number(0.16)}});
  for (const auto& c : dut.configurations()) {
    EXPECT_EQ(dut.FindBehaviour(c.name, climb, drawer_ledge), nullptr) << c.name;
    EXPECT_LT(c.max_step_m, 0.16) << c.name;
  }
  const Resolution r = dut.Resolve("Car", climb, drawer_ledge);
  EXPECT_EQ(r.kind, Resolution::Kind::kNone);
  EXPECT_THAT(r.reason, HasSubstr("no behaviour for action 'climb_drawer'"));
  // a low step, though, is climbed by the Proboscis after a reconfiguration
  const Resolution low =
      dut.Resolve("Car", climb, Env("ledge", {{"height_m", Value::Number(0.05)}}));
  ASSERT_EQ(low.kind, Resolution::Kind::kReconfigure);
  EXPECT_EQ(low.behaviour->configuration, "Proboscis");
  EXPECT_EQ(low.behaviour->name, "climbUpLedge");
}

TEST(DesignLibrary, NoConfigurationCrossesA16cmGapUnaided) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  const ActionRequirement cross = dut.Requirement("cross_gap");
  for (const auto& c : dut.configurations()) {
    EXPECT_LT(c.max_gap_m, 0.16) << c.name;
    EXPECT_EQ(dut.FindBehaviour(c.name, cross), nullptr) << c.name;
  }
  // once a bridge is placed, the environment is a bridge and the Car crosses it
  const Behaviour* b =
      dut.FindBehaviour("Car", cross, Env("bridge", {{"length_m", Value::Number(0.24)}}));
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->name, "crossBridge");
  EXPECT_EQ(dut.FindBehaviour("Car", cross, Env("bridge", {{"length_m", Value::Number(0.56)}})),
            nullptr);
}

TEST(DesignLibrary, OnlyClustersOfThreeOrMoreDriveUpAWedge) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  const ActionRequirement climb = dut.Requirement("climb_drawer");
  const Environment wedge = Env("ramp", {{"incline_deg", Value::Number(45)}});
  int climbers = 0;
  for (const auto& c : dut.configurations()) {
    if (dut.FindBehaviour(c.name, climb, wedge)) {
      ++climbers;
      EXPECT_GE(c.modules, 3) << c.name;
    }
  }
  EXPECT_GE(climbers, 1);
  EXPECT_EQ(dut.FindBehaviour("Car", climb, wedge)->name, "climbRamp");
  EXPECT_EQ(dut.FindBehaviour("Car", climb, Env("ramp", {{"incline_deg", Value::Number(50)}})),
            nullptr);
}

TEST(DesignLibrary, ReconfigurationTakesTheCheapestChain) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  const ActionRequirement open = dut.Requirement("open_drawer");
  const Resolution one = dut.Resolve("Car", open, Env("drawer"));
  ASSERT_EQ(one.kind, Resolution::Kind::kReconfigure);
  ASSERT_EQ(one.path.size(), 1u);
  EXPECT_EQ(one.path[0]->to, "Arm");
  EXPECT_DOUBLE_EQ(one.cost_s, 45);
  // Scorpion -> Tank -> Car -> Arm (50 + 50 + 45 s)
  const Resolution three = dut.Resolve("Scorpion", open, Env("drawer"));
  ASSERT_EQ(three.kind, Resolution::Kind::kReconfigure);
  std::vector<std::string> hops;
  for (const auto* r : three.path) hops.push_back(r->to);
  EXPECT_THAT(hops, ElementsAre("Tank", "Car", "Arm"));
  EXPECT_DOUBLE_EQ(three.cost_s, 145);
  EXPECT_EQ(dut.Resolve("Arm", open, Env("drawer")).kind, Resolution::Kind::kBehaviour);
}

TEST(DesignLibrary, TheObservedEnvironmentOverridesTheRequirementsOwn) {
  ActionRequirement req;
  req.action = "climb_drawer";
  req.properties = {"climb"};
  req.environment = Env("ledge", {{"height_m", Value::Number(0.16)}});
  const ActionRequirement dut = DesignLibrary::InEnvironment(req, Env("ramp"));
  EXPECT_EQ(dut.environment.ToString(), "ramp");
  const ActionRequirement same =
      DesignLibrary::InEnvironment(req, Env("ledge", {{"height_m", Value::Number(0.05)}}));
  EXPECT_EQ(same.environment.ToString(), "ledge (height_m = 0.05)");
}

TEST(DesignLibrary, ActionsWithoutAnEntryRequireTheirOwnName) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  const ActionRequirement r = dut.Requirement("placeWedge");
  EXPECT_THAT(r.properties, ElementsAre("placeWedge"));
  EXPECT_FALSE(r.environment.type);
  EXPECT_EQ(dut.Resolve("Arm", r).kind, Resolution::Kind::kBehaviour);
}

TEST(DesignLibrary, ImpossibleActionsAreThoseWhosePropertiesNoBehaviourHas) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  EXPECT_THAT(dut.ImpossibleActions({"fly", "explore", "climb_drawer", "pickUpBlock"}),
              ElementsAre("fly"));
}

TEST(DesignLibrary, ConfigurationsGiveTerrainTheirCapability) {
  const DesignLibrary dut = DesignLibrary::LoadShipped();
  const terrain::RobotCapability cap = dut.Capability("Proboscis");
  EXPECT_EQ(cap.name, "Proboscis");
  EXPECT_DOUBLE_EQ(cap.max_step_m, 0.07);
  EXPECT_NEAR(cap.max_slope_rad, DegToRad(20), 1e-12);
  EXPECT_DOUBLE_EQ(cap.footprint_radius_m, 0.05);
  EXPECT_NO_THROW(cap.Validate());
  EXPECT_THROW(dut.Capability("Nope"), InputError);
}

TEST(DesignLibrary, SmallLibraryParsesAndReportsAConfigurationWithoutBehaviours) {
  const DesignLibrary dut = DesignLibrary::Parse(kSmall, "small.yaml");
  const auto notes = dut.Check();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_THAT(notes[0], HasSubstr("small.yaml:4:5: configuration 'Arm' has no behaviours"));
}

TEST(DesignLibrary, DuplicateConfigurationIsAnErrorWithItsLine) {
  std::string y = kSmall;
  y.replace(y.find("name: Arm"), 9, "name: Car");
  EXPECT_THAT(ErrorOf(y), HasSubstr("bad.yaml:4:12: duplicate configuration 'Car' (first at "
                                    "bad.yaml:3:5)"));
}

TEST(DesignLibrary, BehaviourOfUnknownConfigurationIsAnError) {
  std::string y = kSmall;
  y.replace(y.find("configuration: Car"), 18, "configuration: Cat");
  EXPECT_THAT(ErrorOf(y), HasSubstr("bad.yaml:6:34: behaviour 'drive' of unknown configuration "
                                    "'Cat' (known: Car, Arm)"));
}

TEST(DesignLibrary, ReconfigurationToNowhereIsAnError) {
  std::string y = kSmall;
  y.replace(y.find("to: Arm"), 7, "to: Snake");
  EXPECT_THAT(ErrorOf(y), HasSubstr("bad.yaml:8:21: reconfiguration to unknown configuration "
                                    "'Snake'"));
}

TEST(DesignLibrary, NegativeAndReversedRangesAreErrors) {
  std::string y = kSmall;
  y.replace(y.find("{type: flat}"), 12, "{type: ledge, height_m: [-0.1, 0.2]}");
  EXPECT_THAT(ErrorOf(y), HasSubstr("bad.yaml:6:97: 'height_m': negative range [-0.1, 0.2]"));
  std::string z = kSmall;
  z.replace(z.find("{type: flat}"), 12, "{type: ledge, height_m: [0.2, 0.1]}");
  EXPECT_THAT(ErrorOf(z), HasSubstr("'height_m': reversed range [0.2, 0.1]"));
}

TEST(DesignLibrary, PhysicsForbidsRampsForSmallClustersLongBridgesAndSteepInclines) {
  std::string y = kSmall;
  y.replace(y.find("modules: 3"), 10, "modules: 2");
  y.replace(y.find("{type: flat}"), 12, "{type: ramp, incline_deg: [0, 45]}");
  EXPECT_THAT(ErrorOf(y), HasSubstr("needs a cluster of 3 or more"));
  std::string z = kSmall;
  z.replace(z.find("{type: flat}"), 12, "{type: bridge, length_m: [0, 0.6]}");
  EXPECT_THAT(ErrorOf(z), HasSubstr("cannot carry three modules at its centre"));
  std::string w = kSmall;
  w.replace(w.find("{type: flat}"), 12, "{type: ramp, incline_deg: [0, 60]}");
  EXPECT_THAT(ErrorOf(w), HasSubstr("no cluster drives steeper than 45°"));
  std::string v = "pieces: {wedge: {rise_m: 0.08, run_m: 0.04, width_m: 0.08, mass_kg: 0.1}}\n" +
                  std::string(kSmall);
  EXPECT_THAT(ErrorOf(v), HasSubstr("63.4° incline: steeper than the 45°"));
}

TEST(DesignLibrary, UnknownKeysAndMissingFieldsAreErrors) {
  EXPECT_THAT(ErrorOf(std::string(kSmall) + "colour: red\n"), HasSubstr("colour"));
  EXPECT_THAT(ErrorOf("name: x\n"), HasSubstr("missing field 'configurations'"));
  EXPECT_THAT(ErrorOf("name: x\nconfigurations:\n  - {name: A, modules: 0, footprint_m: [1, 1]}\n"),
              HasSubstr("'modules' must be >= 1, got 0"));
}

TEST(DesignLibrary, MissingFileIsAnErrorNamingIt) {
  try {
    DesignLibrary::Load("/nonexistent/library.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/library.yaml"));
  }
}

}  // namespace
}  // namespace rampart::library
