#include <gtest/gtest.h>

#include <random>

#include "planner/relocalize_internal.hpp"
#include "rampart/common/units.hpp"

namespace rampart::planner {
namespace {

// ramp-160 (data/structures/ramp-160.yaml): a block at x 0.12, a wedge at 0.04, a wedge on the
// block
std::vector<SlotAndSighting> Ramp160(const Pose2& site, const Position2& low_wedge_off,
                                     double block_turn_rad = 0.0) {
  const Pose2 block(0.12, 0, 0), low(0.04, 0, 0), high(0.12, 0, 0);
  const Pose2 low_seen = site * low;
  return {{block, site * block * Pose2(0, 0, block_turn_rad), true},
          {low, Pose2(low_seen.translation() + low_wedge_off, low_seen.yaw()), false},
          {high, site * high, false}};
}

TEST(StandsAsDesigned, TakesAnAssembledRampSeenWithTheDriftOfMinutesBetweenSightings) {
  const Pose2 site(0.95, -0.83, -0.04);
  // Experiment I seed 10: the low wedge seen 4.2 cm nearer the block than its slot
  const auto dut = StandsAsDesigned(Ramp160(site, {0.042, 0.0}), 0.05, 0.26);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), site.x(), 1e-9);
  EXPECT_NEAR(dut->y(), site.y(), 1e-9);
  EXPECT_NEAR(dut->yaw(), site.yaw(), 1e-9);
}

TEST(StandsAsDesigned, RefusesAPieceASlotAwayOrTurned) {
  const Pose2 site(1.0, 0.0, 0.3);
  // a wedge 8 cm off (beside, not against, the block) is not in its slot
  EXPECT_FALSE(StandsAsDesigned(Ramp160(site, {-0.08, 0.0}), 0.05, 0.26).has_value());
  // nor is a wedge turned 20 degrees
  std::vector<SlotAndSighting> turned = Ramp160(site, {0.0, 0.0});
  turned[1].seen = turned[1].seen * Pose2(0, 0, 0.35);
  EXPECT_FALSE(StandsAsDesigned(turned, 0.05, 0.26).has_value());
  // a single piece is no assembly
  EXPECT_FALSE(StandsAsDesigned({turned[0]}, 0.05, 0.26).has_value());
}

TEST(StandsAsDesigned, ABlockTurnedAQuarterTurnStillStandsInItsSlot) {
  // the reference is the block: its tag gives its heading modulo 90 degrees, and a wedge's
  // slot is read from it, so the wedge is compared square to the block's real heading
  std::vector<SlotAndSighting> slots = Ramp160(Pose2(0.5, 0.5, 0.0), {0.0, 0.0});
  std::swap(slots[0], slots[1]);  // the low wedge as the reference, the block compared
  slots[1].seen = slots[1].seen * Pose2(0, 0, kPi / 2);
  EXPECT_TRUE(StandsAsDesigned(slots, 0.05, 0.26).has_value());
  slots[1].seen = slots[1].seen * Pose2(0, 0, kPi / 4);  // 45 degrees off any quarter turn
  EXPECT_FALSE(StandsAsDesigned(slots, 0.05, 0.26).has_value());
}

// ramp-160's slots: block 0, low wedge 1, high wedge 2 resting on the block
const std::vector<int> kRamp160RestsOn = {-1, -1, 0};

TEST(LargestStandingSubset, FindsTheBlockAndItsWedgeWhenTheLowWedgeWasMoved) {
  const Pose2 site(1.017, -0.802, 0.001);
  // Experiment I seed 16: the low wedge set up 9.9 cm and 31.5 degrees away
  std::vector<SlotAndSighting> slots = Ramp160(site, {0.0, 0.0});
  slots[1].seen = Pose2(0.854, -0.888, 0.550);
  ASSERT_FALSE(StandsAsDesigned(slots, 0.05, 0.26).has_value());
  const auto dut = LargestStandingSubset(slots, kRamp160RestsOn, 0.05, 0.26);
  ASSERT_TRUE(dut.has_value());
  EXPECT_EQ(dut->slots, (std::vector<std::size_t>{0, 2}));
  EXPECT_NEAR(dut->site.x(), site.x(), 1e-9);
  EXPECT_NEAR(dut->site.y(), site.y(), 1e-9);
  EXPECT_NEAR(dut->site.yaw(), site.yaw(), 1e-9);
}

