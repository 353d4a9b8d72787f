// Maps from real scans nobody on this project made (data/real/, see its README).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rampart/config.hpp"
#include "rampart/map/convert.hpp"
#include "support/test_support.hpp"

namespace rampart::map {
namespace {

std::filesystem::path Real(const std::string& name) {
  return testing::SourceDir() / "data" / "real" / name;
}

/** Fraction of known cells whose height lies in [lo, hi]. */
double FractionIn(const ElevationMap& m, double lo, double hi) {
  std::size_t in = 0, known = 0;
  for (float h : m.heights()) {
    if (std::isnan(h)) continue;
    ++known;
    in += (h >= lo && h <= hi);
  }
  return known ? double(in) / double(known) : 0.0;
}

/** The height with most cells in 1 cm bins within [lo, hi]. */
double ModeIn(const ElevationMap& m, double lo, double hi) {
  const int bins = static_cast<int>(std::ceil((hi - lo) / 0.01));
  std::vector<int> counts(bins, 0);
  for (float h : m.heights()) {
    if (std::isnan(h) || h < lo || h >= hi) continue;
    ++counts[static_cast<int>((h - lo) / 0.01)];
  }
  const int best =
      static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  return lo + (best + 0.5) * 0.01;
}

struct PlaneFit {
  double tilt_rad;  // angle between the fitted plane's normal and +z
  double rms_m;     // residual
  std::size_t cells;
};

/** Least-squares plane z = a x + b y + c through the cells with heights in [lo, hi]. */
PlaneFit FitPlane(const ElevationMap& m, double lo, double hi) {
  std::vector<Eigen::Vector3d> pts;
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const float h = m.at(ix, iy);
      if (std::isnan(h) || h < lo || h > hi) continue;
      const Position2 c = m.CellCenter(Index(ix, iy));
      pts.emplace_back(c.x(), c.y(), h);
    }
  }
  Eigen::MatrixXd a(pts.size(), 3);
  Eigen::VectorXd z(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    a.row(i) << pts[i].x(), pts[i].y(), 1.0;
    z(i) = pts[i].z();
  }
  const Eigen::Vector3d coef = a.colPivHouseholderQr().solve(z);
  const double rms = std::sqrt((a * coef - z).squaredNorm() / pts.size());
  const Eigen::Vector3d n = Eigen::Vector3d(-coef.x(), -coef.y(), 1.0).normalized();
  return {std::acos(n.z()), rms, pts.size()};
}

#if RAMPART_WITH_OCTOMAP
TEST(RealOffice, OctoMapHasFloorAtZeroAndDesksAtSeventyFiveCentimetres) {
  LoadOptions o;
  o.z_max_m = 2.0;  // ceiling cut below the 2.9 m ceiling
  const ElevationMap dut = LoadMap(Real("freiburg1_360.bt"), o);
  EXPECT_DOUBLE_EQ(dut.resolution(), 0.02);  // the tree's 2 cm leaves
  const HeightStats s = dut.Stats();
  EXPECT_GT(s.known, 40000u);
  EXPECT_LE(s.max_m, 2.0 + 0.02);
  // the floor: the most common height near 0
  EXPECT_NEAR(ModeIn(dut, -0.3, 0.3), 0.0, 0.05);
  EXPECT_GT(FractionIn(dut, -0.1, 0.1), 0.25);
  // desk tops: a second population around 0.75 m, clearly separate from the floor
  EXPECT_NEAR(ModeIn(dut, 0.5, 1.0), 0.75, 0.06);
  EXPECT_GT(FractionIn(dut, 0.68, 0.82), 0.08);
  EXPECT_LT(FractionIn(dut, 0.3, 0.5), FractionIn(dut, 0.68, 0.82) / 3);
}

TEST(RealOffice, CeilingCutRemovesTheCeiling) {
  const ElevationMap all = LoadMap(Real("freiburg1_360.bt"));
  EXPECT_GT(all.Stats().max_m, 2.5f);  // the 2.9 m ceiling is in the file
  LoadOptions o;
  o.z_max_m = 1.5;
  EXPECT_LE(LoadMap(Real("freiburg1_360.bt"), o).Stats().max_m, 1.5 + 0.02);
}

