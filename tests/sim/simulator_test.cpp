#include "rampart/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <regex>
#include <set>

#include "experiment_two.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/color_blobs.hpp"
#include "rampart/perception/elevation_fusion.hpp"
#include "sim_test_support.hpp"

namespace rampart::sim {
namespace {

using planner::BehaviourStatus;
using planner::FailureReason;
using testing::Parse;
using testing::ScenarioText;

// Two tables 0.74 m high with a gap between them: left [-1, 0], right [gap, gap + 1] along x.
std::string Tables(double gap) {
  return fmt::format(
      "    - {{type: table, name: left, center: [-0.5, 0], size: [1.0, 0.8, 0.74]}}\n"
      "    - {{type: table, name: right, center: [{}, 0], size: [1.0, 0.8, 0.74]}}\n",
      gap + 0.5);
}

// Drives from x = -0.45 on the left table straight across toward the right table.
BehaviourStatus CrossTheGap(Simulator& dut, double distance) {
  return dut.RunToCompletion(planner::CrossBridge{Pose2(-0.35, 0, 0), distance});
}

TEST(Simulator, CrossesASixteenCentimetreGapOnTheTwoFortyMillimetreBridge) {
  // the paper's bridge: wedge, block, wedge (240 mm), resting 40 mm on each table
  const Scenario s = Parse(ScenarioText(
      Tables(0.16) +
          "    - {type: wedge, name: up, center: [0.0, 0, 0.74], tag: 1}\n"
          "    - {type: block, name: mid, center: [0.08, 0, 0.74], tag: 2}\n"
          "    - {type: wedge, name: down, center: [0.16, 0, 0.74], yaw_deg: 180, tag: 3}\n",
      "{pose: [-0.45, 0, 0], modules: 3}"));
  Simulator dut(s);
  EXPECT_TRUE(dut.events().empty()) << dut.events()[0].what;  // the bridge stands
  const BehaviourStatus status = CrossTheGap(dut, 0.75);
  ASSERT_TRUE(status.succeeded()) << status.message;
  EXPECT_GT(dut.TruePose().x(), 0.3);  // on the right table
  EXPECT_NEAR(dut.TrueZ(), 0.74, 1e-9);
}

TEST(Simulator, CrossesAnEightCentimetreGapOnTwoWedgesBackToBack) {
  // bridge-80: a wedge up and a wedge down, their tall faces joined, 40 mm on each table; near
  // the apex the wheels' span ahead reaches the down wedge while the front still climbs the up one
  const Scenario s = Parse(ScenarioText(
      Tables(0.08) +
          "    - {type: wedge, name: up, center: [0.0, 0, 0.74], tag: 1}\n"
          "    - {type: wedge, name: down, center: [0.08, 0, 0.74], yaw_deg: 180, tag: 2}\n",
      "{pose: [-0.45, 0, 0], modules: 3}"));
  Simulator dut(s);
  EXPECT_TRUE(dut.events().empty()) << dut.events()[0].what;  // the bridge stands
  const BehaviourStatus status = CrossTheGap(dut, 0.7);
  ASSERT_TRUE(status.succeeded()) << status.message;
  EXPECT_GT(dut.TruePose().x(), 0.2);  // on the right table
  EXPECT_NEAR(dut.TrueZ(), 0.74, 1e-9);
}

TEST(Simulator, DoesNotCrossOnAOneTwentyMillimetreBridge) {
  // a 120 mm plank cannot rest on both tables: it falls into the gap, and the robot stops at the
  // edge
  const Scenario s = Parse(ScenarioText(
      Tables(0.16) +
          "    - {type: plank, name: short, center: [0.08, 0, 0.74], size: [0.12, 0.08, 0.02]}\n",
      "{pose: [-0.45, 0, 0], modules: 3}"));
  Simulator dut(s);
  ASSERT_EQ(dut.events().size(), 1u);
  EXPECT_LT(dut.world().state().pieces[0].z_bottom_m, 0.01);  // on the floor
  const BehaviourStatus status = CrossTheGap(dut, 0.75);
  EXPECT_EQ(status.failure, FailureReason::kDropAhead) << status.message;
  EXPECT_LT(dut.TruePose().x(), 0.0);
  EXPECT_NEAR(dut.TrueZ(), 0.74, 1e-9);
}

TEST(Simulator, ABridgeLongerThanFourHundredEightyMillimetresCollapses) {
  const Scenario s = Parse(ScenarioText(
      Tables(0.40) +
          "    - {type: plank, name: long, center: [0.20, 0, 0.74], size: [0.56, 0.1, 0.01]}\n",
      "{pose: [-0.45, 0, 0], modules: 3}"));
  Simulator dut(s);
  EXPECT_TRUE(dut.events().empty());  // it rests on both tables until loaded
  const BehaviourStatus status = CrossTheGap(dut, 0.9);
  EXPECT_EQ(status.failure, FailureReason::kStructureCollapsed) << status.message;
  EXPECT_TRUE(dut.fallen());
  EXPECT_EQ(dut.RunToCompletion(planner::TurnInPlace{1.0}).failure, FailureReason::kFell);
}

// A wedge on the floor against a platform as high as the wedge.
std::string WedgeToPlatform() {
  return "    - {type: wedge, name: ramp, center: [0.5, 0], tag: 4}\n"
         "    - {type: box, name: platform, center: [0.79, 0], size: [0.5, 0.6, 0.08]}\n";
}

TEST(Simulator, ThreeModulesClimbAFortyFiveDegreeWedge) {
  Simulator dut(Parse(ScenarioText(WedgeToPlatform(), "{pose: [0.2, 0, 0], modules: 3}")));
  const BehaviourStatus status = dut.RunToCompletion(planner::ClimbRamp{Pose2(0.3, 0, 0), 0.4});
  ASSERT_TRUE(status.succeeded()) << status.message;
  EXPECT_NEAR(dut.TrueZ(), 0.08, 1e-9);
}

TEST(Simulator, TwoModulesCannotClimbAFortyFiveDegreeWedge) {
  Simulator dut(Parse(ScenarioText(WedgeToPlatform(), "{pose: [0.2, 0, 0], modules: 2}")));
  const BehaviourStatus status = dut.RunToCompletion(planner::ClimbRamp{Pose2(0.3, 0, 0), 0.4});
  EXPECT_EQ(status.failure, FailureReason::kTooFewModules);
  EXPECT_EQ(status.message, "a 45 deg incline needs 3 or more modules; the cluster has 2");
  EXPECT_LT(dut.TrueZ(), 0.01);  // it stopped at the foot
}

TEST(Simulator, AMisalignedRampCannotBeClimbed) {
  Simulator dut(
      Parse(ScenarioText("    - {type: wedge, name: ramp, center: [0.5, 0], yaw_deg: 30, tag: 4}\n",
                         "{pose: [0.2, 0, 0], modules: 3}")));
  const BehaviourStatus status = dut.RunToCompletion(planner::ClimbRamp{Pose2(0.3, 0, 0), 0.4});
  EXPECT_EQ(status.failure, FailureReason::kTooSteep) << status.message;
}

TEST(Simulator, ALedgeTooHighStopsTheRobot) {
  const std::string box =
      "    - {type: box, name: step, center: [1.0, 0], size: [0.4, 0.6, 0.06]}\n";
  {
    Simulator dut(Parse(ScenarioText(box, "{pose: [0.2, 0, 0], modules: 3}")));
    const BehaviourStatus status =
        dut.RunToCompletion(planner::DriveAlongPath{{{1.0, 0.0}}, std::nullopt});
    EXPECT_EQ(status.failure, FailureReason::kBlockedByLedge) << status.message;
    EXPECT_NEAR(dut.TruePose().x() + 0.045, 0.8, 0.03);  // stopped at the ledge
  }
  {
    // four modules climb 6 cm with the ledge behaviour
    Simulator dut(Parse(ScenarioText(box, "{pose: [0.2, 0, 0], modules: 4}")));
    const BehaviourStatus status = dut.RunToCompletion(planner::ClimbLedge{Pose2(0.6, 0, 0), 0.4});
    ASSERT_TRUE(status.succeeded()) << status.message;
    EXPECT_NEAR(dut.TrueZ(), 0.06, 1e-9);
  }
}

TEST(Simulator, PicksUpAndPlacesAPieceWhereTheRobotBelievesTheTargetIs) {
  Scenario s = Parse(ScenarioText("    - {type: block, name: b, center: [0.45, 0], tag: 7}\n",
                                  "{pose: [0.2, 0, 0], modules: 3}"));
  Simulator dut(s);
  ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{7}).succeeded());
  EXPECT_EQ(dut.State().carried_tag, 7);
  const Pose2 target = dut.EstimatedPose().pose * Pose2(0.3, 0.1, 0.5);
  const BehaviourStatus status = dut.RunToCompletion(planner::Place{target});
  ASSERT_TRUE(status.succeeded()) << status.message;
  EXPECT_EQ(dut.State().carried_tag, -1);
  const PiecePose& p = dut.world().state().pieces[0];
  const Pose2 truth = dut.TruePose() * dut.EstimatedPose().pose.Inverse() * target;
  EXPECT_LT((p.center - truth.translation()).norm(), 0.015);
  EXPECT_LT(std::abs(AngleDifference(p.yaw_rad, truth.yaw())), 0.1);
  EXPECT_NEAR(p.z_bottom_m, 0.0, 1e-9);
  EXPECT_EQ(dut.RunToCompletion(planner::Place{target}).failure, FailureReason::kNotCarrying);
}