TEST(LargestStandingSubset, TakesAllThreeWhenTheRampStandsAssembled) {
  const Pose2 site(0.5, 0.2, -0.3);
  const auto dut = LargestStandingSubset(Ramp160(site, {0.01, 0.0}), kRamp160RestsOn, 0.05, 0.26);
  ASSERT_TRUE(dut.has_value());
  EXPECT_EQ(dut->slots.size(), 3u);
}

TEST(LargestStandingSubset, NeverKeepsAPieceStandingWithoutWhatItRestsOn) {
  const Pose2 site(1.0, 0.0, 0.0);
  // the block moved away: the two wedges still abut as designed, but the high one would stand
  // on nothing; no other pair stands together
  std::vector<SlotAndSighting> slots = Ramp160(site, {0.0, 0.0});
  slots[0].seen = Pose2(1.4, 0.5, 0.2);
  EXPECT_FALSE(LargestStandingSubset(slots, kRamp160RestsOn, 0.05, 0.26).has_value());
}

TEST(LargestStandingSubset, PiecesLyingApartOnTheGroundAsTheDesignsByChanceAreNoAssembly) {
  // taller-ledge: of six loose pieces, two lay within 5 cm of the design's relative pose; with
  // nothing stacked that is chance, not an assembly
  std::vector<SlotAndSighting> slots = Ramp160(Pose2(1.0, 0.0, 0.0), {0.0, 0.0});
  slots[2].seen = Pose2(0.3, -0.5, 1.0);
  EXPECT_FALSE(LargestStandingSubset(slots, {-1, -1, -1}, 0.05, 0.26).has_value());
  // the same pair with the high wedge on the block: stacked, so standing
  const auto dut =
      LargestStandingSubset(Ramp160(Pose2(1.0, 0.0, 0.0), {0.3, 0.2}), kRamp160RestsOn, 0.05, 0.26);
  ASSERT_TRUE(dut.has_value());
  EXPECT_EQ(dut->slots, (std::vector<std::size_t>{0, 2}));
}

// bridge-160 (data/structures/bridge-160.yaml): a wedge at x 0.04, a block at 0.12, a wedge
// turned round at 0.20, all on the ground
const std::vector<int> kBridge160RestsOn = {-1, -1, -1};
std::vector<SlotAndSighting> Bridge160(const Pose2& site) {
  const Pose2 up(0.04, 0, 0), block(0.12, 0, 0), down(0.20, 0, kPi);
  return {{up, site * up, false}, {block, site * block, true}, {down, site * down, false}};
}

TEST(LargestStandingSubset, TakesPiecesOnTheGroundSeenJoinedByTheirMagnetsAsStanding) {
  // a set-up fault leaves the block against the first
  // wedge's back face, 4.5 cm aside and 8 degrees turned; the second wedge lies elsewhere
  std::vector<SlotAndSighting> slots = Bridge160(Pose2(-0.34, 0.28, 0.0));
  slots[0].seen = Pose2(-0.30, 0.28, 0.0);
  slots[1].seen = Pose2(-0.223, 0.235, -0.138);
  slots[2].seen = Pose2(-0.30, -0.28, kPi);
  // nothing stacked: no standing part without the magnets' evidence
  EXPECT_FALSE(LargestStandingSubset(slots, kBridge160RestsOn, 0.05, 0.26).has_value());
  const auto dut = LargestStandingSubset(slots, kBridge160RestsOn, 0.05, 0.26, 0.02);
  ASSERT_TRUE(dut.has_value());
  EXPECT_EQ(dut->slots, (std::vector<std::size_t>{0, 1}));
}

TEST(LargestStandingSubset, PiecesOnTheGroundNotFlushAreNotJoined) {
  // the block 4 cm short of flush against the wedge (within the 5 cm of a chance lie, beyond
  // the magnets' pull): not joined, so no standing part
  std::vector<SlotAndSighting> slots = Bridge160(Pose2(1.0, 0.0, 0.0));
  slots[1].seen = slots[1].seen * Pose2(0.04, 0.0, 0.0);
  slots[2].seen = Pose2(0.3, -0.5, 1.0);
  EXPECT_FALSE(LargestStandingSubset(slots, kBridge160RestsOn, 0.05, 0.26, 0.02).has_value());
  // flush, it is
  slots[1].seen = slots[1].seen * Pose2(-0.035, 0.0, 0.0);
  const auto dut = LargestStandingSubset(slots, kBridge160RestsOn, 0.05, 0.26, 0.02);
  ASSERT_TRUE(dut.has_value());
  EXPECT_EQ(dut->slots, (std::vector<std::size_t>{0, 1}));
}

