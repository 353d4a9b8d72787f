#include <gtest/gtest.h>

#include "rampart/perception/color_blobs.hpp"
#include "render_support.hpp"
#include "support/test_support.hpp"

namespace rampart::perception {
namespace {

sim::Scenario ExperimentOne() {
  return sim::LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment1.yaml");
}

TEST(ColorBlobs, FindsThePinkDrawerLabelWhenVisibleAndPlacesIt) {
  const sim::Scenario s = ExperimentOne();
  const sim::World world(s.world);
  const planner::RgbdFrame frame =
      testing::FrontFrame(world, s.sensors.front, s.robot.pose, 0.0, 3);
  const std::vector<Blob> dut = DetectBlobs(frame, {PinkClass()});
  ASSERT_EQ(dut.size(), 1u);
  EXPECT_EQ(dut[0].color, "pink");
  ASSERT_TRUE(dut[0].position_world.has_value());
  const Eigen::Vector3d truth = s.world.labels[0].center;
  EXPECT_LT((*dut[0].position_world - truth).norm(), 0.03) << dut[0].position_world->transpose();
}

TEST(ColorBlobs, DoesNotFindTheLabelWhenOccluded) {
  sim::Scenario s = ExperimentOne();
  sim::Solid screen;  // a tall box between the robot and the drawers
  screen.center = {1.2, 0.0};
  screen.size_m = {0.1, 0.6, 1.0};
  screen.color = {90, 110, 90};
  screen.object = 0;
  s.world.fixed.push_back(screen);
  const sim::World world(s.world);
  const planner::RgbdFrame frame =
      testing::FrontFrame(world, s.sensors.front, s.robot.pose, 0.0, 3);
  EXPECT_TRUE(DetectBlobs(frame, {PinkClass()}).empty());
}

TEST(ColorBlobs, DoesNotFindTheLabelBehindTheRobot) {
  const sim::Scenario s = ExperimentOne();
  const sim::World world(s.world);
  const Pose2 away(s.robot.pose.translation(), kPi);
  EXPECT_TRUE(DetectBlobs(testing::FrontFrame(world, s.sensors.front, away, 0.0, 3), {PinkClass()})
                  .empty());
}

TEST(ColorBlobs, FindsThePinkGoalZoneAcrossTheGap) {
  const sim::Scenario s =
      sim::LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  const sim::World world(s.world);
  const std::vector<Blob> dut = DetectBlobs(
      testing::FrontFrame(world, s.sensors.front, s.robot.pose, s.robot.z_m, 4), {PinkClass()}, 10);
  ASSERT_FALSE(dut.empty());
  ASSERT_TRUE(dut[0].position_world.has_value());
  EXPECT_LT((dut[0].position_world->head<2>() - s.world.labels[0].center.head<2>()).norm(), 0.15);
}

TEST(ColorBlobs, TellsTheGreenZoneFromThePinkAndFindsNoGreenInExperimentTwo) {
  // Experiment II's start: the pink zone across the gap, tables, pieces, wall: nothing green
  const sim::Scenario two =
      sim::LoadScenario(rampart::testing::SourceDir() / "data/scenarios/experiment2.yaml");
  const sim::World world_two(two.world);
  const std::vector<Blob> both = DetectBlobs(
      testing::FrontFrame(world_two, two.sensors.front, two.robot.pose, two.robot.z_m, 4),
      {PinkClass(), GreenClass()}, 10);
  ASSERT_FALSE(both.empty());
  for (const Blob& b : both) EXPECT_EQ(b.color, "pink");
  // divert.yaml with its green zone painted, seen from the pink zone's viewpoint
  sim::Scenario s = sim::LoadScenario(rampart::testing::SourceDir() / "data/scenarios/divert.yaml");
  for (sim::Label& l : s.world.labels) l.hidden = false;
  const sim::World world(s.world);
  const Pose2 view(-0.15, 0.0, 0.0);
  const std::vector<Blob> dut =
      DetectBlobs(testing::FrontFrame(world, s.sensors.front, view, s.robot.z_m, 4),
                  {PinkClass(), GreenClass()}, 10);
  ASSERT_EQ(dut.size(), 2u);
  for (const Blob& b : dut) {
    ASSERT_TRUE(b.position_world.has_value());
    const sim::Label& truth = s.world.labels[b.color == "pink" ? 0 : 1];
    EXPECT_EQ(truth.color_name, b.color);
    EXPECT_LT((b.position_world->head<2>() - truth.center.head<2>()).norm(), 0.1) << b.color;
  }
  EXPECT_NE(dut[0].color, dut[1].color);
  EXPECT_FALSE(ColorClassNamed("blue").has_value());
  EXPECT_EQ(ColorClassNamed("green")->name, "green");
}

TEST(ColorBlobs, SeparatesTwoPatchesIntoTwoBlobs) {
  planner::ColorImage img;
  img.width = 40;
  img.height = 20;
  img.rgb.assign(40 * 20 * 3, 90);
  for (int v = 5; v < 15; ++v) {
    for (int u : {3, 4, 5, 6, 7, 30, 31, 32}) {
      std::uint8_t* p = img.at(u, v);
      p[0] = 255;
      p[1] = 105;
      p[2] = 180;
    }
  }
  const std::vector<Blob> dut = DetectBlobs(img, {PinkClass()}, 5);
  ASSERT_EQ(dut.size(), 2u);
  EXPECT_EQ(dut[0].area_px, 50);
  EXPECT_EQ(dut[1].area_px, 30);
  EXPECT_DOUBLE_EQ(dut[0].centroid_px.x(), 5.0);
  EXPECT_EQ(dut[1].u_min, 30);
  EXPECT_EQ(dut[1].v_max, 14);
}

}  // namespace
}  // namespace rampart::perception