// A block set down straddling a wall 1 cm thick that passes under its footprint between its
// centre and its corners (as a drawer's front does under a wedge set into it) is refused and stays
// in the gripper; the same block set with its face 6 mm short of the wall is placed. The target is
// given where the robot believes the true point is, so only the arm's placement error (4 mm, 1.5
// deg) stands between the piece and the wall.
TEST(Simulator, RefusesAPlacementOntoAThinWallBetweenThePiecesCornersButNotBesideIt) {
  for (const double wall_x : {0.52, 0.551}) {
    SCOPED_TRACE(fmt::format("wall's centre at x {}", wall_x));
    Scenario s = Parse(ScenarioText(
        fmt::format(
            "    - {{type: block, name: b, center: [0.45, 0], tag: 7}}\n"
            "    - {{type: wall, name: thin, center: [{}, 0.12], size: [0.01, 0.3, 0.2]}}\n",
            wall_x),
        "{pose: [0.2, 0, 0], modules: 3}"));
    Simulator dut(s);
    ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{7}).succeeded());
    const Pose2 truth(0.5, 0.12, 0.0);
    const Pose2 target = dut.EstimatedPose().pose * dut.TruePose().Inverse() * truth;
    const BehaviourStatus status = dut.RunToCompletion(planner::Place{target});
    if (wall_x < 0.54) {
      EXPECT_EQ(status.failure, FailureReason::kPlacementBlocked) << status.message;
      EXPECT_EQ(dut.State().carried_tag, 7);
    } else {
      ASSERT_TRUE(status.succeeded()) << status.message;
      EXPECT_EQ(dut.State().carried_tag, -1);
      EXPECT_LT((dut.world().state().pieces[0].center - truth.translation()).norm(), 0.015);
    }
  }
}

// planner::Place's rule: a joined structure is placed by its lowest-tagged piece, whatever the
// scenario's order of the pieces and whichever piece was grasped.
TEST(Simulator, PlacesAJoinedStructureByItsLowestTaggedPiece) {
  // two abutting blocks (joined by their magnets at the start): the first declared has the higher
  // tag, so "first in the world" and "lowest tag" disagree
  Scenario s =
      Parse(ScenarioText("    - {type: block, name: far, center: [0.53, 0], tag: 9}\n"
                         "    - {type: block, name: near, center: [0.45, 0], tag: 4}\n",
                         "{pose: [0.2, 0, 0], modules: 3}"));
  for (const char* grasp : {"near", "far"}) {
    SCOPED_TRACE(std::string("grasped by the ") + grasp + " block");
    Simulator dut(s);
    ASSERT_EQ(dut.world().state().pieces[0].assembly, dut.world().state().pieces[1].assembly);
    ASSERT_TRUE(
        dut.RunToCompletion(planner::PickUp{grasp == std::string("near") ? 4 : 9}).succeeded());
    const Pose2 target = dut.EstimatedPose().pose * Pose2(0.32, 0.12, 0.6);
    const BehaviourStatus status = dut.RunToCompletion(planner::Place{target});
    ASSERT_TRUE(status.succeeded()) << status.message;
    const Pose2 truth = dut.TruePose() * dut.EstimatedPose().pose.Inverse() * target;
    const PiecePose& tag4 = dut.world().state().pieces[1];
    const PiecePose& tag9 = dut.world().state().pieces[0];
    EXPECT_LT((tag4.center - truth.translation()).norm(), 0.015);
    EXPECT_LT(std::abs(AngleDifference(tag4.yaw_rad, truth.yaw())), 0.1);
    // the other block keeps its place in the structure: 8 cm along the structure's +x
    const Position2 expected = truth * Position2(0.08, 0.0);
    EXPECT_LT((tag9.center - expected).norm(), 0.015);
    EXPECT_EQ(tag4.assembly, tag9.assembly);
  }
}

// A ramp (a wedge, and a wedge on a block, joined) set down 2 cm into a 16 cm ledge rests a corner
// on it and tips over: it falls as what it is, the upper wedge onto its block again, not through
// the block to the floor (Experiment I: the robot then met an 8 cm step where the ramp should be).
TEST(Simulator, AStackedStructureThatTipsOverLandsWithItsUpperPieceOnTheLowerOne) {
  Simulator dut(Parse(
      ScenarioText("    - {type: wedge, name: low, center: [0.45, 0], yaw_deg: 0, tag: 11}\n"
                   "    - {type: block, name: block, center: [0.53, 0], tag: 12}\n"
                   "    - {type: wedge, name: high, center: [0.53, 0], yaw_deg: 0, tag: 13}\n"
                   "    - {type: box, name: ledge, center: [0.80, 0], size: [0.4, 0.6, 0.16]}\n",
                   "{pose: [0.2, 0, 0], modules: 3}")));
  const auto& pieces = dut.world().state().pieces;
  ASSERT_EQ(pieces[0].assembly, pieces[2].assembly);
  ASSERT_NEAR(pieces[2].z_bottom_m, 0.08, 1e-9);
  ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{11}).succeeded());
  // the low wedge 30 cm ahead: the block's far face 2 cm past the ledge's face at x = 0.60
  const Pose2 target = dut.EstimatedPose().pose * Pose2(0.30, 0.0, 0.0);
  const BehaviourStatus status = dut.RunToCompletion(planner::Place{target});
  ASSERT_TRUE(status.succeeded()) << status.message;
  ASSERT_FALSE(dut.events().empty());  // it did not stand
  EXPECT_NE(dut.events().back().what.find("fell"), std::string::npos) << dut.events().back().what;
  EXPECT_NEAR(pieces[0].z_bottom_m, 0.0, 1e-9);
  EXPECT_NEAR(pieces[1].z_bottom_m, 0.0, 1e-9);
  EXPECT_NEAR(pieces[2].z_bottom_m, 0.08, 1e-9) << "the upper wedge fell through its block";
  EXPECT_LT((pieces[2].center - pieces[1].center).norm(), 1e-9);
  EXPECT_EQ(pieces[0].assembly, pieces[1].assembly);
  EXPECT_EQ(pieces[1].assembly, pieces[2].assembly);
}

TEST(Simulator, KnowsWhetherTheRobotIsTrulyInsideTheGoalZone) {
  const std::string world =
      "    - {type: table, name: t, center: [0.5, 0], size: [1.0, 0.8, 0.74]}\n"
      "    - {type: goal_zone, name: goal, color: pink, center: [0.7, 0.1], size: [0.25, 0.15]}\n";
  {
    Simulator dut(Parse(ScenarioText(world, "{pose: [0.78, 0.05, 0]}")));
    ASSERT_EQ(dut.world().model().labels.size(), 1u);
    const Label& zone = dut.world().model().labels[0];
    ASSERT_TRUE(zone.is_goal_zone);
    EXPECT_NEAR(dut.TrueZ(), 0.74, 1e-9);
    EXPECT_TRUE(dut.RobotInside(zone));
    // 0.1 m further along x is past the zone's 0.125 m half side
    ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.88, 0.05}}, 0.0}).succeeded());
    EXPECT_FALSE(dut.RobotInside(zone)) << "robot at " << dut.TruePose().ToString();
  }
  // across the zone's narrow side: y 0.1 + 0.075 is its edge
  for (const auto& [y, inside] : {std::pair{0.17, true}, std::pair{0.19, false}}) {
    Simulator dut(Parse(ScenarioText(world, fmt::format("{{pose: [0.7, {}, 0]}}", y))));
    EXPECT_EQ(dut.RobotInside(dut.world().model().labels[0]), inside) << "y = " << y;
  }
  // under the zone, on the floor: not on its surface
  {
    const std::string floor_zone =
        "    - {type: goal_zone, name: goal, color: pink, center: [0.7, 0.1], size: [0.25, "
        "0.15]}\n";
    Simulator dut(Parse(ScenarioText(floor_zone, "{pose: [0.7, 0.1, 0]}")));
    EXPECT_TRUE(dut.RobotInside(dut.world().model().labels[0]));
    Label raised = dut.world().model().labels[0];
    raised.center.z() = 0.74;
    EXPECT_FALSE(dut.RobotInside(raised));
    EXPECT_TRUE(dut.RobotInside(raised, 0.75));
  }
}

