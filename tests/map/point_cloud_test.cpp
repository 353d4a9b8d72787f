#include "rampart/map/point_cloud.hpp"

#include <gtest/gtest.h>

#include "rampart/common/error.hpp"

namespace rampart::map {
namespace {

TEST(GridPointCloud, HighestRuleTakesTheTopPoint) {
  const PointCloud cloud{{0.01f, 0.01f, 0.0f}, {0.015f, 0.012f, 0.3f}, {0.012f, 0.018f, 0.1f}};
  CloudGridOptions o;
  o.resolution_m = 0.02;
  o.rule = CellHeightRule::kHighest;
  o.min_points_per_cell = 1;
  CloudGridStats stats;
  const ElevationMap dut = GridPointCloud(cloud, o, &stats);
  EXPECT_EQ(dut.num_cells(), 1u);
  EXPECT_FLOAT_EQ(dut.at(0, 0), 0.3f);
  EXPECT_EQ(stats.points_used, 3u);
  EXPECT_EQ(stats.cells_known, 1u);
}

TEST(GridPointCloud, LowestClusterRuleIgnoresOverhangsAndSparseNoise) {
  // a floor cell under a desk: five floor points, four desk-top points 0.75 m above, one stray
  // point
  PointCloud cloud;
  for (int i = 0; i < 5; ++i) cloud.emplace_back(0.005f + 0.002f * i, 0.01f, 0.001f * i);
  for (int i = 0; i < 4; ++i) cloud.emplace_back(0.01f, 0.005f + 0.002f * i, 0.75f);
  cloud.emplace_back(0.01f, 0.01f, -0.4f);  // a lone outlier below the floor
  CloudGridOptions o;
  o.resolution_m = 0.02;
  o.min_points_per_cell = 3;
  const ElevationMap dut = GridPointCloud(cloud, o);
  EXPECT_FLOAT_EQ(dut.at(0, 0), 0.004f);
  o.rule = CellHeightRule::kHighest;
  EXPECT_FLOAT_EQ(GridPointCloud(cloud, o).at(0, 0), 0.75f);
}

TEST(GridPointCloud, SparseCellsStayUnknown) {
  const PointCloud cloud{{0.01f, 0.01f, 0.0f},
                         {0.011f, 0.01f, 0.0f},
                         {0.05f, 0.01f, 0.2f},
                         {0.051f, 0.01f, 0.2f},
                         {0.052f, 0.01f, 0.2f}};
  CloudGridOptions o;
  o.resolution_m = 0.02;
  o.min_points_per_cell = 3;
  const ElevationMap dut = GridPointCloud(cloud, o);
  EXPECT_TRUE(std::isnan(dut.HeightNearest(Position2(0.01, 0.01))));
  EXPECT_FLOAT_EQ(dut.HeightNearest(Position2(0.05, 0.01)), 0.2f);
}

TEST(GridPointCloud, CropsByHeightAndSkipsNonFinitePoints) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const PointCloud cloud{
      {0.0f, 0.0f, 0.1f}, {0.0f, 0.0f, 2.5f}, {nan, 0.0f, 0.0f}, {1.0f, 1.0f, 3.0f}};
  CloudGridOptions o;
  o.resolution_m = 0.1;
  o.min_points_per_cell = 1;
  o.z_max_m = 2.0;
  CloudGridStats stats;
  const ElevationMap dut = GridPointCloud(cloud, o, &stats);
  EXPECT_EQ(stats.points_in, 4u);
  EXPECT_EQ(stats.points_used, 1u);
  EXPECT_FLOAT_EQ(dut.Stats().max_m, 0.1f);
  EXPECT_EQ(dut.num_cells(), 1u);  // the crop also bounds the extent
}

TEST(GridPointCloud, RejectsBadOptions) {
  const PointCloud cloud{{0, 0, 0}};
  CloudGridOptions o;
  o.resolution_m = 0;
  EXPECT_THROW(GridPointCloud(cloud, o), InputError);
  o.resolution_m = 0.1;
  o.z_min_m = 1.0;
  o.z_max_m = 0.0;
  EXPECT_THROW(GridPointCloud(cloud, o), InputError);
  o.z_min_m.reset();
  o.z_max_m = -1.0;
  try {
    GridPointCloud(cloud, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no finite point within the z crop"), std::string::npos);
  }
}

}  // namespace
}  // namespace rampart::map
