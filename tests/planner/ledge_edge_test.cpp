#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rampart/common/units.hpp"
#include "rampart/planner/navigation.hpp"

namespace rampart::planner {
namespace {

// A 2 m x 2 m map at 2 cm: the floor at z = 0, a platform 0.16 m high beyond the line through
// (edge_x, 1) turned by yaw_deg about it (x > edge along the turned normal), unknown where
// `unknown_beyond_y` cuts it off (a corner of what the camera saw).
map::ElevationMap Ledge(double edge_x, double yaw_deg,
                        double unknown_beyond_y = std::numeric_limits<double>::infinity()) {
  map::ElevationMap m(100, 100, 0.02, {0, 0});
  const double c = std::cos(DegToRad(yaw_deg)), s = std::sin(DegToRad(yaw_deg));
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 p = m.CellCenter(map::Index(ix, iy));
      if (p.y() > unknown_beyond_y) continue;
      const double along = (p.x() - edge_x) * c + (p.y() - 1.0) * s;
      m.at(ix, iy) = along > 0 ? 0.16f : 0.0f;
    }
  }
  return m;
}

TEST(FitLedgeEdge, PutsTheOriginOnTheEdgeSeenWhereTheMapThatLocatedItDrifted) {
  // the map located the edge at x = 1.00; seen again, it lies at x = 1.04 (a cell boundary):
  // the origin goes half a cell into the first high cell, as ChooseFor puts a ledge's
  const map::ElevationMap dut = Ledge(1.04, 0.0);
  const std::optional<Pose2> e = FitLedgeEdge(dut, Pose2(1.00, 1.0, 0.0), 0.16);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->x(), 1.05, 0.006);
  EXPECT_NEAR(e->y(), 1.0, 1e-9);
  EXPECT_NEAR(e->yaw(), 0.0, DegToRad(1.0));
}

TEST(FitLedgeEdge, TurnsTheAxisSquareToAnEdgeMetObliquely) {
  const map::ElevationMap dut = Ledge(1.00, 10.0);
  const std::optional<Pose2> e = FitLedgeEdge(dut, Pose2(0.98, 1.0, 0.0), 0.16);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(RadToDeg(e->yaw()), 10.0, 2.5);
  // the origin lies on the edge: along the true normal, within a cell of it
  const double along =
      (e->x() - 1.00) * std::cos(DegToRad(10.0)) + (e->y() - 1.0) * std::sin(DegToRad(10.0));
  EXPECT_NEAR(along, 0.0, 0.02);
}

TEST(FitLedgeEdge, AnEdgeLowerThanTheTopIsNotTheLedge) {
  // a 16 cm platform looked for at 24 cm: no cell comes within 3 cm of that top
  const map::ElevationMap dut = Ledge(1.00, 0.0);
  EXPECT_FALSE(FitLedgeEdge(dut, Pose2(1.0, 1.0, 0.0), 0.24).has_value());
}

TEST(FitLedgeEdge, TooFewRaysMeetingTheTopIsACornerNotAnEdge) {
  // the platform known only for y < 1.04: the rays at +4..+12 cm meet nothing (5 of 13 lost)
  const map::ElevationMap dut = Ledge(1.00, 0.0, 1.035);
  EXPECT_FALSE(FitLedgeEdge(dut, Pose2(1.0, 1.0, 0.0), 0.16).has_value());
  // with fewer rays asked for it fits
  EXPECT_TRUE(FitLedgeEdge(dut, Pose2(1.0, 1.0, 0.0), 0.16, 0.25, 7).has_value());
}

TEST(FitLedgeEdge, NoEdgeWithinTheRaysIsNullopt) {
  // the edge 0.6 m beyond: the rays run 0.25 m before to 0.25 m past the pose
  const map::ElevationMap dut = Ledge(1.60, 0.0);
  EXPECT_FALSE(FitLedgeEdge(dut, Pose2(1.0, 1.0, 0.0), 0.16).has_value());
}

}  // namespace
}  // namespace rampart::planner