TEST(SeenJoined, NeedsAbuttingSlotsAndSeenCentresAsFarApart) {
  const std::vector<SlotAndSighting> s = Bridge160(Pose2(0.0, 0.0, 0.5));
  EXPECT_TRUE(SeenJoined(s[0], s[1], 0.02));
  // the two wedges' slots are 16 cm apart: never joined to each other directly
  EXPECT_FALSE(SeenJoined(s[0], s[2], 0.02));
  SlotAndSighting apart = s[1];
  apart.seen = apart.seen * Pose2(0.025, 0.0, 0.0);
  EXPECT_FALSE(SeenJoined(s[0], apart, 0.02));
}

TEST(LargestStandingSubset, FindsNothingAmongPiecesLyingApart) {
  std::vector<SlotAndSighting> slots = Ramp160(Pose2(1.0, 0.0, 0.0), {0.0, 0.0});
  slots[0].seen = Pose2(1.4, 0.5, 0.2);
  slots[1].seen = Pose2(0.3, -0.5, 1.0);
  slots[2].seen = Pose2(0.9, 0.6, -1.0);
  EXPECT_FALSE(LargestStandingSubset(slots, kRamp160RestsOn, 0.05, 0.26).has_value());
  // one rests_on per slot, or nothing
  EXPECT_FALSE(LargestStandingSubset(Ramp160(Pose2(), {0.0, 0.0}), {-1}, 0.05, 0.26).has_value());
}

TEST(RampShortOfFeltStep, AFaceMetOnTheSlopeIsTheLedgesOwnEdge) {
  // Experiment I seed 21: the ramp set against the edge located at x 1.570 (camera 5 cm off);
  // the climb stopped 12.4 cm up with the step felt at x 1.508
  const Pose2 ledge(1.570, 0.029, 0.0);
  const auto dut = RampShortOfFeltStep(ledge, Position2(1.508, 0.03), 0.124, 0.015, 0.08);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(*dut, 0.015 + 0.062, 1e-9);
  // the same along a turned ledge: measured along its axis
  const Pose2 turned(1.0, 1.0, kPi / 2);
  const auto along = RampShortOfFeltStep(turned, Position2(1.01, 0.95), 0.124, 0.015, 0.08);
  ASSERT_TRUE(along.has_value());
  EXPECT_NEAR(*along, 0.015 + 0.05, 1e-9);
}

TEST(RampShortOfFeltStep, StoppedAtTheLowWedgesTopTheEdgeIsUnderTheLiftedBlock) {
  // seed 124: stopped 7.9 cm up, a 16 cm face 10.7 cm before the edge as located
  const Pose2 ledge(1.552, 0.05, 0.0);
  const auto dut = RampShortOfFeltStep(ledge, Position2(1.445, 0.052), 0.079, 0.015, 0.08);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(*dut, 0.015 + 0.107 - 0.038, 1e-9);
}

TEST(RampShortOfFeltStep, AStopLowOnTheSlopeOrAtTheFootIsNotTakenForTheLowWedgesTop) {
  // a stop under a block's height + 1.5 cm is not by itself "at the low wedge's top" (the ramp
  // would be set 3.8 cm too near); only 1.5 cm either side of 8 cm is
  const Pose2 ledge(1.552, 0.05, 0.0);
  const Position2 felt(1.445, 0.052);  // 10.7 cm before the edge as located
  for (const double up : {0.0, 0.002, 0.03, 0.064, 0.096, 0.124}) {
    const auto dut = RampShortOfFeltStep(ledge, felt, up, 0.015, 0.08);
    ASSERT_TRUE(dut.has_value()) << up;
    EXPECT_NEAR(*dut, 0.015 + 0.107, 1e-9) << "stopped " << up << " m up";
  }
  for (const double up : {0.066, 0.08, 0.094}) {
    const auto dut = RampShortOfFeltStep(ledge, felt, up, 0.015, 0.08);
    ASSERT_TRUE(dut.has_value()) << up;
    EXPECT_NEAR(*dut, 0.015 + 0.107 - 0.038, 1e-9) << "stopped " << up << " m up";
  }
}

