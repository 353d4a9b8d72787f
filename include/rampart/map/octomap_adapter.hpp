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
 * The most cells ReadOctoMap makes a map of: 2^24 (16 777 216), 64 MiB of heights, a square of
 * 4096 cells a side (82 m at 2 cm, 410 m at 10 cm). An OctoMap tree spans 65 536 leaves a side, so
 * a file of a few bytes whose header claims a coarse resolution, or whose occupied leaves are
 * pruned nodes near the root, would otherwise describe a grid of billions of cells; the reader
 * computes the grid's size from the occupied voxels and refuses a larger one before allocating it.
 */
inline constexpr std::int64_t kMaxOctoMapCells = std::int64_t{1} << 24;

/**
 * The most cell writes the rasterisation makes: 8 · kMaxOctoMapCells. Each occupied voxel writes
 * the cells under its footprint, so coarse voxels stacked over the same cells (a pruned solid
 * block) write them once each; a real scan writes each cell a few times, a crafted tree of a few
 * hundred bytes could write a full grid thousands of times.
 */
inline constexpr std::int64_t kMaxOctoMapFill = 8 * kMaxOctoMapCells;

/**
 * The most nodes a tree file may hold: 2^23 (8 388 608). liboctomap allocates every node it reads
 * (45 bytes a node measured for a tree whose inner nodes have eight children, up to about 110 for
 * one whose inner nodes have one), so the largest accepted tree takes 0.4-0.9 GB, and a tree
 * liboctomap could not hold in memory is refused instead of read. Before liboctomap reads a file
 * the reader walks the file's data, counting the nodes and checking that they nest no deeper than
 * the tree's 16 levels (liboctomap recurses once per level) and that the data is all there. A .bt
 * file of n bytes holds at most 4n + 1 nodes, so only files of more than 2 MiB reach the limit; a
 * room scanned at 2 cm (data/real/freiburg1_360.bt) has 1.5 million nodes.
 */
inline constexpr std::int64_t kMaxOctoMapNodes = std::int64_t{1} << 23;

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
 * @throws InputError naming the file if it is missing, truncated, corrupt (nodes nested deeper
 * than 16 levels, a node count other than the header's), holds more than kMaxOctoMapNodes nodes or
 * no occupied voxel, has a resolution ("res") that is not a positive finite number of metres, or
 * would make a map of more than kMaxOctoMapCells cells (its occupied extent at the map resolution)
 * or more than kMaxOctoMapFill cell writes.
 */
ElevationMap ReadOctoMap(const std::filesystem::path& path, const OctoMapOptions& options = {},
                         OctoMapReport* report = nullptr);

}  // namespace rampart::map
