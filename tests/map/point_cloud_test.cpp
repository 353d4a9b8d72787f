#include "rampart/map/point_cloud.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>

#include "rampart/common/error.hpp"
#include "support/test_support.hpp"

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

TEST(GridPointCloud, RefusesAGridOfMoreThanTheCellLimitBeforeAllocatingIt) {
  CloudGridOptions o;
  o.resolution_m = 0.01;
  o.min_points_per_cell = 1;
  // 40.96 m a side at 1 cm: 4096 x 4096 cells, exactly kMaxCloudGridCells (the corner cells
  // start at 0 and end at 40.96 m)
  const PointCloud at_limit{{0.005f, 0.005f, 0}, {40.955f, 40.955f, 1}};
  const ElevationMap dut = GridPointCloud(at_limit, o);
  EXPECT_EQ(dut.size_x(), 4096);
  EXPECT_EQ(dut.size_y(), 4096);
  EXPECT_EQ(static_cast<std::int64_t>(dut.num_cells()), kMaxCloudGridCells);
  EXPECT_FLOAT_EQ(dut.at(4095, 4095), 1.0f);
  // one cell more a side, and two stray points a kilometre apart at 1 mm (10^12 cells)
  const PointCloud over{{0.005f, 0.005f, 0}, {40.965f, 40.955f, 1}};
  EXPECT_EQ(testing::InputErrorOf([&] { GridPointCloud(over, o); }),
            "point cloud: the points span 40.96 x 40.95 m, a grid of 4097 x 4096 cells at 0.01 m: "
            "more than the 16777216 cells a point cloud is gridded into "
            "(map::kMaxCloudGridCells); a coarser --resolution or a --z-min/--z-max crop makes it "
            "smaller");
  o.resolution_m = 0.001;
  const PointCloud stray{{0, 0, 0}, {1000, 1000, 0}};
  EXPECT_THAT(testing::InputErrorOf([&] { GridPointCloud(stray, o); }),
              ::testing::HasSubstr("a grid of 1000001 x 1000001 cells at 0.001 m"));
  // a crop that leaves out the stray point makes the grid small again
  o.z_max_m = -1.0;
  const PointCloud cropped{{0, 0, -2}, {1000, 1000, 0}};
  EXPECT_EQ(GridPointCloud(cropped, o).num_cells(), 1u);
}

}  // namespace
}  // namespace rampart::map