TEST(RampShortOfFeltStep, GivesNothingForAStepAtOrBeyondTheEdgeFarBeforeItOrBesideIt) {
  const Pose2 ledge(1.5, 0.0, 0.0);
  EXPECT_FALSE(RampShortOfFeltStep(ledge, Position2(1.52, 0.0), 0.12, 0.015, 0.08).has_value());
  EXPECT_FALSE(RampShortOfFeltStep(ledge, Position2(1.30, 0.0), 0.12, 0.015, 0.08).has_value());
  EXPECT_FALSE(RampShortOfFeltStep(ledge, Position2(1.45, 0.25), 0.12, 0.015, 0.08).has_value());
}

TEST(LandmarkDrift, IsTheMedianShiftOfTheFreshSightingsFromTheMappedPosition) {
  const Position2 mapped(1.73, -0.055);
  // Experiment I seed 2: the label seen at (1.663, 0.028) three times
  const auto dut =
      LandmarkDrift(mapped, {{1.6630, 0.0281}, {1.6627, 0.0280}, {1.6629, 0.0281}}, 2, 0.01, 0.15);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), -0.0671, 1e-4);
  EXPECT_NEAR(dut->y(), 0.0831, 1e-4);
}

TEST(LandmarkDrift, OneFrameWithAPoseErrorDoesNotMoveIt) {
  const Position2 mapped(2.0, 0.0);
  const auto dut =
      LandmarkDrift(mapped, {{2.03, 0.0}, {2.13, 0.09}, {2.031, 0.001}}, 2, 0.01, 0.15);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), 0.031, 1e-9);
  EXPECT_NEAR(dut->y(), 0.001, 1e-9);
}

TEST(LandmarkDrift, NoDriftWhenTooFewSightingsNoiseOrAnotherObject) {
  const Position2 mapped(2.0, 0.0);
  EXPECT_FALSE(LandmarkDrift(mapped, {{2.05, 0.0}}, 2, 0.01, 0.15).has_value());
  EXPECT_FALSE(LandmarkDrift(mapped, {}, 2, 0.01, 0.15).has_value());
  EXPECT_FALSE(LandmarkDrift(mapped, {{2.005, 0.0}, {2.004, 0.002}}, 2, 0.01, 0.15).has_value());
  EXPECT_FALSE(LandmarkDrift(mapped, {{2.2, 0.1}, {2.2, 0.1}}, 2, 0.01, 0.15).has_value());
}

// Experiment I's drawers: fronts on the line x = 1.73, facing the robot (their normal, from the
// robot into them, +x), the label on them at y = 0
std::vector<Position2> FrontPoints(const Pose2& front, double noise_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise_m);
  std::vector<Position2> pts;
  for (double y = -0.20; y <= 0.20 + 1e-9; y += 0.01)
    for (int k = 0; k < 3; ++k) pts.push_back(front * Position2(n(rng), y));
  return pts;
}

TEST(FitFrontLine, FindsTheFrontsNormalWithinATenthOfADegreeFromNoisyDepth) {
  const Pose2 front(1.73, 0.02, DegToRad(5.0));
  std::vector<Position2> pts = FrontPoints(front, 0.003, 7);
  // a stray pixel 8 cm before the fronts (the open drawer's rim) is dropped as an outlier
  pts.push_back(front * Position2(-0.08, 0.05));
  pts.push_back(front * Position2(-0.08, 0.06));
  const auto dut = FitFrontLine(pts, Position2(1, 0), 40, 0.2);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(RadToDeg(std::atan2(dut->normal.y(), dut->normal.x())), 5.0, 0.1);
  EXPECT_EQ(dut->inliers, static_cast<int>(pts.size()) - 2);
  EXPECT_LT(dut->rms_m, 0.004);
  EXPECT_NEAR(front.ToBody(dut->point).x(), 0.0, 0.002);  // on the fronts' line
}

TEST(FitFrontLine, TheNormalPointsFromTheViewerIntoTheFronts) {
  const Pose2 front(1.73, 0.0, 0.0);
  const auto dut = FitFrontLine(FrontPoints(front, 0.001, 3), Position2(-1, 0.1), 40, 0.2);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->normal.x(), -1.0, 1e-3);  // a viewer beyond the fronts looks along -x
}