/** The colours of the blobs in the robot's front frame now. */
std::vector<std::string> BlobColours(Simulator& dut) {
  std::vector<std::string> out;
  for (const perception::Blob& b : perception::DetectBlobs(
           dut.CaptureFront(), {perception::PinkClass(), perception::GreenClass()}))
    out.push_back(b.color);
  return out;
}

TEST(Simulator, ALabelAppearsWhenItsWorldEventSays) {
  const std::string world =
      "    - {type: table, name: t, center: [0.5, 0], size: [2.0, 0.8, 0.74]}\n"
      "    - {type: goal_zone, name: green_zone, color: green, center: [1.0, 0], size: [0.2, "
      "0.2]}\n";
  // 0.5 s into the first drive (a 0.1 m drive takes 1.25 s at 0.08 m/s)
  {
    Simulator dut(Parse(ScenarioText(world, "{pose: [0.1, 0, 0]}",
                                     "world_events:\n"
                                     "  - {kind: appear, object: green_zone, drive: 1, after_s: "
                                     "0.5}\n")));
    EXPECT_TRUE(BlobColours(dut).empty());
    dut.WaitFor(5.0);  // time alone does not make it appear
    EXPECT_TRUE(BlobColours(dut).empty());
    EXPECT_TRUE(dut.world_changes().empty());
    const double start = dut.Now();
    ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.2, 0.0}}, 0.0}).succeeded());
    ASSERT_EQ(dut.world_changes().size(), 1u);
    EXPECT_NEAR(dut.world_changes()[0].time_s - start, 0.5, 0.06);
    EXPECT_NE(dut.world_changes()[0].what.find("'green_zone' appears"), std::string::npos);
    EXPECT_EQ(BlobColours(dut), std::vector<std::string>{"green"});
    EXPECT_FALSE(dut.world().model().labels[0].hidden);
  }
  // at a stated time, whatever the robot does
  {
    Simulator dut(
        Parse(ScenarioText(world, "{pose: [0.2, 0, 0]}",
                           "world_events:\n  - {kind: appear, object: green_zone, at_s: 3}\n")));
    dut.WaitFor(2.9);
    EXPECT_TRUE(BlobColours(dut).empty());
    dut.WaitFor(0.2);
    EXPECT_EQ(BlobColours(dut), std::vector<std::string>{"green"});
    ASSERT_EQ(dut.world_changes().size(), 1u);
    EXPECT_NEAR(dut.world_changes()[0].time_s, 3.0, 0.06);
  }
}

TEST(Simulator, ABoxIsSetDownWhenItsWorldEventSaysAndNothingIsInItsWay) {
  const std::string world =
      "    - {type: table, name: t, center: [0.5, 0], size: [2.0, 0.8, 0.74]}\n"
      "    - {type: box, name: crate, center: [0.6, 0, 0.74], size: [0.1, 0.1, 0.1]}\n";
  // at a stated time, in front of the robot: absent to the physics and the cameras until then
  {
    Simulator dut(Parse(ScenarioText(world, "{pose: [0.2, 0, 0]}",
                                     "world_events:\n  - {kind: appear, object: crate, at_s: "
                                     "3}\n")));
    EXPECT_NEAR(dut.world().SurfaceHeight({0.6, 0}), 0.74, 1e-9);
    dut.WaitFor(3.1);
    ASSERT_EQ(dut.world_changes().size(), 1u);
    EXPECT_NEAR(dut.world_changes()[0].time_s, 3.0, 0.06);
    EXPECT_NE(dut.world_changes()[0].what.find("'crate' set down at 0.60, 0.00, 0.74"),
              std::string::npos)
        << dut.world_changes()[0].what;
    EXPECT_NEAR(dut.world().SurfaceHeight({0.6, 0}), 0.84, 1e-9);
    // a drive into it is stopped by its face, as by any solid's
    const planner::BehaviourStatus st =
        dut.RunToCompletion(planner::DriveAlongPath{{{0.8, 0.0}}, 0.0});
    EXPECT_FALSE(st.succeeded());
    EXPECT_LT(dut.TruePose().translation().x(), 0.51) << "the sensor module's front, 4.5 cm ahead";
  }
  // over the robot's body when its time comes (5.5 s into a drive at 0.08 m/s from x = 0.2: the
  // sensor module's centre at 0.64 m, the modules behind it): set down once the robot drove off
  {
    Simulator dut(Parse(ScenarioText(world, "{pose: [0.2, 0, 0]}",
                                     "world_events:\n  - {kind: appear, object: crate, drive: 1, "
                                     "after_s: 5.5}\n")));
    const planner::BehaviourStatus st =
        dut.RunToCompletion(planner::DriveAlongPath{{{1.2, 0.0}}, 0.0});
    ASSERT_TRUE(st.succeeded()) << st.message;
    ASSERT_EQ(dut.world_changes().size(), 1u);
    EXPECT_GT(dut.world_changes()[0].time_s, 5.5 + 1.0) << "not set down on the robot";
    EXPECT_NEAR(dut.world().SurfaceHeight({0.6, 0}), 0.84, 1e-9);
  }
}

TEST(Simulator, CameraMiscalibrationPutsTheFrontCameraOffWhereTheRobotBelievesItForTheRun) {
  const auto scenario = [](const char* probability) {
    return Parse(ScenarioText(
        "    - {type: block, name: b, center: [0.45, 0], tag: 7}\n", "{pose: [0.2, 0, 0]}",
        std::string("faults:\n  - {kind: perception.camera_miscalibration, probability: ") +
            probability + ", magnitude: 2}\n"));
  };
  Simulator nominal(scenario("0")), dut(scenario("1"));
  EXPECT_TRUE(nominal.faults().empty());
  ASSERT_EQ(dut.faults().size(), 1u);
  EXPECT_EQ(dut.faults()[0].kind, FaultKind::kCameraMiscalibration);
  EXPECT_EQ(CategoryOf(dut.faults()[0].kind), FaultCategory::kPerception);
  EXPECT_DOUBLE_EQ(dut.faults()[0].time_s, 0.0) << "drawn once, before the run";
  for (int frame = 0; frame < 2; ++frame) {  // the same error in every frame
    const Eigen::Isometry3d a = nominal.CaptureFront().world_from_camera;
    const Eigen::Isometry3d b = dut.CaptureFront().world_from_camera;
    const Eigen::Vector3d axis = a.linear().col(2);  // the optical axis (z forward)
    EXPECT_NEAR(std::abs((b.translation() - a.translation()).dot(axis)), 0.05, 1e-9)
        << "2.5 cm times the magnitude along the optical axis";
    EXPECT_NEAR((b.translation() - a.translation()).norm(), 0.05, 1e-9);
    const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
    EXPECT_NEAR(angle * 180.0 / kPi, 3.0, 1e-6) << "1.5 degrees of yaw times the magnitude";
    EXPECT_NEAR(b.linear().col(1).dot(a.linear().col(1)), 1.0, 1e-12) << "about the camera's y";
  }
}

TEST(Simulator, EncoderMiscalibrationSpoilsPlacements) {
  Scenario s = Parse(ScenarioText(
      "    - {type: block, name: b, center: [0.45, 0], tag: 7}\n", "{pose: [0.2, 0, 0]}",
      "faults:\n  - {kind: hardware.encoder_miscalibration, probability: 1}\n"));
  Simulator dut(s);
  ASSERT_EQ(dut.faults().size(), 1u);
  EXPECT_EQ(dut.faults()[0].kind, FaultKind::kEncoderMiscalibration);
  ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{7}).succeeded());
  const Pose2 target = dut.EstimatedPose().pose * Pose2(0.3, 0.0, 0.0);
  ASSERT_TRUE(dut.RunToCompletion(planner::Place{target}).succeeded());
  const Pose2 truth = dut.TruePose() * dut.EstimatedPose().pose.Inverse() * target;
  EXPECT_GT((dut.world().state().pieces[0].center - truth.translation()).norm(), 0.02);
}

TEST(Simulator, OpensTheLowestDrawerAndItsContentsMakeALedge) {
  Scenario s = LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment1.yaml");
  s.robot.pose = Pose2(1.62, 0.0, 0.0);  // in front of the drawers
  Simulator dut(s);
  const BehaviourStatus status = dut.RunToCompletion(planner::OpenDrawer{0.25});
  ASSERT_TRUE(status.succeeded()) << status.message;
  EXPECT_NEAR(dut.world().state().drawer_open_m[0][0], 0.25, 1e-9);
  EXPECT_NEAR(dut.world().state().drawer_open_m[0][1], 0.0, 1e-9);
  EXPECT_NEAR(dut.TruePose().x(), 1.37, 0.02);  // it backed away pulling
  // the open drawer's contents are 16 cm up: too high for any cluster
  EXPECT_NEAR(dut.world().SurfaceHeight({1.55, 0.0}), 0.16, 1e-9);
  const BehaviourStatus climb = dut.RunToCompletion(planner::ClimbLedge{Pose2(1.3, 0, 0), 0.2});
  EXPECT_EQ(climb.failure, FailureReason::kBlockedByLedge) << climb.message;
}

