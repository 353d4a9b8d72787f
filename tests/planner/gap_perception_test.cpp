#include <gtest/gtest.h>

#include <random>

#include "planner/gap_perception_internal.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/planner/types.hpp"

namespace rampart::planner {
namespace {

TEST(BridgeAtItsLimit, ABridge160OnAGapReadTwentyCentimetresIsAtItsLimit) {
  // bridge-160: two wedges and a block, 0.24 m; the library's minimum support 2 cm, 1 cm tight
  EXPECT_TRUE(BridgeAtItsLimit(0.24, 0.20, 0.02, 0.01));   // 2 cm a side: a +5 cm camera's read
  EXPECT_TRUE(BridgeAtItsLimit(0.24, 0.19, 0.02, 0.01));   // 2.5 cm a side
  EXPECT_FALSE(BridgeAtItsLimit(0.24, 0.18, 0.02, 0.01));  // 3 cm a side: not below the limit
  EXPECT_FALSE(BridgeAtItsLimit(0.24, 0.16, 0.02, 0.01));  // the true 16 cm gap, 4 cm a side
  // bridge-80: two wedges, 0.16 m
  EXPECT_TRUE(BridgeAtItsLimit(0.16, 0.12, 0.02, 0.01));
  EXPECT_FALSE(BridgeAtItsLimit(0.16, 0.08, 0.02, 0.01));
  // no tightness asked: only a bridge below the minimum support itself
  EXPECT_FALSE(BridgeAtItsLimit(0.24, 0.20, 0.02, 0.0));
  EXPECT_TRUE(BridgeAtItsLimit(0.24, 0.21, 0.02, 0.0));
}

TEST(CorrectGapForCameraBias, AShortCameraWidensTheGapAndMovesItsMiddleFurther) {
  // a camera mounted 5 cm short, which puts the near edge 3.5 cm before the felt one: the gap
  // read 0.12 m (felt near edge, camera's far edge) is 0.155 m, its middle 1.75 cm further, the
  // near edge where it was felt
  const CorrectedGap g = CorrectGapForCameraBias(0.12, -0.035);
  EXPECT_NEAR(g.width_m, 0.155, 1e-12);
  EXPECT_NEAR(g.shift_m, 0.0175, 1e-12);
  EXPECT_NEAR(g.shift_m - g.width_m / 2, 0.0 - 0.12 / 2, 1e-12);  // the near edge stays
  // a camera mounted long, as recalibrate_camera takes it: b narrower, b / 2 nearer
  const CorrectedGap l = CorrectGapForCameraBias(0.20, 0.04);
  EXPECT_NEAR(l.width_m, 0.16, 1e-12);
  EXPECT_NEAR(l.shift_m, -0.02, 1e-12);
  EXPECT_NEAR(l.shift_m - l.width_m / 2, -0.10, 1e-12);
  // no bias: as measured
  EXPECT_EQ(CorrectGapForCameraBias(0.16, 0.0).width_m, 0.16);
  EXPECT_EQ(CorrectGapForCameraBias(0.16, 0.0).shift_m, 0.0);
}

TEST(BridgeSpans, Bridge80DoesNotSpanTheGapAShortCameraReadNarrow) {
  // bridge-80 (0.16 m) on the 0.12 m read: 2 cm a side, the library's minimum
  EXPECT_TRUE(BridgeSpans(0.16, 0.12, library::kMinBridgeSupport_m));
  // on the 0.155 m the corrected camera reads: 2.5 mm a side
  EXPECT_FALSE(BridgeSpans(0.16, 0.155, library::kMinBridgeSupport_m));
  // bridge-160 (0.24 m) spans it, 4.25 cm a side, and a gap up to 0.20 m
  EXPECT_TRUE(BridgeSpans(0.24, 0.155, library::kMinBridgeSupport_m));
  EXPECT_TRUE(BridgeSpans(0.24, 0.20, library::kMinBridgeSupport_m));
  EXPECT_FALSE(BridgeSpans(0.24, 0.205, library::kMinBridgeSupport_m));
}

// At the boundary of the library's minimum support (kMinBridgeSupport_m = 2 cm a side), a tenth
// of a millimetre either way; a gap as wide as the bridge is never spanned; a larger support
// asked shrinks the gaps spanned by twice as much.
TEST(BridgeSpans, SpansTheGapsThatLeaveTheSupportAskedOnBothSides) {
  EXPECT_TRUE(BridgeSpans(0.24, 0.2000, 0.02));  // 2 cm a side: enough
  EXPECT_TRUE(BridgeSpans(0.24, 0.1999, 0.02));
  EXPECT_FALSE(BridgeSpans(0.24, 0.2001, 0.02));  // 1.995 cm a side
  EXPECT_TRUE(BridgeSpans(0.48, 0.44, 0.02));     // 0.48 m, the longest a bridge may be
  EXPECT_FALSE(BridgeSpans(0.48, 0.441, 0.02));
  EXPECT_FALSE(BridgeSpans(0.24, 0.24, 0.02));
  EXPECT_FALSE(BridgeSpans(0.24, 0.30, 0.02));
  // no support asked: the bridge spans gaps up to its own length
  EXPECT_TRUE(BridgeSpans(0.24, 0.24, 0.0));
  EXPECT_FALSE(BridgeSpans(0.24, 0.2401, 0.0));
  // 4 cm a side: a 0.24 m bridge spans 0.16 m, not 0.161 m
  EXPECT_TRUE(BridgeSpans(0.24, 0.16, 0.04));
  EXPECT_FALSE(BridgeSpans(0.24, 0.161, 0.04));
}

TEST(SightGapNarrower, AnUnderReadCameraBiasIsMendedByTheFreshWidth) {
  // measured 0.200 m (felt near edge, the far edge of a camera mounted 5 cm long), a bias of
  // +1.6 cm read against the felt edge, taken 0.184 m; sight_gap's fresh frames see 0.156 m. The
  // width as measured is 4.4 cm wider than seen (over 4 cm): the centring lacks 2.8 cm, the
  // bridge goes 1.4 cm nearer (half of 2.8 cm), as if centred from the felt edge on the width seen
  EXPECT_NEAR(SightGapNarrower(0.184, 0.016, 0.156, 0.04), 0.028, 1e-12);
  // without a bias read (narrowed 0): the map's width decides alone
  EXPECT_NEAR(SightGapNarrower(0.205, 0.0, 0.150, 0.04), 0.055, 1e-12);
  EXPECT_EQ(SightGapNarrower(0.184, 0.0, 0.156, 0.04), 0.0);  // 2.8 cm: the fit's noise
  // a bias read right (+4 cm of a 0.20 m read): 0.16 m taken, 0.155 m seen, 4.5 cm as measured:
  // the centring lacks 5 mm only
  EXPECT_NEAR(SightGapNarrower(0.16, 0.04, 0.155, 0.04), 0.005, 1e-12);
  // the bias over-read (the taken width narrower than seen): the bridge does not go further
  EXPECT_EQ(SightGapNarrower(0.15, 0.06, 0.158, 0.04), 0.0);
  // a gap as measured within 4 cm of the seen one: not triggered, whatever was taken
  EXPECT_EQ(SightGapNarrower(0.17, 0.02, 0.155, 0.04), 0.0);
}

TEST(EstimateCameraAxisBias, MeasuresACameraMappingTheNearEdgeFiveCentimetresFurther) {
  // the wheels felt the edge 0.080 m before the gap's middle; a camera mounted 5 cm off along its
  // axis puts it 3-5 cm further on 13 lines (its sampling is ~3 cm)
  std::vector<double> edges;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> sample(-0.01, 0.01);
  for (int k = 0; k < 13; ++k) edges.push_back(-0.080 + 0.040 + sample(rng));
  const auto dut = EstimateCameraAxisBias(edges, -0.080);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->bias_m, 0.040, 0.01);
  EXPECT_EQ(dut->lines, 13);
  EXPECT_LT(dut->spread_m, 0.01);
}

TEST(EstimateCameraAxisBias, GivesTheSignOfACameraMappingNearer) {
  const std::vector<double> edges{-0.13, -0.12, -0.13, -0.14, -0.13, -0.12};
  const auto dut = EstimateCameraAxisBias(edges, -0.08);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->bias_m, -0.05, 1e-9);
}

