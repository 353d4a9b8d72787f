#include "rampart/characterize/search.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "characterize/scenes.hpp"
#include "rampart/common/error.hpp"
#include "support/test_support.hpp"

namespace rampart::characterize {
namespace {

using rampart::testing::AddNoise;

const std::vector<Template>& Shipped() {
  static const std::vector<Template> t = LoadShippedTemplates();
  return t;
}

int IndexOf(const std::string& name) {
  for (std::size_t i = 0; i < Shipped().size(); ++i) {
    if (Shipped()[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no shipped template " << name;
  return -1;
}

struct Scene {
  map::ElevationMap map;
  terrain::RegionMap regions;
  Characterization fast;
};

Scene Characterized(map::ElevationMap m) {
  Scene s{std::move(m), {}, {}};
  s.regions = terrain::SegmentRegions(s.map);
  s.fast = Characterize(s.map, s.regions, Shipped());
  return s;
}

void ExpectSameFeatures(const Characterization& a, const Characterization& b) {
  ASSERT_EQ(a.features.size(), b.features.size());
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    const Feature& fa = a.features[i];
    const Feature& fb = b.features[i];
    ASSERT_EQ(fa.template_index, fb.template_index) << i;
    ASSERT_TRUE((fa.anchor == fb.anchor).all()) << i;
    ASSERT_EQ(fa.orientation, fb.orientation) << i;
    ASSERT_EQ(fa.log_likelihood, fb.log_likelihood) << i;  // bit for bit
    ASSERT_EQ(fa.first_region, fb.first_region) << i;
    ASSERT_EQ(fa.second_region, fb.second_region) << i;
    ASSERT_EQ(fa.refined.status, fb.refined.status) << i;  // the refinement depends on nothing else
    ASSERT_TRUE(IsApprox(fa.refined.pose, fb.refined.pose, 0, 0)) << i;
  }
  ASSERT_EQ(a.groups.size(), b.groups.size());
  for (std::size_t g = 0; g < a.groups.size(); ++g)
    EXPECT_EQ(a.groups[g].members, b.groups[g].members);
  for (std::size_t g = 0; g < a.groups.size(); ++g)
    EXPECT_EQ(a.groups[g].refined_member, b.groups[g].refined_member);
}

// Each scene clean and with 5 mm noise and 5 % unknown cells.
class Scenes : public ::testing::TestWithParam<bool> {
 protected:
  map::ElevationMap Prepare(map::ElevationMap m) const {
    if (GetParam()) AddNoise(m, 0.005, 0.05, 2018);
    return m;
  }
};

TEST_P(Scenes, OpenFullDrawerHasATwoBlockLedgeFromFloorToDrawerTop) {
  const Scene s = Characterized(Prepare(rampart::testing::DrawerScene(/*full=*/true)));
  const std::int32_t floor = s.regions.RegionAt(Position2(0.3, 0.3));
  const std::int32_t top = s.regions.RegionAt(Position2(1.0, 1.15));
  ASSERT_NE(floor, terrain::kNoRegion);
  ASSERT_NE(top, terrain::kNoRegion);
  ASSERT_FALSE(s.fast.features.empty());
  const int ledge160 = IndexOf("ledge-160");
  bool at_front = false;
  for (const Feature& f : s.fast.features) {
    // only the two-block ledge, always from the floor up onto the drawer
    EXPECT_EQ(f.template_index, ledge160) << f.template_name << " at " << f.pose.ToString();
    EXPECT_EQ(f.first_region, floor);
    EXPECT_EQ(f.second_region, top);
    // on one of the drawer's three open sides (the nearest), pointing into the drawer
    const double to_front = std::abs(f.pose.y() - rampart::testing::kDrawerFrontY);
    const double to_left = std::abs(f.pose.x() - rampart::testing::kDrawerX0);
    const double to_right = std::abs(f.pose.x() - rampart::testing::kDrawerX1);
    const double nearest = std::min({to_front, to_left, to_right});
    EXPECT_LT(nearest, 0.06) << f.pose.ToString();
    EXPECT_GT(f.pose.y(), rampart::testing::kDrawerFrontY - 0.06) << f.pose.ToString();
    const double expected_yaw = nearest == to_front ? kPi / 2 : nearest == to_left ? 0.0 : -kPi;
    const double off = std::abs(AngleDifference(f.pose.yaw(), expected_yaw));
    // at a front corner a ramp may also go up diagonally: anywhere between the two sides' normals
    const Position2 left_corner(rampart::testing::kDrawerX0, rampart::testing::kDrawerFrontY);
    const Position2 right_corner(rampart::testing::kDrawerX1, rampart::testing::kDrawerFrontY);
    const double y = f.pose.yaw();
    const bool diagonal =
        ((f.pose.translation() - left_corner).norm() < 0.1 && y > -0.2 && y < kPi / 2 + 0.2) ||
        ((f.pose.translation() - right_corner).norm() < 0.1 &&
         (y > kPi / 2 - 0.2 || y < -kPi + 0.2));
    // a three-row template resolves the direction of a straight edge to within about 45 degrees
    EXPECT_TRUE(off <= 50 * kPi / 180 || diagonal) << f.pose.ToString();
    // the paper's experiment: the front side, within one template cell (5 cm) and 10 degrees
    if (std::abs(f.pose.y() - rampart::testing::kDrawerFrontY) <= 0.05 &&
        std::abs(f.pose.x() - 1.0) <= 0.05 &&
        std::abs(AngleDifference(f.pose.yaw(), kPi / 2)) <= 10 * kPi / 180) {
      at_front = true;
    }
  }
  EXPECT_TRUE(at_front);
  ASSERT_EQ(s.fast.groups.size(), 1u);
  EXPECT_EQ(s.fast.groups[0].first_region, floor);
  EXPECT_EQ(s.fast.groups[0].second_region, top);
  EXPECT_GT(s.fast.groups[0].best_score, 0.95);
}

TEST_P(Scenes, EmptyDrawerHasNoLedge) {
  const Scene s = Characterized(Prepare(rampart::testing::DrawerScene(/*full=*/false)));
  EXPECT_TRUE(s.fast.features.empty())
      << s.fast.features.size() << " features, the first " << s.fast.features.front().template_name
      << " at " << s.fast.features.front().pose.ToString();
}

TEST_P(Scenes, TwoTablesSixteenCentimetresApartHaveAGapLinkingTheirTops) {
  const Scene s = Characterized(Prepare(rampart::testing::TwoTablesScene()));
  const std::int32_t left = s.regions.RegionAt(Position2(0.8, 1.0));
  const std::int32_t right = s.regions.RegionAt(Position2(1.96, 1.0));
  ASSERT_NE(left, terrain::kNoRegion);
  ASSERT_NE(right, terrain::kNoRegion);
  ASSERT_NE(left, right);
  ASSERT_FALSE(s.fast.features.empty());
  const int gap160 = IndexOf("gap-160");
  const double gap_x = (rampart::testing::kGapX0 + rampart::testing::kGapX1) / 2;
  bool straight_across = false;
  for (const Feature& f : s.fast.features) {
    EXPECT_EQ(f.template_index, gap160) << f.template_name << " at " << f.pose.ToString();
    EXPECT_TRUE((f.first_region == left && f.second_region == right) ||
                (f.first_region == right && f.second_region == left));
    EXPECT_LT(std::abs(f.pose.x() - gap_x), 0.04) << f.pose.ToString();
    EXPECT_GT(f.pose.y(), 0.5);
    EXPECT_LT(f.pose.y(), 1.5);
    const double across = f.first_region == left ? 0.0 : -kPi;
    EXPECT_LT(std::abs(AngleDifference(f.pose.yaw(), across)), 35 * kPi / 180) << f.pose.ToString();
    if (std::abs(f.pose.x() - gap_x) <= 0.04 &&
        std::abs(AngleDifference(f.pose.yaw(), across)) <= 10 * kPi / 180) {
      straight_across = true;
    }
  }
  EXPECT_TRUE(straight_across);
  // both directions across the gap are offered, each a group
  EXPECT_EQ(s.fast.groups.size(), 2u);
}

TEST_P(Scenes, FlatFloorHasNothing) {
  const Scene s = Characterized(Prepare(rampart::testing::FlatFloorScene()));
  EXPECT_EQ(s.regions.regions.size(), 1u);
  EXPECT_TRUE(s.fast.features.empty());
  EXPECT_TRUE(s.fast.groups.empty());
}

TEST_P(Scenes, FastSearchReturnsExactlyTheReferenceFeatures) {
  for (const bool full : {true, false}) {
    const Scene s = Characterized(Prepare(rampart::testing::DrawerScene(full)));
    ExpectSameFeatures(s.fast, CharacterizeReference(s.map, s.regions, Shipped()));
  }
  for (map::ElevationMap m :
       {rampart::testing::TwoTablesScene(), rampart::testing::FlatFloorScene()}) {
    const Scene s = Characterized(Prepare(std::move(m)));
    ExpectSameFeatures(s.fast, CharacterizeReference(s.map, s.regions, Shipped()));
  }
}

INSTANTIATE_TEST_SUITE_P(CleanAndNoisy, Scenes, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Noisy" : "Clean"; });

// The lowest ledges that split the map's regions (a step over the regions' 25 mm) are features: a
// ledge of 42 mm (one that Proboscis climbs unaided) on the planner's 2 cm map is ledge-80's,
// linking the floor's region to the top's.
TEST(Characterize, LowLedgesAreFeaturesLinkingTheirRegions) {
  for (const double yaw : {0.0, 0.4, -1.1}) {
    const Position2 mid(0.6, 0.6);
    const Position2 n(std::cos(yaw), std::sin(yaw));
    const map::ElevationMap ledge =
        rampart::testing::StraightLedgeScene(mid, yaw, 0.042f, 1.2, 0.02);
    const terrain::RegionMap lr = terrain::SegmentRegions(ledge);
    const std::int32_t low = lr.RegionAt(mid - 0.3 * n), high = lr.RegionAt(mid + 0.3 * n);
    ASSERT_NE(low, high);
    bool up = false;
    for (const Feature& f : Characterize(ledge, lr, Shipped()).features)
      up |= f.template_name == "ledge-80" && f.first_region == low && f.second_region == high;
    EXPECT_TRUE(up) << "a 42 mm ledge at yaw " << yaw;
  }
}

TEST(Characterize, MapWithNoTraversableRegionGivesNothingAndAWarning) {
  map::ElevationMap m(60, 60, 0.02);  // all unknown
  const terrain::RegionMap regions = terrain::SegmentRegions(m);
  rampart::testing::ExpectWarnings warnings;
  const Characterization dut = Characterize(m, regions, Shipped());
  EXPECT_TRUE(dut.features.empty());
  EXPECT_EQ(warnings.count(), 1);
  const Characterization ref = CharacterizeReference(m, regions, Shipped());
  EXPECT_TRUE(ref.features.empty());
}

TEST(Characterize, RejectsOptionsOutOfRange) {
  const map::ElevationMap m = rampart::testing::FlatFloorScene();
  const terrain::RegionMap regions = terrain::SegmentRegions(m);
  SearchOptions o;
  o.alpha = 1.0;
  try {
    Characterize(m, regions, Shipped(), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("alpha must be in (0, 1)"));
  }
  o = {};
  o.orientations = 0;
  EXPECT_THROW(Characterize(m, regions, Shipped(), o), InputError);
}

TEST(Characterize, LowerAlphaAcceptsMoreAndMoreThreadsChangeNothing) {
  const map::ElevationMap m = rampart::testing::DrawerScene(true);
  const terrain::RegionMap regions = terrain::SegmentRegions(m);
  SearchOptions strict, loose, one_thread;
  loose.alpha = 0.8;
  one_thread.threads = 1;
  const Characterization a = Characterize(m, regions, Shipped(), strict);
  const Characterization b = Characterize(m, regions, Shipped(), loose);
  EXPECT_GE(b.features.size(), a.features.size());
  ExpectSameFeatures(a, Characterize(m, regions, Shipped(), one_thread));
  EXPECT_LT(a.stats.poses_evaluated, a.stats.poses_total / 10);
}

TEST(Characterize, StrideAndOrientationGridAgreeWithTheReference) {
  map::ElevationMap m = rampart::testing::TwoTablesScene();
  AddNoise(m, 0.005, 0.05, 99);
  const terrain::RegionMap regions = terrain::SegmentRegions(m);
  SearchOptions o;
  o.position_stride = 3;
  o.orientations = 7;
  const Characterization dut = Characterize(m, regions, Shipped(), o);
  EXPECT_FALSE(dut.features.empty());
  for (const Feature& f : dut.features) {
    EXPECT_EQ(f.anchor.x() % 3, 0);
    EXPECT_EQ(f.anchor.y() % 3, 0);
    EXPECT_NEAR(f.template_yaw_rad, WrapAngle(2 * kPi * f.orientation / 7), 1e-12);
  }
  ExpectSameFeatures(dut, CharacterizeReference(m, regions, Shipped(), o));
}

TEST(Characterize, ScoreIsTheGeometricMeanOfTheCellLikelihoods) {
  const map::ElevationMap m = rampart::testing::DrawerScene(true);
  const terrain::RegionMap regions = terrain::SegmentRegions(m);
  const Characterization dut = Characterize(m, regions, Shipped());
  ASSERT_FALSE(dut.features.empty());
  const Feature& f = dut.features.front();
  const Template& t = Shipped()[f.template_index];
  const std::vector<Position2> cells = FeatureCellCenters(t, f);
  // recompute P from the map cells under the template, as the header defines it
  const float href = m.HeightNearest(cells[t.CellIndex(t.reference)]);
  double product = 1;
  for (int k = 0; k < t.size(); ++k) {
    product *= t.cells[k].Evaluate(double(m.HeightNearest(cells[k])) - double(href));
  }
  EXPECT_NEAR(f.score, std::pow(product, 1.0 / t.size()), 1e-9);
  EXPECT_GT(product, std::pow(0.95, t.size()));
}

}  // namespace
}  // namespace rampart::characterize
