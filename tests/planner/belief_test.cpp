// The goal test of "visit ZONE" and the zone's perceived extent (the bug where the robot stopped
// 12 cm from the blob's near-biased centre, outside the zone).
#include "rampart/planner/belief.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rampart::planner {
namespace {

SeenLabel Zone(Position2 lo, Position2 hi) {
  SeenLabel l;
  l.color = "pink";
  l.position = {lo.x(), 0.5 * (lo.y() + hi.y()), 0.74};
  l.sightings = 3;
  l.extent = Extent2{lo, hi};
  return l;
}

TEST(InsideZone, IsTrueInsideTheExtentShrunkByTheMargin) {
  const SeenLabel dut = Zone({0.625, -0.125}, {0.875, 0.125});
  EXPECT_TRUE(InsideZone(dut, {0.75, 0.0}, 0.03));
  EXPECT_TRUE(InsideZone(dut, {0.66, 0.09}, 0.03));
  EXPECT_FALSE(InsideZone(dut, {0.64, 0.0}, 0.03)) << "within the margin of the near edge";
  EXPECT_FALSE(InsideZone(dut, {0.75, 0.10}, 0.03)) << "within the margin of a side";
  EXPECT_FALSE(InsideZone(dut, {0.61, 0.0}, 0.03)) << "the stop of the old goal test";
  EXPECT_TRUE(InsideZone(dut, {0.64, 0.0}, 0.0));
}

TEST(InsideZone, IsNeverTrueWithoutAPerceivedExtent) {
  SeenLabel dut = Zone({0.625, -0.125}, {0.875, 0.125});
  dut.extent.reset();
  EXPECT_FALSE(InsideZone(dut, {0.75, 0.0}, 0.0));
}

TEST(InsideZone, AMarginOfMoreThanHalfTheExtentLeavesNothingInside) {
  const SeenLabel dut = Zone({0.70, -0.05}, {0.80, 0.05});
  EXPECT_FALSE(InsideZone(dut, {0.75, 0.0}, 0.06));
}

// A camera 5 cm above a table (the front camera of the robot) looking along +x at a 25 cm pink
// square centred 1.30 m ahead, rendered exactly (ray against the plane, no noise).
class PlaneSensors : public SensorInterface {
 public:
  PlaneSensors(double camera_x, double zone_x, double zone_half)
      : camera_x_(camera_x), zone_x_(zone_x), zone_half_(zone_half) {}
  RgbdFrame CaptureFront() override {
    RgbdFrame f;
    f.intrinsics = {320, 240, 277.1, 277.1, 159.5, 119.5};
    // camera: z forward = world +x, x right = world -y, y down = world -z
    Eigen::Matrix3d r;
    r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    f.world_from_camera.linear() = r;
    f.world_from_camera.translation() = Eigen::Vector3d(camera_x_, 0, 0.79);
    f.color = {320, 240, std::vector<std::uint8_t>(320 * 240 * 3, 160)};
    f.depth = {320, 240, std::vector<float>(320 * 240, std::nanf(""))};
    for (int v = 0; v < 240; ++v) {
      for (int u = 0; u < 320; ++u) {
        const Eigen::Vector3d d = r * f.intrinsics.Ray(u, v);
        if (d.z() >= -1e-9) continue;
        const double t = (0.74 - 0.79) / d.z();
        const Eigen::Vector3d p = f.world_from_camera.translation() + t * d;
        const double depth = t;  // the ray has camera z = 1
        // colour everywhere, depth only within the sensor's 0.6-5 m range
        if (depth >= 0.6 && depth <= 5.0) f.depth.at(u, v) = static_cast<float>(depth);
        if (std::abs(p.x() - zone_x_) <= zone_half_ && std::abs(p.y()) <= zone_half_) {
          std::uint8_t* c = f.color.at(u, v);
          c[0] = 230;
          c[1] = 80;
          c[2] = 170;
        }
      }
    }
    return f;
  }
  DownFrame CaptureDown() override {
    DownFrame f;
    f.intrinsics = {64, 48, 30, 30, 31.5, 23.5};
    f.color = {64, 48, std::vector<std::uint8_t>(64 * 48 * 3, 120)};
    return f;
  }