TEST(Simulator, RefusesADrawerOutOfReach) {
  Simulator dut(LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment1.yaml"));
  EXPECT_EQ(dut.RunToCompletion(planner::OpenDrawer{0.25}).failure, FailureReason::kNothingInReach);
}

// Drawers of 7 cm: from the floor the arm's 2-18 cm band reaches the fronts of drawers 1 and 2.
Scenario TwoFrontsInReach() {
  return Parse(ScenarioText(
      "    - {type: desk, name: d, center: [2.0, 0], size: [0.5, 0.45, 0.72], yaw_deg: 180,\n"
      "       drawers: [{bottom: 0.0, height: 0.07}, {bottom: 0.08, height: 0.07},\n"
      "                 {bottom: 0.16, height: 0.2}]}\n",
      "{pose: [1.62, 0, 0]}"));
}

TEST(Simulator, OpensTheDrawerItIsAskedForNotTheLowestInReach) {
  Simulator dut(TwoFrontsInReach());
  const BehaviourStatus status = dut.RunToCompletion(planner::OpenDrawer{0.10, 2});
  ASSERT_TRUE(status.succeeded()) << status.message;
  const auto& open = dut.world().state().drawer_open_m[0];
  EXPECT_NEAR(open[1], 0.10, 1e-9) << "drawer 2 from the bottom";
  EXPECT_NEAR(open[0], 0.0, 1e-9) << "the lowest stays closed";
  EXPECT_NEAR(open[2], 0.0, 1e-9);
}

TEST(Simulator, WithoutADrawerNumberOpensTheLowestClosedFrontInReach) {
  Simulator dut(TwoFrontsInReach());
  ASSERT_TRUE(dut.RunToCompletion(planner::OpenDrawer{0.10}).succeeded());
  EXPECT_NEAR(dut.world().state().drawer_open_m[0][0], 0.10, 1e-9);
  EXPECT_NEAR(dut.world().state().drawer_open_m[0][1], 0.0, 1e-9);
}

TEST(Simulator, ADrawerOutOfReachFailsNamingItAndOpensNoOther) {
  Scenario s = LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment1.yaml");
  s.robot.pose = Pose2(1.62, 0.0, 0.0);  // before the drawers, on the floor
  Simulator dut(s);
  // drawer 2's front is 20-34 cm up: out of the arm's band from the floor
  const BehaviourStatus two = dut.RunToCompletion(planner::OpenDrawer{0.25, 2});
  EXPECT_EQ(two.failure, FailureReason::kNothingInReach);
  EXPECT_NE(two.message.find("drawer 2's front (z 0.20-0.34 m) is not in reach"), std::string::npos)
      << two.message;
  for (const double open : dut.world().state().drawer_open_m[0]) EXPECT_EQ(open, 0.0);
  const BehaviourStatus seven = dut.RunToCompletion(planner::OpenDrawer{0.25, 7});
  EXPECT_EQ(seven.failure, FailureReason::kNothingInReach);
  EXPECT_NE(seven.message.find("has 4 drawers, not a drawer 7"), std::string::npos)
      << seven.message;
  const BehaviourStatus bad = dut.RunToCompletion(planner::OpenDrawer{0.25, -1});
  EXPECT_EQ(bad.failure, FailureReason::kInvalidCommand) << bad.message;
  // drawer 1 is the one in reach
  ASSERT_TRUE(dut.RunToCompletion(planner::OpenDrawer{0.25, 1}).succeeded());
  EXPECT_NEAR(dut.world().state().drawer_open_m[0][0], 0.25, 1e-9);
}

// A block set on a stacked layer 1.6 cm short of its neighbour on that layer is pulled flush
// against that neighbour and joins it: the magnets act at the height it comes to rest, so a block
// on the ground layer nearby (g, 9 cm off) does not pull it, as it did when it was compared at
// the robot's ground (then it was drawn to g, 2.5 cm off b1 and 10.5 cm from b3, joined to
// nothing: the taller ramp's upper wedges stayed behind when it was lifted).
TEST(Simulator, APieceSetOnABlockIsPulledAgainstItsNeighbourOnThatLayerAndJoinsIt) {
  Simulator dut(
      Parse(ScenarioText("    - {type: block, name: g, center: [0.195, 0.10], tag: 4}\n"
                         "    - {type: block, name: b1, center: [0.30, 0.10], tag: 1}\n"
                         "    - {type: block, name: b2, center: [0.38, 0.10], tag: 2}\n"
                         "    - {type: block, name: b3, center: [0.38, 0.10], tag: 3}\n"
                         "    - {type: block, name: p, center: [0.25, -0.12], tag: 9}\n",
                         "{pose: [0, 0, 0]}")));
  const auto& pieces = dut.world().state().pieces;
  ASSERT_NEAR(pieces[3].z_bottom_m, 0.08, 1e-9) << "b3 stands on b2";
  ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{9}).succeeded());
  // on b1, 1.6 cm further from b3 than flush (its centre 9.6 cm from b3's, 8.9 cm from g's)
  const BehaviourStatus st = dut.RunToCompletion(planner::Place{Pose2(0.30 - 0.016, 0.10, 0.0)});
  ASSERT_TRUE(st.succeeded()) << st.message;
  EXPECT_NEAR(pieces[4].z_bottom_m, 0.08, 1e-6) << "it rests on b1";
  EXPECT_NEAR((pieces[4].center - pieces[3].center).norm(), 0.08, 0.002) << "flush against b3";
  EXPECT_EQ(pieces[4].assembly, pieces[3].assembly) << "joined to b3";
  EXPECT_NE(pieces[4].assembly, pieces[0].assembly) << "not to g";
}

TEST(Simulator, ReconfigurationTakesTime) {
  Simulator dut(Parse(ScenarioText("", "{pose: [0, 0, 0], configuration: Car}")));
  const BehaviourStatus status = dut.RunToCompletion(planner::Reconfigure{"Proboscis"});
  ASSERT_TRUE(status.succeeded());
  EXPECT_EQ(dut.State().configuration, "Proboscis");
  EXPECT_NEAR(status.finished_s - status.started_s, dut.timing().reconfigure_s, 0.06);
}

TEST(Simulator, CommandsRunAtTwentyHertz) {
  Simulator dut(Parse(ScenarioText("", "{pose: [0, 0, 0]}")));
  dut.Start(planner::DriveAlongPath{{{0.4, 0.0}}, std::nullopt});
  dut.WaitFor(1.0);
  EXPECT_EQ(dut.ticks(), 20);
  EXPECT_TRUE(dut.Poll().running());
  // a second Start while one runs is ignored
  dut.Start(planner::Reconfigure{"Snake"});
  EXPECT_TRUE(dut.Poll().running());
  dut.Cancel();
  EXPECT_EQ(dut.Poll().failure, FailureReason::kCancelled);
  EXPECT_NE(dut.State().configuration, "Snake");
}

TEST(Simulator, OdometryDriftsAndTagsCorrectIt) {
  // tags around a square loop; the robot drives it twice; drift with and without correction
  std::string objects;
  int tag = 30;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0.55, 0.0}, {1.0, 0.45}, {0.45, 1.0}, {0.0, 0.55}, {1.2, 1.2}}) {
    objects += fmt::format("    - {{type: block, center: [{}, {}], tag: {}}}\n", x, y, tag++);
  }
  const std::string extra =
      "sensors: {odometry: {scale_sigma: 0.03, yaw_scale_sigma: 0.05, xy_noise_per_sqrt_m: 0.01, "
      "yaw_noise_per_sqrt_m: 0.02}}\n";
  const Scenario s = Parse(ScenarioText(objects, "{pose: [0.2, 0.2, 0]}", extra));
  auto loop_error = [&](bool correct) {
    Simulator dut(s);
    dut.set_localisation(correct);
    const planner::DriveAlongPath loop{{{0.8, 0.2},
                                        {0.8, 0.8},
                                        {0.2, 0.8},
                                        {0.2, 0.2},
                                        {0.8, 0.2},
                                        {0.8, 0.8},
                                        {0.2, 0.8},
                                        {0.2, 0.2}},
                                       0.0,  // face the first tag again
                                       0.16};
    const BehaviourStatus st = dut.RunToCompletion(loop);
    EXPECT_TRUE(st.succeeded()) << st.message << " at " << dut.TruePose().ToString() << " est "
                                << dut.EstimatedPose().pose.ToString() << " corr "
                                << dut.corrections() << " frames " << dut.localisation_frames();
    if (correct) {
      EXPECT_GT(dut.corrections(), 0);
    }
    return (dut.EstimatedPose().pose.translation() - dut.TruePose().translation()).norm();
  };
  const double drifted = loop_error(false), corrected = loop_error(true);
  EXPECT_GT(drifted, 0.03);
  EXPECT_LT(corrected, 0.5 * drifted) << corrected << " vs " << drifted;
}

