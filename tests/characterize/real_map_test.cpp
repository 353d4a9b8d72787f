// Characterization of a real office OctoMap (TUM RGB-D fr1/360, data/real/freiburg1_360.bt) with a
// fixture ledge template for its desks (about 0.75 m high).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rampart/characterize/refine.hpp"
#include "rampart/characterize/search.hpp"
#include "rampart/map/convert.hpp"
#include "support/test_support.hpp"

namespace rampart::characterize {
namespace {

class RealOffice : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    map::LoadOptions o;
    o.z_max_m = 1.5;  // cut the ceiling
    map_ = new map::ElevationMap(
        map::LoadMap(rampart::testing::SourceDir() / "data/real/freiburg1_360.bt", o));
    regions_ = new terrain::RegionMap(terrain::SegmentRegions(*map_));
    templates_ = new std::vector<Template>{
        LoadTemplate(rampart::testing::SourceDir() / "tests/characterize/data/ledge-750.yaml")};
  }
  static void TearDownTestSuite() {
    delete map_;
    delete regions_;
    delete templates_;
  }
  static map::ElevationMap* map_;
  static terrain::RegionMap* regions_;
  static std::vector<Template>* templates_;
};
map::ElevationMap* RealOffice::map_ = nullptr;
terrain::RegionMap* RealOffice::regions_ = nullptr;
std::vector<Template>* RealOffice::templates_ = nullptr;

TEST_F(RealOffice, FloorIsTheLargestRegion) {
  ASSERT_GE(regions_->regions.size(), 2u);
  const auto largest = std::max_element(
      regions_->regions.begin(), regions_->regions.end(),
      [](const terrain::Region& a, const terrain::Region& b) { return a.area_m2 < b.area_m2; });
  EXPECT_GT(largest->area_m2, 3.0);
  EXPECT_LT(std::abs(largest->height_m), 0.1);
}

TEST_F(RealOffice, DeskLedgesLinkTheFloorToDeskTopsAndNoneLieInOpenFloor) {
  const Characterization dut = Characterize(*map_, *regions_, *templates_);
  ASSERT_GE(dut.features.size(), 20u);
  ASSERT_GE(dut.groups.size(), 2u);  // more than one desk top is reachable
  const auto largest = std::max_element(
      regions_->regions.begin(), regions_->regions.end(),
      [](const terrain::Region& a, const terrain::Region& b) { return a.area_m2 < b.area_m2; });
  for (const Feature& f : dut.features) {
    // from the floor up onto a desk
    EXPECT_EQ(f.first_region, largest->id) << f.pose.ToString();
    const double step = regions_->regions[f.second_region].height_m - largest->height_m;
    EXPECT_GT(step, 0.6) << f.pose.ToString();
    EXPECT_LT(step, 0.9) << f.pose.ToString();
    // along a desk edge: desk-height cells within the template's reach, floor behind the first end
    bool desk_near = false;
    const map::Index c = map_->UncheckedIndexAt(f.pose.translation());
    const int r = static_cast<int>(std::ceil(0.25 / map_->resolution()));
    for (int dy = -r; dy <= r && !desk_near; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const map::Index i = c + map::Index(dx, dy);
        if (map_->IsInside(i) && map_->at(i) > largest->height_m + 0.6) {
          desk_near = true;
          break;
        }
      }
    }
    EXPECT_TRUE(desk_near) << "feature in open floor at " << f.pose.ToString();
    EXPECT_LT(std::abs(map_->HeightNearest(f.first_end_m) - largest->height_m), 0.1);
  }
}

TEST_F(RealOffice, FastSearchReturnsExactlyTheReferenceFeatures) {
  const Characterization fast = Characterize(*map_, *regions_, *templates_);
  const Characterization ref = CharacterizeReference(*map_, *regions_, *templates_);
  ASSERT_EQ(fast.features.size(), ref.features.size());
  for (std::size_t i = 0; i < fast.features.size(); ++i) {
    EXPECT_TRUE((fast.features[i].anchor == ref.features[i].anchor).all());
    EXPECT_EQ(fast.features[i].orientation, ref.features[i].orientation);
    EXPECT_EQ(fast.features[i].log_likelihood, ref.features[i].log_likelihood);
  }
}

// Refinement on the real map: the desk edges of a 2 cm OctoMap are ragged, but most groups get a
// refined representative, its pose stays within the bounds, still links the floor to the same
// desk top, and its edge has floor just before it and the desk top just after it.
TEST_F(RealOffice, RefinedRepresentativesSitOnDeskEdgesWithinTheBounds) {
  SearchOptions o;
  o.refine = RefineMode::kAll;
  const Characterization all = Characterize(*map_, *regions_, *templates_, o);
  const Characterization ref = CharacterizeReference(*map_, *regions_, *templates_, o);
  const Template& t = templates_->front();
  const double floor = regions_->regions[all.features.front().first_region].height_m;
  int refined_groups = 0;
  ASSERT_EQ(all.groups.size(), ref.groups.size());
  for (std::size_t gi = 0; gi < all.groups.size(); ++gi) {
    const FeatureGroup& g = all.groups[gi];
    EXPECT_EQ(g.refined_member, ref.groups[gi].refined_member);
    if (!g.refined_member) continue;
    ++refined_groups;
    const Feature& f = all.features[*g.refined_member];
    ASSERT_TRUE(f.refined.ok());
    EXPECT_TRUE(IsApprox(f.refined.pose, ref.features[*g.refined_member].refined.pose, 0, 0));
    EXPECT_LE((f.refined.pose.translation() - f.pose.translation()).norm(),
              map_->resolution() + 1e-9);
    EXPECT_LE(std::abs(AngleDifference(f.refined.template_yaw_rad, f.template_yaw_rad)),
              2 * kPi / 36 + 1e-9);
    EXPECT_GT(f.refined.log_likelihood, t.size() * std::log(0.95));
    // the template's floor | don't care | top boundary is at its centre: floor one template cell
    // before it, desk top one template cell after it
    const Pose2 body(f.refined.pose.translation(), f.refined.template_yaw_rad);
    EXPECT_LT(std::abs(map_->HeightNearest(body * Position2(-t.cell_m, 0)) - floor), 0.1)
        << f.refined.pose.ToString();
    EXPECT_GT(map_->HeightNearest(body * Position2(t.cell_m, 0)) - floor, 0.6)
        << f.refined.pose.ToString();
  }
  EXPECT_GE(refined_groups, 4) << "of " << all.groups.size();
  // every refined feature, not only the representatives, keeps its regions and the threshold
  std::size_t refined = 0;
  for (const Feature& f : all.features) {
    if (!f.refined.ok()) continue;
    ++refined;
    EXPECT_GT(f.refined.log_likelihood, t.size() * std::log(0.95));
  }
  EXPECT_EQ(refined, all.stats.refined);
  EXPECT_GT(refined, all.features.size() / 10);
}

}  // namespace
}  // namespace rampart::characterize