 private:
  double camera_x_, zone_x_, zone_half_;
};

TEST(Belief, PerceivesAFarZonesExtentAroundItsTrueCentreWhileItsBlobPositionIsNearBiased) {
  PlaneSensors sensors(-0.55, 0.75, 0.125);
  PoseEstimate est;
  est.pose = Pose2(-0.55, 0, 0);
  est.z_m = 0.74;
  Belief dut(est.pose, {});
  dut.Observe(sensors, est);
  dut.Observe(sensors, est);
  const auto zone = dut.Label("pink");
  ASSERT_TRUE(zone);
  ASSERT_TRUE(zone->extent);
  EXPECT_LT(zone->position.x(), 0.72) << "the blob's median depth lies toward the near edge";
  EXPECT_NEAR(zone->Center().x(), 0.75, 0.03);
  EXPECT_NEAR(zone->Center().y(), 0.0, 0.01);
  EXPECT_NEAR(zone->extent->Size().y(), 0.25, 0.02);
  EXPECT_NEAR(zone->extent->Size().x(), 0.25, 0.08) << "a pixel row covers 12 cm at 1.3 m";
  EXPECT_TRUE(InsideZone(*zone, {0.75, 0.0}, 0.03));
  EXPECT_FALSE(InsideZone(*zone, {0.61, 0.0}, 0.03));
}

TEST(Belief, ASightingCutByTheMinimumRangeDoesNotShrinkTheExtent) {
  PlaneSensors far(-0.05, 0.75, 0.125), near(0.35, 0.75, 0.125);
  PoseEstimate est;
  est.z_m = 0.74;
  est.pose = Pose2(-0.05, 0, 0);
  Belief dut(est.pose, {});
  dut.Observe(far, est);
  dut.Observe(far, est);
  const Extent2 before = *dut.Label("pink")->extent;
  EXPECT_NEAR(before.Center().x(), 0.75, 0.02);
  // from 0.35 m the zone's near edge is closer than the camera's 0.6 m minimum range
  est.pose = Pose2(0.35, 0, 0);
  dut.Observe(near, est);
  const Extent2 after = *dut.Label("pink")->extent;
  EXPECT_DOUBLE_EQ(after.min.x(), before.min.x());
  EXPECT_DOUBLE_EQ(after.max.x(), before.max.x());
}

}  // namespace
}  // namespace rampart::planner

namespace rampart::planner {
namespace {

// Experiment I's ramp fetched assembled: the upper wedge covers its block's tag.
TEST(Belief, InfersAnUnseenBlockUnderAWedgeRestingABlocksHeightUp) {
  Belief dut(Pose2(0, 0, 0),
             {{11, PieceKind::kWedge}, {12, PieceKind::kBlock}, {13, PieceKind::kWedge}});
  SeenPiece low;
  low.tag_id = 11;
  low.kind = PieceKind::kWedge;
  low.pose = Pose2(0.90, -0.80, 0.0);
  low.z_top_m = 0.04;  // mid-incline of a wedge on the floor
  low.sightings = 2;
  SeenPiece high = low;
  high.tag_id = 13;
  high.pose = Pose2(0.98, -0.80, 0.0);
  high.z_top_m = 0.12;  // a block's height higher
  dut.mutable_pieces()[11] = low;
  dut.mutable_pieces()[13] = high;
  dut.InferHiddenBlocks(0.0);
  ASSERT_EQ(dut.pieces().count(12), 1u);
  const SeenPiece& block = dut.pieces().at(12);
  EXPECT_TRUE(block.inferred);
  EXPECT_EQ(block.kind, PieceKind::kBlock);
  EXPECT_NEAR((block.pose.translation() - high.pose.translation()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(block.z_top_m, 0.08, 1e-9);
  // once there, it is not inferred twice, and a wedge on the floor infers nothing
  dut.InferHiddenBlocks(0.0);
  EXPECT_EQ(dut.pieces().size(), 3u);
}

TEST(Belief, InfersNoBlockWhenTheRobotOwnsNoUnseenOne) {
  Belief dut(Pose2(0, 0, 0), {{13, PieceKind::kWedge}});
  SeenPiece high;
  high.tag_id = 13;
  high.kind = PieceKind::kWedge;
  high.pose = Pose2(0.98, -0.80, 0.0);
  high.z_top_m = 0.12;
  high.sightings = 1;
  dut.mutable_pieces()[13] = high;
  dut.InferHiddenBlocks(0.0);
  EXPECT_EQ(dut.pieces().size(), 1u);
}

}  // namespace
}  // namespace rampart::planner