#if RAMPART_WITH_OCTOMAP
TEST(RealOffice, TheDetectedCeilingIsCutAndTheFloorAndDesksShow) {
  const ElevationMap all = LoadMap(Real("freiburg1_360.bt"));
  LoadOptions o;
  o.cut_ceiling = true;
  const ElevationMap dut = LoadMap(Real("freiburg1_360.bt"), o);
  // the whole scan: a large part of the known cells are the ceiling near 3 m
  EXPECT_GT(FractionIn(all, 2.5, 3.5), 0.3);
  // cut a door's height over the floor: nothing of the ceiling left; the walls end at the cut; the
  // floor and the desks under the ceiling seen
  // a voxel's centre is at or below the cut, its top half a voxel higher (pruned voxels are
  // coarser)
  EXPECT_LE(dut.Stats().max_m, 2.05f + 0.05f);
  EXPECT_GT(dut.Stats().max_m, 1.9f) << "the cut is a door's height over the floor, not lower";
  EXPECT_EQ(FractionIn(dut, 2.2, 3.5), 0.0);
  EXPECT_GT(FractionIn(dut, -0.1, 0.1), 1.5 * FractionIn(all, -0.1, 0.1));
  EXPECT_GT(FractionIn(dut, 0.68, 0.82), 1.5 * FractionIn(all, 0.68, 0.82));
  EXPECT_NEAR(ModeIn(dut, -0.2, 0.3), 0.0, 0.05);
  EXPECT_GT(FractionIn(dut, 0.68, 0.82), 0.08);
}
#endif

TEST(RealOffice, CoarserResolutionKeepsTheHighestVoxel) {
  LoadOptions fine, coarse;
  fine.z_max_m = coarse.z_max_m = 2.0;
  coarse.resolution_m = 0.1;
  const ElevationMap f = LoadMap(Real("freiburg1_360.bt"), fine);
  const ElevationMap c = LoadMap(Real("freiburg1_360.bt"), coarse);
  EXPECT_NEAR(c.length().x(), f.length().x(), 0.1 + 1e-9);
  // every coarse cell is at least as high as the fine cells under its centre
  int checked = 0;
  for (int iy = 0; iy < c.size_y(); iy += 3) {
    for (int ix = 0; ix < c.size_x(); ix += 3) {
      const float hc = c.at(ix, iy);
      const float hf = f.HeightNearest(c.CellCenter(Index(ix, iy)));
      if (std::isnan(hf)) continue;
      ASSERT_FALSE(std::isnan(hc));
      EXPECT_GE(hc + 1e-5, hf);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}
#endif

#if RAMPART_WITH_PCL
TEST(RealRoomScan, FloorIsFlatWithinAFewCentimetres) {
  LoadOptions o;
  o.resolution_m = 0.05;  // 112 586 points over a room: 5 cm cells are dense enough
  const ElevationMap dut = LoadMap(Real("room_scan1.pcd"), o);
  // the scan is z-up with the sensor at the origin; the floor is the lowest large population
  const double floor = ModeIn(dut, -1.6, -1.0);
  const PlaneFit fit = FitPlane(dut, floor - 0.08, floor + 0.08);
  EXPECT_GT(fit.cells, 1000u);
  EXPECT_LT(fit.tilt_rad, 0.02);  // about 1 degree
  EXPECT_LT(fit.rms_m, 0.03);
}

TEST(RealOfficeFrame, LevelledFloorIsFlatAtZero) {
  LoadOptions o;
  o.level_floor = true;  // camera frame: z forward, y down
  const ElevationMap dut = LoadMap(Real("office1.pcd"), o);
  EXPECT_NEAR(ModeIn(dut, -0.3, 0.3), 0.0, 0.02);
  // The Kinect's depth is quantised (steps of 4-8 cm at the 3-5 m this floor is seen from), so the
  // levelled floor comes in layers about 7 cm apart; flat means no tilt and residuals of that
  // order.
  const PlaneFit fit = FitPlane(dut, -0.1, 0.1);
  EXPECT_GT(fit.cells, 5000u);
  EXPECT_LT(fit.tilt_rad, 0.02) << "tilt " << fit.tilt_rad << " rad";
  EXPECT_LT(fit.rms_m, 0.06);
  EXPECT_GT(FractionIn(dut, -0.1, 0.1), 0.4);
}

TEST(RealOfficeFrame, UnlevelledCameraCloudIsNotFlat) {
  // the same frame without levelling: the floor is a steep plane in the camera frame
  const ElevationMap dut = LoadMap(Real("office1.pcd"));
  EXPECT_LT(FractionIn(dut, -0.05, 0.05), 0.2);
}
#endif

}  // namespace
}  // namespace rampart::map
