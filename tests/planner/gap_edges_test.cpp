// FitGapEdges (relook_gap's heading reference, Experiment II), the front camera's axis bias in
// Belief::Observe and Belief::MoveLabels; FreshGapExtent (sight_gap).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "planner/crossing_internal.hpp"
#include "planner/gap_perception_internal.hpp"
#include "planner/plane_sensors.hpp"
#include "rampart/common/units.hpp"
#include "rampart/planner/belief.hpp"

namespace rampart::planner {
namespace {

constexpr double kTable = 0.74;

/** Two tables at kTable with a gap between, its middle at the origin, its normal (x across it)
 * turned by @p yaw_deg; 2 cm cells; the gap's floor unknown (the camera does not see into it).
 * With @p holes, one cell in five is left unknown, along diagonals (a sparse fresh map). */
map::ElevationMap TwoTables(double gap_m, double yaw_deg, bool holes = false) {
  map::ElevationMap m = map::ElevationMap::Covering({-0.8, -0.6}, {0.8, 0.6}, 0.02);
  const Pose2 gap(0, 0, DegToRad(yaw_deg));
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 q = gap.Inverse() * m.CellCenter(map::Index(ix, iy));
      if (holes && (ix + iy) % 5 == 0) continue;
      if (std::abs(q.x()) > gap_m / 2 && std::abs(q.y()) < 0.4) m.at(ix, iy) = kTable;
    }
  }
  return m;
}

TEST(FitGapEdges, FindsTheTurnThatSquaresTheAxisToAGapSeenTurnedTenDegrees) {
  const map::ElevationMap m = TwoTables(0.16, 10.0);
  const auto dut = FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(RadToDeg(dut->turn_rad), 10.0, 1.5);
  // along the unturned axis the gap measures 0.16 / cos(10 deg); the cells' 2 cm sampling adds
  // up to a cell to the width
  EXPECT_NEAR(dut->far_m - dut->near_m, 0.16 / std::cos(DegToRad(10.0)), 0.03);
  EXPECT_NEAR(0.5 * (dut->near_m + dut->far_m), 0.0, 0.015);
  EXPECT_EQ(dut->near_lines, 13);
  EXPECT_EQ(dut->far_lines, 13);
  const Pose2 mid = dut->Middle(Pose2(0, 0, 0));
  EXPECT_NEAR(RadToDeg(mid.yaw()), 10.0, 1.5);
  EXPECT_LT(mid.translation().norm(), 0.015);
}

TEST(FitGapEdges, FindsNoTurnOnASquareGapAndItsMiddleOffTheAxisOrigin) {
  const map::ElevationMap m = TwoTables(0.16, 0.0);
  // the axis origin 5 cm short of the gap's middle: the middle is found 5 cm along it
  const auto dut = FitGapEdges(m, Pose2(-0.05, 0.1, 0), kTable, kTable);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(RadToDeg(dut->turn_rad), 0.0, 0.5);
  EXPECT_NEAR(0.5 * (dut->near_m + dut->far_m), 0.05, 0.015);
  EXPECT_LT(dut->rms_m, 0.01);
}

TEST(FitGapEdges, ToleratesTheHolesOfASparseFreshMap) {
  const map::ElevationMap m = TwoTables(0.16, -6.0, /*holes=*/true);
  const auto dut = FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(RadToDeg(dut->turn_rad), -6.0, 2.0);
}

TEST(FitGapEdges, UsesOnlyTheLinesItIsGivenBesideABridgeThatHidesTheMiddle) {
  map::ElevationMap m = TwoTables(0.16, 0.0);
  // a bridge 8 cm wide and 8 cm high across the middle, from -0.12 to 0.12
  for (double x = -0.12; x <= 0.12; x += 0.01) {
    for (double y = -0.04; y <= 0.04; y += 0.01) m.at(*m.IndexAt({x, y})) = kTable + 0.08;
  }
  const std::vector<double> beside{-0.19, -0.15, -0.11, -0.07, 0.07, 0.11, 0.15, 0.19};
  const auto dut = FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable, beside, 8);
  ASSERT_TRUE(dut.has_value());
  EXPECT_EQ(dut->near_lines, 8);
  EXPECT_NEAR(dut->far_m - dut->near_m, 0.16, 0.03);
  EXPECT_NEAR(RadToDeg(dut->turn_rad), 0.0, 0.5);
}

