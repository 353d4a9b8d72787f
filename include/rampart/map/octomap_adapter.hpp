/** @file
 * OctoMap adapter (target rampart::map_octomap, built when RAMPART_WITH_OCTOMAP): `.bt` and `.ot`
 * files into elevation maps.
 */
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "rampart/map/ceiling.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::map {

/**
 * The most cells ReadOctoMap makes a map of: 2^28 (268 435 456), 1 GiB of heights, a square of
 * 16 384 cells a side (328 m at 2 cm). An OctoMap tree spans 65 536 leaves a side, so a file of a
 * few bytes whose header claims a coarse resolution, or whose occupied leaves are pruned nodes
 * near the root, would otherwise describe a grid of billions of cells; the reader computes the
 * grid's size from the occupied voxels and refuses a larger one before allocating it.
 */
inline constexpr std::int64_t kMaxOctoMapCells = std::int64_t{1} << 28;

struct OctoMapOptions {
  std::optional<double> resolution_m;  ///< map cell side; default: the tree's leaf size
  std::optional<double> z_min_m;       ///< voxels whose centre is below are ignored
  std::optional<double> z_max_m;       ///< ceiling cut: voxels whose centre is above are ignored
  /** Without z_max_m: find the ceiling (rampart/map/ceiling.hpp) in the occupied voxels (above
   * z_min_m) and ignore the voxels whose centre is above Ceiling::cut_m. */
  bool cut_ceiling = false;
};

/** What ReadOctoMap found, for the caller to report. */
struct OctoMapReport {
  bool ceiling_searched = false;  ///< cut_ceiling was asked and applied (no z_max_m)
  std::optional<Ceiling> ceiling;
};

/**
 * Each cell's height is the top of the highest occupied voxel (centre below the ceiling cut) over
 * it; cells with no occupied voxel stay unknown. Coarse leaves (pruned inner nodes) cover every
 * cell under them. `.bt` files are read with OcTree::readBinary (ColorOcTree binaries too), `.ot`
 * with AbstractOcTree::read.
 * @throws InputError naming the file if it is missing, truncated, corrupt, holds no occupied
 * voxel, has a resolution ("res") that is not a positive finite number of metres, or would make a
 * map of more than kMaxOctoMapCells cells (its occupied extent at the map resolution).
 */
ElevationMap ReadOctoMap(const std::filesystem::path& path, const OctoMapOptions& options = {},
                         OctoMapReport* report = nullptr);

}  // namespace rampart::map
