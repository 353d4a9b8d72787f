#include "rampart/map/elevation_map.hpp"

#include <gtest/gtest.h>

#include "rampart/common/error.hpp"

namespace rampart::map {
namespace {

TEST(ElevationMap, StartsUnknownWithTheGivenGeometry) {
  const ElevationMap dut(4, 3, 0.5, Position2(-1.0, 2.0));
  EXPECT_EQ(dut.size_x(), 4);
  EXPECT_EQ(dut.size_y(), 3);
  EXPECT_EQ(dut.num_cells(), 12u);
  EXPECT_DOUBLE_EQ(dut.length().x(), 2.0);
  EXPECT_DOUBLE_EQ(dut.length().y(), 1.5);
  EXPECT_TRUE(dut.max_corner().isApprox(Position2(1.0, 3.5)));
  for (float h : dut.heights()) EXPECT_TRUE(std::isnan(h));
  EXPECT_EQ(dut.Stats().known, 0u);
  EXPECT_DOUBLE_EQ(dut.Stats().unknown_fraction(), 1.0);
}

TEST(ElevationMap, ConvertsBetweenIndicesAndPositions) {
  const ElevationMap dut(10, 5, 0.1, Position2(1.0, -0.5));
  // the lower-left corner of cell (0, 0) is the origin
  EXPECT_TRUE((*dut.IndexAt(Position2(1.0, -0.5)) == Index(0, 0)).all());
  EXPECT_TRUE((*dut.IndexAt(Position2(1.05, -0.45)) == Index(0, 0)).all());
  EXPECT_TRUE((*dut.IndexAt(Position2(1.95, -0.05)) == Index(9, 4)).all());
  EXPECT_FALSE(dut.IndexAt(Position2(2.0, 0.0)).has_value());  // upper edge is outside
  EXPECT_FALSE(dut.IndexAt(Position2(0.99, 0.0)).has_value());
  EXPECT_TRUE(dut.CellCenter(Index(3, 2)).isApprox(Position2(1.35, -0.25)));
  for (int iy = 0; iy < 5; ++iy) {
    for (int ix = 0; ix < 10; ++ix)
      EXPECT_TRUE((*dut.IndexAt(dut.CellCenter(Index(ix, iy))) == Index(ix, iy)).all());
  }
  EXPECT_EQ(dut.LinearIndex(3, 2), 23u);
}

TEST(ElevationMap, NearestLookupReadsTheContainingCell) {
  ElevationMap dut(3, 3, 1.0);
  dut.at(1, 2) = 0.25f;
  EXPECT_FLOAT_EQ(dut.HeightNearest(Position2(1.9, 2.1)), 0.25f);
  EXPECT_TRUE(std::isnan(dut.HeightNearest(Position2(0.5, 0.5))));
  EXPECT_TRUE(std::isnan(dut.HeightNearest(Position2(-0.5, 0.5))));
}

TEST(ElevationMap, BilinearInterpolatesBetweenCellCentres) {
  ElevationMap dut(2, 2, 1.0);
  dut.at(0, 0) = 0.0f;
  dut.at(1, 0) = 1.0f;
  dut.at(0, 1) = 2.0f;
  dut.at(1, 1) = 3.0f;
  EXPECT_NEAR(dut.HeightBilinear(Position2(0.5, 0.5)), 0.0, 1e-6);  // a centre gives its cell
  EXPECT_NEAR(dut.HeightBilinear(Position2(1.0, 0.5)), 0.5, 1e-6);
  EXPECT_NEAR(dut.HeightBilinear(Position2(1.0, 1.0)), 1.5, 1e-6);
  EXPECT_NEAR(dut.HeightBilinear(Position2(1.25, 0.75)), 0.75 + 0.5, 1e-6);
  // outside the centres it clamps to the border cells
  EXPECT_NEAR(dut.HeightBilinear(Position2(0.1, 0.1)), 0.0, 1e-6);
}

TEST(ElevationMap, BilinearRenormalisesAroundUnknownCells) {
  ElevationMap dut(2, 2, 1.0);
  dut.at(0, 0) = 1.0f;
  dut.at(1, 0) = 3.0f;
  dut.at(0, 1) = kUnknown;
  dut.at(1, 1) = kUnknown;
  EXPECT_NEAR(dut.HeightBilinear(Position2(1.0, 1.0)), 2.0, 1e-6);
  EXPECT_TRUE(std::isnan(dut.HeightBilinear(Position2(0.5, 1.5))));  // all weight on unknown
}

TEST(ElevationMap, CoveringSpansTheRectangle) {
  const ElevationMap dut = ElevationMap::Covering(Position2(-1, -2), Position2(1.05, 2), 0.1);
  EXPECT_EQ(dut.size_x(), 21);
  EXPECT_EQ(dut.size_y(), 40);
  EXPECT_TRUE(dut.origin().isApprox(Position2(-1, -2)));
}

TEST(ElevationMap, StatsCountKnownCellsAndRange) {
  ElevationMap dut(2, 2, 1.0);
  dut.at(0, 0) = -0.5f;
  dut.at(1, 1) = 0.75f;
  const HeightStats s = dut.Stats();
  EXPECT_EQ(s.known, 2u);
  EXPECT_FLOAT_EQ(s.min_m, -0.5f);
  EXPECT_FLOAT_EQ(s.max_m, 0.75f);
  EXPECT_DOUBLE_EQ(s.unknown_fraction(), 0.5);
}

TEST(ElevationMap, CarriesNamedLayers) {
  ElevationMap dut(2, 2, 1.0);
  EXPECT_FALSE(dut.HasLayer(kVarianceLayer));
  auto v = dut.AddLayer(kVarianceLayer, 0.01f);
  v[3] = 0.5f;
  EXPECT_TRUE(dut.HasLayer(kVarianceLayer));
  EXPECT_FLOAT_EQ(dut.Layer(kVarianceLayer)[3], 0.5f);
  EXPECT_FLOAT_EQ(dut.Layer(kVarianceLayer)[0], 0.01f);
  EXPECT_EQ(dut.LayerNames(), std::vector<std::string>{"variance"});
  try {
    dut.Layer("count");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "layer: the map has no layer 'count'");
  }
}

TEST(ElevationMap, RejectsBadGeometry) {
  EXPECT_THROW(ElevationMap(2, 2, 0.0), InputError);
  EXPECT_THROW(ElevationMap(2, 2, -0.1), InputError);
  EXPECT_THROW(ElevationMap(2, 2, std::nan("")), InputError);
  EXPECT_THROW(ElevationMap(-1, 2, 0.1), InputError);
  EXPECT_THROW(ElevationMap(1 << 16, 1 << 16, 0.1), InputError);
  try {
    ElevationMap(2, 2, 0.0);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "resolution: must be a positive number of metres, got 0");
  }
}

}  // namespace
}  // namespace rampart::map
