/** @file
 * Elevation maps from point clouds: gridding 3D points into per-cell heights.
 *
 * This part needs no PCL: it takes points already in a z-up world frame. Reading PCD/PLY files and
 * levelling camera-frame clouds live in the PCL adapter (rampart/map/pcl_adapter.hpp).
 */
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rampart/map/elevation_map.hpp"

namespace rampart::map {

using PointCloud = std::vector<Eigen::Vector3f>;

/**
 * The most cells GridPointCloud makes a map of: 2^24 (16 777 216), the same bound as an OctoMap's
 * grid (map::kMaxOctoMapCells): a square of 4096 cells a side, 82 m at 2 cm, 410 m at 10 cm.
 * Gridding takes 12 bytes a cell (the height and two bucket offsets), 192 MiB at the limit. A
 * cloud's extent is the extent of its points, so two stray points kilometres apart, or a fine
 * `--resolution`, would otherwise ask for a grid of up to the elevation map's 2^31 cells (24 GiB
 * while gridding); GridPointCloud computes the grid's size from the points and refuses a larger
 * one before allocating it.
 */
inline constexpr std::int64_t kMaxCloudGridCells = std::int64_t{1} << 24;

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
 * @throws InputError if the options are invalid (resolution <= 0, z_max < z_min, min points < 1),
 * no point survives the crop, or the points' extent at the resolution makes a grid of more than
 * kMaxCloudGridCells cells.
 */
ElevationMap GridPointCloud(std::span<const Eigen::Vector3f> points,
                            const CloudGridOptions& options, CloudGridStats* stats = nullptr);

}  // namespace rampart::map
