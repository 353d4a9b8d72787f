#include "rampart/planner/navigation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rampart/common/units.hpp"
#include "rampart/terrain/regions.hpp"

namespace rampart::planner {
namespace {

map::ElevationMap Floor() {
  map::ElevationMap m(100, 60, 0.02, {0, 0});
  for (int iy = 0; iy < m.size_y(); ++iy)
    for (int ix = 0; ix < m.size_x(); ++ix) m.at(ix, iy) = 0.0f;
  return m;
}

// A 3 m x 3 m map at 2 cm: the floor 16 cm down, a platform at z = 0 where the robot stands
// (x0..x1, y0..y1), as platform A of data/scenarios/ramp-and-bridge.yaml.
map::ElevationMap Platform(double x0, double x1, double y0, double y1) {
  map::ElevationMap m(150, 150, 0.02, {0, 0});
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const Position2 c = m.CellCenter(map::Index(ix, iy));
      const bool on = c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1;
      m.at(ix, iy) = on ? 0.0f : -0.16f;
    }
  }
  return m;
}

// The paper's bridge: three pieces along the site's x; its stances 0.30 m behind each.
const std::vector<Position2> kBridgeSlots = {{0.04, 0}, {0.12, 0}, {0.20, 0}};

bool Standable(const map::ElevationMap& m, const NavGrid& g, const Position2& p) {
  const auto i = m.IndexAt(p);
  return i && g.At(i->x(), i->y()) != NavCell::kBlocked;
}

TEST(ChooseAssemblySite, OnOpenGroundAssemblesStraightBehindTheFeatureAt40cm) {
  const map::ElevationMap m = Platform(0.0, 3.0, 0.0, 3.0);
  const NavGrid g = BuildNavGrid(m, 0.0, {}, {});
  const Pose2 feature(2.0, 1.5, 0.0);
  std::string why;
  const auto dut = ChooseAssemblySite(m, g, kBridgeSlots, 0.24, feature, 0.30, "bridge-160", &why);
  ASSERT_TRUE(dut) << why;
  EXPECT_NEAR(dut->x(), 2.0 - 0.40 - 0.24, 1e-9);
  EXPECT_NEAR(dut->y(), 1.5, 1e-9);
  EXPECT_NEAR(dut->yaw(), 0.0, 1e-9);
}

TEST(ChooseAssemblySite, OnASmallPlatformPutsEveryPieceAndStanceOnIt) {
  // platform A, 0.8 m x 0.9 m; a gap feature met at 40 degrees near its corner (the oblique
  // match of ramp-and-bridge): straight behind it the first stance is off the platform
  const map::ElevationMap m = Platform(0.9, 1.7, 1.05, 1.95);
  const NavGrid g = BuildNavGrid(m, 0.0, {}, {});
  const Pose2 feature(1.755, 1.317, DegToRad(40));
  const Pose2 straight = feature * Pose2(-0.40 - 0.24, 0, 0);
  EXPECT_FALSE(Standable(m, g, straight * Position2(0.04 - 0.30, 0)));
  std::string why;
  const auto dut = ChooseAssemblySite(m, g, kBridgeSlots, 0.24, feature, 0.30, "bridge-160", &why);
  ASSERT_TRUE(dut) << why;
  for (const Position2& slot : kBridgeSlots) {
    EXPECT_TRUE(Standable(m, g, *dut * slot)) << "piece at " << (*dut * slot).transpose();
    const Position2 stance = *dut * Position2(slot.x() - 0.30, 0);
    EXPECT_TRUE(Standable(m, g, stance)) << "stance at " << stance.transpose();
    // on the platform itself, not merely an unblocked cell beside it
    EXPECT_GE(stance.x(), 0.9);
    EXPECT_LE(stance.y(), 1.95);
    EXPECT_GE(stance.y(), 1.05);
  }
}

