// Bumps on the robot's map that may be unseen pieces (UnexplainedPieceBumps): scripted maps of a
// floor with pieces, a low platform and a table, as the front camera maps them.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner/piece_bumps_internal.hpp"

namespace rampart::planner {
namespace {

constexpr double kRes = 0.02;

/** A 3 m x 2 m floor at height 0, every cell known. */
map::ElevationMap Floor() {
  map::ElevationMap m(150, 100, kRes, Position2(0, 0));
  m.Fill(0.0f);
  return m;
}

/** Sets the cells whose centres lie in [x0, x1) x [y0, y1) to @p h(x). */
template <typename H>
void Box(map::ElevationMap& m, double x0, double x1, double y0, double y1, H h) {
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      if (c.x() >= x0 && c.x() < x1 && c.y() >= y0 && c.y() < y1)
        m.at(ix, iy) = static_cast<float>(h(c.x()));
    }
  }
}

void Block(map::ElevationMap& m, const Position2& c) {
  Box(m, c.x() - 0.04, c.x() + 0.04, c.y() - 0.04, c.y() + 0.04, [](double) { return 0.08; });
}

TEST(UnexplainedPieceBumps, FindsPiecesNotPlatformsTablesOrSeenPieces) {
  map::ElevationMap m = Floor();
  Block(m, Position2(0.5, 0.5));
  // a wedge rising along +x from its toe at x = 1.0 to 8 cm at x = 1.08
  Box(m, 1.0, 1.08, 0.46, 0.54, [](double x) { return x - 1.0; });
  // a block the robot has seen, at 2.0, 0.5
  Block(m, Position2(2.0, 0.5));
  // a platform 10 cm high, 0.5 m square: no piece
  Box(m, 1.5, 2.0, 1.2, 1.7, [](double) { return 0.10; });
  // a table 0.7 m high with a cell of its edge mapped 6 cm up (the fusion of its face): no piece
  Box(m, 0.2, 0.7, 1.4, 1.9, [](double) { return 0.70; });
  Box(m, 0.2, 0.7, 1.38, 1.4, [](double) { return 0.06; });

  // a patch of a 24 cm platform's top seen over its edge at a grazing angle, the rest of the
  // top and the floor behind it unseen: it drops to the floor on one side only
  Box(m, 2.4, 2.9, 1.2, 1.8, [](double) { return std::nan(""); });
  Box(m, 2.4, 2.48, 1.3, 1.38, [](double) { return 0.24; });
  Box(m, 2.38, 2.4, 1.3, 1.38, [](double) { return 0.0; });

  const std::vector<PieceBump> dut =
      UnexplainedPieceBumps(m, 0.0, {Position2(2.01, 0.49)}, Position2(0.0, 0.5));
  ASSERT_EQ(dut.size(), 2u);
  // nearest the robot first: the block, then the wedge's upper half
  EXPECT_NEAR(dut[0].centre.x(), 0.5, 0.02);
  EXPECT_NEAR(dut[0].centre.y(), 0.5, 0.02);
  EXPECT_FALSE(dut[0].downhill.has_value()) << "a block's sides drop straight to the floor";
  EXPECT_NEAR(dut[1].centre.x(), 1.06, 0.02);
  EXPECT_NEAR(dut[1].centre.y(), 0.5, 0.02);
  ASSERT_TRUE(dut[1].downhill.has_value());
  // its tag is read from its toe's side: -x
  EXPECT_LT(dut[1].downhill->x(), -0.95);
}

TEST(UnexplainedPieceBumps, MeasuresHeightsFromTheRobotsGroundAndSkipsTheUnknown) {
  map::ElevationMap m = Floor();
  Box(m, 0.0, 3.0, 0.0, 2.0, [](double) { return 0.40; });  // a table top the robot stands on
  Box(m, 1.0, 1.08, 1.0, 1.08, [](double) { return 0.48; });
  // a block on the floor would be below the robot's level; an unknown patch is no bump
  Box(m, 2.0, 2.1, 1.0, 1.1, [](double) { return std::nan(""); });
  EXPECT_TRUE(UnexplainedPieceBumps(m, 0.0, {}, Position2(0, 0)).empty())
      << "0.48 m above the floor: not a piece on the floor";
  const std::vector<PieceBump> dut = UnexplainedPieceBumps(m, 0.40, {}, Position2(0, 0));
  ASSERT_EQ(dut.size(), 1u);
  EXPECT_NEAR(dut[0].centre.x(), 1.04, 0.02);
  // a bump mapped over less than a strip of a piece's top is noise
  map::ElevationMap speck = Floor();
  Box(speck, 1.0, 1.02, 1.0, 1.02, [](double) { return 0.08; });
  EXPECT_TRUE(UnexplainedPieceBumps(speck, 0.0, {}, Position2(0, 0)).empty());
}

// The front camera mounted off along its axis maps every surface up to 5 cm off where the
// downward camera reads the tags. Two blocks lie in a row along the view, 4 cm apart (edge to
// edge), both mapped 4 cm nearer the robot: the near one's tag was read, the far one's not. The
// seen block's bump is that block (its centre within known_radius_m of the tag); the far one's
// bump is not explained by it, though its nearest cells lie 5 cm from the seen tag.
TEST(UnexplainedPieceBumps, ABumpBesideASeenPieceIsStillUnexplainedUnderTheMapsShift) {
  map::ElevationMap m = Floor();
  const double shift = -0.04;  // mapped 4 cm nearer the robot (at x = 0)
  Block(m, Position2(1.00 + shift, 0.5));
  Block(m, Position2(1.12 + shift, 0.5));
  const std::vector<PieceBump> dut =
      UnexplainedPieceBumps(m, 0.0, {Position2(1.00, 0.5)}, Position2(0.0, 0.5));
  ASSERT_EQ(dut.size(), 1u) << "the unseen block's bump taken for the seen one";
  EXPECT_NEAR(dut[0].centre.x(), 1.12 + shift, 0.02);
  EXPECT_NEAR(dut[0].centre.y(), 0.5, 0.02);
}

}  // namespace
}  // namespace rampart::planner
