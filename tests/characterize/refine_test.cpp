// Sub-cell refinement of characterized features (refine.hpp): accuracy on generated straight
// ledges and gaps at random sub-cell offsets and yaws with height noise, its bounds, and that it
// leaves the discrete search alone.
#include "rampart/characterize/refine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "characterize/scenes.hpp"
#include "rampart/common/random.hpp"
#include "support/test_support.hpp"

namespace rampart::characterize {
namespace {

using rampart::testing::AddNoise;

const Template& Shipped(const std::string& name) {
  static const std::vector<Template> t = LoadShippedTemplates();
  for (const Template& x : t) {
    if (x.name == name) return x;
  }
  throw std::runtime_error("no shipped template " + name);
}

// Height noise of the scenes: a few millimetres, as the fused map's cells over flat surfaces.
constexpr double kNoiseM = 0.003;
constexpr int kScenes = 100;

struct Errors {
  std::vector<double> pos_m, yaw_deg;  // absolute errors
  void Add(double p, double y) {
    pos_m.push_back(std::abs(p));
    yaw_deg.push_back(std::abs(y));
  }
};

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(q * (v.size() - 1)))];
}

void Print(const char* what, const Errors& e) {
  std::printf(
      "  %-22s position: median %.2f mm, p95 %.2f mm, max %.2f mm;  yaw: median %.2f deg, "
      "p95 %.2f deg, max %.2f deg  (n = %zu)\n",
      what, Quantile(e.pos_m, 0.5) * 1000, Quantile(e.pos_m, 0.95) * 1000,
      Quantile(e.pos_m, 1.0) * 1000, Quantile(e.yaw_deg, 0.5), Quantile(e.yaw_deg, 0.95),
      Quantile(e.yaw_deg, 1.0), e.pos_m.size());
}

struct Accuracy {
  Errors refined, discrete;  // the group's refined member; its best member, discrete
  int groups = 0, groups_refined = 0;
  double search_s = 0, refine_s = 0;
};

// Characterizes @p m with @p t; for the group linking the two sides, the errors of its best
// feature's centre along the true normal from the line through @p point (the ledge edge or the
// gap's centre line: both shipped templates are symmetric about their centre) and of its body x
// from the true normal.
void Measure(const map::ElevationMap& m, const Template& t, const Position2& point,
             double normal_yaw, Accuracy& acc) {
  const terrain::RegionMap regions = terrain::SegmentRegions(m);
  const std::vector<Template> ts{t};
  const Characterization c = Characterize(m, regions, ts);
  const Position2 n(std::cos(normal_yaw), std::sin(normal_yaw));
  ASSERT_FALSE(c.groups.empty());
  const auto err = [&](const Pose2& centre, double template_yaw) {
    return std::make_pair((centre.translation() - point).dot(n),
                          AngleDifference(template_yaw, normal_yaw) * 180 / kPi);
  };
  // the group whose template body x runs along n (ledge: floor to top; gap: either way, take the
  // best)
  const FeatureGroup* best = nullptr;
  for (const FeatureGroup& g : c.groups) {
    const Feature& f = c.features[g.members.front()];
    if (std::cos(f.template_yaw_rad - normal_yaw) > 0 && (!best || g.best_score > best->best_score))
      best = &g;
  }
  ASSERT_NE(best, nullptr);
  const Feature& f = c.features[best->members.front()];
  ++acc.groups;
  acc.search_s += c.stats.seconds - c.stats.refine_seconds;
  acc.refine_s += c.stats.refine_seconds;
  const auto [dp, dy] = err(f.pose, f.template_yaw_rad);
  acc.discrete.Add(dp, dy);
  if (!best->refined_member) return;
  ++acc.groups_refined;
  const Feature& r = c.features[*best->refined_member];
  EXPECT_TRUE(r.refined.ok());
  const auto [rp, ry] = err(r.refined.pose, r.refined.template_yaw_rad);
  acc.refined.Add(rp, ry);
}

