// Generated templates are real templates: the characterization search (paper §III-A) finds a
// generated ramp's ledge and a generated bridge's gap on synthetic maps, where the shipped
// templates of other sizes find nothing, and the placement puts the structure where it belongs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/characterize/search.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/terrain/regions.hpp"
#include "support/test_support.hpp"

namespace rampart::library {
namespace {

// A flat map at 1 cm with the cells whose centre has x in [x0, x1) raised to @p h.
map::ElevationMap Step(double size_x, double size_y,
                       const std::vector<std::array<double, 3>>& boxes) {
  map::ElevationMap m(static_cast<int>(size_x / 0.01), static_cast<int>(size_y / 0.01), 0.01);
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const double x = (ix + 0.5) * 0.01;
      float h = 0;
      for (const auto& b : boxes) {
        if (x >= b[0] && x < b[1]) h = static_cast<float>(b[2]);
      }
      m.at(ix, iy) = h;
    }
  }
  return m;
}

characterize::Characterization Search(const map::ElevationMap& m,
                                      const std::vector<characterize::Template>& templates) {
  const terrain::RegionMap regions =
      terrain::SegmentRegions(m, DesignLibrary::LoadShipped().Capability("Car"));
  characterize::SearchOptions o;
  o.orientations = 8;
  o.position_stride = 2;
  return characterize::Characterize(m, regions, templates, o);
}

TEST(GeneratedTemplates, TheCharacterizationFindsAGeneratedRampsLedge) {
  const Structure ramp = DesignRamp(0.40, {});
  const map::ElevationMap m = Step(2.4, 0.6, {{{1.2, 2.4, 0.40}}});
  const auto dut = Search(m, {ramp.feature});
  ASSERT_FALSE(dut.features.empty());
  const characterize::Feature& f = dut.features[dut.groups.front().members.front()];
  EXPECT_EQ(f.template_name, "ledge-400mm");
  EXPECT_NE(f.first_region, f.second_region);
  // bottom towards top: +x; the ledge's edge at x = 1.2
  EXPECT_NEAR(std::cos(f.pose.yaw()), 1.0, 1e-6);
  EXPECT_NEAR(f.pose.x(), 1.2, 0.06);
  // placed with its top against the edge: the foot 0.40 m before it, the approach 0.4 m further
  const Pose2 foot = ramp.placement.StructureInWorld(f.pose);
  EXPECT_NEAR(foot.x(), f.pose.x() - 0.40, 1e-9);
  EXPECT_NEAR(ramp.placement.ApproachInWorld(f.pose).x(), f.pose.x() - 0.80, 1e-9);
  // the shipped templates for lower ledges do not match this one
  std::vector<characterize::Template> low;
  for (const auto& t : characterize::LoadShippedTemplates()) {
    if (t.kind == "ledge") low.push_back(t);
  }
  EXPECT_TRUE(Search(m, low).features.empty());
}

TEST(GeneratedTemplates, TheCharacterizationFindsAGeneratedBridgesGap) {
  const Structure bridge = DesignBridge(0.30, {});
  // two tables 0.75 m high, 0.30 m apart
  const map::ElevationMap m = Step(2.2, 0.6, {{{0.0, 0.95, 0.75}}, {{1.25, 2.2, 0.75}}});
  const auto dut = Search(m, {bridge.feature});
  ASSERT_FALSE(dut.features.empty());
  const characterize::Feature& f = dut.features[dut.groups.front().members.front()];
  EXPECT_EQ(f.template_name, "gap-300mm");
  EXPECT_NE(f.first_region, f.second_region);
  EXPECT_NEAR(std::abs(std::cos(f.pose.yaw())), 1.0, 1e-6);
  EXPECT_NEAR(f.pose.x(), 1.10, 0.06);  // the middle of the gap
  // the paper's 16 cm gap template does not match a 30 cm gap
  const auto shipped =
      characterize::LoadTemplate(characterize::ShippedTemplateDir() / "gap-160.yaml");
  EXPECT_TRUE(Search(m, {shipped}).features.empty());
}

}  // namespace
}  // namespace rampart::library
