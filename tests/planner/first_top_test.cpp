// FirstTopAlong: the one ray march to a ledge's top that FitLedgeEdge, the planner's ledge axis
// and its room-on-top test share (one function, so the three cannot drift apart).
#include <gtest/gtest.h>

#include <limits>

#include "rampart/planner/navigation.hpp"

namespace rampart::planner {
namespace {

// a 1 m x 1 m map at 2 cm: the floor at z = 0, a 0.16 m top from x = 0.60, unknown for y > 0.7
map::ElevationMap Step() {
  map::ElevationMap m(50, 50, 0.02, {0, 0});
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 p = m.CellCenter(map::Index(ix, iy));
      if (p.y() > 0.7) continue;
      m.at(ix, iy) = p.x() > 0.60 ? 0.16f : 0.0f;
    }
  }
  return m;
}

TEST(FirstTopAlong, IsTheDistanceToTheFirstCellWithinThreeCentimetresOfTheTop) {
  const map::ElevationMap m = Step();
  // from x = 0.35 along +x: the first top cell starts at x = 0.60, met in quarter-cell steps
  const auto dut = FirstTopAlong(m, Pose2(0.35, 0.3, 0.0), 0.16, 0.5);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(*dut, 0.25, 0.005 + 1e-9);
  EXPECT_GE(0.35 + *dut, 0.60 - 1e-9) << "not before the top's first cell";
  // a top 2.5 cm lower is still "the top" (within 3 cm); 4 cm lower is not met
  EXPECT_TRUE(FirstTopAlong(m, Pose2(0.35, 0.3, 0.0), 0.185, 0.5).has_value());
  EXPECT_FALSE(FirstTopAlong(m, Pose2(0.35, 0.3, 0.0), 0.20, 0.5).has_value());
}

TEST(FirstTopAlong, GivesNothingBeyondItsReachOffTheMapOrOverUnknownCells) {
  const map::ElevationMap m = Step();
  EXPECT_FALSE(FirstTopAlong(m, Pose2(0.35, 0.3, 0.0), 0.16, 0.2).has_value()) << "too short";
  EXPECT_FALSE(FirstTopAlong(m, Pose2(0.35, 0.3, kPi), 0.16, 0.5).has_value()) << "off the map";
  EXPECT_FALSE(FirstTopAlong(m, Pose2(0.35, 0.8, 0.0), 0.16, 0.5).has_value()) << "unknown";
}

}  // namespace
}  // namespace rampart::planner