TEST(FitFrontLine, RefusesTooFewPointsOrTooShortASpan) {
  const Pose2 front(1.73, 0.0, 0.0);
  std::vector<Position2> pts = FrontPoints(front, 0.001, 5);
  pts.resize(30);  // 30 points, from y = -0.20 to -0.11
  EXPECT_FALSE(FitFrontLine(pts, Position2(1, 0), 40, 0.2).has_value());
  EXPECT_FALSE(FitFrontLine(pts, Position2(1, 0), 20, 0.2).has_value());  // spans 9 cm only
  EXPECT_TRUE(FitFrontLine(pts, Position2(1, 0), 20, 0.05).has_value());
  EXPECT_FALSE(FitFrontLine({}, Position2(1, 0), 2, 0.0).has_value());
}

TEST(LandmarkPoseDrift, MovesALedgeBeforeTheLabelWithTheTurnOfTheEstimate) {
  // the estimate drifted 6 cm back and turned 4 degrees while the ramp was carried (Experiment I
  // seed 11: the label appeared (-0.051, +0.048) m and +3.4 deg away); the ledge, 0.25 m before
  // the label, moves with the rigid motion, not with the label's shift alone
  const Pose2 truth_drift(-0.06, 0.01, DegToRad(4.0));
  const Position2 label(1.73, 0.0);
  const Pose2 ledge(1.48, 0.0, 0.0);
  const Position2 label_now = truth_drift * label;
  const double yaw_now = truth_drift.yaw();
  const Pose2 dut = LandmarkPoseDrift(label, 0.0, label_now, yaw_now);
  const Pose2 moved = dut * ledge;
  const Pose2 want = truth_drift * ledge;
  EXPECT_NEAR(moved.x(), want.x(), 1e-9);
  EXPECT_NEAR(moved.y(), want.y(), 1e-9);
  EXPECT_NEAR(moved.yaw(), want.yaw(), 1e-9);
  // the label's shift alone would leave the ledge 1.7 cm off sideways and 4 degrees turned
  const Position2 by_shift = ledge.translation() + (label_now - label);
  EXPECT_GT((by_shift - want.translation()).norm(), 0.015);
}

TEST(LandmarkPoseDrift, NoDriftIsTheIdentity) {
  const Pose2 dut = LandmarkPoseDrift({1.73, 0.05}, 0.3, {1.73, 0.05}, 0.3);
  EXPECT_NEAR(dut.x(), 0.0, 1e-12);
  EXPECT_NEAR(dut.y(), 0.0, 1e-12);
  EXPECT_NEAR(dut.yaw(), 0.0, 1e-12);
}

TEST(DrawerEdge, IsThePullBeforeTheFrontsSquareToThemOnTheLineThroughThePointGiven) {
  // the lowest drawer pulled 0.25 m out of fronts at x = 1.73: its open end at x = 1.48
  const Pose2 dut = DrawerEdge({1.73, 0.1}, 0.0, 0.25, {1.41, 0.03});
  EXPECT_NEAR(dut.x(), 1.48, 1e-9);
  EXPECT_NEAR(dut.y(), 0.03, 1e-9);
  EXPECT_NEAR(dut.yaw(), 0.0, 1e-9);
  // fronts turned 10 degrees (the estimate's heading): the edge turns with them
  const double yaw = DegToRad(10.0);
  const Pose2 front({1.73, 0.0}, yaw);
  const Pose2 turned = DrawerEdge(front.translation(), yaw, 0.25, front * Position2(-0.3, 0.04));
  const Position2 in_front = front.ToBody(turned.translation());
  EXPECT_NEAR(in_front.x(), -0.25, 1e-9);
  EXPECT_NEAR(in_front.y(), 0.04, 1e-9);
  EXPECT_NEAR(turned.yaw(), yaw, 1e-9);
}

TEST(MedianHeading, IgnoresOneWrongFrameAndWrapsAroundPi) {
  EXPECT_NEAR(MedianHeading({0.10, 0.11, 0.45}), 0.11, 1e-12);
  const double dut = MedianHeading({DegToRad(179.0), DegToRad(-179.0), DegToRad(178.5)});
  EXPECT_NEAR(std::abs(AngleDifference(dut, DegToRad(179.0))), 0.0, 1e-9);
}

}  // namespace
}  // namespace rampart::planner

