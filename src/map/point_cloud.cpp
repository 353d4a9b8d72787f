#include "rampart/map/point_cloud.hpp"

#include <algorithm>
#include <cmath>

#include "rampart/common/error.hpp"

namespace rampart::map {

namespace {

// Height of one cell from its points' z values (sorted in place).
float CellHeight(std::vector<float>& zs, const CloudGridOptions& o) {
  if (static_cast<int>(zs.size()) < o.min_points_per_cell) return kUnknown;
  if (o.rule == CellHeightRule::kHighest) return *std::max_element(zs.begin(), zs.end());
  std::sort(zs.begin(), zs.end());
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= zs.size(); ++i) {
    const bool split = i == zs.size() || zs[i] - zs[i - 1] > o.cluster_gap_m;
    if (!split) continue;
    if (static_cast<int>(i - begin) >= o.min_points_per_cell) return zs[i - 1];
    begin = i;
  }
  return kUnknown;  // no cluster dense enough: sparse noise only
}

}  // namespace

ElevationMap GridPointCloud(std::span<const Eigen::Vector3f> points, const CloudGridOptions& o,
                            CloudGridStats* stats) {
  RAMPART_THROW_IF(!(std::isfinite(o.resolution_m) && o.resolution_m > 0),
                   SourceLocation{"--resolution"}, "must be a positive number of metres, got {}",
                   o.resolution_m);
  RAMPART_THROW_IF(o.z_min_m && o.z_max_m && *o.z_max_m < *o.z_min_m, SourceLocation{"--z-max"},
                   "must not be below --z-min ({} < {})", *o.z_max_m, *o.z_min_m);
  RAMPART_THROW_IF(o.min_points_per_cell < 1, SourceLocation{"min points per cell"},
                   "must be at least 1, got {}", o.min_points_per_cell);
  const float zlo = o.z_min_m ? static_cast<float>(*o.z_min_m) : -INFINITY;
  const float zhi = o.z_max_m ? static_cast<float>(*o.z_max_m) : INFINITY;

  CloudGridStats s;
  s.points_in = points.size();
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& p : points) {
    if (!p.allFinite() || p.z() < zlo || p.z() > zhi) continue;
    ++s.points_used;
    lo = lo.cwiseMin(p.head<2>().cast<double>());
    hi = hi.cwiseMax(p.head<2>().cast<double>());
  }
  RAMPART_THROW_IF(s.points_used == 0, SourceLocation{"point cloud"},
                   "no finite point within the z crop [{}, {}] (of {} points)", zlo, zhi,
                   s.points_in);

  // align the grid to whole cells so maps of overlapping clouds share cell boundaries
  const double r = o.resolution_m;
  const Position2 min_corner(std::floor(lo.x() / r) * r, std::floor(lo.y() / r) * r);
  const Position2 max_corner(std::floor(hi.x() / r) * r + r, std::floor(hi.y() / r) * r + r);
  // the grid's size before it is allocated (as ElevationMap::Covering counts it)
  const double nx = std::max(1.0, std::ceil((max_corner.x() - min_corner.x()) / r - 1e-9));
  const double ny = std::max(1.0, std::ceil((max_corner.y() - min_corner.y()) / r - 1e-9));
  RAMPART_THROW_IF(
      !(nx * ny <= static_cast<double>(kMaxCloudGridCells)), SourceLocation{"point cloud"},
      "the points span {:.6g} x {:.6g} m, a grid of {:.0f} x {:.0f} cells at {} m: "
      "more than the {} cells a point cloud is gridded into (map::kMaxCloudGridCells); "
      "a coarser --resolution or a --z-min/--z-max crop makes it smaller",
      hi.x() - lo.x(), hi.y() - lo.y(), nx, ny, r, kMaxCloudGridCells);
  ElevationMap map = ElevationMap::Covering(min_corner, max_corner, r);

  // bucket z values by cell: count, prefix-sum, scatter (two passes, no per-cell vectors)
  std::vector<std::uint32_t> start(map.num_cells() + 1, 0);
  std::vector<std::uint32_t> cell_of;
  cell_of.reserve(s.points_used);
  for (const auto& p : points) {
    if (!p.allFinite() || p.z() < zlo || p.z() > zhi) continue;
    Index i = map.UncheckedIndexAt(p.head<2>().cast<double>());
    i = i.max(Index(0, 0)).min(Index(map.size_x() - 1, map.size_y() - 1));
    const auto c = static_cast<std::uint32_t>(map.LinearIndex(i.x(), i.y()));
    cell_of.push_back(c);
    ++start[c + 1];
  }
  for (std::size_t c = 0; c < map.num_cells(); ++c) start[c + 1] += start[c];
  std::vector<float> zs(s.points_used);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  std::size_t k = 0;
  for (const auto& p : points) {
    if (!p.allFinite() || p.z() < zlo || p.z() > zhi) continue;
    zs[fill[cell_of[k++]]++] = p.z();
  }

  std::vector<float> cell;
  auto heights = map.heights();
  for (std::size_t c = 0; c < map.num_cells(); ++c) {
    if (start[c + 1] == start[c]) continue;
    cell.assign(zs.begin() + start[c], zs.begin() + start[c + 1]);
    heights[c] = CellHeight(cell, o);
    if (!std::isnan(heights[c])) ++s.cells_known;
  }
  if (stats) *stats = s;
  return map;
}

}  // namespace rampart::map
