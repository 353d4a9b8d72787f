#include "rampart/map/grid_sampler.hpp"

#include <gtest/gtest.h>

#include "rampart/common/random.hpp"

namespace rampart::map {
namespace {

ElevationMap RandomMap(int nx, int ny, double res, std::uint64_t seed) {
  ElevationMap m(nx, ny, res, Position2(-0.37, 1.21));
  Rng rng(seed);
  for (auto& h : m.heights()) h = static_cast<float>(rng.Uniform(-1, 1));
  return m;
}

TEST(RotatedGridSampler, GatherAtCellsEqualsPointLookupsAtEveryYaw) {
  const ElevationMap map = RandomMap(120, 90, 0.01, 3);
  const SampleGrid grid = SampleGrid::Centered(7, 4, 0.023);  // cell size unrelated to the map's
  Rng rng(11);
  std::vector<float> fast(grid.size()), slow(grid.size());
  for (int k = 0; k < 72; ++k) {
    const double yaw = -kPi + k * 2 * kPi / 72;
    const RotatedGridSampler dut(map, grid, yaw);
    for (int trial = 0; trial < 50; ++trial) {
      const Index anchor(static_cast<int>(rng.UniformInt(0, map.size_x() - 1)),
                         static_cast<int>(rng.UniformInt(0, map.size_y() - 1)));
      dut.SampleAtCell(anchor, fast);
      dut.SampleNearest(map.CellCenter(anchor), slow);
      for (int i = 0; i < grid.size(); ++i) {
        if (std::isnan(slow[i])) {
          EXPECT_TRUE(std::isnan(fast[i]));
        } else {
          // the same cell is read, except where a sample lies within rounding of a cell edge
          const Position2 p =
              map.CellCenter(anchor) + Pose2(0, 0, yaw) * grid.CellCenter(i % grid.nx, i / grid.nx);
          const Eigen::Vector2d f = (p - map.origin()) / map.resolution();
          const bool on_edge = std::abs(f.x() - std::round(f.x())) < 1e-9 ||
                               std::abs(f.y() - std::round(f.y())) < 1e-9;
          if (!on_edge) {
            EXPECT_EQ(fast[i], slow[i]) << "yaw " << yaw << " sample " << i;
          }
        }
      }
    }
  }
}

TEST(RotatedGridSampler, QuarterTurnRotatesTheOffsets) {
  const ElevationMap map(50, 50, 0.1);
  SampleGrid grid;
  grid.nx = 3;
  grid.ny = 1;
  grid.cell_m = 0.1;
  grid.first_center_body = Position2(0.1, 0.0);  // samples 1, 2 and 3 cells ahead
  const RotatedGridSampler east(map, grid, 0.0);
  const RotatedGridSampler north(map, grid, kPi / 2);
  EXPECT_TRUE((east.offsets()[2] == Index(3, 0)).all());
  EXPECT_TRUE((north.offsets()[2] == Index(0, 3)).all());
  EXPECT_EQ(north.linear_offsets()[2], 3 * 50);
}

TEST(RotatedGridSampler, SamplesOutsideTheMapAreUnknown) {
  ElevationMap map(10, 10, 0.1);
  map.Fill(1.0f);
  const RotatedGridSampler dut(map, SampleGrid::Centered(5, 5, 0.1), 0.3);
  EXPECT_TRUE(dut.FootprintInside(Index(5, 5)));
  EXPECT_FALSE(dut.FootprintInside(Index(0, 5)));
  std::vector<float> out(25);
  dut.SampleAtCell(Index(0, 0), out);
  int unknown = 0;
  for (float h : out) unknown += std::isnan(h);
  EXPECT_GT(unknown, 5);
  EXPECT_LT(unknown, 25);
  dut.SampleAtCell(Index(5, 5), out);
  for (float h : out) EXPECT_EQ(h, 1.0f);
}

TEST(RotatedGridSampler, BilinearSamplesFollowASlope) {
  ElevationMap map(40, 40, 0.05);
  for (int iy = 0; iy < 40; ++iy) {
    for (int ix = 0; ix < 40; ++ix)
      map.at(ix, iy) = static_cast<float>(map.CellCenter(Index(ix, iy)).x());
  }
  const RotatedGridSampler dut(map, SampleGrid::Centered(3, 3, 0.2), kPi / 6);
  std::vector<float> out(9);
  const Position2 at(1.0, 1.0);
  dut.SampleBilinear(at, out);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Position2 p = at + Pose2(0, 0, kPi / 6) * dut.grid().CellCenter(i, j);
      EXPECT_NEAR(out[j * 3 + i], p.x(), 1e-5);
    }
  }
}

}  // namespace
}  // namespace rampart::map
