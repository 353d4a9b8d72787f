#include <gtest/gtest.h>

#include "rampart/common/units.hpp"
#include "rampart/planner/navigation.hpp"

namespace rampart::planner {
namespace {

// An Experiment II situation: the far wedge seen at (-0.440, -0.051, 3.059) after its
// placement; the block, set against it, seen at (-0.520, -0.066, 3.058), 2.1 cm from flush
const Pose2 kWedgeSeen(-0.440, -0.051, 3.059);
const Pose2 kBlockInWedge(0.08, 0.0, 0.0);  // the block's slot in the wedge's slot frame

TEST(AbutsFlush, AcceptsABlockWithinTheTwoSightingsErrorOfFlushAgainstItsNeighbour) {
  const Pose2 flush =
      AbuttingTarget(kWedgeSeen, false, kWedgeSeen.yaw(), kBlockInWedge, true, false, 0.0);
  EXPECT_NEAR(flush.x(), -0.520, 1e-3);
  EXPECT_NEAR(flush.y(), -0.045, 1e-3);
  const Pose2 seen(-0.520, -0.066, 3.058);
  EXPECT_TRUE(AbutsFlush(seen, flush, true, 0.04, 0.21));
  // 2.1 cm: not within the 2 cm a placement against a seen neighbour is held to
  EXPECT_FALSE(AbutsFlush(seen, flush, true, 0.02, 0.21));
}

TEST(AbutsFlush, CountsABlocksHeadingModuloAQuarterTurnAndAWedgesWhole) {
  const Pose2 flush(-0.52, -0.045, 3.059);
  EXPECT_TRUE(AbutsFlush(Pose2(-0.52, -0.045, 3.059 - kPi / 2), flush, true, 0.04, 0.21));
  EXPECT_FALSE(AbutsFlush(Pose2(-0.52, -0.045, 3.059 - kPi / 2), flush, false, 0.04, 0.21));
  // seed 118: the block seen 10 degrees off its neighbour's heading (both truly square)
  EXPECT_TRUE(AbutsFlush(Pose2(-0.52, -0.045, 3.059 - DegToRad(10)), flush, true, 0.04, 0.21));
  EXPECT_FALSE(AbutsFlush(Pose2(-0.52, -0.045, 3.059 - DegToRad(13)), flush, true, 0.04, 0.21));
}

TEST(AbutsFlush, RejectsAPieceThatLandedAPieceFurtherOn) {
  // seed 70's second try: the block lifted with the wedge joined to it and both set down 8 cm on
  const Pose2 flush(-0.52, -0.045, 3.059);
  EXPECT_FALSE(AbutsFlush(Pose2(-0.608, -0.031, 3.081), flush, true, 0.04, 0.21));
  // across the joint: 4.5 cm aside
  EXPECT_FALSE(AbutsFlush(Pose2(-0.52, 0.0, 3.059), flush, true, 0.04, 0.21));
}

// look_behind's doubt (Exp. II seed 188): the far wedge unseen after its placement, believed where
// the arm sent it, (-0.455, -0.051, -3.069); the block, sent flush against it, seen 11.0 cm from
// that belief (flush is 8 cm): outside the 2 cm the magnets pull, so they cannot have joined the
// two as the robot believes them (truly the block was 14 deg off the wedge and did not join).
TEST(WithinMagnetsPull, ABlockSeenBeyondThePullOfAnUnseenWedgeLeavesTheJointInDoubt) {
  const Pose2 wedge(-0.455, -0.051, -3.069);
  EXPECT_FALSE(WithinMagnetsPull(Pose2(-0.565, -0.060, -2.958), wedge, 0.08, 0.02, DegToRad(10)));
  // seed 85 (completes): the block 3.9 cm off its target but 8.8 cm from its wedge, 1.9 deg
  // turned: within the pull
  EXPECT_TRUE(WithinMagnetsPull(Pose2(-0.555, -0.067, -3.019), Pose2(-0.480, -0.021, -3.052), 0.08,
                                0.02, DegToRad(10)));
}

TEST(WithinMagnetsPull, CountsTheHeadingModuloAQuarterTurnAndOnlyTheDistanceBeyondFlush) {
  const Pose2 wedge(-0.406, -0.003, 3.085);
  // seed 123: the block seen 11.6 deg turned from its wedge
  EXPECT_FALSE(WithinMagnetsPull(Pose2(-0.464, 0.011, 2.882), wedge, 0.08, 0.02, DegToRad(10)));
  EXPECT_FALSE(WithinMagnetsPull(Pose2(-0.486, -0.003, 3.085 - DegToRad(11)), wedge, 0.08, 0.02,
                                 DegToRad(10)))
      << "flush, but turned 11 deg";
  EXPECT_TRUE(WithinMagnetsPull(Pose2(-0.486, -0.003, 3.085 - DegToRad(9)), wedge, 0.08, 0.02,
                                DegToRad(10)));
  EXPECT_TRUE(
      WithinMagnetsPull(Pose2(-0.486, -0.003, 3.085 - kPi / 2), wedge, 0.08, 0.02, DegToRad(10)))
      << "a quarter turn is square";
  // seed 149 (completes with the camera's fix): the block 5.2 cm from its wedge's belief, nearer
  // than flush: toward the wedge, whose belief is off (the two cannot overlap)
  EXPECT_TRUE(WithinMagnetsPull(Pose2(-0.503, -0.086, -3.140), Pose2(-0.453, -0.070, 3.071), 0.08,
                                0.02, DegToRad(10)));
  EXPECT_TRUE(WithinMagnetsPull(Pose2(-0.505, -0.003, 3.085), wedge, 0.08, 0.02, DegToRad(10)));
  EXPECT_FALSE(WithinMagnetsPull(Pose2(-0.510, -0.003, 3.085), wedge, 0.08, 0.02, DegToRad(10)));
}

}  // namespace
}  // namespace rampart::planner
