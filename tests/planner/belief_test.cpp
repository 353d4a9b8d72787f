// The goal test of "visit ZONE" and the zone's perceived extent (the bug where the robot stopped
// 12 cm from the blob's near-biased centre, outside the zone).
#include "rampart/planner/belief.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/plane_sensors.hpp"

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
  EXPECT_FALSE(InsideZone(dut, {0.61, 0.0}, 0.03)) << "1.5 cm before the zone's near edge";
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

using fakes::PlaneSensors;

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

// Recovery resight_zone: after the estimate drifted 10 cm, the zone seen again is where the
// drifted frame puts it only when the earlier sightings are set aside (averaged with them it stays
// half-way); when the fresh look fails they are put back.
TEST(Belief, TakenLabelsLetAFreshSightingStandAloneAndRestoringThemUndoesIt) {
  PlaneSensors before(-0.55, 0.75, 0.125), drifted(-0.55, 0.85, 0.125);
  PoseEstimate est;
  est.pose = Pose2(-0.55, 0, 0);
  est.z_m = 0.74;
  Belief dut(est.pose, {});
  dut.Observe(before, est);
  dut.Observe(before, est);
  ASSERT_NEAR(dut.Label("pink")->Center().x(), 0.75, 0.03);
  Belief averaged(est.pose, {});
  averaged.Observe(before, est);
  averaged.Observe(before, est);
  averaged.Observe(drifted, est);
  averaged.Observe(drifted, est);
  EXPECT_NEAR(averaged.Label("pink")->Center().x(), 0.80, 0.03) << "half-way when averaged";
  std::vector<SeenLabel> taken = dut.TakeLabels("pink");
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_FALSE(dut.Label("pink")) << "nothing left of the old sightings";
  dut.Observe(drifted, est);
  dut.Observe(drifted, est);
  EXPECT_NEAR(dut.Label("pink")->Center().x(), 0.85, 0.03) << "the fresh sightings alone";
  dut.RestoreLabels(std::move(taken));
  EXPECT_NEAR(dut.Label("pink")->Center().x(), 0.75, 0.03) << "the old estimate back";
  EXPECT_EQ(dut.TakeLabels("pink").size(), 1u) << "restored in place of the fresh one";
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

// Experiment I seed 50: the wedge seen again 14 cm from where the block was inferred under it
TEST(Belief, AnInferredBlockFollowsItsWedgeSeenAgainButASeenBlockStays) {
  Belief dut(Pose2(0, 0, 0), {{11, PieceKind::kWedge},
                              {12, PieceKind::kBlock},
                              {13, PieceKind::kWedge},
                              {14, PieceKind::kBlock}});
  SeenPiece high;
  high.tag_id = 13;
  high.kind = PieceKind::kWedge;
  high.pose = Pose2(0.845, -0.877, -0.108);
  high.z_top_m = 0.12;
  high.sightings = 1;
  high.seen_s = 10.0;
  dut.mutable_pieces()[13] = high;
  dut.InferHiddenBlocks(0.0);
  ASSERT_TRUE(dut.pieces().at(12).inferred);
  // the wedge seen again later, the estimate having drifted in between
  SeenPiece& again = dut.mutable_pieces()[13];
  again.pose = Pose2(0.979, -0.930, 0.027);
  again.seen_s = 200.0;
  // a wedge on the floor and a seen block are not moved
  SeenPiece low = high;
  low.tag_id = 11;
  low.pose = Pose2(0.898, -0.932, 0.029);
  low.z_top_m = 0.04;
  dut.mutable_pieces()[11] = low;
  SeenPiece seen_block = high;
  seen_block.tag_id = 14;
  seen_block.kind = PieceKind::kBlock;
  seen_block.pose = Pose2(0.9, -0.7, 0.0);
  seen_block.z_top_m = 0.08;
  dut.mutable_pieces()[14] = seen_block;
  EXPECT_EQ(dut.FollowHiddenBlocks(0.0), 1);
  const SeenPiece& block = dut.pieces().at(12);
  EXPECT_NEAR(block.pose.x(), 0.979, 1e-9);
  EXPECT_NEAR(block.pose.y(), -0.930, 1e-9);
  EXPECT_NEAR(block.pose.yaw(), 0.027, 1e-9);
  EXPECT_NEAR(block.z_top_m, 0.08, 1e-9);
  EXPECT_DOUBLE_EQ(block.seen_s, 200.0);
  EXPECT_NEAR(dut.pieces().at(14).pose.x(), 0.9, 1e-9);
  EXPECT_NEAR(dut.pieces().at(11).pose.x(), 0.898, 1e-9);
  // already under it: nothing moves; a wedge farther than max_m is not its wedge
  EXPECT_EQ(dut.FollowHiddenBlocks(0.0), 0);
  dut.mutable_pieces()[13].pose = Pose2(1.5, -0.93, 0.0);
  EXPECT_EQ(dut.FollowHiddenBlocks(0.0, 0.25), 0);
  EXPECT_NEAR(dut.pieces().at(12).pose.x(), 0.979, 1e-9);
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

namespace rampart::planner {
namespace {

// The table of the other tests (a plane at 0.74 m seen from a camera 5 cm above it), but the frame
// reports its camera pose pitched by @p pitch_deg: what a camera pose error of the SLAM does
// (sim's perception.feature_pose_error: up to 2-3 degrees).
class MisreportedSensors : public SensorInterface {
 public:
  explicit MisreportedSensors(double pitch_deg) : pitch_rad_(pitch_deg * kPi / 180.0) {}
  RgbdFrame CaptureFront() override {
    RgbdFrame f = plane_.CaptureFront();
    // turn the reported pose about the camera's own x axis (right): a pitch
    f.world_from_camera.linear() =
        f.world_from_camera.linear() *
        Eigen::AngleAxisd(pitch_rad_, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return f;
  }
  DownFrame CaptureDown() override { return plane_.CaptureDown(); }

 private:
  PlaneSensors plane_{-0.55, 5.0, 0.0};  // no zone in view
  double pitch_rad_;
};

PoseEstimate AtTheTable() {
  PoseEstimate est;
  est.pose = Pose2(-0.55, 0, 0);
  est.z_m = 0.74;
  return est;
}

TEST(CompareFrameWithMap, AFrameFromTheSamePoseAgreesEverywhere) {
  PlaneSensors sensors(-0.55, 5.0, 0.0);
  Belief map_maker(AtTheTable().pose, {});
  map_maker.Observe(sensors, AtTheTable());
  map_maker.Observe(sensors, AtTheTable());
  const FrameAgreement dut = CompareFrameWithMap(map_maker.map(), sensors.CaptureFront(), 2, 0.05);
  EXPECT_GT(dut.overlap, 500u);
  EXPECT_EQ(dut.disagree, 0u);
}

TEST(CompareFrameWithMap, AFrameWhosePoseIsPitchedByThreeDegreesDisagreesFarAway) {
  PlaneSensors sensors(-0.55, 5.0, 0.0);
  MisreportedSensors wrong(3.0);
  Belief map_maker(AtTheTable().pose, {});
  map_maker.Observe(sensors, AtTheTable());
  map_maker.Observe(sensors, AtTheTable());
  const FrameAgreement dut = CompareFrameWithMap(map_maker.map(), wrong.CaptureFront(), 2, 0.05);
  EXPECT_GT(dut.overlap, 100u);
  // 3 degrees tilt a plane by 5 cm at 0.95 m: every cell further away disagrees
  EXPECT_GT(dut.Share(), 0.3);
}

TEST(CompareFrameWithMap, AnEmptyMapHasNoOverlap) {
  PlaneSensors sensors(-0.55, 5.0, 0.0);
  const Belief empty(AtTheTable().pose, {});
  const FrameAgreement dut = CompareFrameWithMap(empty.map(), sensors.CaptureFront(), 2, 0.05);
  EXPECT_EQ(dut.overlap, 0u);
  EXPECT_EQ(dut.Share(), 0.0);
}

TEST(Belief, WithTheRegistrationCheckAMisreportedFrameIsNotFusedButAfterThreeInARowItIs) {
  PlaneSensors sensors(-0.55, 5.0, 0.0);
  MisreportedSensors wrong(3.0);
  BeliefOptions o;
  o.check_registration = true;
  Belief dut(AtTheTable().pose, {}, o);
  dut.Observe(sensors, AtTheTable());
  dut.Observe(sensors, AtTheTable());
  const std::vector<float> before(dut.map().heights().begin(), dut.map().heights().end());
  dut.Observe(wrong, AtTheTable());
  EXPECT_EQ(dut.rejected_frames(), 1);
  EXPECT_GT(dut.last_agreement().Share(), o.registration_max_disagreement);
  const std::span<const float> after = dut.map().heights();
  int changed = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const bool both_nan = std::isnan(before[i]) && std::isnan(after[i]);
    if (!both_nan && before[i] != after[i]) ++changed;
  }
  // only the footprint under the robot is marked again (the same heights): nothing changed
  EXPECT_EQ(changed, 0);
  dut.Observe(wrong, AtTheTable());
  dut.Observe(wrong, AtTheTable());
  EXPECT_EQ(dut.rejected_frames(), 3);
  dut.Observe(wrong, AtTheTable());  // the fourth in a row: the map, not the frame, is stale
  EXPECT_EQ(dut.rejected_frames(), 3);
}

TEST(Belief, WithoutTheRegistrationCheckEveryFrameIsFused) {
  PlaneSensors sensors(-0.55, 5.0, 0.0);
  MisreportedSensors wrong(3.0);
  Belief dut(AtTheTable().pose, {});
  dut.Observe(sensors, AtTheTable());
  dut.Observe(sensors, AtTheTable());
  dut.Observe(wrong, AtTheTable());
  EXPECT_EQ(dut.rejected_frames(), 0);
  EXPECT_GT(dut.last_agreement().Share(), 0.3) << "the disagreement is measured all the same";
}

TEST(MovedCellSources, TakesEachCellFromWhereTheMoveBringsItFrom) {
  map::ElevationMap m(10, 8, 0.02, {0.0, 0.0});
  const std::vector<std::ptrdiff_t> dut = MovedCellSources(m, Pose2(0.02, 0.0, 0.0));
  ASSERT_EQ(dut.size(), m.num_cells());
  EXPECT_EQ(dut[m.LinearIndex(5, 3)], static_cast<std::ptrdiff_t>(m.LinearIndex(4, 3)));
  EXPECT_EQ(dut[m.LinearIndex(0, 3)], -1) << "its contents come from off the map";
  // a quarter turn about the map's centre (0.10, 0.08)
  const Pose2 turn = Pose2(0.10, 0.08, 0.0) * Pose2(0, 0, M_PI / 2) * Pose2(-0.10, -0.08, 0.0);
  const std::vector<std::ptrdiff_t> turned = MovedCellSources(m, turn);
  // cell (6, 4), centre (0.13, 0.09), comes from (0.11, 0.05): cell (5, 2)
  EXPECT_EQ(turned[m.LinearIndex(6, 4)], static_cast<std::ptrdiff_t>(m.LinearIndex(5, 2)));
}

// far_label: what the map holds, the labels and the pieces on the ground move with the drift;
// a carried piece is where the robot holds it
TEST(Belief, MoveAllMovesTheMapItsLayersAndThePiecesNotCarried) {
  Belief dut(Pose2(0, 0, 0), {{11, PieceKind::kWedge}, {12, PieceKind::kBlock}});
  map::ElevationMap& m = dut.mutable_map();
  const map::Index at = *m.IndexAt({1.0, 0.5});
  m.at(at) = 0.16f;
  if (!m.HasLayer(map::kCountLayer)) m.AddLayer(map::kCountLayer, 0.0f);
  m.Layer(map::kCountLayer)[m.LinearIndex(at.x(), at.y())] = 3.0f;
  dut.mutable_pieces()[11] = SeenPiece{11, PieceKind::kWedge, Pose2(0.5, 0.0, 0.0)};
  dut.mutable_pieces()[12] = SeenPiece{12, PieceKind::kBlock, Pose2(0.2, 0.0, 0.0)};
  dut.mutable_pieces()[12].carried = true;
  dut.MoveAll(Pose2(0.20, -0.10, 0.0));
  const map::Index to = *dut.map().IndexAt({1.2, 0.4});
  EXPECT_FLOAT_EQ(dut.map().at(to), 0.16f);
  EXPECT_FLOAT_EQ(dut.map().Layer(map::kCountLayer)[dut.map().LinearIndex(to.x(), to.y())], 3.0f);
  EXPECT_TRUE(std::isnan(dut.map().at(at))) << "nothing was mapped where it comes from";
  EXPECT_NEAR(dut.pieces().at(11).pose.x(), 0.70, 1e-9);
  EXPECT_NEAR(dut.pieces().at(11).pose.y(), -0.10, 1e-9);
  EXPECT_NEAR(dut.pieces().at(12).pose.x(), 0.20, 1e-9) << "carried";
}

// a placed structure joins its two regions in the belief; it lies in the world, so a drift
// correction moves it with the map
TEST(Belief, AJoinedStructureIsKeptInOrderAndMovesWithTheMap) {
  Belief dut(Pose2(0, 0, 0), {});
  EXPECT_TRUE(dut.links().empty());
  StructureLink bridge;
  bridge.structure = "bridge-160";
  bridge.kind = "bridge";
  bridge.parameter = "length_m";
  bridge.size = 0.24;
  bridge.pose = Pose2(0.5, 0.0, 0.0);
  dut.JoinRegions(bridge);
  StructureLink ramp = bridge;
  ramp.structure = "ramp-2";
  ramp.kind = "ramp";
  dut.JoinRegions(ramp);
  ASSERT_EQ(dut.links().size(), 2u);
  EXPECT_EQ(dut.links()[0].structure, "bridge-160");
  EXPECT_EQ(dut.links()[1].structure, "ramp-2");
  EXPECT_FALSE(dut.links()[0].used);
  dut.MoveAll(Pose2(0.0, 0.0, kPi / 2));
  EXPECT_NEAR(dut.links()[0].pose.x(), 0.0, 1e-9);
  EXPECT_NEAR(dut.links()[0].pose.y(), 0.5, 1e-9);
  EXPECT_NEAR(dut.links()[0].pose.yaw(), kPi / 2, 1e-9);
}

// The downward camera as the simulator mounts it (sim/render.cpp): 0.47 m above the robot's
// ground at the robot's pose, looking straight down at the 1 m x 0.75 m from 4 cm before it, the
// image's rows running backwards; 640 x 480 pixels. A pink square of half side @p half centred at
// @p zone on the table at 0.74 m, rendered exactly (each pixel's ray against the table). The frame
// reports the camera at @p reported, the truth at @p truth.
DownFrame DownOnTable(const Pose2& truth, const Pose2& reported, const Position2& zone,
                      double half) {
  constexpr double kH = 0.47, kTable = 0.74;
  DownFrame f;
  f.intrinsics = {640, 480, 640 * kH / 1.0, 480 * kH / 0.75, 319.5, 0.0};
  f.intrinsics.cy = -0.5 + f.intrinsics.fy * (0.04 + 0.75) / kH;
  Eigen::Matrix3d mount;
  mount.col(0) = Eigen::Vector3d(0, -1, 0);
  mount.col(1) = Eigen::Vector3d(-1, 0, 0);
  mount.col(2) = Eigen::Vector3d(0, 0, -1);
  auto camera = [&](const Pose2& p) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(p.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix() * mount;
    T.translation() = Eigen::Vector3d(p.x(), p.y(), kTable + kH);
    return T;
  };
  const Eigen::Isometry3d world_from_camera = camera(truth);
  f.world_from_camera = camera(reported);
  f.color = {640, 480, std::vector<std::uint8_t>(640 * 480 * 3, 150)};
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d d = world_from_camera.linear() * f.intrinsics.Ray(u, v);
      const Eigen::Vector3d q = world_from_camera.translation() + (-kH / d.z()) * d;
      if (std::abs(q.x() - zone.x()) > half || std::abs(q.y() - zone.y()) > half) continue;
      std::uint8_t* c = f.color.at(u, v);
      c[0] = 230;
      c[1] = 80;
      c[2] = 170;
    }
  }
  return f;
}

TEST(ZoneInDownFrame, MeasuresAZoneSeenWholeOnTheRobotsGroundToMillimetres) {
  // seed 170 across the bridge: the robot at (0.44, -0.10), turned -2 deg, the 25 cm zone at
  // (0.75, 0.00), 0.31 m ahead and 0.10 m to its left
  const Pose2 robot(0.436, -0.104, -0.037);
  const std::optional<Extent2> dut = ZoneInDownFrame(
      DownOnTable(robot, robot, Position2(0.75, 0.0), 0.125), perception::PinkClass(), 0.74);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->Center().x(), 0.75, 0.005);
  EXPECT_NEAR(dut->Center().y(), 0.0, 0.005);
  // the extent is axis-aligned: a square turned 2 deg in the image measures 0.25 x (1 + 0.03)
  EXPECT_NEAR(dut->Size().x(), 0.25, 0.012);
  EXPECT_NEAR(dut->Size().y(), 0.25, 0.012);
}

TEST(ZoneInDownFrame, PutsTheZoneWhereTheEstimateSeesItNotWhereItIs) {
  // the estimate 9 cm beside the truth and turned 6 deg (seed 170 after its crossing): the zone
  // is measured in the estimate's frame, where the robot will drive
  const Pose2 truth(0.436, -0.104, -0.037), reported(0.412, -0.024, 0.075);
  const std::optional<Extent2> dut = ZoneInDownFrame(
      DownOnTable(truth, reported, Position2(0.75, 0.0), 0.125), perception::PinkClass(), 0.74);
  ASSERT_TRUE(dut.has_value());
  // the zone's centre relative to the truth, carried to the reported pose
  const Position2 expected = reported * (truth.Inverse() * Position2(0.75, 0.0));
  EXPECT_NEAR(dut->Center().x(), expected.x(), 0.005);
  EXPECT_NEAR(dut->Center().y(), expected.y(), 0.005);
}

TEST(ZoneInDownFrame, SeesNothingOfAZoneCutByTheImageBorderOrOutOfView) {
  // the robot stands in the zone: its near half lies under and behind the camera's view
  const Pose2 inside(0.75, 0.0, 0.0);
  EXPECT_FALSE(ZoneInDownFrame(DownOnTable(inside, inside, Position2(0.75, 0.0), 0.125),
                               perception::PinkClass(), 0.74)
                   .has_value());
  // 1.2 m ahead: beyond the 0.79 m the camera sees
  const Pose2 far(-0.45, 0.0, 0.0);
  EXPECT_FALSE(ZoneInDownFrame(DownOnTable(far, far, Position2(0.75, 0.0), 0.125),
                               perception::PinkClass(), 0.74)
                   .has_value());
  // an empty frame
  EXPECT_FALSE(ZoneInDownFrame(DownFrame{}, perception::PinkClass(), 0.74).has_value());
}

}  // namespace
}  // namespace rampart::planner
