#include <gtest/gtest.h>

#include <cmath>

#include "rampart/perception/elevation_fusion.hpp"
#include "render_support.hpp"
#include "support/test_support.hpp"

namespace rampart::perception {
namespace {

// True height is the same at the corners and the centre of the cell: no edge runs through it.
bool FlatCell(const sim::World& world, const map::ElevationMap& m, int ix, int iy, double* h) {
  const Position2 c = m.CellCenter({ix, iy});
  const double r = 0.55 * m.resolution();  // a little beyond the cell: no edge within reach
  *h = world.SurfaceHeight(c);
  for (const double dx : {-r, r}) {
    for (const double dy : {-r, r}) {
      if (std::abs(world.SurfaceHeight(c + Position2(dx, dy)) - *h) > 1e-6) return false;
    }
  }
  return true;
}

TEST(ElevationFusion, FusedMapMatchesTrueHeightsWithinSensorAccuracy) {
  const sim::Scenario scenario =
      sim::LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  const sim::World world(scenario.world);
  map::ElevationMap m = map::ElevationMap::Covering({-1.1, -0.6}, {1.3, 0.6}, 0.02);
  ElevationFusion dut(&m);
  // look around from the start pose, as `rampart sim map` does
  int frame = 0;
  for (double yaw_deg = -40; yaw_deg <= 40; yaw_deg += 10) {
    const Pose2 pose(scenario.robot.pose.translation(), yaw_deg * kPi / 180);
    const FusionStats s = dut.Fuse(testing::FrontFrame(world, scenario.sensors.front, pose,
                                                       scenario.robot.z_m, 100 + frame++));
    EXPECT_GT(s.points, 500u);
  }
  const auto var = m.Layer(map::kVarianceLayer);
  const auto count = m.Layer(map::kCountLayer);
  int checked = 0, within = 0, on_right_table = 0;
  double worst = 0;
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const float h = m.at(ix, iy);
      if (!std::isfinite(h)) continue;
      double truth;
      if (!FlatCell(world, m, ix, iy, &truth)) continue;
      const std::size_t i = m.LinearIndex(ix, iy);
      ASSERT_GE(count[i], 1.0f);
      ++checked;
      const double err = std::abs(h - truth);
      worst = std::max(worst, err);
      // three standard deviations of the fused estimate
      if (err <= 3.0 * std::sqrt(var[i])) ++within;
      if (m.CellCenter({ix, iy}).x() > 0.3 && std::abs(truth - 0.74) < 1e-9) ++on_right_table;
    }
  }
  EXPECT_GT(checked, 800);
  EXPECT_GT(on_right_table, 300);  // the goal's table was mapped
  EXPECT_GE(within, 0.98 * checked) << within << " of " << checked;
  EXPECT_LT(worst, 0.03);
}

TEST(ElevationFusion, RepeatedFramesShrinkTheVariance) {
  const sim::Scenario scenario =
      sim::LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  const sim::World world(scenario.world);
  map::ElevationMap m = map::ElevationMap::Covering({-1.1, -0.6}, {1.3, 0.6}, 0.02);
  ElevationFusion dut(&m);
  const Pose2 pose = scenario.robot.pose;
  dut.Fuse(testing::FrontFrame(world, scenario.sensors.front, pose, scenario.robot.z_m, 1));
  const std::vector<float> first(m.Layer(map::kVarianceLayer).begin(),
                                 m.Layer(map::kVarianceLayer).end());
  for (int k = 2; k < 6; ++k) {
    dut.Fuse(testing::FrontFrame(world, scenario.sensors.front, pose, scenario.robot.z_m, k));
  }
  const auto var = m.Layer(map::kVarianceLayer);
  int shrunk = 0, known = 0;
  for (std::size_t i = 0; i < var.size(); ++i) {
    if (!std::isfinite(first[i])) continue;
    ++known;
    if (var[i] < 0.5f * first[i]) ++shrunk;
  }
  EXPECT_GT(known, 0);
  EXPECT_GT(shrunk, 0.8 * known);
}

TEST(ElevationFusion, RefusesADepthImageOfTheWrongSize) {
  map::ElevationMap m(10, 10, 0.1);
  ElevationFusion dut(&m);
  planner::RgbdFrame frame;
  frame.intrinsics.width = 4;
  frame.intrinsics.height = 3;
  frame.depth.width = 2;
  frame.depth.height = 2;
  frame.depth.depth_m.assign(4, 1.0f);
  try {
    dut.Fuse(frame);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "depth frame: depth image is 2x2, intrinsics say 4x3");
  }
}

}  // namespace
}  // namespace rampart::perception
