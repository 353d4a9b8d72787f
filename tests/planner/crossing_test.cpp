#include <gtest/gtest.h>

#include <vector>

#include "planner/crossing_internal.hpp"

namespace rampart::planner {
namespace {

// the gap of Experiment II as a camera mounted 5 cm off along its axis maps it: its middle at
// x = 0.02 and 0.18 m wide, where the true gap runs from x = 0 to 0.16
const Pose2 kMappedGap(0.02, -0.01, 0.003);
constexpr double kMappedWidth_m = 0.18;
constexpr double kFront_m = 0.05;

TEST(CorrectedFeltDrop, MovesTheDropByTheEstimatesCorrectionWhereTheRobotStood) {
  // seed 150: the drive stopped at the drop believed at (-0.10, -0.17), 6 cm short of where the
  // robot stood; looking around there a tag moved the estimate to (-0.05, -0.19)
  const Pose2 felt(-0.10, -0.17, -0.39);
  const std::optional<Pose2> dut = CorrectedFeltDrop(felt, Position2(-0.05, -0.19));
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), -0.05, 1e-9);
  EXPECT_NEAR(dut->y(), -0.19, 1e-9);
  EXPECT_NEAR(dut->yaw(), -0.39, 1e-9) << "the heading is kept";
  // the edge it says moves as much: 5.4 cm nearer the gap along the robot's heading
  const std::vector<Pose2> before = {felt}, after = {*dut};
  const Pose2 gap(0.05, -0.11, -0.04);
  const std::optional<double> was = FeltEdgeShift(gap, 0.20, before, kFront_m, 0.2, 0.0);
  const std::optional<double> now = FeltEdgeShift(gap, 0.20, after, kFront_m, 0.2, 0.0);
  ASSERT_TRUE(was && now);
  EXPECT_GT(*now - *was, 0.04);
}

TEST(CorrectedFeltDrop, KeepsTheDropForNoiseACorrectionAlongTheEdgeOrAnImplausibleJump) {
  const Pose2 felt(-0.04, 0.0, 0.0);
  EXPECT_FALSE(CorrectedFeltDrop(felt, Position2(-0.025, 0.01)).has_value()) << "1.5 cm: noise";
  // seed 43: 2 cm across the robot's heading moves the felt edge along itself only
  EXPECT_FALSE(CorrectedFeltDrop(felt, Position2(-0.04, 0.025)).has_value()) << "across";
  EXPECT_FALSE(CorrectedFeltDrop(felt, Position2(0.14, 0.05)).has_value()) << "19 cm: a bad tag";
  EXPECT_TRUE(CorrectedFeltDrop(felt, Position2(-0.065, 0.01)).has_value()) << "2.5 cm back";
  EXPECT_TRUE(CorrectedFeltDrop(Pose2(-0.04, 0.0, kPi / 2), Position2(-0.03, 0.025)).has_value())
      << "2.5 cm along a robot facing +y";
}

TEST(FeltEdgeShift, MovesTheGapToTheEdgeTheWheelsFeltEightCentimetresOff) {
  // seed 26: the drive stopped at the drop with the robot at x = -0.039, the edge 5 cm ahead
  const std::vector<Pose2> felt = {Pose2(-0.039, -0.028, -0.047)};
  const std::optional<double> dut = FeltEdgeShift(kMappedGap, kMappedWidth_m, felt, kFront_m);
  ASSERT_TRUE(dut.has_value());
  // the near edge was mapped at 0.02 - 0.09 = -0.07 and felt at 0.011 (the gap's frame turned
  // 0.003 rad): the gap moves 8.1 cm toward the far side
  EXPECT_NEAR(*dut, 0.081, 0.002);
}

TEST(FeltEdgeShift, IgnoresADropFeltBesideTheGapOrFacingAcrossIt) {
  const std::vector<Pose2> felt = {
      Pose2(-0.039, 0.45, 0.0),  // 0.46 m beside the gap's middle: another edge
      Pose2(-0.039, 0.0, 1.57),  // facing along the gap, not across it: a side edge
      Pose2(-0.25, 0.0, 0.0)};   // its edge 0.14 m before the mapped near edge
  EXPECT_FALSE(FeltEdgeShift(kMappedGap, kMappedWidth_m, felt, kFront_m).has_value());
}

