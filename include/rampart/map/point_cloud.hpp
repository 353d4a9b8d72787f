/** @file
 * Elevation maps from point clouds: gridding 3D points into per-cell heights.
 *
 * This part needs no PCL: it takes points already in a z-up world frame. Reading PCD/PLY files and
 * levelling camera-frame clouds live in the PCL adapter (rampart/map/pcl_adapter.hpp).
 */
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "rampart/map/elevation_map.hpp"

namespace rampart::map {

using PointCloud = std::vector<Eigen::Vector3f>;

/** How a cell's height is chosen from the points that fall in it. */
enum class CellHeightRule {
  /** The highest point: right for open terrain and table tops seen from above. */
  kHighest,
  /**
   * The top of the lowest dense cluster: points sorted by z are split where consecutive heights
   * differ by more than `cluster_gap_m`; the lowest run with at least `min_points_per_cell` points
   * gives its highest point. Ignores overhangs (a desk's top above the floor under it, a lamp) and
   * sparse noise.
   */
  kLowestClusterTop,
};

struct CloudGridOptions {
  double resolution_m = 0.02;     ///< cell side
  std::optional<double> z_min_m;  ///< points below are dropped (crop)
  std::optional<double> z_max_m;  ///< points above are dropped (crop, ceiling cut)
  CellHeightRule rule = CellHeightRule::kLowestClusterTop;
  int min_points_per_cell = 3;  ///< cells with fewer points stay unknown
  double cluster_gap_m = 0.05;  ///< kLowestClusterTop: a larger vertical gap starts a new cluster
};

/** Statistics of a conversion, for progress messages and benchmarks. */
struct CloudGridStats {
  std::size_t points_in = 0;    ///< points given
  std::size_t points_used = 0;  ///< finite points inside the z crop
  std::size_t cells_known = 0;  ///< cells that received a height
};

/**
 * Grids @p points (world frame, z up, metres) into a map covering their x-y extent.
 * Non-finite points are skipped.
 * @throws InputError if the options are invalid (resolution <= 0, z_max < z_min, min points < 1) or
 * no point survives the crop.
 */
ElevationMap GridPointCloud(std::span<const Eigen::Vector3f> points,
                            const CloudGridOptions& options, CloudGridStats* stats = nullptr);

}  // namespace rampart::map