TEST(ChooseAssemblySite, NoSiteOnAPlatformTooSmallIsAReason) {
  const map::ElevationMap m = Platform(1.3, 1.6, 1.35, 1.65);
  const NavGrid g = BuildNavGrid(m, 0.0, {}, {});
  std::string why;
  EXPECT_FALSE(ChooseAssemblySite(m, g, kBridgeSlots, 0.24, Pose2(1.65, 1.5, 0.0), 0.30,
                                  "bridge-160", &why));
  EXPECT_NE(why.find("no assembly site for bridge-160"), std::string::npos) << why;
  EXPECT_NE(why.find("of 210 candidate sites"), std::string::npos) << why;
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

namespace rampart::planner {
namespace {

// Two tables 14 cm apart (x < 1.0 and x >= 1.14), the gap between them unseen; the robot stood
// at the near edge and marked its footprint as ground 8 cm into the gap (a 10 cm disc, a pose
// error), and felt the drop ahead of it.
TEST(ForgetFeltDrops, ReopensAGapTheFootprintNarrowedSoInpaintingCannotCloseIt) {
  map::ElevationMap m(100, 60, 0.02, {0, 0});
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const double x = (ix + 0.5) * 0.02;
      if (x < 1.0 || x >= 1.14) m.at(ix, iy) = 0.74f;
    }
  }
  std::vector<std::uint8_t> felt(m.num_cells(), 0);
  for (int iy = 25; iy < 35; ++iy) {
    for (int ix = 50; ix < 54; ++ix) m.at(ix, iy) = 0.74f;  // the footprint, 8 cm into the gap
    for (int ix = 50; ix < 57; ++ix) felt[m.LinearIndex(ix, iy)] = 1;
  }
  felt[m.LinearIndex(10, 10)] = 2;  // a step felt elsewhere stays as it is
  const map::ElevationMap closed = Inpaint(m, 0.05, 0.02);
  EXPECT_TRUE(std::isfinite(closed.at(55, 30))) << "the 6 cm left of the gap fills in";
  map::ElevationMap dut = m;
  ForgetFeltDrops(dut, felt);
  EXPECT_TRUE(std::isnan(dut.at(51, 30)));
  EXPECT_FLOAT_EQ(dut.at(49, 30), 0.74f) << "the table the robot stood on stays";
  EXPECT_FLOAT_EQ(dut.at(10, 10), 0.74f);
  const map::ElevationMap open = Inpaint(dut, 0.05, 0.02);
  for (int ix = 50; ix < 57; ++ix) EXPECT_TRUE(std::isnan(open.at(ix, 30))) << ix;
}

TEST(FitEdgeSlope, RecoversAnObliqueEdgeDespiteAHoleInTheMap) {
  std::vector<double> l, x;
  const double slope = std::tan(DegToRad(20));
  for (int i = -8; i <= 8; ++i) {
    l.push_back(0.02 * i);
    x.push_back(0.10 + slope * 0.02 * i + (i % 2 ? 0.001 : -0.001));
  }
  x[3] += 0.04;  // a hole: the edge looks 4 cm farther on one line
  const auto dut = FitEdgeSlope(l, x);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(*dut, slope, 0.01);
}

TEST(FitEdgeSlope, RefusesAnEdgeThatIsNotStraightOrTooShort) {
  std::vector<double> l, x;
  for (int i = -8; i <= 8; ++i) {
    l.push_back(0.02 * i);
    x.push_back(0.5 * std::abs(0.02 * i));  // a corner, not an edge
  }
  EXPECT_FALSE(FitEdgeSlope(l, x).has_value());
  EXPECT_FALSE(FitEdgeSlope({0.0, 0.02, 0.04}, {0.1, 0.1, 0.1}).has_value());
}

TEST(FitStructureFrame, RecoversABridgeFrameFromItsPiecesWithABlockSeenAQuarterTurnOff) {
  const Pose2 truth(0.31, -0.12, 0.4);
  const std::vector<Pose2> slots = {Pose2(-0.08, 0, 0), Pose2(0, 0, 0), Pose2(0.08, 0, kPi)};
  std::vector<SlotSighting> pieces;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    Pose2 seen = truth * slots[k];
    if (k == 1) seen = Pose2(seen.translation(), seen.yaw() + kPi / 2);  // a block's tag
    pieces.push_back({slots[k], seen, k == 1});
  }
  const auto dut = FitStructureFrame(pieces);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR(dut->x(), truth.x(), 1e-9);
  EXPECT_NEAR(dut->y(), truth.y(), 1e-9);
  EXPECT_NEAR(AngleDifference(dut->yaw(), truth.yaw()), 0.0, 1e-9);
  // one wedge alone still gives the whole frame by its heading
  const auto one = FitStructureFrame({pieces[0]});
  ASSERT_TRUE(one.has_value());
  EXPECT_NEAR((one->translation() - truth.translation()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(AngleDifference(one->yaw(), truth.yaw()), 0.0, 1e-9);
  EXPECT_FALSE(FitStructureFrame({}).has_value());
}

TEST(AbuttingTarget, PutsABlockAgainstTheWedgeAsSeenWithTheMagnetsGapToSpare) {
  // the far wedge of a bridge (slot yaw pi) seen 1 cm and 3 degrees off its slot
  const Pose2 wedge_slot(0.08, 0, kPi), block_slot(0, 0, 0);
  const Pose2 seen = Pose2(0.09, 0.004, kPi + DegToRad(3));
  const Pose2 dut = AbuttingTarget(seen, false, kPi, wedge_slot.Inverse() * block_slot, true);
  EXPECT_NEAR((dut.translation() - seen.translation()).norm(), 0.083, 1e-9);
  // the block sits on the wedge's axis, in the wedge's quarter turn
  EXPECT_NEAR((seen.Inverse() * dut).y(), 0.0, 1e-9);
  EXPECT_NEAR(AngleDifference(dut.yaw(), seen.yaw()), 0.0, 1e-9);
}

TEST(AbuttingTarget, AnArmErrorInTheGrippersFrameMovesBlockAndWedgeAlike) {
  // mis-calibrated encoders: every placement lands 3 cm and 8 degrees off in the target's frame
  const Pose2 error(0.03, 0.0, DegToRad(8));
  const Pose2 wedge_cmd(-0.40, 0.0, kPi);
  const Pose2 rel = Pose2(0.08, 0, kPi).Inverse() * Pose2(0, 0, 0);
  const Pose2 matched = AbuttingTarget(wedge_cmd, false, kPi, rel, true);
  const Pose2 designed = AbuttingTarget(wedge_cmd, false, kPi, rel, true, true);
  const Pose2 wedge = wedge_cmd * error;
  // sent in the wedge's quarter turn, the block still lands 83 mm from it (the magnets close it)
  EXPECT_NEAR(((matched * error).translation() - wedge.translation()).norm(), 0.083, 1e-9);
  // sent as designed (a half turn from the wedge) the error pushes them 6 cm into each other
  EXPECT_NEAR(((designed * error).translation() - wedge.translation()).norm(), 0.023, 1e-9);
}

TEST(ReleaseTarget, ThePlacedPiecesSeenAgainFromTheStanceCancelTheEstimatesDrift) {
  // a block stands truly at `block`; the wedge goes against it, 83 mm along its -x (3 mm spare)
  const Pose2 block(-0.49, 0.04, kPi);
  const Pose2 rel(-0.08, 0, 0);
  // the block was seen while the estimate was exact; by the release the estimate has drifted:
  // the world is `drift` * the estimate (2 cm across and 1 degree, a fetch round trip's worth)
  const Pose2 drift(0.004, 0.02, DegToRad(-1.0));
  const Pose2 seen_before = block;
  const Pose2 seen_now = drift.Inverse() * block;  // the same block in the present estimate
  const Pose2 planned = AbuttingTarget(seen_before, true, kPi, rel, false);
  // a second placed piece farther away (a wedge 16 cm on), seen with 1 cm of error: not used
  const Pose2 far_before(-0.25, 0.04, 0.0);
  const Pose2 far_now = Pose2(0.01, 0, 0) * drift.Inverse() * far_before;
  const Pose2 dut =
      ReleaseTarget(planned, {{far_before, far_now, false}, {seen_before, seen_now, true}}, 0.08);
  // the arm works in the present estimate: a target lands at drift * target in the world
  const Pose2 flush = block * rel;
  const double off_fresh = ((drift * dut).translation() - flush.translation()).norm();
  const double off_planned = ((drift * planned).translation() - flush.translation()).norm();
  EXPECT_NEAR(off_fresh, 0.003, 1e-9);  // the magnets' spare only
  EXPECT_GT(off_planned, 0.02);         // beyond the magnets' pull
  EXPECT_NEAR(AngleDifference((drift * dut).yaw(), flush.yaw()), 0.0, 1e-9);
}

TEST(ReleaseTarget, ABlocksQuarterTurnDoesNotTurnTheTarget) {
  // a block's tag read a quarter turn from before (its heading counts modulo 90 degrees), and the
  // estimate moved 1 cm: the target moves 1 cm, not around the block
  const Pose2 planned(0.10, 0.0, 0.0);
  const Pose2 before(0.18, 0.0, 0.0), now(0.19, 0.0, kPi / 2);
  const Pose2 dut = ReleaseTarget(planned, {{before, now, true}}, 0.08);
  EXPECT_NEAR(dut.x(), 0.11, 1e-9);
  EXPECT_NEAR(dut.y(), 0.0, 1e-9);
  EXPECT_NEAR(dut.yaw(), 0.0, 1e-9);
}

TEST(ReleaseTarget, KeepsThePlannedTargetWithoutAnAnchorOrPastTheBound) {
  const Pose2 planned(0.10, 0.20, 0.3);
  const Pose2 none = ReleaseTarget(planned, {}, 0.08);
  EXPECT_NEAR((none.translation() - planned.translation()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(none.yaw(), 0.3, 1e-12);
  // an anchor seen 9 cm from before: not a drift but another sighting
  const Pose2 refused =
      ReleaseTarget(planned, {{Pose2(0.18, 0.2, 0.3), Pose2(0.18, 0.29, 0.3), false}}, 0.08);
  EXPECT_NEAR((refused.translation() - planned.translation()).norm(), 0.0, 1e-12);
}

TEST(AgreedDrift, TwoPlacedPiecesMovedAlikeShowADriftBeyondOnePiecesBound) {
  // a block and a wedge stand still, 2 m from the estimate's origin; the estimate turned 9 deg
  // about it since they were seen (the world is `drift` * the estimate): each is now seen ~30 cm
  // from its last sighting, where one piece that far may be another sighting
  const Pose2 block(1.50, -1.10, 1.8), wedge(1.54, -1.26, 1.8);
  const Pose2 drift(0.0, 0.0, DegToRad(-9.0));
  const Pose2 block_now = drift.Inverse() * block, wedge_now = drift.Inverse() * wedge;
  ASSERT_GT((block_now.translation() - block.translation()).norm(), 0.25);
  const Pose2 planned(1.52, -1.19, 1.8);  // computed from the earlier sightings
  const std::vector<AnchorSighting> both = {{block, block_now, true}, {wedge, wedge_now, false}};
  // one piece's bound refuses the move
  const Pose2 refused = ReleaseTarget(planned, both, 0.08);
  EXPECT_NEAR((refused.translation() - planned.translation()).norm(), 0.0, 1e-12);
  // the two agree: the drift is taken, and the target lands on its place in the world
  const std::optional<Pose2> dut = AgreedDrift(planned, both, 0.02);
  ASSERT_TRUE(dut.has_value());
  const Pose2 target = *dut * planned;
  EXPECT_NEAR(((drift * target).translation() - planned.translation()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(AngleDifference((drift * target).yaw(), planned.yaw()), 0.0, 1e-9);
  // the same with the block's tag read a quarter turn from before (its heading counts mod 90)
  const Pose2 block_quarter(block_now.translation(), block_now.yaw() + kPi / 2);
  const std::optional<Pose2> quarter =
      AgreedDrift(planned, {{block, block_quarter, true}, {wedge, wedge_now, false}}, 0.02);
  ASSERT_TRUE(quarter.has_value());
  EXPECT_NEAR(((drift * *quarter * planned).translation() - planned.translation()).norm(), 0.0,
              1e-9);
}

TEST(AgreedDrift, OnePieceOrPiecesThatDisagreeShowNoDrift) {
  const Pose2 planned(0.10, 0.20, 0.3);
  const Pose2 a(0.18, 0.20, 0.3), b(0.18, 0.28, 0.3);
  // one piece seen 9 cm on: another sighting as likely as the estimate's drift
  EXPECT_FALSE(AgreedDrift(planned, {{a, Pose2(0.18, 0.29, 0.3), false}}, 0.02).has_value());
  EXPECT_FALSE(AgreedDrift(planned, {}, 0.02).has_value());
  // two pieces, one moved 9 cm (pulled along), the other where it was: no drift
  EXPECT_FALSE(
      AgreedDrift(planned, {{a, Pose2(0.18, 0.29, 0.3), false}, {b, b, false}}, 0.02).has_value());
  // the two moved alike but for 3 cm at the target: beyond the sightings' error, no drift
  EXPECT_FALSE(AgreedDrift(planned,
                           {{a, Pose2(0.18, 0.29, 0.3), false}, {b, Pose2(0.18, 0.40, 0.3), false}},
                           0.02)
                   .has_value());
  // within it (1 cm), the nearest one's motion
  const std::optional<Pose2> dut = AgreedDrift(
      planned, {{a, Pose2(0.18, 0.29, 0.3), false}, {b, Pose2(0.18, 0.38, 0.3), false}}, 0.02);
  ASSERT_TRUE(dut.has_value());
  EXPECT_NEAR((*dut * planned).y(), 0.29, 1e-9);
}

}  // namespace
}  // namespace rampart::planner

namespace rampart::planner {
namespace {

// A 0.5 m table (x < 1.6) beside the floor, and across it a row of 80 mm blocks 10 cm apart at
// x = 0.8 (their tops at 0.58 m): a wall to the terrain, which splits the table into two regions.
// Levelled, the table is one region again; a block at its edge does not extend it over the floor.
TEST(LevelLyingPieces, JoinsATableARowOfPiecesSplitButNeverExtendsItPastItsEdge) {
  map::ElevationMap m(100, 60, 0.02, {0, 0});
  std::vector<LyingPiece> pieces;
  for (int iy = 0; iy < m.size_y(); ++iy)
    for (int ix = 0; ix < m.size_x(); ++ix) m.at(ix, iy) = ix < 80 ? 0.5f : 0.0f;
  auto block = [&](const Position2& c) {
    for (int iy = 0; iy < m.size_y(); ++iy) {
      for (int ix = 0; ix < m.size_x(); ++ix) {
        const Position2 p = m.CellCenter({ix, iy});
        if (std::abs(p.x() - c.x()) < 0.04 && std::abs(p.y() - c.y()) < 0.04) m.at(ix, iy) = 0.58f;
      }
    }
    pieces.push_back({c, 0.5});
  };
  for (double y = 0.05; y < 1.2; y += 0.10) block({0.81, y});
  block({1.57, 0.61});  // at the table's edge, the disc reaching over the floor
  const terrain::RegionMap split = terrain::SegmentRegions(m, {});
  const std::int32_t left = split.RegionAt(20, 30), right = split.RegionAt(60, 30);
  ASSERT_NE(left, terrain::kNoRegion);
  ASSERT_NE(right, terrain::kNoRegion);
  EXPECT_NE(left, right) << "the row of blocks is a wall";

  map::ElevationMap dut = m;
  LevelLyingPieces(dut, pieces, 0.07, 0.015);
  EXPECT_FLOAT_EQ(dut.at(40, 30), 0.5f) << "a block's cell lowered to the table";
  EXPECT_FLOAT_EQ(dut.at(81, 30), 0.0f) << "the floor beside the edge block is not raised";
  EXPECT_FLOAT_EQ(dut.at(78, 30), 0.5f) << "the edge block lowered";
  const terrain::RegionMap joined = terrain::SegmentRegions(dut, {});
  EXPECT_EQ(joined.RegionAt(20, 30), joined.RegionAt(60, 30));
  EXPECT_NE(joined.RegionAt(20, 30), terrain::kNoRegion);
  EXPECT_NE(joined.RegionAt(20, 30), joined.RegionAt(90, 30)) << "the floor stays its own";

  // a piece not seen standing there (the map shows the table) changes nothing
  map::ElevationMap bare(100, 60, 0.02, {0, 0});
  for (int iy = 0; iy < bare.size_y(); ++iy)
    for (int ix = 0; ix < bare.size_x(); ++ix) bare.at(ix, iy) = ix < 80 ? 0.5f : 0.0f;
  map::ElevationMap same = bare;
  LevelLyingPieces(same, {{Position2(0.81, 0.61), 0.5}}, 0.07, 0.015);
  for (std::size_t i = 0; i < same.num_cells(); ++i)
    EXPECT_EQ(same.heights()[i], bare.heights()[i]);
}

}  // namespace
}  // namespace rampart::planner