// A short mission touching every part of the simulator, with every fault likely.
std::uint64_t ScriptedRun(const Scenario& s, std::uint64_t seed,
                          std::vector<std::uint8_t>* pixels) {
  Simulator dut(s, seed);
  dut.RunToCompletion(planner::DriveAlongPath{{{-0.45, 0.1}}, 0.0});
  const planner::RgbdFrame front = dut.CaptureFront();
  const planner::DownFrame down = dut.CaptureDown();
  pixels->insert(pixels->end(), front.color.rgb.begin(), front.color.rgb.end());
  pixels->insert(pixels->end(), down.color.rgb.begin(), down.color.rgb.end());
  const auto* d = reinterpret_cast<const std::uint8_t*>(front.depth.depth_m.data());
  pixels->insert(pixels->end(), d, d + front.depth.depth_m.size() * sizeof(float));
  dut.RunToCompletion(planner::PickUp{3});
  dut.RunToCompletion(planner::TurnInPlace{0.5});
  return dut.StateHash();
}

TEST(Simulator, TheSameSeedReproducesARunBitForBit) {
  Scenario s = LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  for (const char* kind :
       {"perception.missed_detection", "perception.false_detection",
        "perception.feature_pose_error", "navigation.drift", "hardware.lost_command"}) {
    FaultSpec f;
    for (int k = 0; k < 7; ++k) {
      if (std::string(FaultKindName(static_cast<FaultKind>(k))) == kind)
        f.kind = static_cast<FaultKind>(k);
    }
    f.probability = 0.5;
    s.faults.push_back(f);
  }
  std::vector<std::uint8_t> a, b, c;
  const std::uint64_t ha = ScriptedRun(s, 42, &a), hb = ScriptedRun(s, 42, &b);
  const std::uint64_t hc = ScriptedRun(s, 43, &c);
  EXPECT_EQ(ha, hb);
  EXPECT_EQ(a, b);
  EXPECT_NE(ha, hc);
  EXPECT_NE(a, c);
}

TEST(Simulator, LogsEachFaultWithItsTimeAndKind) {
  const Scenario s = Parse(ScenarioText(
      "    - {type: block, name: b, center: [0.45, 0], tag: 7}\n", "{pose: [0.2, 0, 0]}",
      "faults:\n"
      "  - {kind: hardware.lost_command, probability: 1}\n"
      "  - {kind: perception.feature_pose_error, probability: 1}\n"
      "  - {kind: perception.missed_detection, probability: 1}\n"
      "  - {kind: perception.false_detection, probability: 1}\n"
      "  - {kind: setup.misplaced_object, probability: 1}\n"));
  Simulator dut(s);
  ASSERT_EQ(dut.faults().size(), 1u);
  EXPECT_EQ(CategoryOf(dut.faults()[0].kind), FaultCategory::kSetup);
  EXPECT_DOUBLE_EQ(dut.faults()[0].time_s, 0.0);
  const BehaviourStatus status =
      dut.RunToCompletion(planner::DriveAlongPath{{{0.0, 0.0}}, std::nullopt});
  EXPECT_EQ(status.failure, FailureReason::kLostCommand);
  ASSERT_EQ(dut.faults().size(), 2u);
  EXPECT_EQ(dut.faults()[1].kind, FaultKind::kLostCommand);
  EXPECT_GT(dut.faults()[1].time_s, 0.4);
  EXPECT_NEAR(dut.faults()[1].time_s, status.finished_s, 1e-9);
  dut.CaptureFront();
  ASSERT_EQ(dut.faults().size(), 5u);
  std::set<FaultKind> kinds;
  for (const FaultEvent& f : dut.faults()) kinds.insert(f.kind);
  EXPECT_TRUE(kinds.count(FaultKind::kFeaturePoseError));
  EXPECT_TRUE(kinds.count(FaultKind::kMissedDetection));
  EXPECT_TRUE(kinds.count(FaultKind::kFalseDetection));
}

// SetDownAlongMove, the set-up fault's rule: a block moved straight at another stops 3 mm short of
// it; one moved away from a block it touches goes all the way, one moved into it stops where it
// stands (to the 1 mm a scenario's pieces may overlap); a piece stacked on it is not in the way
TEST(Simulator, AMisplacedPieceKeptOnItsSurfaceStopsAtTheTablesEdgeAndTheFurniture) {
  // a table whose +x edge is at x = 0.5 m, a block 10 cm from it, a box on the table at y = 0.3
  const Scenario s = Parse(
      ScenarioText("    - {type: table, name: t, center: [0.0, 0.0], size: [1.0, 1.0, 0.7]}\n"
                   "    - {type: box, name: x, center: [0.0, 0.3, 0.7], size: [0.1, 0.1, 0.1]}\n"
                   "    - {type: block, name: a, center: [0.36, 0.0], tag: 1}\n",
                   "{pose: [-0.3, 0, 0]}"));
  const World world(s.world);
  // 20 cm toward the edge: the default model lets it go over (it falls); kept on its surface,
  // it stops with its face 0.98 of its half-side from the edge (the corners tested a hair inside)
  SetDown down = SetDownAlongMove(world, 0, Position2(0.2, 0.0), 0.0, 0.003);
  EXPECT_EQ(down.fraction, 1.0);
  down = SetDownAlongMove(world, 0, Position2(0.2, 0.0), 0.0, 0.003, /*on_its_surface=*/true);
  EXPECT_TRUE(down.left_surface);
  EXPECT_EQ(down.overlapped, -1);
  EXPECT_NEAR(0.36 + down.fraction * 0.2, 0.5 - 0.98 * 0.04, 1e-5);
  // 40 cm toward the box on the table: stopped at the box (furniture), the default goes into it
  down = SetDownAlongMove(world, 0, Position2(-0.36, 0.3), 0.0, 0.003);
  EXPECT_EQ(down.fraction, 1.0);
  down = SetDownAlongMove(world, 0, Position2(-0.36, 0.3), 0.0, 0.003, true);
  EXPECT_TRUE(down.left_surface);
  EXPECT_LT(down.fraction, 1.0);
  // a move that stays on the table: the whole move either way
  down = SetDownAlongMove(world, 0, Position2(-0.1, -0.1), 0.3, 0.003, true);
  EXPECT_EQ(down.fraction, 1.0);
  EXPECT_FALSE(down.left_surface);
}

TEST(Simulator, APieceIsSetDownAlongItsMoveClearOfTheOtherPieces) {
  const Scenario s =
      Parse(ScenarioText("    - {type: block, name: a, center: [0.0, 0.5], tag: 1}\n"
                         "    - {type: block, name: b, center: [0.2, 0.5], tag: 2}\n"
                         "    - {type: block, name: c, center: [0.0, -0.5], tag: 3}\n"
                         "    - {type: block, name: d, center: [0.08, -0.5], tag: 4}\n"
                         "    - {type: wedge, name: e, center: [0.08, -0.5, 0.08], tag: 5}\n",
                         "{pose: [-0.6, 0, 0]}"));
  const World world(s.world);
  // 12 cm between a and b: a moved 20 cm at b goes 11.7 cm
  SetDown down = SetDownAlongMove(world, 0, Position2(0.2, 0.0), 0.0, 0.003);
  EXPECT_NEAR(down.fraction, (0.12 - 0.003) / 0.2, 1e-5);
  EXPECT_EQ(down.overlapped, 1);
  // moved 5 cm at b and turned: clear, the whole move
  down = SetDownAlongMove(world, 0, Position2(0.05, 0.0), 0.5, 0.003);
  EXPECT_EQ(down.fraction, 1.0);
  EXPECT_EQ(down.overlapped, -1);
  // turned in place by 45 degrees next to b, 1.5 cm away: its corners would reach 1.7 cm further
  const World near = [&] {
    World w(s.world);
    w.mutable_state().pieces[1].center = Position2(0.095, 0.5);
    w.Rebuild();
    return w;
  }();
  down = SetDownAlongMove(near, 0, Position2(0.0, 0.0), DegToRad(90.0), 0.003);
  EXPECT_EQ(down.fraction, 1.0);  // a quarter turn: a square ends as it started (where it stands
                                  // counts, not the way there)
  down = SetDownAlongMove(near, 0, Position2(0.0, 0.0), DegToRad(45.0), 0.003);
  EXPECT_EQ(down.overlapped, 1);
  ASSERT_LT(down.fraction, 1.0);
  // where it stops, its corner is 3 mm from b's face at x = 0.055: 0.04 * sqrt(2) cos(45° - t 45°)
  EXPECT_NEAR(std::sqrt(2.0) * 0.04 * std::cos(DegToRad(45.0) * (1.0 - down.fraction)), 0.052,
              1e-5);
  // c touches d: moved away, the whole move; moved into d, 2 mm at most (the scenario's tolerance)
  down = SetDownAlongMove(world, 2, Position2(-0.05, 0.01), 0.1, 0.003);
  EXPECT_EQ(down.fraction, 1.0);
  down = SetDownAlongMove(world, 2, Position2(0.05, 0.0), 0.0, 0.003);
  EXPECT_EQ(down.overlapped, 3);
  EXPECT_NEAR(down.fraction * 0.05, 0.002, 1e-6);
  // d moved from under the wedge e stacked on it and away from c: e is not in its way
  down = SetDownAlongMove(world, 3, Position2(0.06, 0.0), 0.0, 0.003);
  EXPECT_EQ(down.fraction, 1.0);
}

