#include "rampart/terrain/regions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "characterize/scenes.hpp"
#include "rampart/common/error.hpp"
#include "rampart/terrain/report.hpp"

namespace rampart::terrain {
namespace {

using rampart::testing::AddNoise;
using rampart::testing::FillBox;

map::ElevationMap Floor(int nx, int ny, double res = 0.01) {
  map::ElevationMap m(nx, ny, res);
  m.Fill(0.0f);
  return m;
}

TEST(SegmentRegions, FlatFloorIsOneRegionErodedByTheFootprint) {
  const map::ElevationMap m = Floor(100, 80);
  const RegionMap dut = SegmentRegions(m);
  ASSERT_EQ(dut.regions.size(), 1u);
  EXPECT_TRUE(dut.links.empty());
  // the map border counts as an obstacle: cells within the footprint radius of it are eroded
  EXPECT_EQ(dut.RegionAt(50, 40), 0);
  EXPECT_EQ(dut.RegionAt(2, 40), kNoRegion);
  EXPECT_EQ(dut.cell_class[m.LinearIndex(2, 40)], CellClass::kEroded);
  // the outside (cell -1) is 4 cells = 4 cm from the centre of cell 3: not more than the radius
  EXPECT_EQ(dut.RegionAt(3, 40), kNoRegion);
  EXPECT_EQ(dut.RegionAt(4, 40), 0);
  EXPECT_NEAR(dut.regions[0].height_m, 0.0, 1e-9);
  EXPECT_NEAR(dut.regions[0].area_m2, 0.92 * 0.72, 1e-9);
}

TEST(SegmentRegions, BoxOnTheFloorMakesTwoAdjacentRegionsWithItsStep) {
  map::ElevationMap m = Floor(150, 150);
  FillBox(m, 0.4, 0.4, 1.0, 1.0, 0.16f);
  const RegionMap dut = SegmentRegions(m);
  ASSERT_EQ(dut.regions.size(), 2u);
  const std::int32_t floor = dut.RegionAt(Position2(0.2, 0.2));
  const std::int32_t top = dut.RegionAt(Position2(0.7, 0.7));
  ASSERT_NE(floor, kNoRegion);
  ASSERT_NE(top, kNoRegion);
  ASSERT_NE(floor, top);
  EXPECT_NEAR(dut.regions[top].height_m - dut.regions[floor].height_m, 0.16, 1e-6);
  // the edge itself is steep, and the cells beside it eroded
  EXPECT_EQ(dut.cell_class[m.LinearIndex(40, 70)], CellClass::kSteep);
  EXPECT_EQ(dut.RegionAt(Position2(0.43, 0.7)), kNoRegion);
  ASSERT_EQ(dut.links.size(), 1u);
  EXPECT_EQ(dut.links[0].first, std::min(floor, top));
  EXPECT_EQ(dut.links[0].second, std::max(floor, top));
  EXPECT_NEAR(std::abs(dut.links[0].step_m), 0.16, 1e-6);
  EXPECT_GT(dut.links[0].distance_m, 0.05);
  EXPECT_LT(dut.links[0].distance_m, 0.30);
}

TEST(SegmentRegions, SmallStepIsDrivenOverButOneBlockIsNot) {
  map::ElevationMap m = Floor(200, 100);
  FillBox(m, 1.0, 0.0, 2.0, 1.0, 0.02f);  // 20 mm: under the 25 mm limit
  EXPECT_EQ(SegmentRegions(m).regions.size(), 1u);
  FillBox(m, 1.0, 0.0, 2.0, 1.0, 0.08f);  // one block
  EXPECT_EQ(SegmentRegions(m).regions.size(), 2u);
}

TEST(SegmentRegions, SlopeAboveTheLimitIsNotTraversable) {
  map::ElevationMap m = Floor(300, 100);
  const auto ramp = [&](double degrees) {
    for (int iy = 0; iy < m.size_y(); ++iy) {
      for (int ix = 0; ix < m.size_x(); ++ix) {
        const double x = m.CellCenter({ix, iy}).x();
        m.at(ix, iy) =
            static_cast<float>(std::tan(degrees * kPi / 180) * std::clamp(x - 1.0, 0.0, 1.0));
      }
    }
  };
  ramp(10);
  EXPECT_EQ(SegmentRegions(m).regions.size(), 1u);
  ramp(30);
  const RegionMap steep = SegmentRegions(m);
  EXPECT_EQ(steep.RegionAt(Position2(1.5, 0.5)), kNoRegion);
  EXPECT_EQ(steep.cell_class[m.LinearIndex(150, 50)], CellClass::kSteep);
  EXPECT_EQ(steep.regions.size(), 2u);  // the floor below and the floor above
}

TEST(SegmentRegions, NarrowPassageNarrowerThanTheFootprintSplitsRegions) {
  map::ElevationMap m = Floor(200, 100);
  // a wall across with a 6 cm opening: the 8 cm-wide robot cannot pass
  FillBox(m, 0.95, 0.0, 1.05, 0.47, 0.5f);
  FillBox(m, 0.95, 0.53, 1.05, 1.0, 0.5f);
  EXPECT_EQ(SegmentRegions(m).regions.size(), 2u);
  // a 30 cm opening it can
  FillBox(m, 0.95, 0.35, 1.05, 0.65, 0.0f);
  EXPECT_EQ(SegmentRegions(m).regions.size(), 1u);
}

TEST(SegmentRegions, RegionsBelowTheMinimumAreaAreDropped) {
  map::ElevationMap m = Floor(150, 150);
  FillBox(m, 0.6, 0.6, 0.86, 0.86, 0.3f);  // a 26 cm stool: its eroded top is tiny
  const RegionMap dut = SegmentRegions(m);
  EXPECT_EQ(dut.regions.size(), 1u);
  RobotCapability tiny;
  tiny.min_region_area_m2 = 0;
  EXPECT_EQ(SegmentRegions(m, tiny).regions.size(), 2u);
}

TEST(SegmentRegions, NoiseAndScatteredUnknownCellsDoNotBreakAFloor) {
  map::ElevationMap m = Floor(200, 150);
  FillBox(m, 0.6, 0.5, 1.4, 1.0, 0.16f);
  AddNoise(m, 0.005, 0.05, 7);
  const RegionMap dut = SegmentRegions(m);
  ASSERT_EQ(dut.regions.size(), 2u);
  const std::int32_t floor = dut.RegionAt(Position2(0.2, 0.2));
  ASSERT_NE(floor, kNoRegion);
  // nearly all the floor away from the box and the border is in the floor region
  int in = 0, total = 0;
  for (int iy = 10; iy < 40; ++iy) {
    for (int ix = 10; ix < 190; ++ix) {
      ++total;
      in += dut.RegionAt(ix, iy) == floor;
    }
  }
  EXPECT_GT(in, 0.97 * total);
}

TEST(SegmentRegions, AllUnknownMapHasNoRegion) {
  map::ElevationMap m(50, 50, 0.02);
  const RegionMap dut = SegmentRegions(m);
  EXPECT_TRUE(dut.regions.empty());
  EXPECT_TRUE(dut.links.empty());
  EXPECT_EQ(dut.cell_class[0], CellClass::kUnknown);
}

TEST(SegmentRegions, RegionsAreFarApartAreNotLinked) {
  map::ElevationMap m = Floor(300, 100);
  FillBox(m, 1.0, 0.0, 2.0, 1.0, 1.5f);  // a 1 m-wide, 1.5 m-high block between two floors
  const RegionMap dut = SegmentRegions(m);
  // the two floors and the block's top, but the floors are a metre apart: not linked to each other
  ASSERT_EQ(dut.regions.size(), 3u);
  for (const RegionLink& l : dut.links) EXPECT_LE(l.distance_m, 0.48);
  const std::int32_t left = dut.RegionAt(Position2(0.3, 0.5));
  const std::int32_t right = dut.RegionAt(Position2(2.7, 0.5));
  for (const RegionLink& l : dut.links) {
    EXPECT_FALSE(l.first == std::min(left, right) && l.second == std::max(left, right));
  }
}

TEST(RobotCapability, RejectsBadValuesNamingTheField) {
  RobotCapability dut;
  dut.max_slope_rad = 2.0;
  try {
    dut.Validate();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("max_slope_rad"));
  }
  dut = {};
  dut.footprint_radius_m = -1;
  EXPECT_THROW(dut.Validate(), InputError);
  dut = {};
  dut.max_step_m = std::nan("");
  EXPECT_THROW(SegmentRegions(Floor(10, 10), dut), InputError);
}

TEST(RegionsToJson, ListsEveryRegionWithAreaAndHeight) {
  map::ElevationMap m = Floor(150, 150);
  FillBox(m, 0.4, 0.4, 1.0, 1.0, 0.16f);
  const RegionMap r = SegmentRegions(m);
  const nlohmann::json dut = RegionsToJson(r);
  ASSERT_EQ(dut.size(), 2u);
  EXPECT_EQ(dut[1]["id"], 1);
  EXPECT_GT(dut[0]["area_m2"].get<double>(), 0.1);
  EXPECT_EQ(LinksToJson(r).size(), 1u);
  EXPECT_EQ(CapabilityToJson(r.capability)["max_step_m"], 0.025);
}

}  // namespace
}  // namespace rampart::terrain
