// The open drawer's inside hidden behind its front panel (FillPanelShadow): scripted maps of a
// drawer as a camera 0.30 m up sees it, with the cells its rays cannot reach left unknown.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/drawer_shadow_internal.hpp"

namespace rampart::planner {
namespace {

constexpr double kRes = 0.02;

/** A 2 m map along +x: the fronts at x = 0 (the desk at x < 0, 0.6 m high), a drawer pulled
 * 0.25 m out (its panel's top @p panel_m over x 0.23-0.25, contents at @p contents_m over
 * 0.02-0.23, 0.40 m wide), the floor beyond; the cells in the panel's shadow from a camera at
 * @p camera (computed as a ray over the panel's top edge) unknown. */
map::ElevationMap Drawer(double panel_m, double contents_m, const Eigen::Vector3d& camera) {
  map::ElevationMap m(100, 60, kRes, Position2(-0.6, -0.6));
  m.AddLayer(map::kVarianceLayer, 1e-4f);
  m.AddLayer(map::kCountLayer, 3.0f);
  const double hidden = (panel_m - contents_m) * (camera.x() - 0.25) / (camera.z() - panel_m);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      float h = 0.0f;
      if (c.x() < 0)
        h = 0.6f;
      else if (std::abs(c.y()) < 0.2 && c.x() < 0.23)
        h = static_cast<float>(contents_m);
      else if (std::abs(c.y()) < 0.2 && c.x() < 0.25)
        h = static_cast<float>(panel_m);
      if (std::abs(c.y()) < 0.2 && c.x() >= 0.23 - hidden && c.x() < 0.23) h = map::kUnknown;
      m.heights()[m.LinearIndex(ix, iy)] = h;
    }
  }
  return m;
}

int Unknown(const map::ElevationMap& m, double x0, double x1) {
  int n = 0;
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      if (c.x() > x0 && c.x() < x1 && std::abs(c.y()) < 0.18 &&
          !std::isfinite(m.heights()[m.LinearIndex(ix, iy)]))
        ++n;
    }
  }
  return n;
}

// the fronts' frame: origin on the fronts, +x out of the desk toward the robot
const Pose2 kFronts(0.0, 0.0, 0.0);

TEST(PanelShadow, ContentsUnderTheTopOfAShallowDrawerAreFilledBehindThePanel) {
  const Eigen::Vector3d camera(1.0, 0.0, 0.30);  // 0.75 m before the panel
  map::ElevationMap m = Drawer(0.123, 0.106, camera);
  ASSERT_GT(Unknown(m, 0.10, 0.23), 40);  // a 6 cm shadow over 0.36 m
  const int filled = FillPanelShadow(m, kFronts, 0.0, camera, 0.35, 0.30);
  EXPECT_GT(filled, 40);
  EXPECT_EQ(Unknown(m, 0.10, 0.23), 0);
  // at the contents' height, without variance (the next frame that sees a cell replaces it)
  const auto i = m.IndexAt(Position2(0.21, 0.0));
  ASSERT_TRUE(i);
  EXPECT_NEAR(m.heights()[m.LinearIndex(i->x(), i->y())], 0.106, 1e-6);
  EXPECT_TRUE(std::isnan(m.Layer(map::kVarianceLayer)[m.LinearIndex(i->x(), i->y())]));
  // the floor, the panel and the desk are untouched
  const auto f = m.IndexAt(Position2(0.40, 0.0)), p = m.IndexAt(Position2(0.23, 0.0));
  EXPECT_NEAR(m.heights()[m.LinearIndex(f->x(), f->y())], 0.0, 1e-6);
  EXPECT_NEAR(m.heights()[m.LinearIndex(p->x(), p->y())], 0.123, 1e-6);
}

TEST(PanelShadow, TheFloorSeenUnderTheDrawerBehindItsPanelIsTakenAsItsShadow) {
  // a drawer 2.5 cm above the floor: through the gap below its front the camera sees the floor
  // under it, 6 cm behind the panel, where the contents are hidden from above
  const Eigen::Vector3d camera(1.0, 0.0, 0.30);
  map::ElevationMap m = Drawer(0.123, 0.106, camera);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      if (std::abs(c.y()) < 0.2 && c.x() >= 0.19 && c.x() < 0.23)
        m.heights()[m.LinearIndex(ix, iy)] = 0.002f;
    }
  }
  EXPECT_GT(FillPanelShadow(m, kFronts, 0.0, camera, 0.35, 0.30), 40);
  const auto i = m.IndexAt(Position2(0.21, 0.0));
  ASSERT_TRUE(i);
  EXPECT_NEAR(m.heights()[m.LinearIndex(i->x(), i->y())], 0.106, 1e-6);
  EXPECT_EQ(Unknown(m, 0.10, 0.23), 0);
}

TEST(PanelShadow, AnEmptyDrawersFloorLongerThanThePanelsShadowIsLeftAsSeen) {
  // an empty drawer: its inside at the floor's level for 21 cm behind the panel, then its back
  // wall 2 cm under the panel's top; the wall's shadow from 0.75 m is 9 cm: the floor is seen
  // there, not hidden, and stays the floor
  const Eigen::Vector3d camera(1.0, 0.0, 0.30);
  map::ElevationMap m = Drawer(0.123, 0.103, camera);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      if (std::abs(c.y()) < 0.2 && c.x() >= 0.02 && c.x() < 0.23)
        m.heights()[m.LinearIndex(ix, iy)] = 0.005f;
    }
  }
  EXPECT_EQ(FillPanelShadow(m, kFronts, 0.0, camera, 0.35, 0.30), 0);
  const auto i = m.IndexAt(Position2(0.15, 0.0));
  ASSERT_TRUE(i);
  EXPECT_NEAR(m.heights()[m.LinearIndex(i->x(), i->y())], 0.005, 1e-6);
}

TEST(PanelShadow, AnUnknownRunLongerThanThePanelsShadowIsLeftUnknown) {
  // an unknown strip of 12 cm where the heights explain 6 cm: not the panel's shadow (something
  // else hid it, a hole may be there)
  const Eigen::Vector3d camera(1.0, 0.0, 0.30);
  map::ElevationMap m = Drawer(0.123, 0.106, camera);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      if (std::abs(c.y()) < 0.2 && c.x() >= 0.11 && c.x() < 0.23)
        m.heights()[m.LinearIndex(ix, iy)] = map::kUnknown;
    }
  }
  EXPECT_EQ(FillPanelShadow(m, kFronts, 0.0, camera, 0.35, 0.30), 0);
}

TEST(PanelShadow, ContentsLevelWithThePanelLeaveNothingToFill) {
  // a full drawer (Experiment I's): the contents and the panel one level, no shadow
  const Eigen::Vector3d camera(1.0, 0.0, 0.30);
  map::ElevationMap m = Drawer(0.16, 0.16, camera);
  EXPECT_EQ(Unknown(m, 0.02, 0.23), 0);
  const map::ElevationMap before = m;
  EXPECT_EQ(FillPanelShadow(m, kFronts, 0.0, camera, 0.35, 0.30), 0);
  for (std::size_t k = 0; k < m.num_cells(); ++k)
    EXPECT_EQ(std::isfinite(m.heights()[k]), std::isfinite(before.heights()[k]));
}

}  // namespace
}  // namespace rampart::planner
