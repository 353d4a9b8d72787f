#include <gtest/gtest.h>

#include "rampart/common/units.hpp"
#include "rampart/planner/navigation.hpp"

namespace rampart::planner {
namespace {

// Experiment II seed 70 (session 5): the far wedge seen at (-0.440, -0.051, 3.059) after its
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
// the arm put it, (-0.455, -0.051, -3.069); the block, sent flush against it, seen 3.1 cm and
// 6.4 deg from flush: within the 5 cm a placement against an unseen neighbour is taken to, not
// within the 2 cm and 8 deg a joint is held to. The magnets did not join them.
TEST(AbutsFlush, ABlockSeenBeyondTheJointsToleranceOfAnUnseenWedgeLeavesTheJointInDoubt) {
  const Pose2 wedge(-0.455, -0.051, -3.069);
  const Pose2 flush = AbuttingTarget(wedge, false, wedge.yaw(), kBlockInWedge, true, false, 0.0);
  const Pose2 seen(-0.565, -0.060, -2.958);
  EXPECT_NEAR((seen.translation() - flush.translation()).norm(), 0.031, 1e-3);
  EXPECT_TRUE(AbutsFlush(seen, flush, true, 0.05, 0.21)) << "taken loosely";
  EXPECT_FALSE(AbutsFlush(seen, flush, true, 0.020, 0.14)) << "in doubt";
  // seed 42 (completes): the block 0.3 cm from flush against its unseen wedge, not in doubt
  const Pose2 wedge42(-0.407, 0.046, -3.132);
  const Pose2 flush42 =
      AbuttingTarget(wedge42, false, wedge42.yaw(), kBlockInWedge, true, false, 0.0);
  EXPECT_TRUE(AbutsFlush(Pose2(-0.487, 0.048, -3.090), flush42, true, 0.020, 0.14));
}

}  // namespace
}  // namespace rampart::planner
