#include "rampart/planner/navigation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rampart::planner {
namespace {

map::ElevationMap Floor() {
  map::ElevationMap m(100, 60, 0.02, {0, 0});
  for (int iy = 0; iy < m.size_y(); ++iy)
    for (int ix = 0; ix < m.size_x(); ++ix) m.at(ix, iy) = 0.0f;
  return m;
}

TEST(PlanPath, GoesAroundAWallAndKeepsTheRobotsRadiusFromIt) {
  map::ElevationMap m = Floor();
  for (int iy = 0; iy < 45; ++iy) m.at(50, iy) = 0.3f;  // a wall with a way round at the top
  NavigationOptions o;
  const NavGrid g = BuildNavGrid(m, 0.0, {}, o);
  const auto dut = PlanPath(g, {0.3, 0.3}, {1.7, 0.3}, 0.03, o.unknown_cost);
  ASSERT_TRUE(dut);
  bool above = false;
  for (const Position2& p : *dut) above |= p.y() > 0.9 + o.robot_radius_m - 0.02;
  EXPECT_TRUE(above);
  EXPECT_LT(((*dut).back() - Position2(1.7, 0.3)).norm(), 0.04);
}

TEST(PlanPath, FindsNoPathThroughAClosedWall) {
  map::ElevationMap m = Floor();
  for (int iy = 0; iy < m.size_y(); ++iy) m.at(50, iy) = 0.3f;
  NavigationOptions o;
  EXPECT_FALSE(PlanPath(BuildNavGrid(m, 0.0, {}, o), {0.3, 0.3}, {1.7, 0.3}, 0.03, 4.0));
}

TEST(PlanPath, CrossesUnknownCellsOnlyWhenAllowed) {
  map::ElevationMap m = Floor();
  for (int iy = 0; iy < m.size_y(); ++iy)
    for (int ix = 45; ix < 55; ++ix) m.at(ix, iy) = map::kUnknown;
  NavigationOptions o;
  EXPECT_TRUE(PlanPath(BuildNavGrid(m, 0.0, {}, o), {0.3, 0.3}, {1.7, 0.3}, 0.03, 4.0));
  o.allow_unknown = false;
  EXPECT_FALSE(PlanPath(BuildNavGrid(m, 0.0, {}, o), {0.3, 0.3}, {1.7, 0.3}, 0.03, 4.0));
}

TEST(PlanPath, CellsFeltAsEdgesAreObstacles) {
  map::ElevationMap m = Floor();
  std::vector<std::uint8_t> felt(m.num_cells(), 0);
  for (int iy = 0; iy < m.size_y(); ++iy) felt[m.LinearIndex(50, iy)] = 1;
  EXPECT_FALSE(PlanPath(BuildNavGrid(m, 0.0, felt, {}), {0.3, 0.3}, {1.7, 0.3}, 0.03, 4.0));
}

TEST(Inpaint, FillsASmallHoleInALevelSurfaceButNotPastItsEdge) {
  map::ElevationMap m = Floor();
  m.at(20, 20) = map::kUnknown;
  for (int iy = 0; iy < m.size_y(); ++iy)
    for (int ix = 80; ix < 100; ++ix) m.at(ix, iy) = map::kUnknown;
  const map::ElevationMap dut = Inpaint(m, 0.05, 0.01);
  EXPECT_FLOAT_EQ(dut.at(20, 20), 0.0f);
  EXPECT_TRUE(std::isnan(dut.at(85, 20)));
  EXPECT_TRUE(std::isnan(dut.at(81, 20)));  // only one side known: an edge, not a hole
}

}  // namespace
}  // namespace rampart::planner
