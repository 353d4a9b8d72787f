#include "rampart/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rampart/common/units.hpp"
#include "sim_test_support.hpp"

namespace rampart::sim {
namespace {

using testing::ErrorOf;
using testing::Parse;
using testing::ScenarioText;

const std::string kTable = "    - {type: table, name: t, center: [0, 0], size: [1, 1, 0.5]}\n";

TEST(Scenario, LoadsTheShippedExperimentTwoWorld) {
  const Scenario dut =
      LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  EXPECT_EQ(dut.name, "experiment2");
  ASSERT_EQ(dut.world.fixed.size(), 3u);
  const Solid& left = dut.world.fixed[0];
  const Solid& right = dut.world.fixed[1];
  // the gap between the tables is the paper's 16 cm
  EXPECT_NEAR((right.center.x() - right.size_m.x() / 2) - (left.center.x() + left.size_m.x() / 2),
              0.16, 1e-9);
  ASSERT_EQ(dut.world.pieces.size(), 3u);
  // the pieces rest on the left table
  for (const PiecePose& p : dut.world.initial_pieces) EXPECT_NEAR(p.z_bottom_m, 0.74, 1e-9);
  EXPECT_NEAR(dut.robot.z_m, 0.74, 1e-9);
  EXPECT_EQ(dut.materials.size(), 3u);
  ASSERT_EQ(dut.world.labels.size(), 1u);
  EXPECT_TRUE(dut.world.labels[0].is_goal_zone);
  EXPECT_NEAR(dut.world.labels[0].center.z(), 0.74, 1e-9);
}

TEST(Scenario, LoadsTheShippedExperimentOneWorlds) {
  for (const char* name : {"experiment1.yaml", "experiment1-empty.yaml"}) {
    const Scenario dut = LoadScenario(rampart::testing::SourceDir() / "data/scenarios" / name);
    ASSERT_EQ(dut.world.desks.size(), 1u) << name;
    EXPECT_EQ(dut.world.desks[0].drawers.size(), 4u);
    // the ramp's upper wedge stands on its block
    EXPECT_NEAR(dut.world.initial_pieces[2].z_bottom_m, 0.08, 1e-9);
  }
}

TEST(Scenario, ParsesFaultsAndSensors) {
  const Scenario dut =
      Parse(ScenarioText(kTable, "{pose: [0, 0, 90], modules: 4}",
                         "faults:\n  - {kind: hardware.lost_command, probability: 0.25}\n"
                         "sensors: {front: {width: 160, height: 120, max_range: 3.5}, odometry: "
                         "{scale_sigma: 0.02}}\n"));
  ASSERT_EQ(dut.faults.size(), 1u);
  EXPECT_EQ(dut.faults[0].kind, FaultKind::kLostCommand);
  EXPECT_EQ(CategoryOf(dut.faults[0].kind), FaultCategory::kHardware);
  EXPECT_DOUBLE_EQ(dut.faults[0].probability, 0.25);
  EXPECT_EQ(dut.sensors.front.width, 160);
  EXPECT_DOUBLE_EQ(dut.sensors.front.noise.max_m, 3.5);
  EXPECT_DOUBLE_EQ(dut.sensors.odometry.scale_sigma, 0.02);
  EXPECT_EQ(dut.robot.modules, 4);
  EXPECT_NEAR(dut.robot.pose.yaw(), kPi / 2, 1e-12);
  EXPECT_NEAR(dut.robot.z_m, 0.5, 1e-12);  // it stands on the table
}

TEST(Scenario, RejectsAnUnknownObjectTypeWithItsLine) {
  const std::string e = ErrorOf([] {
    Parse(ScenarioText(kTable + "    - {type: trampoline, center: [3, 3], size: [1, 1, 1]}\n",
                       "{pose: [0, 0, 0]}"));
  });
  EXPECT_EQ(
      e,
      "s.yaml:7:14: unknown object type 'trampoline' (expected one of: table, box, wall, desk, "
      "block, wedge, plank, label, goal_zone)");
}

TEST(Scenario, RejectsOverlappingSolidsNamingBoth) {
  const std::string e = ErrorOf([] {
    Parse(ScenarioText(
        kTable + "    - {type: box, name: crate, center: [0.4, 0], size: [0.5, 0.5, 0.3]}\n",
        "{pose: [-2, 0, 0]}"));
  });
  EXPECT_EQ(e, "s.yaml:7:7: object 'crate' overlaps object 't' (declared at line 6)");
}

TEST(Scenario, AcceptsABoxStandingOnATable) {
  EXPECT_NO_THROW(Parse(
      ScenarioText(kTable + "    - {type: box, center: [0.2, 0, 0.5], size: [0.2, 0.2, 0.2]}\n",
                   "{pose: [-2, 0, 0]}")));
}

TEST(Scenario, RejectsARobotStartingInsideASolid) {
  // the sensor module stands on the floor in front of the table, its modules reach into the table
  const std::string e = ErrorOf([] { Parse(ScenarioText(kTable, "{pose: [0.6, 0, 0]}")); });
  EXPECT_EQ(e, "s.yaml:7:8: the robot starts inside object 't' (declared at line 6)");
}

TEST(Scenario, RejectsAMissingTaskFile) {
  const std::string e = ErrorOf([] {
    Parse("name: x\ntask: nowhere.task\nworld: {objects: []}\nrobot: {pose: [0, 0, 0]}\n");
  });
  EXPECT_EQ(e.rfind("s.yaml:2:7: task file 'nowhere.task' does not exist", 0), 0u) << e;
}

TEST(Scenario, RejectsANegativeSize) {
  const std::string e = ErrorOf([] {
    Parse(ScenarioText("    - {type: box, center: [2, 2], size: [0.3, -0.2, 0.3]}\n",
                       "{pose: [0, 0, 0]}"));
  });
  EXPECT_EQ(e, "s.yaml:6:47: size must be positive in every dimension, got -0.2");
}

TEST(Scenario, ReadsWhetherAMisplacedPieceStaysOnItsSurface) {
  const Scenario dut = Parse(ScenarioText(
      kTable, "{pose: [-2, 0, 0]}",
      "faults:\n  - {kind: setup.misplaced_object, probability: 0.4, on_its_surface: true}\n"));
  ASSERT_EQ(dut.faults.size(), 1u);
  EXPECT_TRUE(dut.faults[0].on_its_surface);
  EXPECT_FALSE(
      Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}",
                         "faults:\n  - {kind: setup.misplaced_object, probability: 0.4}\n"))
          .faults[0]
          .on_its_surface);
  EXPECT_EQ(
      ErrorOf([] {
        Parse(ScenarioText(
            kTable, "{pose: [-2, 0, 0]}",
            "faults:\n  - {kind: navigation.drift, probability: 0.1, on_its_surface: true}\n"));
      }),
      "s.yaml:9:64: on_its_surface applies to setup.misplaced_object only, not "
      "navigation.drift");
}