TEST(FitGapEdges, RefusesAGapWhoseFarSideWasNotSeen) {
  map::ElevationMap m = TwoTables(0.16, 0.0);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      if (m.CellCenter(map::Index(ix, iy)).x() > 0) m.at(ix, iy) = map::kUnknown;
    }
  }
  EXPECT_FALSE(FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable).has_value());
  // and says which of its tests refused it (relook_gap's and sight_gap's notes)
  std::string why;
  EXPECT_FALSE(
      FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable, {}, 9, 0.01, 0.05, 0.30, &why).has_value());
  EXPECT_EQ(why, "the gap found on 0 of 13 lines, 0 and 0 kept on the near and far edges' lines");
}

TEST(FitGapEdges, RefusesRaggedEdgesThatNoStraightLineFits) {
  map::ElevationMap m = TwoTables(0.16, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> bite(0.0, 0.10);
  // each row of the near table ends anywhere within 10 cm of the edge
  for (int iy = 0; iy < m.size_y(); ++iy) {
    const double end = -0.08 - bite(rng);
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const double x = m.CellCenter(map::Index(ix, iy)).x();
      if (x < 0 && x > end) m.at(ix, iy) = map::kUnknown;
    }
  }
  EXPECT_FALSE(FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable).has_value());
}

TEST(FitGapEdges, RefusesEdgesThatAreNotParallel) {
  // the near table's edge turned 8 degrees, the far one square
  map::ElevationMap m = map::ElevationMap::Covering({-0.8, -0.6}, {0.8, 0.6}, 0.02);
  const Pose2 near(-0.08, 0, DegToRad(8.0));
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 p = m.CellCenter(map::Index(ix, iy));
      if (std::abs(p.y()) > 0.4) continue;
      if ((near.Inverse() * p).x() < 0 || p.x() > 0.08) m.at(ix, iy) = kTable;
    }
  }
  EXPECT_FALSE(FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable).has_value());
  std::string why;
  EXPECT_FALSE(
      FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable, {}, 9, 0.01, 0.05, 0.30, &why).has_value());
  EXPECT_NE(why.find("the edges turned"), std::string::npos) << why;
}

TEST(FitGapEdges, GivesWhereARefusedGapRoughlyLiesAndNothingForOneNotFound) {
  // the edges not parallel (the near one turned 8 deg), the gap's middle 12 cm along the axis
  // from its origin: refused, but roughly found there (sight_gap looks again from there)
  map::ElevationMap m = map::ElevationMap::Covering({-0.8, -0.6}, {0.8, 0.6}, 0.02);
  const Pose2 near(0.04, 0, DegToRad(8.0));
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 p = m.CellCenter(map::Index(ix, iy));
      if (std::abs(p.y()) > 0.4) continue;
      if ((near.Inverse() * p).x() < 0 || p.x() > 0.20) m.at(ix, iy) = kTable;
    }
  }
  std::string why;
  std::optional<GapEdgeFit> rough;
  EXPECT_FALSE(FitGapEdges(m, Pose2(0, 0, 0), kTable, kTable, {}, 9, 0.01, 0.05, 0.30, &why, &rough)
                   .has_value());
  ASSERT_TRUE(rough.has_value()) << why;
  EXPECT_NEAR(0.5 * (rough->near_m + rough->far_m), 0.12, 0.02);
  EXPECT_NEAR(rough->far_m - rough->near_m, 0.16, 0.03);
  // a confident fit leaves no rough one; a gap found on no line gives none either
  const map::ElevationMap square = TwoTables(0.16, 0.0);
  EXPECT_TRUE(
      FitGapEdges(square, Pose2(0, 0, 0), kTable, kTable, {}, 9, 0.01, 0.05, 0.30, &why, &rough)
          .has_value());
  EXPECT_FALSE(rough.has_value());
  map::ElevationMap unseen = TwoTables(0.16, 0.0);
  for (int iy = 0; iy < unseen.size_y(); ++iy) {
    for (int ix = 0; ix < unseen.size_x(); ++ix) {
      if (unseen.CellCenter(map::Index(ix, iy)).x() > 0) unseen.at(ix, iy) = map::kUnknown;
    }
  }
  EXPECT_FALSE(
      FitGapEdges(unseen, Pose2(0, 0, 0), kTable, kTable, {}, 9, 0.01, 0.05, 0.30, &why, &rough)
          .has_value());
  EXPECT_FALSE(rough.has_value());
}