// The set-up fault, at probability 1 in a world built to provoke it (two blocks and a wedge side by
// side, 1 cm apart): over 40 seeds no piece is set into another, and about half were pulled back
TEST(Simulator, AMisplacedPieceNeverOverlapsAnother) {
  const Scenario s =
      Parse(ScenarioText("    - {type: block, name: a, center: [0.0, 0.0], tag: 1}\n"
                         "    - {type: block, name: b, center: [0.09, 0.0], tag: 2}\n"
                         "    - {type: wedge, name: c, center: [0.0, 0.09], yaw_deg: 90, tag: 3}\n",
                         "{pose: [-0.6, 0, 0]}",
                         "faults:\n"
                         "  - {kind: setup.misplaced_object, probability: 1, magnitude: 2.0}\n"));
  int pulled_back = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Simulator dut(s, seed);
    ASSERT_EQ(dut.faults().size(), 1u);
    const bool pulled = dut.faults()[0].detail.find("pulled back to") != std::string::npos;
    pulled_back += pulled;
    const auto& solids = dut.world().solids();
    for (const Solid& a : solids) {
      for (const Solid& b : solids) {
        if (a.piece < 0 || b.piece <= a.piece) continue;
        // 1 cm apart as set up, so 3 mm at least (to rounding) once one is moved
        EXPECT_FALSE(FootprintsOverlap(a, b, -0.0029 / 2))
            << "seed " << seed << ": pieces " << a.piece << " and " << b.piece << "; "
            << dut.faults()[0].detail;
      }
    }
    if (pulled) {
      EXPECT_NE(dut.faults()[0].detail.find("which met piece '"), std::string::npos)
          << dut.faults()[0].detail;
    }
  }
  EXPECT_GE(pulled_back, 10);  // the world provokes it: about half the draws meet a neighbour
}

// The set-up fault in Experiment II's world (three pieces apart on a table), at probability 1 and
// twice its default size so that some draws meet a neighbour: every seed moves one piece, which
// stands where its fault event says (the distance and turn it reports, to their printed digits);
// clear of the others, it stands where it was drawn; where the drawn move met a piece, it moved the
// stated fraction of the drawn move and turn and stands beside that piece, not in it, within 3 mm
TEST(Simulator, AMisplacedPieceStandsWhereItsFaultSaysClearOfOrBesideTheOthers) {
  Scenario s = LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  s.faults = {FaultSpec{FaultKind::kMisplacedObject, 1.0, 2.0}};
  const std::regex moved(R"(piece '(\w+)' set up ([0-9.]+) m and ([-0-9.]+) deg away)");
  const std::regex pulled(
      R"(\(pulled back to ([0-9.]+) of the drawn ([0-9.]+) m and ([-0-9.]+) deg, which met piece '(\w+)'\))");
  auto index_of = [&s](const std::string& name) {
    for (std::size_t i = 0; i < s.world.pieces.size(); ++i)
      if (s.world.pieces[i].name == name) return static_cast<int>(i);
    return -1;
  };
  int clear = 0, beside = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(seed);
    const Simulator dut(s, seed);
    ASSERT_EQ(dut.faults().size(), 1u);
    const std::string& detail = dut.faults()[0].detail;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(detail, m, moved)) << detail;
    const int piece = index_of(m[1]);
    ASSERT_GE(piece, 0) << detail;
    const double dist = std::stod(m[2]), deg = std::stod(m[3]);
    const PiecePose& now = dut.world().state().pieces[piece];
    const PiecePose& was = s.world.initial_pieces[piece];
    EXPECT_NEAR((now.center - was.center).norm(), dist, 0.0006) << detail;
    EXPECT_NEAR(RadToDeg(AngleDifference(now.yaw_rad, was.yaw_rad)), deg, 0.06) << detail;
    // the other pieces stay where the scenario put them
    for (std::size_t j = 0; j < s.world.pieces.size(); ++j) {
      if (static_cast<int>(j) == piece) continue;
      EXPECT_LT((dut.world().state().pieces[j].center - s.world.initial_pieces[j].center).norm(),
                1e-12)
          << s.world.pieces[j].name;
    }
    const auto& solids = dut.world().solids();
    const auto solid_of = [&solids](int k) {
      return std::find_if(solids.begin(), solids.end(),
                          [k](const Solid& x) { return x.piece == k; });
    };
    for (std::size_t j = 0; j < s.world.pieces.size(); ++j) {
      if (static_cast<int>(j) == piece) continue;
      EXPECT_FALSE(FootprintsOverlap(*solid_of(piece), *solid_of(static_cast<int>(j)), -0.0029 / 2))
          << detail << ": into " << s.world.pieces[j].name;
    }
    std::smatch p;
    if (!std::regex_search(detail, p, pulled)) {
      ++clear;
      continue;
    }
    ++beside;
    const double fraction = std::stod(p[1]);
    EXPECT_GT(fraction, 0.0);
    EXPECT_LT(fraction, 1.0);
    // along the drawn move: that fraction of its length and of its turn (to the printed digits)
    EXPECT_NEAR(dist, fraction * std::stod(p[2]), 0.005 * std::stod(p[2]) + 0.0006) << detail;
    EXPECT_NEAR(deg, fraction * std::stod(p[3]), 0.005 * std::abs(std::stod(p[3])) + 0.06)
        << detail;
    // and no further than 3 mm from the piece it met
    const int met = index_of(p[4]);
    ASSERT_GE(met, 0) << detail;
    EXPECT_TRUE(FootprintsOverlap(*solid_of(piece), *solid_of(met), -0.0031 / 2)) << detail;
  }
  EXPECT_GE(clear, 5);   // most draws are clear of the others
  EXPECT_GE(beside, 1);  // and a few meet a neighbour
}

TEST(Simulator, ExperimentTwoBuildsTheBridgeAndCrossesTheGapWithIdealOdometry) {
  Scenario s = LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  s.sensors.odometry = OdometrySpec{0, 0, 0, 0, 0.7};
  s.faults.clear();  // the mechanics alone
  Simulator dut(s);
  map::ElevationMap m = map::ElevationMap::Covering({-2, -2}, {2.5, 2}, 0.02);
  perception::ElevationFusion fusion(&m);
  const testing::ScriptResult r = testing::RunExperimentTwo(dut, fusion);
  ASSERT_TRUE(r.ok) << r.failure << " at t=" << dut.Now();
  // the three pieces are one structure resting on both tables across the gap
  const auto& pieces = dut.world().state().pieces;
  EXPECT_EQ(pieces[0].assembly, pieces[1].assembly);
  EXPECT_EQ(pieces[1].assembly, pieces[2].assembly);
  for (const PiecePose& p : pieces) EXPECT_NEAR(p.z_bottom_m, 0.74, 1e-9);
  EXPECT_LT(pieces[0].center.x(), 0.04);  // the up wedge reaches back over the left table
  EXPECT_GT(pieces[1].center.x(), 0.12);  // the down wedge over the right one
  EXPECT_GT(dut.TruePose().x(), 0.55);    // on the right table, at the goal
  EXPECT_NEAR(dut.TrueZ(), 0.74, 1e-9);
  EXPECT_EQ(dut.State().configuration, "Arm");
  EXPECT_GE(r.pink_blobs, 1);
}

