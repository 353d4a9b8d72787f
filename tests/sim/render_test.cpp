#include "rampart/sim/render.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace rampart::sim {
namespace {

// A 1 m-tall wall-like box whose front face is 1.4 m ahead of the robot, across the whole view.
World BoxAhead() {
  WorldModel m;
  Solid box;
  box.center = {1.6, 0.0};
  box.size_m = {0.4, 6.0, 3.0};
  box.object = 0;
  m.fixed.push_back(box);
  m.object_names = {"box"};
  m.object_where = {SourceLocation{"test"}};
  return World(m);
}

struct Frame {
  planner::ColorImage color;
  planner::DepthImage depth;
};

Frame RenderFront(const World& world, const FrontCameraSpec& spec, std::uint64_t seed) {
  Rng rng(seed);
  Frame f;
  const Eigen::Isometry3d T = RobotInWorld(Pose2(0, 0, 0), 0.0) * FrontCameraInRobot(spec);
  Render(world, FrontIntrinsics(spec), T, spec.noise, spec.color_noise, rng, {}, &f.color,
         &f.depth);
  return f;
}

FrontCameraSpec LevelCamera() {
  FrontCameraSpec spec;
  spec.width = 160;
  spec.height = 120;
  spec.pitch_down_rad = 0.0;
  spec.mount_height_m = 0.3;
  return spec;
}

TEST(Render, DepthOfAKnownBoxIsExactWithoutNoise) {
  FrontCameraSpec spec = LevelCamera();
  spec.noise.a_m = spec.noise.b_per_m = 0.0;
  const Frame dut = RenderFront(BoxAhead(), spec, 1);
  const double expected = 1.4 - spec.mount_forward_m;  // the face is perpendicular to the axis
  int seen = 0;
  for (int v = 0; v < dut.depth.height; ++v) {
    for (int u = 0; u < dut.depth.width; ++u) {
      const float d = dut.depth.at(u, v);
      if (std::isnan(d)) continue;
      ++seen;
      // the floor (below the box) is farther along the rays that miss the face; the face itself is
      // flat at the expected depth
      if (v < dut.depth.height / 2) {
        EXPECT_NEAR(d, expected, 1e-5) << u << "," << v;
      }
    }
  }
  EXPECT_GT(seen, dut.depth.width * dut.depth.height / 2);
}

TEST(Render, DepthNoiseOfAKnownBoxFollowsTheSensorModel) {
  const FrontCameraSpec spec = LevelCamera();
  const Frame dut = RenderFront(BoxAhead(), spec, 7);
  const double z = 1.4 - spec.mount_forward_m;
  const double sigma = spec.noise.Sigma(z);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 0; v < dut.depth.height / 2; ++v) {
    for (int u = 0; u < dut.depth.width; ++u) {
      const double e = dut.depth.at(u, v) - z;
      EXPECT_LT(std::abs(e), 5.5 * sigma);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 4.0 * sigma / std::sqrt(double(n)));
  EXPECT_NEAR(stddev, sigma, 0.05 * sigma);
}

TEST(Render, NothingCloserThanTheMinimumRangeReturnsDepth) {
  FrontCameraSpec spec = LevelCamera();
  spec.noise.min_m = 1.5;  // the box face at 1.355 m is too close
  const Frame dut = RenderFront(BoxAhead(), spec, 3);
  for (int u = 0; u < dut.depth.width; ++u) EXPECT_TRUE(std::isnan(dut.depth.at(u, 0)));
}

TEST(Render, SameSeedGivesTheSameFrameBitForBit) {
  const FrontCameraSpec spec = LevelCamera();
  const Frame a = RenderFront(BoxAhead(), spec, 11), b = RenderFront(BoxAhead(), spec, 11);
  const Frame c = RenderFront(BoxAhead(), spec, 12);
  EXPECT_EQ(std::memcmp(a.depth.depth_m.data(), b.depth.depth_m.data(),
                        a.depth.depth_m.size() * sizeof(float)),
            0);
  EXPECT_EQ(a.color.rgb, b.color.rgb);
  EXPECT_NE(a.color.rgb, c.color.rgb);
}

TEST(Render, DownwardCameraSeesTheOneMetreByThreeQuarterFootprint) {
  const DownCameraSpec spec;
  const planner::CameraIntrinsics K = DownIntrinsics(spec);
  const Eigen::Isometry3d camera_from_robot = DownCameraInRobot(spec).inverse();
  const double front = paper::kSensorBodyLength_m / 2;
  // ground points at the footprint's corners project to the image's corners
  const auto project = [&](double x, double y) {
    return K.Project(camera_from_robot * Eigen::Vector3d(x, y, 0.0));
  };
  const Eigen::Vector2d far_left = project(front + 0.75, 0.5);
  const Eigen::Vector2d near_right = project(front, -0.5);
  EXPECT_NEAR(far_left.x(), -0.5, 1e-9);
  EXPECT_NEAR(far_left.y(), -0.5, 1e-9);
  EXPECT_NEAR(near_right.x(), K.width - 0.5, 1e-9);
  EXPECT_NEAR(near_right.y(), K.height - 0.5, 1e-9);
}

TEST(Render, TagCellsFollowTheTag36h11Layout) {
  // the outer ring of a tag36h11 image is white, the next ring black
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(World::TagCellIsWhite(5, i, 0));
    EXPECT_TRUE(World::TagCellIsWhite(5, 0, i));
  }
  for (int i = 1; i < 9; ++i) {
    EXPECT_FALSE(World::TagCellIsWhite(5, i, 1));
    EXPECT_FALSE(World::TagCellIsWhite(5, 1, i));
  }
}

}  // namespace
}  // namespace rampart::sim
