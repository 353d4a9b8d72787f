#include "rampart/planner/crossing.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace rampart::planner {
namespace {

// the gap of Experiment II as a camera mounted 5 cm off along its axis maps it: its middle at
// x = 0.02 and 0.18 m wide, where the true gap runs from x = 0 to 0.16
const Pose2 kMappedGap(0.02, -0.01, 0.003);
constexpr double kMappedWidth_m = 0.18;
constexpr double kFront_m = 0.05;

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

TEST(LateralShiftToSpan, KeepsACrossingLineWhoseNeighboursAllShowBothEdges) {
  std::vector<double> lateral;
  std::vector<bool> spanned;
  for (int k = -15; k <= 15; ++k) {
    lateral.push_back(0.02 * k);
    spanned.push_back(true);
  }
  const std::optional<double> dut =
      LateralShiftToSpan(lateral, spanned, 0.10, {0.0, 0.04, -0.04, 0.08, -0.08});
  ASSERT_TRUE(dut.has_value());
  EXPECT_DOUBLE_EQ(*dut, 0.0);
}

TEST(LateralShiftToSpan, MovesALineNearATablesSideInwardByTheLeastThatKeepsItOnBothTables) {
  // seed 6: the tables' side 9 cm to the right of the crossing line (lines beyond -0.08 show
  // no far table): the line moves 4 cm left, the least of the candidates that keeps 10 cm of
  // table on either side
  std::vector<double> lateral;
  std::vector<bool> spanned;
  for (int k = -15; k <= 15; ++k) {
    lateral.push_back(0.02 * k);
    spanned.push_back(0.02 * k >= -0.08 - 1e-9);
  }
  const std::optional<double> dut =
      LateralShiftToSpan(lateral, spanned, 0.10, {0.0, 0.04, -0.04, 0.08, -0.08});
  ASSERT_TRUE(dut.has_value());
  EXPECT_DOUBLE_EQ(*dut, 0.04);
}

TEST(LateralShiftToSpan, FindsNothingWhenNoCandidateFitsBetweenTheSides) {
  std::vector<double> lateral;
  std::vector<bool> spanned;
  for (int k = -15; k <= 15; ++k) {
    lateral.push_back(0.02 * k);
    spanned.push_back(std::abs(0.02 * k) <= 0.06);  // a strip 12 cm wide: narrower than 20 cm
  }
  EXPECT_FALSE(LateralShiftToSpan(lateral, spanned, 0.10, {0.0, 0.04, -0.04}).has_value());
  EXPECT_FALSE(LateralShiftToSpan({}, {}, 0.10, {0.0}).has_value());
}

TEST(RelocatedGap, MovesTheGapByTheDriftTheFreshLookShows) {
  // seed 97: the estimate 14 cm off along the gap's axis by the time the bridge was assembled
  const Pose2 mapped(0.08, -0.03, 0.0);
  const Pose2 seen(0.22, 0.0, -0.10);
  const std::optional<Pose2> dut = RelocatedGap(mapped, seen, 0.025, 0.0436, 0.30, 0.52);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), 0.22, 1e-12);
  EXPECT_NEAR(dut->yaw(), -0.10, 1e-12);
}

TEST(RelocatedGap, KeepsTheMappedGapForSamplingNoiseAndForAnotherEdge) {
  const Pose2 mapped(0.08, -0.03, 0.0);
  // 1.5 cm and 1 deg: the fresh look's own sampling
  EXPECT_FALSE(RelocatedGap(mapped, Pose2(0.095, -0.03, 0.017), 0.025, 0.0436, 0.30, 0.52));
  // 40 cm away or turned 45 deg: not the same gap
  EXPECT_FALSE(RelocatedGap(mapped, Pose2(0.48, -0.03, 0.0), 0.025, 0.0436, 0.30, 0.52));
  EXPECT_FALSE(RelocatedGap(mapped, Pose2(0.08, -0.03, 0.79), 0.025, 0.0436, 0.30, 0.52));
  // a turn alone of 5 deg is a drift
  EXPECT_TRUE(RelocatedGap(mapped, Pose2(0.08, -0.03, 0.087), 0.025, 0.0436, 0.30, 0.52));
}

}  // namespace
}  // namespace rampart::planner
