#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rampart/perception/tag_detector.hpp"
#include "rampart/perception/tag_localizer.hpp"
#include "render_support.hpp"

namespace rampart::perception {
namespace {

// Pieces on the floor around a robot at the origin: some in the downward camera's 1 m x 0.75 m
// view, some outside it.
sim::WorldModel PiecesOnTheFloor() {
  sim::WorldModel m;
  struct P {
    double x, y, yaw_deg;
    bool wedge;
    int tag;
  };
  const P pieces[] = {
      {0.30, 0.00, 0, false, 1},
      {0.55, 0.30, 35, false, 2},
      {0.45, -0.32, -60, true, 3},
      {0.60, -0.05, 10, true, 4},
      {0.25, 0.38, 90, false, 5},
      // outside the view: behind, far ahead, to the side
      {-0.40, 0.00, 0, false, 20},
      {1.20, 0.00, 0, false, 21},
      {0.40, 0.80, 0, true, 22},
  };
  for (const P& p : pieces) {
    sim::PieceSpec spec;
    spec.kind = p.wedge ? sim::SolidKind::kWedge : sim::SolidKind::kBlock;
    spec.tag_id = p.tag;
    spec.object = static_cast<int>(m.pieces.size());
    m.pieces.push_back(spec);
    sim::PiecePose pose;
    pose.center = {p.x, p.y};
    pose.yaw_rad = p.yaw_deg * kPi / 180;
    m.initial_pieces.push_back(pose);
    m.object_names.push_back("p" + std::to_string(p.tag));
    m.object_where.push_back(SourceLocation{"test"});
  }
  return m;
}

// Where the centre of a piece's tag is, and its frame (AprilTag convention: x right, y down, z in).
Eigen::Isometry3d TrueTagPose(const sim::World& world, int piece) {
  const sim::PiecePose& p = world.state().pieces[piece];
  const bool wedge = world.model().pieces[piece].kind == sim::SolidKind::kWedge;
  const double s = sim::paper::kBlockSide_m;
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d x(1, 0, 0);
  if (wedge) x = Eigen::Vector3d(1, 0, 1).normalized();
  const Eigen::Vector3d y(0, -1, 0);
  Eigen::Matrix3d R;
  R.col(0) = Rz * x;
  R.col(1) = Rz * y;
  R.col(2) = R.col(0).cross(R.col(1));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(p.center.x(), p.center.y(), p.z_bottom_m + (wedge ? s / 2 : s));
  return T;
}

TEST(TagDetector, FindsEveryTagInViewWithItsPoseAndNoneOutOfView) {
  const sim::World world(PiecesOnTheFloor());
  const sim::DownCameraSpec spec;
  const planner::DownFrame frame = testing::DownFrame(world, spec, Pose2(0, 0, 0), 0.0, 9);
  const TagDetector dut;
  const std::vector<TagDetection> found = dut.Detect(frame);
  std::set<int> ids;
  for (const TagDetection& d : found) {
    ids.insert(d.id);
    const int piece = world.PieceWithTag(d.id);
    ASSERT_GE(piece, 0) << "false detection of tag " << d.id;
    const Eigen::Isometry3d truth = TrueTagPose(world, piece);
    const double pos_err = (d.world_from_tag.translation() - truth.translation()).norm();
    const double rot_err =
        Eigen::AngleAxisd(truth.linear().transpose() * d.world_from_tag.linear()).angle();
    EXPECT_LT(pos_err, 0.005) << "tag " << d.id << " est "
                              << d.world_from_tag.translation().transpose() << " true "
                              << truth.translation().transpose() << " rot " << rot_err * 180 / kPi
                              << " margin " << d.decision_margin;
    EXPECT_LT(rot_err * 180 / kPi, 6.0) << "tag " << d.id;
    EXPECT_LT(
        std::abs(AngleDifference(d.yaw_rad(), world.state().pieces[piece].yaw_rad)) * 180 / kPi,
        2.0)
        << "tag " << d.id;
  }
  EXPECT_EQ(ids, (std::set<int>{1, 2, 3, 4, 5}));
}

TEST(TagDetector, FindsTagsFromTheRobotOnATableAtTheSameWorkingDistance) {
  sim::WorldModel m = PiecesOnTheFloor();
  sim::Solid table;
  table.center = {0.3, 0.0};
  table.size_m = {2.0, 2.0, 0.74};
  table.object = static_cast<int>(m.object_names.size());
  m.fixed.push_back(table);
  m.object_names.push_back("table");
  m.object_where.push_back(SourceLocation{"test"});
  for (auto& p : m.initial_pieces) p.z_bottom_m = 0.74;
  const sim::World world(m);
  const planner::DownFrame frame =
      testing::DownFrame(world, sim::DownCameraSpec{}, Pose2(0, 0, 0), 0.74, 10);
  std::set<int> ids;
  for (const TagDetection& d : TagDetector().Detect(frame)) {
    ids.insert(d.id);
    const Eigen::Isometry3d truth = TrueTagPose(world, world.PieceWithTag(d.id));
    EXPECT_LT((d.world_from_tag.translation() - truth.translation()).norm(), 0.005);
  }
  EXPECT_EQ(ids, (std::set<int>{1, 2, 3, 4, 5}));
}

TEST(TagLandmarks, ReobservingTwoTagsPullsADriftedEstimateBack) {
  TagLandmarks dut;
  const Pose2 start(1.0, 2.0, 0.3);
  const std::vector<TagObservation> seen = {{7, Pose2(0.4, 0.1, 0.1)}, {8, Pose2(0.5, -0.2, 2.0)}};
  EXPECT_TRUE(IsApprox(dut.Update(start, seen, 0.7), start));
  EXPECT_TRUE(dut.Knows(7) && dut.Knows(8));
  // the robot really is back at the start, but odometry says it is 5 cm and 3 degrees off
  const Pose2 drifted(1.05, 1.98, 0.35);
  int n = 0;
  const Pose2 corrected = dut.Update(drifted, seen, 1.0, &n);
  EXPECT_EQ(n, 2);
  EXPECT_TRUE(IsApprox(corrected, start, 1e-9, 1e-9)) << corrected.ToString();
  const Pose2 half = dut.Update(drifted, seen, 0.5);
  EXPECT_NEAR((half.translation() - start.translation()).norm(),
              0.5 * (drifted.translation() - start.translation()).norm(), 1e-9);
  dut.Forget(7);
  EXPECT_FALSE(dut.Knows(7));
}

TEST(TagLandmarks, OneTagCorrectsThePositionAndHalfTheHeading) {
  TagLandmarks dut;
  const Pose2 start(0.0, 0.0, 0.0);
  dut.Update(start, {{3, Pose2(0.4, 0.0, 0.0)}}, 1.0);
  // drifted 4 cm along x, heading right: the tag is seen where it was
  const Pose2 corrected = dut.Update(Pose2(0.04, 0.0, 0.0), {{3, Pose2(0.4, 0.0, 0.0)}}, 1.0);
  EXPECT_TRUE(IsApprox(corrected, start, 1e-9, 1e-9)) << corrected.ToString();
  // heading off by 0.1 rad: the tag's orientation pulls it half way back
  const Pose2 turned = dut.Update(Pose2(0.0, 0.0, 0.1), {{3, Pose2(0.4, 0.0, 0.0)}}, 1.0);
  EXPECT_NEAR(turned.yaw(), 0.05, 1e-9);
}

TEST(TagLandmarks, IgnoresAnImplausibleJump) {
  TagLandmarks dut(0.25, 0.35);
  dut.Update(Pose2(0, 0, 0), {{3, Pose2(0.4, 0.0, 0.0)}}, 1.0);
  int n = -1;
  const Pose2 e(0.0, 0.0, 0.0);
  EXPECT_TRUE(IsApprox(dut.Update(e, {{3, Pose2(0.9, 0.0, 0.0)}}, 1.0, &n), e));
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace rampart::perception
