#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planner/ledge_internal.hpp"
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

// A platform 0.16 m high over x in [1.0, 1.8] and y in [0.2, top_y1] (its face toward the robot
// along x = 1.0), on a 2 m x 2 m map at 2 cm, with an 8 cm piece lying on its top at x in
// [1.10, 1.18] and y in [piece_y0, piece_y0 + 0.08] (none when piece_y0 is NaN).
map::ElevationMap Platform(double top_y1, double piece_y0) {
  map::ElevationMap m(100, 100, 0.02, {0, 0});
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 p = m.CellCenter(map::Index(ix, iy));
      const bool top = p.x() > 1.0 && p.x() < 1.8 && p.y() > 0.2 && p.y() < top_y1;
      const bool piece =
          top && p.x() > 1.10 && p.x() < 1.18 && p.y() > piece_y0 && p.y() < piece_y0 + 0.08;
      m.at(ix, iy) = piece ? 0.24f : top ? 0.16f : 0.0f;
    }
  }
  return m;
}

TEST(LedgeClimbPoint, FindsTheFewCentimetresOfRoomBetweenACornerAndAPieceOnTheTop) {
  // the best match at the face's corner (y = 0.24), the goal 0.6 m along the face: the top
  // continues 25 cm to each side of the axis for y in [0.45, 0.70], and the piece at y
  // 0.60-0.68 leaves the 10 cm beside the axis clear only below y = 0.50: the room is 5 cm long,
  // between the quarter steps of the slide (0.39, 0.54)
  const map::ElevationMap dut = Platform(0.95, 0.60);
  bool roomy = false;
  const std::optional<Pose2> e =
      internal::LedgeClimbPoint(dut, Pose2(1.0, 0.24, 0.0), 0.6, 0.16, 0.02, 0.25, &roomy);
  ASSERT_TRUE(e.has_value());
  EXPECT_TRUE(roomy);
  EXPECT_TRUE(internal::RoomOnTop(dut, *e, 0.16, 0.25));
  EXPECT_NEAR(e->x(), 1.01, 0.012);
  EXPECT_GE(e->y(), 0.44);
  EXPECT_LE(e->y(), 0.51);
  EXPECT_NEAR(e->yaw(), 0.0, DegToRad(2.0));
  // the quarter steps alone find no such point
  for (const double fr : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    const auto q = FitLedgeEdge(dut, Pose2(1.0, 0.24 + fr * 0.6, 0.0), 0.16);
    if (q) {
      EXPECT_FALSE(internal::RoomOnTop(dut, *q, 0.16, 0.25)) << q->ToString();
    }
  }
}

TEST(LedgeClimbPoint, APieceBesideTheAxisOnTheTopLeavesNoRoomThere) {
  const map::ElevationMap dut = Platform(0.95, 0.60);
  // the axis 4 cm beside the piece: the climb would meet it as an 8 cm ledge
  EXPECT_FALSE(internal::RoomOnTop(dut, Pose2(1.01, 0.56, 0.0), 0.16, 0.25));
  // with no piece the same axis has room
  const map::ElevationMap clear = Platform(0.95, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(internal::RoomOnTop(clear, Pose2(1.01, 0.56, 0.0), 0.16, 0.25));
}

TEST(LedgeClimbPoint, WithNoRoomAnywhereTakesTheFittedEdgeNearestTheGoal) {
  // a top 0.4 m long: never 25 cm of it to each side of an axis
  const map::ElevationMap dut = Platform(0.60, std::numeric_limits<double>::quiet_NaN());
  bool roomy = true;
  const std::optional<Pose2> e =
      internal::LedgeClimbPoint(dut, Pose2(1.0, 0.30, 0.0), 0.2, 0.16, 0.02, 0.25, &roomy);
  ASSERT_TRUE(e.has_value());
  EXPECT_FALSE(roomy);
  // the farthest slide along the face (y 0.50) whose edge is fitted: the rays every 2 cm over
  // +-12 cm meet the top (y < 0.60) on at least 9 of 13
  EXPECT_GE(e->y(), 0.40);
  EXPECT_LE(e->y(), 0.50 + 1e-9);
}

// Ledge()'s platform with a ramp riding it: a strip 8 cm wide about y = 1 from ramp_x0 to
// ramp_x1 at the top's height (a ramp set with its far end over the top rests on it whole).
map::ElevationMap RiddenLedge(double edge_x, double yaw_deg, double ramp_x0, double ramp_x1) {
  map::ElevationMap m = Ledge(edge_x, yaw_deg);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 p = m.CellCenter(map::Index(ix, iy));
      if (std::abs(p.y() - 1.0) < 0.04 && p.x() > ramp_x0 && p.x() < ramp_x1) m.at(ix, iy) = 0.16f;
    }
  }
  return m;
}