TEST(FeltEdgeShift, TheDropNearestTheMappedEdgeDecidesAndUnderNoiseNothingMoves) {
  // the second drop puts the edge at -0.065, 0.5 cm from the mapped -0.07: it is the nearest,
  // and that little is noise
  const std::vector<Pose2> felt = {Pose2(-0.039, 0.0, 0.0), Pose2(-0.115, 0.05, 0.0)};
  EXPECT_FALSE(FeltEdgeShift(kMappedGap, kMappedWidth_m, felt, kFront_m).has_value());
  // a drop 3 cm nearer than mapped moves the gap back by as much
  const std::vector<Pose2> nearer = {Pose2(-0.15, 0.05, 0.0)};
  const std::optional<double> dut = FeltEdgeShift(kMappedGap, kMappedWidth_m, nearer, kFront_m);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(*dut, -0.03, 1e-3);
}

// Experiment II seed 191: the bridge-160 (its pieces at -0.08, 0, 0.08 of its frame, 0.24 m long)
// set down with its near end 10 cm beyond the 16 cm gap's near edge, on the far table
const Pose2 kBridgeBeyond(0.221, 0.017, 0.0);
constexpr double kNearEnd_m = -0.12, kFarEnd_m = 0.12;

TEST(BridgeShiftToFeltEdge, BringsABridgeLyingBeyondTheGapBackAcrossIt) {
  // the crossing stopped 5 cm before the edge at x = 0, facing along the bridge
  const std::optional<double> dut =
      BridgeShiftToFeltEdge(kBridgeBeyond, kNearEnd_m, kFarEnd_m, 0.16, Position2(0.0, 0.01), 0.02);
  ASSERT_TRUE(dut.has_value());
  // its near end goes from 0.101 to 4 cm before the edge: half of 24 - 16 cm rests on each side
  EXPECT_NEAR(*dut, -0.141, 1e-3);
  EXPECT_NEAR(kBridgeBeyond.x() + *dut + kNearEnd_m, -0.04, 1e-3);
}

TEST(BridgeShiftToFeltEdge, LeavesABridgeThatStartsAtTheEdgeOrADropElsewhere) {
  // the near end 0.5 cm beyond the felt edge: the wheels reach it, the drop was something else
  const Pose2 across(0.075, 0.0, 0.0);
  EXPECT_FALSE(
      BridgeShiftToFeltEdge(across, kNearEnd_m, kFarEnd_m, 0.16, Position2(-0.05, 0.0), 0.0)
          .has_value());
  // a drop felt 0.3 m beside the bridge (the table's side edge)
  EXPECT_FALSE(
      BridgeShiftToFeltEdge(kBridgeBeyond, kNearEnd_m, kFarEnd_m, 0.16, Position2(0.0, 0.32), 0.0)
          .has_value());
  // felt while facing across the bridge's axis
  EXPECT_FALSE(
      BridgeShiftToFeltEdge(kBridgeBeyond, kNearEnd_m, kFarEnd_m, 0.16, Position2(0.0, 0.01), 1.2)
          .has_value());
}

TEST(BridgeShiftToFeltEdge, RestsAtLeastTwoCentimetresWhenTheMapSaysTheGapIsAsLongAsTheBridge) {
  const std::optional<double> dut =
      BridgeShiftToFeltEdge(kBridgeBeyond, kNearEnd_m, kFarEnd_m, 0.24, Position2(0.0, 0.0), 0.0);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(kBridgeBeyond.x() + *dut + kNearEnd_m, -0.02, 1e-3);
}

Extent2 ZoneAt(double cx, double cy, double sx, double sy) {
  Extent2 e;
  e.min = Position2(cx - sx / 2, cy - sy / 2);
  e.max = Position2(cx + sx / 2, cy + sy / 2);
  return e;
}

TEST(SideRoomShift, SlidesAFeatureNineCentimetresFromTheTablesSideTowardTheirMiddle) {
  // seed 6: the gap measured from the axis 0.09 m toward -y (the tables' side edge) and 0.50 m
  // (the search's end) toward +y: the axis moves 0.11 m to have 0.20 m on its short side
  EXPECT_NEAR(SideRoomShift(0.09, 0.50), 0.11, 1e-12);
  // mirrored: toward -y
  EXPECT_NEAR(SideRoomShift(0.50, 0.09), -0.11, 1e-12);
  // a gap 0.30 m long in all: the axis goes to its middle, not beyond it
  EXPECT_NEAR(SideRoomShift(0.04, 0.26), 0.11, 1e-12);
}

TEST(SideRoomShift, LeavesAFeatureWithRoomBothSidesOrNoneOrANoiseOfACentimetre) {
  EXPECT_EQ(SideRoomShift(0.30, 0.40), 0.0);  // room both sides
  EXPECT_EQ(SideRoomShift(0.10, 0.12), 0.0);  // a short gap seen, or a fresh map's narrow view
  EXPECT_EQ(SideRoomShift(0.19, 0.50), 0.0);  // 1 cm short of the room: noise
  EXPECT_EQ(SideRoomShift(0.10, 0.20), 0.0);  // the other side has no more than the room
}

