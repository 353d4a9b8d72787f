#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "rampart/perception/tag_detector.hpp"
#include "rampart/perception/tag_localizer.hpp"
#include "render_support.hpp"
#include "support/test_support.hpp"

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

// libapriltag's estimate_tag_pose prints "Error, more than one new minimum found." on stderr when
// its ambiguity search is unsure; the detector estimates poses itself, silently, as well as the
// test above demands (both tilts of a wedge's 45-degree incline, from several robot poses).
TEST(TagDetector, EstimatesPosesFromManyViewpointsWithoutWritingToStderr) {
  const sim::World world(PiecesOnTheFloor());
  const TagDetector dut;
  const Pose2 robots[] = {Pose2(0, 0, 0), Pose2(0.1, 0.05, 0.3), Pose2(0.05, -0.1, -0.4),
                          Pose2(0.15, 0.0, 0.8)};
  int poses_checked = 0;
  std::uint64_t seed = 20;
  for (const Pose2& robot : robots) {
    const planner::DownFrame frame =
        testing::DownFrame(world, sim::DownCameraSpec{}, robot, 0.0, seed++);
    ::testing::internal::CaptureStderr();
    const std::vector<TagDetection> found = dut.Detect(frame);
    const std::string written = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(written, "") << "from robot pose " << robot.x() << ", " << robot.y();
    for (const TagDetection& d : found) {
      const int piece = world.PieceWithTag(d.id);
      ASSERT_GE(piece, 0) << "false detection of tag " << d.id;
      const Eigen::Isometry3d truth = TrueTagPose(world, piece);
      EXPECT_LT((d.world_from_tag.translation() - truth.translation()).norm(), 0.005)
          << "tag " << d.id;
      EXPECT_LT(Eigen::AngleAxisd(truth.linear().transpose() * d.world_from_tag.linear()).angle() *
                    180 / kPi,
                6.0)
          << "tag " << d.id << " from robot pose " << robot.x() << ", " << robot.y();
      EXPECT_GE(d.pose_error, 0.0);
      ++poses_checked;
    }
  }
  EXPECT_GE(poses_checked, 12);
}

// A grey PGM (P5, 8 bit) as the detector's input.
planner::GreyImage ReadPgm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  planner::GreyImage g;
  int maxval = 0;
  in >> magic >> g.width >> g.height >> maxval;
  in.get();
  g.pixels.resize(static_cast<std::size_t>(g.width) * g.height);
  in.read(reinterpret_cast<char*>(g.pixels.data()), static_cast<std::streamsize>(g.pixels.size()));
  EXPECT_TRUE(magic == "P5" && maxval == 255 && in) << path;
  return g;
}

// The library's own estimate_tag_pose on every detection of @p image: camera_from_tag per tag id,
// and what it wrote to stderr.
struct LibraryPose {
  Eigen::Isometry3d camera_from_tag = Eigen::Isometry3d::Identity();
  double error = 0.0;  ///< object-space error of the pose it returns
};
std::map<int, LibraryPose> LibraryPoses(const planner::GreyImage& image,
                                        const planner::CameraIntrinsics& K, double tag_size_m,
                                        std::string* written) {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->quad_decimate = 1.0f;
  detector->refine_edges = 1;
  detector->quad_sigma = 0.0f;
  image_u8_t im{image.width, image.height, image.width,
                const_cast<std::uint8_t*>(image.pixels.data())};
  zarray_t* found = apriltag_detector_detect(detector, &im);
  std::map<int, LibraryPose> poses;
  ::testing::internal::CaptureStderr();
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det;
    zarray_get(found, i, &det);
    apriltag_detection_info_t info{det, tag_size_m, K.fx, K.fy, K.cx, K.cy};
    apriltag_pose_t pose;
    const double error = estimate_tag_pose(&info, &pose);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T.linear()(r, c) = MATD_EL(pose.R, r, c);
      T.translation()(r) = MATD_EL(pose.t, r, 0);
    }
    std::free(pose.R);  // Debian's 3.3 exports no matd_destroy; a matd_t is one calloc'd block
    std::free(pose.t);
    poses[det->id] = {T, error};
  }
  *written = ::testing::internal::GetCapturedStderr();
  apriltag_detections_destroy(found);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  return poses;
}

// Heading of a tag's x axis in the horizontal plane, seen by the downward camera of a robot at the
// origin facing +x, degrees.
double YawDeg(const Eigen::Isometry3d& camera_from_tag) {
  const Eigen::Matrix3d R =
      sim::DownCameraInRobot(sim::DownCameraSpec{}).linear() * camera_from_tag.linear();
  return std::atan2(R(1, 0), R(0, 0)) * 180 / kPi;
}

// A downward frame (the simulator's half-resolution 320 x 240 camera) from Experiment II, seed 3,
// on which libapriltag 3.3's estimate_tag_pose prints "Error, more than one new minimum found.":
// the detector says nothing; its poses are where the library puts the tags and at most as far from
// the image rays (object-space error) as the library's.
TEST(TagDetector, IsSilentOnAFrameWhereTheLibrarysPoseSearchWritesToStderr) {
  const planner::GreyImage image = ReadPgm(
      rampart::testing::SourceDir() / "tests/data/perception/tag-pose-ambiguity-down-320x240.pgm");
  planner::CameraIntrinsics K;
  K.width = 320;
  K.height = 240;
  K.fx = K.fy = 150.4;
  K.cx = 159.5;
  K.cy = 253.9;
  const TagDetector dut;
  std::string library_wrote;
  const std::map<int, LibraryPose> library =
      LibraryPoses(image, K, TagDetectorOptions{}.tag_size_m, &library_wrote);
  EXPECT_NE(library_wrote.find("more than one new minimum"), std::string::npos)
      << "the frame no longer makes the library write to stderr (a new libapriltag?): '"
      << library_wrote << "'";
  ::testing::internal::CaptureStderr();
  const std::vector<TagDetection> found = dut.Detect(image, K, Eigen::Isometry3d::Identity());
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  ASSERT_EQ(found.size(), library.size());
  for (const TagDetection& d : found) {
    ASSERT_TRUE(library.count(d.id)) << "tag " << d.id;
    const LibraryPose& lib = library.at(d.id);
    EXPECT_LT((d.camera_from_tag.translation() - lib.camera_from_tag.translation()).norm(), 0.005)
        << "tag " << d.id;
    EXPECT_NEAR(YawDeg(d.camera_from_tag), YawDeg(lib.camera_from_tag), 3.0) << "tag " << d.id;
    EXPECT_LE(d.pose_error, lib.error * (1 + 1e-6)) << "tag " << d.id;
  }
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