TEST(EstimateCameraAxisBias, IsRobustToAFewLinesThatMissedTheEdge) {
  // two lines ran through a hole of the map and found the table 20 cm further back
  const std::vector<double> edges{-0.04, -0.04, -0.28, -0.05, -0.04, -0.30, -0.04, -0.05};
  const auto dut = EstimateCameraAxisBias(edges, -0.08);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->bias_m, 0.04, 0.006);
}

TEST(EstimateCameraAxisBias, RefusesTooFewLinesOrARaggedEdge) {
  EXPECT_FALSE(EstimateCameraAxisBias({-0.04, -0.04, -0.05}, -0.08).has_value());
  EXPECT_FALSE(EstimateCameraAxisBias({}, -0.08).has_value());
  // values scattered over 20 cm: no single shift explains them
  const std::vector<double> ragged{-0.30, -0.02, -0.20, -0.10, -0.26, 0.0, -0.16};
  EXPECT_FALSE(EstimateCameraAxisBias(ragged, -0.08).has_value());
}

TEST(EstimateCameraAxisBias, FindsNoBiasWhereTheCameraAgreesWithTheFeltEdge) {
  const std::vector<double> edges{-0.085, -0.08, -0.075, -0.08, -0.09, -0.08};
  const auto dut = EstimateCameraAxisBias(edges, -0.08);
  ASSERT_TRUE(dut.has_value());
  EXPECT_LT(std::abs(dut->bias_m), 0.015);
}