namespace rampart::planner {
namespace {

// ramp-160: slot 0 the low wedge, slot 1 the block, slot 2 the upper wedge on the block
TEST(StayedBehind, APieceLeftOnItsSupportTakesTheSupportWithIt) {
  const std::vector<int> rests_on = {-1, -1, 1};
  // seed 45: lifted by the low wedge, only the upper wedge's tag seen where it was
  EXPECT_EQ(StayedBehind(rests_on, {2}, 0), (std::vector<std::size_t>{1, 2}));
  // a piece on the ground brings nothing; the lifted piece is never listed
  EXPECT_EQ(StayedBehind(rests_on, {1}, 0), (std::vector<std::size_t>{1}));
  EXPECT_EQ(StayedBehind(rests_on, {2}, 1), (std::vector<std::size_t>{2}));
  EXPECT_TRUE(StayedBehind(rests_on, {}, 0).empty());
}

TEST(StayedBehind, FollowsAStackDownAndListsEachSlotOnce) {
  // taller-ledge's ramp-240: a wedge on two blocks (3 on 2 on 1), another block beside
  const std::vector<int> rests_on = {-1, -1, 1, 2};
  EXPECT_EQ(StayedBehind(rests_on, {3, 2, 3}, 0), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(StayedBehind(rests_on, {3, 7}, 0), (std::vector<std::size_t>{1, 2, 3}))
      << "a slot out of range is ignored";
}

TEST(CoveredBySeen, ABlockUnderASeenStandingWedgeIsCovered) {
  // ramp-160: low wedge 0, block 1, upper wedge 2 on the block
  const std::vector<int> rests_on = {-1, -1, 1};
  // seed 151: block and upper wedge standing (partial assembly), only the wedge seen
  EXPECT_TRUE(CoveredBySeen(rests_on, 1, {1, 2}, {false, false, true}));
  EXPECT_FALSE(CoveredBySeen(rests_on, 1, {1, 2}, {false, false, false}))
      << "the wedge on it not seen";
  EXPECT_FALSE(CoveredBySeen(rests_on, 1, {1}, {false, false, true}))
      << "the wedge seen is not standing on it (not placed)";
  EXPECT_FALSE(CoveredBySeen(rests_on, 0, {0, 1, 2}, {false, true, true}))
      << "nothing rests on the low wedge";
  EXPECT_FALSE(CoveredBySeen(rests_on, 1, {7}, {true, true, true})) << "a slot out of range";
}

// Experiment I seed 74: the estimate 54 cm and 38 deg off; the label appears 0.76 m from the
// map's, at its height, in each frame, beside a reflection on the floor nearer the map's
TEST(FarLabelSeen, FindsTheLabelFarFromTheMapsAtItsHeightAndNotAReflectionNearer) {
  const Eigen::Vector3d near(1.731, -0.011, 0.43);
  const std::vector<std::vector<Eigen::Vector3d>> frames = {
      {{1.80, -0.10, 0.0}, {2.045, -0.696, 0.431}},
      {{2.047, -0.694, 0.429}},
      {{2.044, -0.697, 0.432}, {1.75, 0.05, 0.02}}};
  const std::optional<Position2> dut = FarLabelSeen(frames, near, 1.0, 0.10, 2);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), 2.045, 1e-9);
  EXPECT_NEAR(dut->y(), -0.696, 1e-9);
}

TEST(FarLabelSeen, NothingFromOneFrameFramesThatDisagreeOrBlobsBeyondTheWindow) {
  const Eigen::Vector3d near(1.731, -0.011, 0.43);
  EXPECT_FALSE(FarLabelSeen({{{2.0, -0.6, 0.43}}, {}, {}}, near, 1.0, 0.10, 2))
      << "seen in one frame of three";
  EXPECT_FALSE(FarLabelSeen({{{2.0, -0.6, 0.43}}, {{1.7, 0.2, 0.43}}}, near, 1.0, 0.10, 2))
      << "two sightings 0.85 m apart: not one label";
  EXPECT_FALSE(FarLabelSeen({{{2.9, -0.4, 0.43}}, {{2.9, -0.4, 0.43}}}, near, 1.0, 0.10, 2))
      << "1.2 m from the map's label";
  EXPECT_FALSE(FarLabelSeen({{{2.0, -0.6, 0.25}}, {{2.0, -0.6, 0.25}}}, near, 1.0, 0.10, 2))
      << "18 cm below the label's height";
}

// Experiment I seed 118: fronts facing -11.1 deg at the reference sighting, +13.9 deg now
TEST(MatchDrawerSighting, FrontsTurnedMoreThanADriftButNearTheLabelAreTheDrawersTurned) {
  const Position2 ref(1.706, -0.273), now(1.455, 0.063);
  const double ref_yaw = DegToRad(-11.1);
  EXPECT_EQ(MatchDrawerSighting(ref, ref_yaw, now, DegToRad(13.9), 0.45, 0.40, 0.785),
            DrawerMatch::kTurned);
  EXPECT_EQ(MatchDrawerSighting(ref, ref_yaw, now, DegToRad(5.0), 0.45, 0.40, 0.785),
            DrawerMatch::kDrift);
  EXPECT_EQ(MatchDrawerSighting(ref, ref_yaw, now, DegToRad(40.0), 0.45, 0.40, 0.785),
            DrawerMatch::kOther)
      << "51 deg: not the fronts";
  EXPECT_EQ(
      MatchDrawerSighting(ref, ref_yaw, Position2(1.2, 0.2), DegToRad(-11.1), 0.45, 0.40, 0.785),
      DrawerMatch::kOther)
      << "the label 0.69 m off";
  EXPECT_EQ(MatchDrawerSighting(ref, DegToRad(179.0), now, DegToRad(-170.0), 0.45, 0.40, 0.785),
            DrawerMatch::kDrift)
      << "11 deg across the wrap";
}

// look_behind (Exp. II seed 188): the far wedge, believed at (-0.455, -0.051, -3.069) when the
// bridge was lifted from (-0.90, -0.03, 0.0); the robot then turned and drove to a viewpoint
// beyond the wedge, on its incline's side
const Pose2 kFarWedge(-0.455, -0.051, -3.069);
const Pose2 kLiftedAt(-0.90, -0.03, 0.0);

TEST(InclineViewpoint, StandsBeforeTheWedgesInclineFacingIt) {
  const Pose2 dut = InclineViewpoint(Pose2(0.1, 0.2, 0.0), 0.30);
  EXPECT_NEAR(dut.x(), -0.2, 1e-9);
  EXPECT_NEAR(dut.y(), 0.2, 1e-9);
  EXPECT_NEAR(dut.yaw(), 0.0, 1e-9);
  // the far wedge of a bridge faces the robot's side: its incline, and the viewpoint, toward
  // the gap, the robot facing back toward the wedge
  const Pose2 far = InclineViewpoint(kFarWedge, 0.30);
  EXPECT_NEAR(far.x(), -0.455 + 0.30 * std::cos(0.0726), 1e-3);
  EXPECT_NEAR(far.y(), -0.051 + 0.30 * std::sin(0.0726), 1e-3);
  EXPECT_NEAR(far.yaw(), kFarWedge.yaw(), 1e-9);
  EXPECT_NEAR((far.translation() - kFarWedge.translation()).norm(), 0.30, 1e-9);
}

TEST(StayedWhereItLay, AWedgeSeenWhereItLayAfterTheRobotDroveOnStayedBehind) {
  const Pose2 now = InclineViewpoint(kFarWedge, 0.30);
  // the lift would have carried it with the robot, 0.15 m from where it lay
  const Pose2 carried = now * kLiftedAt.Inverse() * kFarWedge;
  ASSERT_GT((carried.translation() - kFarWedge.translation()).norm(), 0.12);
  EXPECT_TRUE(StayedWhereItLay(Pose2(-0.44, -0.06, -3.0), kFarWedge, kLiftedAt, now, 0.06));
  EXPECT_FALSE(StayedWhereItLay(carried, kFarWedge, kLiftedAt, now, 0.06)) << "it came along";
  EXPECT_FALSE(StayedWhereItLay(Pose2(-0.385, -0.051, -3.069), kFarWedge, kLiftedAt, now, 0.06))
      << "7 cm from where it lay: not that piece's place";
}

TEST(StayedWhereItLay, CannotTellFromTheLiftingStanceItself) {
  // back where it lifted, a carried piece would be where it lay: the two are not told apart
  EXPECT_FALSE(StayedWhereItLay(kFarWedge, kFarWedge, kLiftedAt, kLiftedAt, 0.06));
}

}  // namespace
}  // namespace rampart::planner