TEST(ZoneSeenAgain, TakesTheZoneSeenAThirdOfAMetreAwayAfterAHeadingDrift) {
  // seed 104: located at (0.70, -0.03), 0.30 x 0.26 m; seen again after an 11 degree drift of
  // the estimate's heading at (0.71, 0.30), 0.32 x 0.26 m
  const Extent2 before = ZoneAt(0.70, -0.03, 0.30, 0.26);
  EXPECT_TRUE(ZoneSeenAgain(before, ZoneAt(0.71, 0.30, 0.32, 0.26)));
}

TEST(ZoneSeenAgain, RefusesABlobOfAnotherSizeOrTooFarFromTheZone) {
  const Extent2 before = ZoneAt(0.70, -0.03, 0.30, 0.26);
  // a pink reflection: a few centimetres across where the zone is
  EXPECT_FALSE(ZoneSeenAgain(before, ZoneAt(0.70, -0.03, 0.04, 0.03)));
  // the zone cut in half by the image border
  EXPECT_FALSE(ZoneSeenAgain(before, ZoneAt(0.70, 0.04, 0.30, 0.12)));
  // the right size, but 0.6 m away: not the drift of one mission
  EXPECT_FALSE(ZoneSeenAgain(before, ZoneAt(0.70, 0.57, 0.30, 0.26)));
  // the bounds themselves
  EXPECT_TRUE(ZoneSeenAgain(before, ZoneAt(0.70, 0.469, 0.379, 0.181)));
}

TEST(ZoneWithinBlindReach, TakesAZoneNearerThanTheCamerasRangeOnTheRobotsTable) {
  // seed 170 across the bridge: the robot at (0.42, -0.06) on the far table (ground 0.738 m), the
  // zone seen at (0.68, 0.07), 0.31 x 0.25 m, on the table top (0.74 m): 0.29 m away
  SeenLabel zone;
  zone.position = Eigen::Vector3d(0.68, 0.07, 0.74);
  zone.extent = ZoneAt(0.68, 0.07, 0.31, 0.25);
  EXPECT_TRUE(ZoneWithinBlindReach(zone, Position2(0.42, -0.06), 0.738, 0.6, 0.03));
  // from the near table, across the gap: 1.1 m away, the camera sees it again from there
  EXPECT_FALSE(ZoneWithinBlindReach(zone, Position2(-0.42, -0.06), 0.738, 0.6, 0.03));
  // as near, but on another level (the floor below, a platform above): not driven into
  EXPECT_FALSE(ZoneWithinBlindReach(zone, Position2(0.42, -0.06), 0.0, 0.6, 0.03));
  EXPECT_FALSE(ZoneWithinBlindReach(zone, Position2(0.42, -0.06), 0.78, 0.6, 0.03));
  // no complete sighting: no extent to drive into
  zone.extent.reset();
  EXPECT_FALSE(ZoneWithinBlindReach(zone, Position2(0.42, -0.06), 0.738, 0.6, 0.03));
}

TEST(ZoneSightingCorrects, TakesTheSameZoneSeenFromAboveOnlyWhenItMovesBeyondTheMargin) {
  // seed 170: believed at (0.62, -0.12), 0.27 x 0.27 m (resight_zone's look after a 10 deg
  // slip); the downward camera across the bridge sees it at (0.71, 0.11), 0.25 x 0.25 m
  const Extent2 before = ZoneAt(0.62, -0.12, 0.27, 0.27);
  EXPECT_TRUE(ZoneSightingCorrects(before, ZoneAt(0.71, 0.11, 0.25, 0.25)));
  // within the goal test's 3 cm margin: nothing to drive for
  EXPECT_FALSE(ZoneSightingCorrects(before, ZoneAt(0.64, -0.11, 0.26, 0.26)));
  EXPECT_TRUE(ZoneSightingCorrects(before, ZoneAt(0.65, -0.11, 0.26, 0.26)));
  // not the same zone: a part of it (10 cm wide), or 0.6 m away
  EXPECT_FALSE(ZoneSightingCorrects(before, ZoneAt(0.71, 0.11, 0.10, 0.25)));
  EXPECT_FALSE(ZoneSightingCorrects(before, ZoneAt(1.20, 0.25, 0.25, 0.25)));
}

}  // namespace
}  // namespace rampart::planner