// Experiment I's mechanics (§V-A) with ideal odometry: open the lowest drawer, fetch the ramp, set
// it against the drawer's side, climb onto the contents, open the second drawer from there.
TEST(Simulator, ExperimentOneRampAgainstTheOpenDrawerReachesTheSecondDrawer) {
  Scenario s = LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment1.yaml");
  s.sensors.odometry = OdometrySpec{0, 0, 0, 0, 0.7};
  s.faults.clear();
  s.robot.pose = Pose2(1.62, 0.0, 0.0);
  Simulator dut(s);
  auto run = [&](const planner::BehaviourCommand& c) {
    const BehaviourStatus st = dut.RunToCompletion(c);
    EXPECT_TRUE(st.succeeded()) << planner::CommandName(c) << ": " << st.message;
    return st.succeeded();
  };
  ASSERT_TRUE(run(planner::OpenDrawer{0.25}));
  // the ramp (two wedges and a block, joined) stands at (0.9..1.06, -0.8): grasp it by its block
  ASSERT_TRUE(run(planner::DriveAlongPath{{{0.70, -0.8}}, 0.0}));
  ASSERT_TRUE(run(planner::PickUp{12}));
  // carry it beside the open drawer and set it rising toward +y, its top against the drawer's side
  ASSERT_TRUE(run(planner::DriveAlongPath{{{1.62, -0.80}, {1.62, -0.575}}, kPi / 2}));
  ASSERT_TRUE(run(planner::Place{Pose2(1.62, -0.325, kPi / 2)}));
  const auto& pieces = dut.world().state().pieces;
  EXPECT_EQ(pieces[0].assembly, pieces[2].assembly);  // still one ramp
  // climb it onto the drawer's contents, 16 cm up
  ASSERT_TRUE(run(planner::ClimbRamp{Pose2(1.62, -0.52, kPi / 2), 0.5}));
  EXPECT_NEAR(dut.TrueZ(), 0.16, 1e-9);
  // face the desk and open the second drawer from up there
  ASSERT_TRUE(run(planner::TurnInPlace{0.0}));
  ASSERT_TRUE(run(planner::OpenDrawer{0.08}));
  EXPECT_NEAR(dut.world().state().drawer_open_m[0][1], 0.08, 1e-9);
}

// --- scripted faults (Scenario::script) -----------------------------------------------------

const std::string kScriptBlocks =
    "    - {type: block, name: a, center: [0.45, 0], tag: 7}\n"
    "    - {type: block, name: b, center: [0.45, 0.3], tag: 8}\n";

Scenario Scripted(const std::string& script, const std::string& faults = "") {
  Scenario s = Parse(ScenarioText(kScriptBlocks, "{pose: [0.2, 0, 0], modules: 3}",
                                  (script.empty() ? "" : "script:\n" + script) + faults));
  s.sensors.odometry = OdometrySpec{0, 0, 0, 0, 0.7};  // the truth and the estimate agree
  return s;
}

int ScriptedFaults(const Simulator& dut, FaultKind kind) {
  int n = 0;
  for (const FaultEvent& f : dut.faults())
    n += f.kind == kind && f.detail.rfind("scripted: ", 0) == 0 ? 1 : 0;
  return n;
}

TEST(ScriptedFault, APieceDisplacedAtSetUpStandsExactlyWhereTheScriptSays) {
  const Simulator dut(Scripted("  - {kind: displace_piece, piece: b, move: [0.05, -0.02, 20]}\n"));
  const PiecePose& b = dut.world().state().pieces[1];
  EXPECT_NEAR(b.center.x(), 0.50, 1e-12);
  EXPECT_NEAR(b.center.y(), 0.28, 1e-12);
  EXPECT_NEAR(b.yaw_rad, DegToRad(20.0), 1e-12);
  EXPECT_NEAR(dut.world().state().pieces[0].center.x(), 0.45, 1e-12);  // a stays
  ASSERT_EQ(dut.faults().size(), 1u);
  EXPECT_EQ(dut.faults()[0].kind, FaultKind::kMisplacedObject);  // category setup, as a draw
  EXPECT_EQ(dut.faults()[0].detail,
            "scripted: piece 'b' set up 0.054 m and 20.0 deg away from its scenario pose");
}

TEST(ScriptedFault, APieceScriptedIntoAnotherAtSetUpIsAnInputErrorAtItsEntry) {
  const Scenario s = Scripted("  - {kind: displace_piece, piece: b, move: [0, -0.25, 0]}\n");
  const std::string e = testing::ErrorOf([&] { const Simulator dut(s); });
  EXPECT_NE(e.find("s.yaml:10:5: scripted set-up: piece 'b'"), std::string::npos) << e;
  EXPECT_NE(e.find("overlaps 'a'"), std::string::npos) << e;
}

TEST(ScriptedFault, DrawsNothingFromTheRandomStreams) {
  // the same seed with and without a script: the random faults fall the same (the drives take as
  // long, steered by the estimate, which a slip unseen by odometry leaves as it is)
  const std::string faults =
      "faults:\n"
      "  - {kind: navigation.drift, probability: 0.5}\n"
      "  - {kind: hardware.lost_command, probability: 0.3}\n";
  Simulator plain(Scripted("", faults), 11);
  Simulator scripted(Scripted("  - {kind: camera_mount, along: 0.03}\n"
                              "  - {kind: wheel_slip, drive: 2, move: [0.05, 0, 3]}\n",
                              faults),
                     11);
  for (Simulator* dut : {&plain, &scripted}) {
    dut->set_localisation(false);
    for (int k = 0; k < 6; ++k) {
      dut->RunToCompletion(planner::DriveAlongPath{{{0.2 - 0.1 * (k + 1), 0.0}}, 0.0});
      dut->CaptureFront();
    }
  }
  std::vector<std::string> a, b;
  for (const FaultEvent& f : plain.faults()) a.push_back(f.detail);
  for (const FaultEvent& f : scripted.faults())
    if (f.detail.rfind("scripted: ", 0) != 0) b.push_back(f.detail);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(scripted.faults().size(), a.size() + 2);
}

TEST(ScriptedFault, TheFrontCameraMountedOffIsBelievedWhereItIsNot) {
  Simulator plain(Scripted(""));
  Simulator dut(Scripted("  - {kind: camera_mount, along: 0.05, yaw_deg: 2}\n"));
  const planner::RgbdFrame a = plain.CaptureFront(), b = dut.CaptureFront();
  // the same image (the true camera is where it is), believed 5 cm further along its optical
  // axis and turned 2 deg about its vertical
  ASSERT_EQ(a.depth.depth_m.size(), b.depth.depth_m.size());
  EXPECT_TRUE(
      std::equal(a.depth.depth_m.begin(), a.depth.depth_m.end(), b.depth.depth_m.begin(),
                 [](float x, float y) { return x == y || (std::isnan(x) && std::isnan(y)); }));
  const Eigen::Isometry3d off = a.world_from_camera.inverse() * b.world_from_camera;
  EXPECT_NEAR(off.translation().z(), 0.05, 1e-9);
  EXPECT_NEAR(off.translation().head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(off.linear()).angle(), DegToRad(2.0), 1e-9);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kCameraMiscalibration), 1);
}

TEST(ScriptedFault, AWheelSlipOnTheNthDriveIsUnseenByOdometry) {
  Simulator dut(Scripted("  - {kind: wheel_slip, drive: 2, move: [0.1, 0.02, 5]}\n"));
  dut.set_localisation(false);
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.0, 0.0}}, kPi}).succeeded());
  EXPECT_NEAR((dut.TruePose().translation() - dut.EstimatedPose().pose.translation()).norm(), 0.0,
              1e-9);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 0);
  // the second drive: the robot still believes it reached its waypoint, truly 0.1 m further and
  // 2 cm aside (in its heading, -x, when it slipped) and turned 5 deg
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{-0.3, 0.0}}, kPi}).succeeded());
  EXPECT_NEAR(dut.EstimatedPose().pose.x(), -0.3, 1e-3);
  const Pose2 off = dut.EstimatedPose().pose.Inverse() * dut.TruePose();
  EXPECT_NEAR(off.translation().norm(), std::hypot(0.1, 0.02), 0.01);
  EXPECT_NEAR(std::abs(off.yaw()), DegToRad(5.0), 1e-6);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 1);
  // and only that drive
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{-0.5, 0.0}}, kPi}).succeeded());
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 1);
}

TEST(ScriptedFault, AWheelSlipOnTheNthTurnInPlaceIsUnseenByOdometry) {
  Simulator dut(Scripted("  - {kind: wheel_slip, turn: 2, move: [0, 0, 4]}\n"));
  dut.set_localisation(false);
  ASSERT_TRUE(dut.RunToCompletion(planner::TurnInPlace{1.0}).succeeded());
  EXPECT_NEAR(AngleDifference(dut.TruePose().yaw(), dut.EstimatedPose().pose.yaw()), 0.0, 1e-9);
  // a drive is not a turn: it does not count
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.1, 0.0}}, 1.0}).succeeded());
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 0);
  // the second turn: the robot believes it faces 0.5 rad, truly 4 deg further counter-clockwise
  ASSERT_TRUE(dut.RunToCompletion(planner::TurnInPlace{0.5}).succeeded());
  EXPECT_NEAR(dut.EstimatedPose().pose.yaw(), 0.5, 0.01);
  EXPECT_NEAR(AngleDifference(dut.TruePose().yaw(), dut.EstimatedPose().pose.yaw()), DegToRad(4.0),
              1e-6);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 1);
}