void Check(const char* what, const Accuracy& a) {
  std::printf("%s: %d scenes, a refined member in %d\n", what, a.groups, a.groups_refined);
  std::printf("  search %.3f s, refinement %.3f s in all\n", a.search_s, a.refine_s);
  Print("discrete (best member)", a.discrete);
  Print("refined (group)", a.refined);
  EXPECT_EQ(a.groups_refined, a.groups);
  ASSERT_FALSE(a.refined.pos_m.empty());
  // the planner's tolerance, 1 cm along the normal and 2° in yaw, met by the 95th percentile with
  // a margin (measured on these scenes: at most 1.9 mm and 1.1°; the largest errors 4.2 mm, 1.9°)
  EXPECT_LE(Quantile(a.refined.pos_m, 0.95), 0.003);
  EXPECT_LE(Quantile(a.refined.yaw_deg, 0.95), 1.5);
  EXPECT_LE(Quantile(a.refined.pos_m, 1.0), 0.010);
  // and clearly better than the discrete pose
  EXPECT_LT(Quantile(a.refined.pos_m, 0.5), 0.5 * Quantile(a.discrete.pos_m, 0.5));
  EXPECT_LT(Quantile(a.refined.yaw_deg, 0.5), 0.5 * Quantile(a.discrete.yaw_deg, 0.5));
}

TEST(RefineAccuracy, StraightLedgesAtRandomSubCellOffsetsAndYaws) {
  Rng rng(20180521);
  Accuracy acc;
  for (int s = 0; s < kScenes; ++s) {
    const Position2 point(0.6 + rng.Uniform(-0.01, 0.01), 0.6 + rng.Uniform(-0.01, 0.01));
    const double yaw = rng.Uniform(-kPi, kPi);
    const float height = static_cast<float>(rng.Uniform(0.13, 0.19));
    map::ElevationMap m = testing::StraightLedgeScene(point, yaw, height);
    AddNoise(m, kNoiseM, 0.0, 1000 + s);
    Measure(m, Shipped("ledge-160"), point, yaw, acc);
  }
  Check("ledge-160", acc);
}

TEST(RefineAccuracy, StraightGapsAtRandomSubCellOffsetsYawsAndWidths) {
  Rng rng(20180522);
  Accuracy acc;
  for (int s = 0; s < kScenes; ++s) {
    const Position2 point(0.6 + rng.Uniform(-0.01, 0.01), 0.6 + rng.Uniform(-0.01, 0.01));
    const double yaw = rng.Uniform(-kPi, kPi);
    const double width = rng.Uniform(0.14, 0.18);  // gap-160 accepts 120..200 mm
    map::ElevationMap m = testing::StraightGapScene(point, yaw, width, 0.75f, s % 2 == 1);
    AddNoise(m, kNoiseM, 0.0, 2000 + s);
    Measure(m, Shipped("gap-160"), point, yaw, acc);
  }
  Check("gap-160", acc);
}

