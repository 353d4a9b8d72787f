// Characterization of a real office OctoMap (TUM RGB-D fr1/360, data/real/freiburg1_360.bt) with a
// fixture ledge template for its desks (about 0.75 m high).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

}  // namespace
}  // namespace rampart::characterize