// FreshGapExtent (sight_gap): where the gap ends beside the axis on a fresh map.
TEST(FreshGapExtent, FindsTheTablesSideEdgesFifteenCentimetresBesideAnAxisAtYMinusQuarter) {
  // the tables end at y = -0.40 and +0.40; the axis 0.25 m from the first
  const map::ElevationMap m = TwoTables(0.16, 0.0);
  const Pose2 axis(0, -0.25, 0);
  const double neg = FreshGapExtent(m, axis, -0.08, 0.08, kTable, -1.0);
  const double pos = FreshGapExtent(m, axis, -0.08, 0.08, kTable, 1.0);
  EXPECT_NEAR(neg, 0.15, 0.021);
  EXPECT_DOUBLE_EQ(pos, 0.45) << "the tables go on past the 0.45 m looked at";
  // sight_gap then slides the bridge 5 cm toward +y, as gap_side_room would (0.20 m of room)
  EXPECT_NEAR(SideRoomShift(neg, pos), 0.05, 0.021);
}

TEST(FreshGapExtent, FindsItOnASparseFreshMapAndOnAGapTurnedSixDegrees) {
  const map::ElevationMap m = TwoTables(0.16, -6.0, /*holes=*/true);
  const Pose2 axis = Pose2(0, 0, DegToRad(-6.0)) * Pose2(0, -0.25, 0);
  EXPECT_NEAR(FreshGapExtent(m, axis, -0.08, 0.08, kTable, -1.0), 0.15, 0.021);
}

TEST(FreshGapExtent, ASectorHiddenBehindACarriedPieceIsNoEnd) {
  // the camera 0.8 m before the gap, a carried piece hiding everything more than 12 deg to its
  // right: the lines beside the axis are seen in part (their far ends) before they vanish
  map::ElevationMap m = TwoTables(0.16, 0.0);
  const Position2 camera(-0.8, 0.0);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 d = m.CellCenter(map::Index(ix, iy)) - camera;
      if (std::atan2(d.y(), d.x()) < -DegToRad(12.0)) m.at(ix, iy) = map::kUnknown;
    }
  }
  EXPECT_DOUBLE_EQ(FreshGapExtent(m, Pose2(0, 0, 0), -0.08, 0.08, kTable, -1.0), 0.45);
  // the other side, not hidden, ends where the tables do
  EXPECT_NEAR(FreshGapExtent(m, Pose2(0, 0, 0), -0.08, 0.08, kTable, 1.0), 0.38, 0.021);
}

// A camera 5 cm above a table looking along +x at a 25 cm pink square 1.30 m ahead, rendered
// exactly. The frame reports the camera @p reported_bias_m further along its optical axis than it
// is (perception.camera_miscalibration's translation).
class BiasedPlaneSensors : public fakes::PlaneSensors {
 public:
  explicit BiasedPlaneSensors(double reported_bias_m)
      : PlaneSensors(-0.55, 0.75, 0.125, reported_bias_m) {}
};

PoseEstimate AtTheTable() {
  PoseEstimate est;
  est.pose = Pose2(-0.55, 0, 0);
  est.z_m = 0.74;
  return est;
}

/** The pink zone's centre (x) as a belief perceives it in three frames from @p sensors, with
 * the camera's axis bias @p learnt_m set (or none). */