TEST(Refine, OffLeavesTheDiscretePoseAndOnChangesNoDiscreteField) {
  map::ElevationMap m = testing::StraightLedgeScene({0.603, 0.597}, 0.3, 0.16f);
  AddNoise(m, kNoiseM, 0.0, 7);
  const terrain::RegionMap r = terrain::SegmentRegions(m);
  const std::vector<Template> ts{Shipped("ledge-160")};
  SearchOptions off, all;
  off.refine = RefineMode::kOff;
  all.refine = RefineMode::kAll;
  const Characterization a = Characterize(m, r, ts, off);
  const Characterization b = Characterize(m, r, ts, all);
  const Characterization ref = CharacterizeReference(m, r, ts, all);
  ASSERT_FALSE(a.features.empty());
  ASSERT_EQ(a.features.size(), b.features.size());
  ASSERT_EQ(a.features.size(), ref.features.size());
  EXPECT_EQ(a.stats.refined, 0u);
  EXPECT_GT(b.stats.refined, 0u);
  ASSERT_EQ(b.groups.size(), 1u);
  EXPECT_FALSE(a.groups[0].refined_member.has_value());
  ASSERT_TRUE(b.groups[0].refined_member.has_value());
  EXPECT_EQ(b.groups[0].refined_member, ref.groups[0].refined_member);
  EXPECT_TRUE(b.features[*b.groups[0].refined_member].refined.ok());
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    const Feature& fa = a.features[i];
    const Feature& fb = b.features[i];
    EXPECT_EQ(fa.refined.status, RefineStatus::kNotRun);
    EXPECT_TRUE(IsApprox(fa.refined.pose, fa.pose, 0, 0));
    EXPECT_TRUE((fa.anchor == fb.anchor).all());
    EXPECT_EQ(fa.orientation, fb.orientation);
    EXPECT_EQ(fa.log_likelihood, fb.log_likelihood);
    EXPECT_TRUE(IsApprox(fa.pose, fb.pose, 0, 0));
    // the reference refines the same features to the same poses
    EXPECT_EQ(fb.refined.status, ref.features[i].refined.status);
    EXPECT_TRUE(IsApprox(fb.refined.pose, ref.features[i].refined.pose, 0, 0));
    // a refined pose is within the bounds and passes the threshold; else it is the discrete one
    if (fb.refined.ok()) {
      EXPECT_LE((fb.refined.pose.translation() - fb.pose.translation()).norm(),
                m.resolution() + 1e-12);  // one search step
      EXPECT_LE(std::abs(AngleDifference(fb.refined.template_yaw_rad, fb.template_yaw_rad)),
                2 * kPi / 36 + 1e-12);
      EXPECT_GT(fb.refined.log_likelihood, ts[0].size() * std::log(0.95));
      EXPECT_GT(fb.refined.edge_points, 0);
    } else {
      EXPECT_TRUE(IsApprox(fb.refined.pose, fb.pose, 0, 0));
      EXPECT_EQ(fb.refined.log_likelihood, fb.log_likelihood);
    }
  }
}

TEST(Refine, TemplateWithoutAStepAcrossBodyXIsNoEdge) {
  map::ElevationMap m = testing::StraightLedgeScene({0.6, 0.6}, 0.0, 0.16f);
  const terrain::RegionMap r = terrain::SegmentRegions(m);
  const Template& t = Shipped("ledge-160");
  // the same cells, every one a floor: nothing to fit, whatever the map
  Template flat = t;
  std::fill(flat.symbols.begin(), flat.symbols.end(), 'F');
  Feature f;
  f.pose = Pose2(0.6, 0.6, 0);
  f.first_region = r.RegionAt(10, 60);
  f.second_region = r.RegionAt(110, 60);
  const RefinedPose p = RefineFeature(m, r, flat, f);
  EXPECT_EQ(p.status, RefineStatus::kNoEdge);
  EXPECT_TRUE(IsApprox(p.pose, f.pose, 0, 0));
  // the real template from a pose 8 mm and 4° off finds the edge at x = 0.6
  f.pose = Pose2(0.608, 0.6, 4 * kPi / 180);
  f.template_yaw_rad = f.pose.yaw();
  const RefinedPose q = RefineFeature(m, r, t, f);
  ASSERT_EQ(q.status, RefineStatus::kOk) << ToString(q.status);
  EXPECT_NEAR(q.pose.x(), 0.6, 0.002);
  EXPECT_NEAR(q.pose.yaw(), 0.0, 0.5 * kPi / 180);
  EXPECT_NEAR(q.pose.y(), 0.6, 0.002);  // along the edge it stays where it was
  // from 2 cm off it finds the edge but does not move more than one search step (1 cm)
  f.pose = Pose2(0.62, 0.6, 0);
  f.template_yaw_rad = 0;
  const RefinedPose far = RefineFeature(m, r, t, f);
  EXPECT_EQ(far.status, RefineStatus::kOutOfBounds);
  EXPECT_TRUE(IsApprox(far.pose, f.pose, 0, 0));
  // from 8 cm off, the edge lies beyond the scan lines' reach of one template cell
  f.pose = Pose2(0.68, 0.6, 0);
  EXPECT_EQ(RefineFeature(m, r, t, f).status, RefineStatus::kNoEdge);
}

}  // namespace
}  // namespace rampart::characterize
