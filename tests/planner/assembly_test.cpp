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

}  // namespace
}  // namespace rampart::planner