TEST(Scenario, RejectsAnUnknownFaultKindListingTheKnownOnes) {
  const std::string e = ErrorOf([] {
    Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}",
                       "faults:\n  - {kind: cosmic.ray, probability: 0.1}\n"));
  });
  EXPECT_EQ(e.rfind("s.yaml:9:12: unknown fault kind 'cosmic.ray' (expected one of: "
                    "perception.missed_detection, ",
                    0),
            0u)
      << e;
}

TEST(Scenario, RejectsAProbabilityOutsideTheUnitInterval) {
  const std::string e = ErrorOf([] {
    Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}",
                       "faults:\n  - {kind: navigation.drift, probability: 1.5}\n"));
  });
  EXPECT_EQ(e, "s.yaml:9:43: probability must be in [0, 1], got 1.5");
}

TEST(Scenario, ScalingTheFaultRatesMultipliesEveryProbabilityAndClampsItToOne) {
  const std::string faults =
      "faults:\n  - {kind: hardware.lost_command, probability: 0.25, magnitude: 2}\n"
      "  - {kind: perception.missed_detection, probability: 0.01}\n";
  Scenario dut = Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}", faults));
  ScaleFaultRates(dut, 3.0);
  ASSERT_EQ(dut.faults.size(), 2u);
  EXPECT_DOUBLE_EQ(dut.faults[0].probability, 0.75);
  EXPECT_DOUBLE_EQ(dut.faults[0].magnitude, 2.0) << "the effect's size is not scaled";
  EXPECT_DOUBLE_EQ(dut.faults[1].probability, 0.03);
  ScaleFaultRates(dut, 2.0);
  EXPECT_DOUBLE_EQ(dut.faults[0].probability, 1.0) << "1.5 clamped to a certainty";
  EXPECT_DOUBLE_EQ(dut.faults[1].probability, 0.06);
  ScaleFaultRates(dut, 0.0);
  EXPECT_DOUBLE_EQ(dut.faults[0].probability, 0.0);
  EXPECT_DOUBLE_EQ(dut.faults[1].probability, 0.0);
  EXPECT_EQ(dut.faults.size(), 2u) << "the faults stay declared, so every draw is still made";
}