TEST(FitLedgeEdgeBeside, FindsTheEdgeUnderARampThatRidesIt) {
  // the ramp's top at x = 1.12, its near end 24 cm back at 0.88, level with the 0.16 m top
  // whose edge is at x = 1.04: on the ramp's own axis the first high cell is its near end
  const map::ElevationMap dut = RiddenLedge(1.04, 0.0, 0.88, 1.12);
  const Pose2 top(1.12, 1.0, 0.0);
  const std::optional<Pose2> along_axis = FitLedgeEdge(dut, top * Pose2(-0.24, 0, 0), 0.16);
  ASSERT_TRUE(along_axis.has_value());
  EXPECT_LT(along_axis->x(), 0.92);  // the ramp's near end, not the ledge
  const std::optional<Pose2> e = internal::FitLedgeEdgeBeside(dut, top, 0.16, 0.06, 0.20, 0.34, 3);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->x(), 1.05, 0.006);
  EXPECT_NEAR(e->y(), 1.0, 1e-9);
  EXPECT_NEAR(e->yaw(), 0.0, DegToRad(1.0));
}

TEST(FitLedgeEdgeBeside, TurnsWithAnEdgeMetObliquely) {
  const map::ElevationMap dut = RiddenLedge(1.00, 10.0, 0.86, 1.10);
  const std::optional<Pose2> e =
      internal::FitLedgeEdgeBeside(dut, Pose2(1.10, 1.0, 0.0), 0.16, 0.06, 0.20, 0.34, 3);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(RadToDeg(e->yaw()), 10.0, 2.0);
  EXPECT_NEAR(e->y(), 1.0, 1e-9);  // where the ramp's axis meets the edge
  EXPECT_NEAR(e->x(), 1.00, 0.02);
}

TEST(FitLedgeEdgeBeside, ARampAtACornerHasNoEdgeBesideItOnOneSide) {
  // the platform known only for y < 1.04: every ray on the far side meets nothing
  map::ElevationMap dut = Ledge(1.04, 0.0, 1.04);
  EXPECT_FALSE(internal::FitLedgeEdgeBeside(dut, Pose2(1.12, 1.0, 0.0), 0.16, 0.06, 0.20, 0.34, 3)
                   .has_value());
}

TEST(RampSetBack, SetsTheTopShortOfTheEdgeItRides) {
  // the top 8 cm beyond the edge: back by that and the aim's 1.5 cm
  const std::optional<double> dut = internal::RampSetBack(
      Pose2(1.12, 1.0, 0.0), Pose2(1.04, 1.0, 0.0), 0.24, 0.015, 0.02, DegToRad(15.0));
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(*dut, -0.095, 1e-9);
  // an edge turned 10 deg, its origin beside the axis: measured where the axis meets it
  const Pose2 turned(1.04, 1.05, DegToRad(10.0));
  const std::optional<double> oblique =
      internal::RampSetBack(Pose2(1.12, 1.0, 0.0), turned, 0.24, 0.015, 0.02, DegToRad(15.0));
  ASSERT_TRUE(oblique.has_value());
  EXPECT_NEAR(*oblique, 1.04 + 0.05 * std::tan(DegToRad(10.0)) - 1.12 - 0.015, 1e-9);
}

TEST(RampSetBack, AnEdgeWhereRidingCannotPutItIsNotTheLedge) {
  const Pose2 top(1.12, 1.0, 0.0);
  const double turn = DegToRad(15.0);
  // beyond the top by more than a cell: the ramp does not reach it
  EXPECT_FALSE(internal::RampSetBack(top, Pose2(1.15, 1.0, 0.0), 0.24, 0.015, 0.02, turn));
  // behind the top by more than the window asked for: another edge
  EXPECT_FALSE(internal::RampSetBack(top, Pose2(0.85, 1.0, 0.0), 0.24, 0.015, 0.02, turn));
  // a ramp lying on the top whole has the edge behind its near end, within a wider window
  const std::optional<double> whole =
      internal::RampSetBack(top, Pose2(0.85, 1.0, 0.0), 0.49, 0.015, 0.02, turn);
  ASSERT_TRUE(whole.has_value());
  EXPECT_NEAR(*whole, -0.285, 1e-9);
  // turned 20 deg from its axis
  EXPECT_FALSE(
      internal::RampSetBack(top, Pose2(1.04, 1.0, DegToRad(20.0)), 0.24, 0.015, 0.02, turn));
}

}  // namespace
}  // namespace rampart::planner
