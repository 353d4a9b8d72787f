// The ceiling of an indoor scan from its occupied area by height (rampart/map/ceiling.hpp), on
// synthetic rooms: a 4 m x 4 m floor, 2 cm walls around it, a desk, and a ceiling or not.
#include "rampart/map/ceiling.hpp"

#include <gtest/gtest.h>

namespace rampart::map {
namespace {

/** Floor, walls up to @p wall_top_m, a 0.75 m desk, in 2 cm voxel layers. */
CeilingDetector Room(double wall_top_m) {
  CeilingDetector d;
  d.Add(-0.02, 0.0, 16.0);  // the floor
  // walls: 16 m of perimeter, 2 cm thick: 0.32 m² per voxel layer, 1.6 m² per 10 cm slice
  for (double z = 0; z < wall_top_m - 1e-9; z += 0.02) d.Add(z, z + 0.02, 16 * 0.02);
  d.Add(0.74, 0.76, 1.2);  // a desk top
  return d;
}

TEST(CeilingDetector, FindsTheCeilingOverARoomAndCutsAtItsBottom) {
  CeilingDetector d = Room(2.6);
  d.Add(2.6, 2.62, 16.0);
  const auto c = d.Detect();
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->bottom_m, 2.6, 1e-9);
  EXPECT_NEAR(c->top_m, 2.7, 1e-9);
  EXPECT_NEAR(c->floor_m, -0.05, 1e-9);
  // a door's height over the floor: under the ceiling
  EXPECT_NEAR(c->cut_m, -0.05 + kIndoorCut_m, 1e-9);
  EXPECT_NEAR(c->area_m2, 16.0, 1e-6);
  EXPECT_NEAR(c->area_fraction, 16.0 / (16 + 130 * 0.32 + 1.2 + 16), 1e-3);
}

TEST(CeilingDetector, ALowCeilingIsCutAtItsBottom) {
  CeilingDetector d = Room(1.9);
  d.Add(1.9, 1.92, 16.0);  // 1.95 m over the floor slice's centre
  const auto c = d.Detect();
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->bottom_m, 1.9, 1e-9);
  EXPECT_NEAR(c->cut_m, 1.9, 1e-9);
}

TEST(CeilingDetector, TheLayerTakesInANoisyUndersideButNotTheWalls) {
  CeilingDetector d = Room(2.6);
  d.Add(2.6, 2.62, 12.0);
  d.Add(2.5, 2.52, 4.0);  // the ceiling's uneven underside (a beam, noise): far denser than walls
  const auto c = d.Detect();
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->bottom_m, 2.5, 1e-9);
  EXPECT_NEAR(c->top_m, 2.7, 1e-9);
}

TEST(CeilingDetector, NoCeilingOverAnOpenRoom) { EXPECT_FALSE(Room(2.6).Detect().has_value()); }

TEST(CeilingDetector, ALargeTableTopIsNotACeiling) {
  CeilingDetector d = Room(1.2);
  d.Add(1.0, 1.02, 10.0);  // dense, but 1.05 m over the floor: furniture
  EXPECT_FALSE(d.Detect().has_value());
}

TEST(CeilingDetector, AThinHighLayerNoDenserThanTheWallsIsNotACeiling) {
  CeilingDetector d = Room(3.0);
  d.Add(2.9, 2.92, 2.0);  // a shelf's top at 2.9 m: with the walls, not 3 x their 1.6 m² per slice
  EXPECT_FALSE(d.Detect().has_value());
}

TEST(CeilingDetector, EmptyOrDegenerateBoxesFindNothing) {
  CeilingDetector d;
  EXPECT_FALSE(d.Detect().has_value());
  d.Add(1.0, 1.0, 5.0);  // no height
  d.Add(2.0, 1.0, 5.0);  // upside down
  d.Add(0.0, 1.0, 0.0);  // no area
  EXPECT_FALSE(d.Detect().has_value());
}

}  // namespace
}  // namespace rampart::map