TEST(CorrectAlongOpticalAxis, MapsADepthPixelWhereTheTrueCameraSawIt) {
  // the true camera looks along world +x (optical z = world x) from (1, 2, 0.8)
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera x right = -y, y down = -z, z = +x
  truth.translation() = Eigen::Vector3d(1.0, 2.0, 0.8);
  // the robot believes it 5 cm further along its axis (the simulator's mounting fault: the
  // estimated pose times a translation along the camera's z)
  const Eigen::Isometry3d believed = truth * Eigen::Translation3d(0.0, 0.0, 0.05);
  // a surface point seen at pixel (200, 90) of a 320x240 camera, 1.20 m deep
  const CameraIntrinsics k{320, 240, 277.1, 277.1, 159.5, 119.5};
  const Eigen::Vector3d p_camera = 1.20 * k.Ray(200, 90);
  const Eigen::Vector3d p_world = truth * p_camera;
  // uncorrected, the point is mapped 5 cm further along the optical axis (world +x)
  const Eigen::Vector3d off = believed * p_camera - p_world;
  EXPECT_NEAR(off.x(), 0.05, 1e-9);
  EXPECT_NEAR(off.y(), 0.0, 1e-9);
  EXPECT_NEAR(off.z(), 0.0, 1e-9);
  // corrected by the learnt bias, it is mapped where it is (to a micrometre)
  const Eigen::Isometry3d dut = CorrectAlongOpticalAxis(believed, 0.05);
  EXPECT_LT((dut * p_camera - p_world).norm(), 1e-6);
  // a bias learnt 2 cm short leaves exactly the 2 cm along the axis, whatever the depth
  for (const double depth : {0.7, 1.2, 3.0}) {
    const Eigen::Vector3d q = depth * k.Ray(40, 200);
    const Eigen::Vector3d rest = CorrectAlongOpticalAxis(believed, 0.03) * q - truth * q;
    EXPECT_NEAR(rest.x(), 0.02, 1e-9) << "depth " << depth;
    EXPECT_NEAR(rest.norm(), 0.02, 1e-9) << "depth " << depth;
  }
  // the orientation is left as it is
  EXPECT_TRUE(dut.linear().isApprox(believed.linear(), 1e-12));
}

TEST(Median, TakesTheMiddleOrTheMeanOfTheTwoMiddleValues) {
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

NavGrid Grid10x10Blocked() {
  NavGrid g;
  g.size_x = 10;
  g.size_y = 10;
  g.resolution_m = 0.1;
  g.origin = Position2(0, 0);
  g.cells.assign(100, NavCell::kBlocked);
  return g;
}

TEST(NearestFreeCell, FindsTheNearestFreeCellOutsideTheInnerRadius) {
  NavGrid dut = Grid10x10Blocked();
  dut.cells[5 * 10 + 5] = NavCell::kFree;  // under the robot: nearer than min, not taken
  dut.cells[5 * 10 + 8] = NavCell::kFree;  // 0.3 m to +x
  dut.cells[3 * 10 + 5] = NavCell::kFree;  // 0.2 m to -y
  const auto to = NearestFreeCell(dut, Position2(0.55, 0.55), 0.08, 0.35);
  ASSERT_TRUE(to.has_value());
  EXPECT_NEAR(to->x(), 0.55, 1e-9);
  EXPECT_NEAR(to->y(), 0.35, 1e-9);
}

TEST(NearestFreeCell, IgnoresUnknownCellsAndGivesNothingBeyondTheOuterRadius) {
  NavGrid dut = Grid10x10Blocked();
  dut.cells[5 * 10 + 6] = NavCell::kUnknown;  // 0.1 m away but unknown: maybe off the table
  dut.cells[5 * 10 + 9] = NavCell::kFree;     // 0.4 m away: beyond 0.35 m
  EXPECT_FALSE(NearestFreeCell(dut, Position2(0.55, 0.55), 0.08, 0.35).has_value());
}

}  // namespace
}  // namespace rampart::planner