TEST(Scenario, ScalingTheFaultRatesByANegativeOrNonFiniteNumberIsAnInputErrorNamingTheFlag) {
  Scenario dut = Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}",
                                    "faults:\n  - {kind: navigation.drift, probability: 0.5}\n"));
  EXPECT_EQ(ErrorOf([&] { ScaleFaultRates(dut, -0.5, "--fault-scale"); }),
            "--fault-scale: expected a finite number >= 0 (0 = no injected faults, 1 = the "
            "scenario's rates), got -0.5");
  EXPECT_NE(ErrorOf([&] { ScaleFaultRates(dut, std::nan(""), "--fault-scale"); }).find("got nan"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(dut.faults[0].probability, 0.5) << "a rejected scale changes nothing";
}

TEST(Diagnosis, AFailureConfirmedByAFaultOfItsCategoryIsChargedToIt) {
  EXPECT_EQ(DiagnoseFailure("hardware", {"setup", "perception", "hardware", "perception"}),
            "hardware");
  EXPECT_EQ(DiagnoseFailure("navigation", {}), "navigation") << "no fault: what the robot saw";
}

TEST(Diagnosis, AnUnconfirmedFailureIsChargedToAWrongSetUpBeforeTheLastFault) {
  EXPECT_EQ(DiagnoseFailure("navigation", {"setup", "perception", "hardware"}), "setup");
  EXPECT_EQ(DiagnoseFailure("navigation", {"hardware", "perception"}), "perception")
      << "no set-up fault: the proximate cause";
}

TEST(Scenario, RejectsAnUnknownTopLevelKey) {
  const std::string e =
      ErrorOf([] { Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}", "gravity: 9.8\n")); });
  EXPECT_EQ(e.rfind("s.yaml:8:1: unknown field 'gravity'", 0), 0u) << e;
}

TEST(Scenario, RejectsAMaterialThatIsNotAPiece) {
  const std::string e =
      ErrorOf([] { Parse(ScenarioText(kTable, "{pose: [-2, 0, 0]}", "materials: [t]\n")); });
  EXPECT_EQ(e, "s.yaml:8:13: material 't' is not a block or wedge of the world");
}

TEST(Scenario, RejectsDrawerContentsTallerThanTheDrawer) {
  const std::string e = ErrorOf([] {
    Parse(
        ScenarioText("    - {type: desk, center: [2, 0], size: [0.5, 0.4, 0.7], drawers: [{bottom: "
                     "0.05, height: 0.1, contents: 0.2}]}\n",
                     "{pose: [0, 0, 0]}"));
  });
  EXPECT_EQ(e.rfind("s.yaml:6:", 0), 0u) << e;
  EXPECT_NE(e.find("drawer contents (0.2 m) are taller than the drawer (0.1 m)"), std::string::npos)
      << e;
}

const std::string kTwoBlocks =
    "    - {type: block, name: a, center: [0.45, 0], tag: 7}\n"
    "    - {type: block, name: b, center: [0.45, 0.3], tag: 8}\n";

TEST(Scenario, ParsesAScriptOfStatedFaults) {
  const Scenario dut = Parse(ScenarioText(
      kTwoBlocks, "{pose: [0.2, 0, 0]}",
      "script:\n"
      "  - {kind: displace_piece, piece: b, move: [0.05, -0.02, 20]}\n"
      "  - {kind: displace_piece, piece: a, when: placement, n: 2, move: [0.03, 0, -5]}\n"
      "  - {kind: displace_piece, piece: a, when: lift, move: [0, 0.01, 0]}\n"
      "  - {kind: camera_mount, along: -0.05, yaw_deg: 1.5}\n"
      "  - {kind: wheel_slip, drive: 3, carrying: [a], after_s: 2, move: [0.1, 0.02, 8]}\n"
      "  - {kind: lost_command, command: climbRamp, reversing: true, n: 2, after_s: 1.5}\n"
      "  - {kind: missed_detection, piece: b, when: placement, frames: 12}\n"
      "  - {kind: frame_pose, piece: a, when: placement, n: 2, frames: 40, pitch_deg: 3, "
      "yaw_deg: -1}\n"
      "  - {kind: arm_bias, along: -0.02, yaw_deg: 5}\n"
      "  - {kind: lost_command, command: crossBridge, above_m: 0.06, after_m: 0.3}\n"));
  ASSERT_EQ(dut.script.size(), 10u);
  EXPECT_EQ(dut.script[9].kind, ScriptedFault::Kind::kLostCommand);
  EXPECT_DOUBLE_EQ(dut.script[9].above_m, 0.06);
  EXPECT_DOUBLE_EQ(dut.script[9].after_m, 0.3);
  EXPECT_DOUBLE_EQ(dut.script[9].after_s, 0.5);  // the default
  EXPECT_DOUBLE_EQ(dut.script[5].above_m, 0.0);  // none: lost at after_s
  EXPECT_DOUBLE_EQ(dut.script[5].after_m, 0.0);
  EXPECT_EQ(dut.script[8].kind, ScriptedFault::Kind::kArmBias);
  EXPECT_DOUBLE_EQ(dut.script[8].along_m, -0.02);
  EXPECT_NEAR(dut.script[8].yaw_rad, DegToRad(5.0), 1e-12);
  EXPECT_EQ(dut.script[7].kind, ScriptedFault::Kind::kFramePose);
  EXPECT_EQ(dut.script[7].when, ScriptedFault::When::kPlacement);
  EXPECT_EQ(dut.script[7].piece, 0);
  EXPECT_EQ(dut.script[7].n, 2);
  EXPECT_EQ(dut.script[7].frames, 40);
  EXPECT_NEAR(dut.script[7].pitch_rad, DegToRad(3.0), 1e-12);
  EXPECT_NEAR(dut.script[7].yaw_rad, DegToRad(-1.0), 1e-12);
  using K = ScriptedFault::Kind;
  using W = ScriptedFault::When;
  EXPECT_EQ(dut.script[0].kind, K::kDisplacePiece);
  EXPECT_EQ(dut.script[0].when, W::kSetup);
  EXPECT_EQ(dut.script[0].piece, 1);
  EXPECT_DOUBLE_EQ(dut.script[0].move_m.x(), 0.05);
  EXPECT_DOUBLE_EQ(dut.script[0].move_m.y(), -0.02);
  EXPECT_NEAR(dut.script[0].turn_rad, DegToRad(20.0), 1e-12);
  EXPECT_EQ(dut.script[0].where.ToString(), "s.yaml:10:5");
  EXPECT_EQ(dut.script[1].when, W::kPlacement);
  EXPECT_EQ(dut.script[1].n, 2);
  EXPECT_EQ(dut.script[2].when, W::kLift);
  EXPECT_EQ(dut.script[2].n, 1);  // the first, when not given
  EXPECT_EQ(dut.script[3].kind, K::kCameraMount);
  EXPECT_DOUBLE_EQ(dut.script[3].along_m, -0.05);
  EXPECT_NEAR(dut.script[3].yaw_rad, DegToRad(1.5), 1e-12);
  EXPECT_EQ(dut.script[4].kind, K::kWheelSlip);
  EXPECT_EQ(dut.script[4].n, 3);
  EXPECT_EQ(dut.script[4].carrying, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(dut.script[4].after_s, 2.0);
  EXPECT_DOUBLE_EQ(dut.script[4].move_m.x(), 0.1);
  EXPECT_EQ(dut.script[5].kind, K::kLostCommand);
  EXPECT_EQ(dut.script[5].command, "climbRamp");
  EXPECT_TRUE(dut.script[5].reversing);
  EXPECT_EQ(dut.script[5].n, 2);
  EXPECT_DOUBLE_EQ(dut.script[5].after_s, 1.5);
  EXPECT_EQ(dut.script[6].kind, K::kMissedDetection);
  EXPECT_EQ(dut.script[6].when, W::kPlacement);
  EXPECT_EQ(dut.script[6].piece, 1);
  EXPECT_EQ(dut.script[6].n, 1);
  EXPECT_EQ(dut.script[6].frames, 12);
  // scaling the fault rates leaves a script alone
  Scenario scaled = dut;
  ScaleFaultRates(scaled, 0.0);
  EXPECT_EQ(scaled.script.size(), 10u);
}

const std::string kTwoZones =
    "    - {type: goal_zone, name: green_zone, color: green, center: [0.9, 0], size: [0.2, 0.2]}\n"
    "    - {type: label, name: sign, color: pink, center: [1.5, 0, 0.3], size: [0.1, 0.06], "
    "facing_deg: 180}\n"
    "    - {type: goal_zone, name: pink_zone, color: pink, center: [0.9, 0.5], size: [0.2, 0.2]}\n";

TEST(Scenario, ParsesWorldEvents) {
  const Scenario dut = Parse(ScenarioText(kTwoZones, "{pose: [0, 0, 0]}",
                                          "world_events:\n"
                                          "  - {kind: appear, object: green_zone, drive: 2, "
                                          "after_s: 1.5}\n"
                                          "  - {kind: appear, object: sign, at_s: 40}\n"));
  ASSERT_EQ(dut.world_events.size(), 2u);
  EXPECT_EQ(dut.world_events[0].kind, WorldEvent::Kind::kAppear);
  EXPECT_EQ(dut.world_events[0].label, 0);
  EXPECT_EQ(dut.world_events[0].drive, 2);
  EXPECT_DOUBLE_EQ(dut.world_events[0].after_s, 1.5);
  EXPECT_FALSE(dut.world_events[0].at_s.has_value());
  EXPECT_EQ(dut.world_events[0].where.ToString(), "s.yaml:11:5");
  EXPECT_EQ(dut.world_events[1].label, 1);
  EXPECT_EQ(dut.world_events[1].drive, 0);
  ASSERT_TRUE(dut.world_events[1].at_s.has_value());
  EXPECT_DOUBLE_EQ(*dut.world_events[1].at_s, 40.0);
  // what appears later starts hidden; the rest is painted from the start
  ASSERT_EQ(dut.world.labels.size(), 3u);
  EXPECT_TRUE(dut.world.labels[0].hidden);
  EXPECT_TRUE(dut.world.labels[1].hidden);
  EXPECT_FALSE(dut.world.labels[2].hidden);
}

TEST(Scenario, ParsesABoxSetDownByAWorldEvent) {
  const Scenario dut = Parse(ScenarioText(
      "    - {type: table, name: t, center: [0.5, 0], size: [2.0, 0.8, 0.74]}\n"
      "    - {type: box, name: crate, center: [0.9, 0.3, 0.74], size: [0.1, 0.1, 0.1]}\n"
      "    - {type: block, name: b, center: [0.5, -0.2, 0.74], tag: 3}\n",
      "{pose: [0.1, 0, 0]}",
      "world_events:\n  - {kind: appear, object: crate, drive: 2, carrying: [b]}\n"));
  ASSERT_EQ(dut.world_events.size(), 1u);
  EXPECT_EQ(dut.world_events[0].label, -1);
  EXPECT_EQ(dut.world_events[0].object, 1);
  EXPECT_EQ(dut.world_events[0].drive, 2);
  EXPECT_EQ(dut.world_events[0].carrying, std::vector<int>{0});
  ASSERT_EQ(dut.world.fixed.size(), 2u);
  EXPECT_FALSE(dut.world.fixed[0].hidden) << "the table is there from the start";
  EXPECT_TRUE(dut.world.fixed[1].hidden) << "the crate is set down later";
  // a box set down later may not overlap what the scenario declares either
  EXPECT_NE(
      ErrorOf([] {
        Parse(ScenarioText(
            "    - {type: table, name: t, center: [0.5, 0], size: [2.0, 0.8, 0.74]}\n"
            "    - {type: box, name: crate, center: [0.9, 0.3, 0.7], size: [0.1, 0.1, "
            "0.1]}\n",
            "{pose: [0.1, 0, 0]}", "world_events:\n  - {kind: appear, object: crate, drive: 1}\n"));
      }).find("object 'crate' overlaps object 't'"),
      std::string::npos);
}

TEST(Scenario, RejectsABadWorldEventWithItsLine) {
  auto error = [](const std::string& entries) {
    return ErrorOf(
        [&] { Parse(ScenarioText(kTwoZones, "{pose: [0, 0, 0]}", "world_events:\n" + entries)); });
  };
  EXPECT_EQ(error("  - {kind: vanish, object: sign, at_s: 1}\n"),
            "s.yaml:11:12: unknown world event kind 'vanish' (expected one of: appear)");
  EXPECT_EQ(error("  - {kind: appear, object: table, at_s: 1}\n"),
            "s.yaml:11:28: 'table' is not a label, goal zone, table, box or wall of the world "
            "(its labels, zones, tables, boxes and walls: green_zone, sign, pink_zone)");
  EXPECT_EQ(error("  - {kind: appear, object: sign}\n"),
            "s.yaml:11:5: a world event needs 'at_s' (seconds) or 'drive' (the n-th drive "
            "command)");
  EXPECT_EQ(error("  - {kind: appear, object: sign, at_s: 1, drive: 2}\n"),
            "s.yaml:11:5: a world event happens at 'at_s' or by 'drive' (and 'after_s', "
            "'carrying'), not both");
  EXPECT_EQ(error("  - {kind: appear, object: sign, drive: 1, carrying: [crate]}\n"),
            "s.yaml:11:55: 'crate' is not a block or wedge of the world");
  EXPECT_EQ(error("  - {kind: appear, object: sign, at_s: -1}\n"),
            "s.yaml:11:40: at_s must not be negative, got -1");
  EXPECT_EQ(error("  - {kind: appear, object: sign, drive: 0}\n"),
            "s.yaml:11:41: drive counts from 1, got 0");
  EXPECT_EQ(error("  - {kind: appear, object: sign, at_s: 1}\n"
                  "  - {kind: appear, object: sign, at_s: 2}\n"),
            "s.yaml:12:28: 'sign' already appears by an earlier world event");
  EXPECT_NE(error("  - {kind: appear, object: sign, at_s: 1, colour: red}\n").find("colour"),
            std::string::npos);
}

TEST(Scenario, RejectsABadScriptEntryWithItsLine) {
  auto error = [](const std::string& entry) {
    return ErrorOf([&] {
      Parse(ScenarioText(kTwoBlocks, "{pose: [0.2, 0, 0]}", "script:\n  - " + entry + "\n"));
    });
  };
  EXPECT_EQ(error("{kind: displace_piece, piece: c, move: [0, 0, 0]}"),
            "s.yaml:10:35: 'c' is not a block or wedge of the world (its pieces: a, b)");
  EXPECT_EQ(error("{kind: displace_piece, piece: a, when: later, move: [0, 0, 0]}"),
            "s.yaml:10:44: unknown 'when' 'later' (expected one of: setup, placement, lift)");
  EXPECT_EQ(error("{kind: displace_piece, piece: a, when: lift, n: 0, move: [0, 0, 0]}"),
            "s.yaml:10:53: n counts from 1, got 0");
  EXPECT_EQ(error("{kind: displace_piece, piece: a, move: [0, 0]}"),
            "s.yaml:10:44: field 'move' must have 3 elements, got 2");
  EXPECT_EQ(error("{kind: wheel_slip, drive: 1, carrying: [z], move: [0.1, 0, 0]}"),
            "s.yaml:10:45: 'z' is not a block or wedge of the world");
  EXPECT_EQ(error("{kind: wheel_slip, drive: 1, turn: 2, move: [0.1, 0, 0]}"),
            "s.yaml:10:5: a wheel slip happens on the n-th 'drive' or the n-th 'turn', one of "
            "them");
  EXPECT_EQ(error("{kind: camera_mount, along: 0.5}"),
            "s.yaml:10:33: along must be within [-0.2, 0.2] m, got 0.5");
  EXPECT_EQ(error("{kind: arm_bias, along: 0.2}"),
            "s.yaml:10:29: along must be within [-0.1, 0.1] m, got 0.2");
  EXPECT_EQ(error("{kind: teleport}"),
            "s.yaml:10:12: unknown scripted fault kind 'teleport' (expected one of: "
            "displace_piece, camera_mount, arm_bias, wheel_slip, lost_command, "
            "missed_detection, frame_pose)");
  EXPECT_EQ(error("{kind: lost_command, command: fly}"),
            "s.yaml:10:35: unknown command 'fly' (expected one of: drive, climbRamp, crossBridge, "
            "climbLedge, descendLedge, pickUp, place, openDrawer, reconfigure, turn)");
  EXPECT_EQ(error("{kind: lost_command, command: crossBridge, above_m: -0.1}"),
            "s.yaml:10:57: above_m must not be negative, got -0.1");
  EXPECT_EQ(error("{kind: lost_command, command: place, reversing: true}"),
            "s.yaml:10:53: 'reversing' counts climbRamp or crossBridge commands only, not 'place'");
  EXPECT_EQ(error("{kind: missed_detection, piece: a}"),
            "s.yaml:10:5: a missed detection needs 'frames'");
  EXPECT_EQ(error("{kind: missed_detection, piece: a, when: lift, frames: 3}"),
            "s.yaml:10:46: unknown 'when' 'lift' for a missed detection (expected one of: setup, "
            "placement)");
  EXPECT_EQ(error("{kind: missed_detection, piece: a, frames: 0}"),
            "s.yaml:10:48: frames counts from 1, got 0");
  EXPECT_EQ(error("{kind: frame_pose, pitch_deg: 2}"), "s.yaml:10:5: a frame pose needs 'frames'");
  EXPECT_EQ(error("{kind: frame_pose, piece: a, frames: 4}"),
            "s.yaml:10:31: 'piece' names whose placement starts it, not the set-up");
  EXPECT_EQ(error("{kind: frame_pose, when: lift, frames: 4}"),
            "s.yaml:10:30: unknown 'when' 'lift' for a frame pose (expected one of: setup, "
            "placement)");
  EXPECT_NE(error("{kind: wheel_slip, drive: 1, move: [0.1, 0, 0], speed: 3}").find("speed"),
            std::string::npos);
}

TEST(ScenarioLimits, RefusesMoreObjectsThanTheLimit) {
  std::string objects;
  for (int i = 0; i < 10001; ++i) objects += "    - {type: box}\n";
  EXPECT_EQ(ErrorOf([&] { Parse(ScenarioText(objects, "{pose: [0, 0, 0]}")); }),
            "s.yaml:6:5: 'objects' lists 10001 objects (limit 10000)");
}

}  // namespace
}  // namespace rampart::sim