TEST(ScriptedFault, AWheelSlipCountsOnlyTheDrivesCarryingTheNamedPieces) {
  Simulator dut(Scripted(
      "  - {kind: wheel_slip, drive: 1, carrying: [a], after_s: 100, move: [0.05, 0, 0]}\n"));
  dut.set_localisation(false);
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.1, 0.0}}, 0.0}).succeeded());
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 0);  // not carrying a
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.2, 0.0}}, 0.0}).succeeded());
  ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{7}).succeeded());
  // a drive shorter than after_s slips as it ends
  ASSERT_TRUE(dut.RunToCompletion(planner::DriveAlongPath{{{0.1, 0.0}}, 0.0}).succeeded());
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kDrift), 1);
  EXPECT_NEAR(dut.TruePose().x() - dut.EstimatedPose().pose.x(), 0.05, 1e-6);
}

TEST(ScriptedFault, TheNthReversingCommandIsLostPartWayAndTheRobotStaysOnTheRamp) {
  Simulator dut(Parse(ScenarioText(
      WedgeToPlatform(), "{pose: [0.2, 0, 0], modules: 3}",
      "script:\n  - {kind: lost_command, command: climbRamp, reversing: true, after_s: 1.0}\n")));
  dut.set_localisation(false);
  // forward: not counted
  ASSERT_TRUE(dut.RunToCompletion(planner::ClimbRamp{Pose2(0.3, 0, 0), 0.4}).succeeded());
  ASSERT_NEAR(dut.TrueZ(), 0.08, 1e-9);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kLostCommand), 0);
  // the first reversing climbRamp: lost a second in, the robot still on the wedge's slope
  const Pose2 top = dut.EstimatedPose().pose;
  const BehaviourStatus lost = dut.RunToCompletion(planner::ClimbRamp{top, -0.4});
  EXPECT_EQ(lost.failure, FailureReason::kLostCommand) << lost.message;
  EXPECT_NEAR(lost.finished_s - lost.started_s, 1.0, 0.1);
  EXPECT_GT(dut.TrueZ(), 0.005) << "stopped on the way down";
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kLostCommand), 1);
  // the entry is spent: the rest of the way down succeeds
  const double rest = 0.4 - (top.translation() - dut.EstimatedPose().pose.translation()).norm();
  ASSERT_GT(rest, 0.0);
  EXPECT_TRUE(dut.RunToCompletion(planner::ClimbRamp{dut.EstimatedPose().pose, -rest}).succeeded());
  EXPECT_LT(dut.TrueZ(), 0.005);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kLostCommand), 1);
}

TEST(ScriptedFault, AMissedDetectionWashesThePiecesTagOutOfTheStatedFramesOnly) {
  // a glare over the tag of block a in the first two frames: those two differ from the same
  // frames without the script, and the third is the same again (the glare draws no number)
  Simulator plain(Scripted("")),
      dut(Scripted("  - {kind: missed_detection, piece: a, frames: 2}\n"));
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kMissedDetection), 1);
  for (int k = 0; k < 3; ++k) {
    const planner::DownFrame a = plain.CaptureDown(), b = dut.CaptureDown();
    if (k < 2)
      EXPECT_NE(a.color.rgb, b.color.rgb) << "frame " << k << ": the tag under glare";
    else
      EXPECT_EQ(a.color.rgb, b.color.rgb) << "the glare is over";
  }
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kMissedDetection), 1);
}

TEST(ScriptedFault, AMissedDetectionAfterAPlacementStartsWithThatPlacement) {
  Simulator dut(
      Scripted("  - {kind: missed_detection, piece: a, when: placement, n: 1, frames: 4}\n"));
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kMissedDetection), 0);
  ASSERT_TRUE(dut.RunToCompletion(planner::PickUp{7}).succeeded());
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kMissedDetection), 0) << "not at the lift";
  const Pose2 target = dut.EstimatedPose().pose * Pose2(0.3, 0.0, 0.0);
  ASSERT_TRUE(dut.RunToCompletion(planner::Place{target}).succeeded());
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kMissedDetection), 1);
}

TEST(ScriptedFault, TheNthPlacementOfAPieceLandsOffByTheStatedMove) {
  const std::string entry =
      "  - {kind: displace_piece, piece: a, when: placement, n: 2, move: [0.03, -0.02, 12]}\n";
  Simulator plain(Scripted("")), dut(Scripted(entry));
  for (int k = 0; k < 2; ++k) {
    for (Simulator* sim : {&plain, &dut}) {
      ASSERT_TRUE(sim->RunToCompletion(planner::PickUp{7}).succeeded());
      const Pose2 target = sim->EstimatedPose().pose * Pose2(0.3, -0.05 * k, 0.0);
      ASSERT_TRUE(sim->RunToCompletion(planner::Place{target}).succeeded());
    }
    if (k == 0) {
      // the first placement is as without the script
      EXPECT_EQ(ScriptedFaults(dut, FaultKind::kEncoderMiscalibration), 0);
      EXPECT_NEAR(
          (dut.world().state().pieces[0].center - plain.world().state().pieces[0].center).norm(),
          0.0, 1e-12);
    }
  }
  const PiecePose& p = plain.world().state().pieces[0];
  const PiecePose& q = dut.world().state().pieces[0];
  EXPECT_NEAR(q.center.x() - p.center.x(), 0.03, 1e-9);
  EXPECT_NEAR(q.center.y() - p.center.y(), -0.02, 1e-9);
  EXPECT_NEAR(AngleDifference(q.yaw_rad, p.yaw_rad), DegToRad(12.0), 1e-9);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kEncoderMiscalibration), 1);
}

TEST(ScriptedFault, AnArmBiasPutsEveryPlacementOffByTheStatedError) {
  Simulator plain(Scripted("")), dut(Scripted("  - {kind: arm_bias, along: 0.03, yaw_deg: 8}\n"));
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kEncoderMiscalibration), 1);
  for (int k = 0; k < 2; ++k) {
    for (Simulator* sim : {&plain, &dut}) {
      ASSERT_TRUE(sim->RunToCompletion(planner::PickUp{7}).succeeded());
      const Pose2 target = sim->EstimatedPose().pose * Pose2(0.3, -0.05 * k, 0.0);
      ASSERT_TRUE(sim->RunToCompletion(planner::Place{target}).succeeded());
    }
    // each placement, not one: 3 cm along the placed piece's own x and 8 deg more turned
    const PiecePose& p = plain.world().state().pieces[0];
    const PiecePose& q = dut.world().state().pieces[0];
    EXPECT_NEAR((Pose2(p.center, p.yaw_rad).Inverse() * Pose2(q.center, q.yaw_rad)).x(), 0.03, 1e-3)
        << k;
    EXPECT_NEAR(AngleDifference(q.yaw_rad, p.yaw_rad), DegToRad(8.0), 1e-9) << k;
  }
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kEncoderMiscalibration), 1);
}

TEST(ScriptedFault, APieceMovedBeforeItsLiftIsCarriedWhereItWasPushed) {
  Simulator plain(Scripted(""));
  Simulator dut(
      Scripted("  - {kind: displace_piece, piece: a, when: lift, move: [0.02, 0.01, 0]}\n"));
  for (Simulator* sim : {&plain, &dut})
    ASSERT_TRUE(sim->RunToCompletion(planner::PickUp{7}).succeeded());
  const Position2 d = dut.world().state().pieces[0].center - plain.world().state().pieces[0].center;
  EXPECT_NEAR(d.x(), 0.02, 1e-9);
  EXPECT_NEAR(d.y(), 0.01, 1e-9);
  EXPECT_EQ(ScriptedFaults(dut, FaultKind::kMisplacedObject), 1);
}

TEST(ScriptedFault, APiecePushedBeforeItsLiftStopsShortOfAnotherInTheWay) {
  // b 30 cm to a's left; pushed 40 cm toward it, a stops short of b, not in it
  Simulator dut(Scripted("  - {kind: displace_piece, piece: a, when: lift, move: [0, 0.4, 0]}\n"));
  dut.RunToCompletion(planner::PickUp{7});  // out of reach now: the lift may fail
  const auto& solids = dut.world().solids();
  const auto of = [&solids](int k) {
    return *std::find_if(solids.begin(), solids.end(),
                         [k](const Solid& x) { return x.piece == k; });
  };
  EXPECT_FALSE(SolidsOverlap(of(0), of(1)));
  EXPECT_GT(dut.world().state().pieces[0].center.y(), 0.1);
  EXPECT_LT(dut.world().state().pieces[0].center.y(), 0.23);
  ASSERT_EQ(ScriptedFaults(dut, FaultKind::kMisplacedObject), 1);
  EXPECT_NE(dut.faults().back().detail.find("of the stated move: another solid was in the way"),
            std::string::npos)
      << dut.faults().back().detail;
}

}  // namespace
}  // namespace rampart::sim
