#include "rampart/planner/relocalize.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rampart::planner