double ZoneCentreX(SensorInterface& sensors, std::optional<double> learnt_m) {
  Belief b(AtTheTable().pose, {});
  b.SetFrontCameraAxisBias(learnt_m);
  for (int k = 0; k < 3; ++k) b.Observe(sensors, AtTheTable());
  const auto zone = b.Label("pink");
  EXPECT_TRUE(zone.has_value() && zone->extent.has_value());
  return zone ? zone->Center().x() : std::nan("");
}

TEST(BeliefFrontCameraAxisBias, ACameraBiasedFiveCentimetresPutsTheZoneFiveCentimetresFurther) {
  BiasedPlaneSensors exact(0.0), biased(0.05);
  const double truth = ZoneCentreX(exact, std::nullopt);
  EXPECT_NEAR(truth, 0.75, 0.04) << "the extent's centre of a zone seen at a grazing angle";
  EXPECT_NEAR(ZoneCentreX(biased, std::nullopt) - truth, 0.05, 0.005);
}

TEST(BeliefFrontCameraAxisBias, TheLearntBiasPutsTheZoneWhereTheExactCameraSeesIt) {
  BiasedPlaneSensors exact(0.0), biased(0.05);
  const double truth = ZoneCentreX(exact, std::nullopt);
  EXPECT_NEAR(ZoneCentreX(biased, 0.05), truth, 0.002);
  // learnt 2 cm short, 2 cm of the bias stay
  EXPECT_NEAR(ZoneCentreX(biased, 0.03) - truth, 0.02, 0.005);
}

TEST(BeliefFrontCameraAxisBias, TheLearntBiasCorrectsTheMapsFusedFrames) {
  BiasedPlaneSensors biased(0.05);
  Belief dut(AtTheTable().pose, {});
  dut.SetFrontCameraAxisBias(0.05);
  ASSERT_TRUE(dut.front_camera_axis_bias().has_value());
  for (int k = 0; k < 3; ++k) dut.Observe(biased, AtTheTable());
  // the table's cells are mapped at its height, from the camera's 0.6 m minimum range on
  const auto i = dut.map().IndexAt({0.2, 0.0});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(dut.map().at(*i), 0.74, 0.01);
  // the nearest mapped cell ahead is where the exact camera's nearest is, not 5 cm further
  Belief exact_map(AtTheTable().pose, {});
  BiasedPlaneSensors exact(0.0);
  for (int k = 0; k < 3; ++k) exact_map.Observe(exact, AtTheTable());
  auto nearest = [](const Belief& b) {
    for (double x = -0.3; x < 0.5; x += 0.005) {
      const auto j = b.map().IndexAt({x, 0.0});
      if (j && std::isfinite(b.map().at(*j))) return x;
    }
    return 1.0;
  };
  EXPECT_NEAR(nearest(dut), nearest(exact_map), 0.021);
}

TEST(BeliefMoveLabels, TurnsAndShiftsTheZoneAsTheDriftSaysKeepingItsSize) {
  BiasedPlaneSensors sensors(0.0);
  Belief dut(AtTheTable().pose, {});
  for (int k = 0; k < 3; ++k) dut.Observe(sensors, AtTheTable());
  const auto before = dut.Label("pink");
  ASSERT_TRUE(before.has_value() && before->extent.has_value());
  // the estimate turned 10 degrees about the gap's middle (0, 0) and moved 3 cm since
  const Pose2 drift(0.03, 0.0, DegToRad(10.0));
  dut.MoveLabels(drift);
  const auto after = dut.Label("pink");
  ASSERT_TRUE(after.has_value() && after->extent.has_value());
  const Position2 expected = drift * before->Center();
  EXPECT_NEAR(after->Center().x(), expected.x(), 1e-9);
  EXPECT_NEAR(after->Center().y(), expected.y(), 1e-9);
  EXPECT_NEAR(after->extent->Size().x(), before->extent->Size().x(), 1e-9);
  EXPECT_NEAR(after->extent->Size().y(), before->extent->Size().y(), 1e-9);
  EXPECT_GT(after->Center().y(), 0.1) << "0.75 m from the turn's centre, 10 deg is 13 cm";
}

}  // namespace
}  // namespace rampart::planner
