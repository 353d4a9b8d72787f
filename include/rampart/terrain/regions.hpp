/** @file
 * Traversable regions of an elevation map (paper §III-A, "the algorithm preprocesses the elevation
 * map by segmenting it into flat, unobstructed regions that are traversable without augmentation").
 *
 * The segmentation, for a robot described by a RobotCapability:
 *
 *  1. smoothed height s(c): the mean of the known heights in the (2k+1)² window around c, with
 *     k = round(smoothing_radius_m / resolution); s is defined where at least half of the window
 * (the part inside the map) is known, so isolated unknown cells (sensor drop-outs) do not break a
 * floor, while large unknown areas stay unknown;
 *  2. slope: from central differences of s over a baseline of ±b cells, b = max(1, round(footprint
 * radius / resolution)): slope(c) = atan(|∇s|); measured over the robot's footprint so that a step
 * small enough to drive over does not read as a wall;
 *  3. step: the largest |s(c) - s(n)| over the 8 neighbours n of c;
 *  4. a cell is traversable when s, the slope and the step are defined and slope <= max_slope_rad
 * and step <= max_step_m;
 *  5. erosion by the footprint: a cell stays when every cell whose centre lies within
 * footprint_radius_m of its centre is traversable (and inside the map), i.e. the robot's centre can
 * stand there — computed with an exact Euclidean distance transform;
 *  6. regions are the 4-connected components of the eroded cells with area >= min_region_area_m2,
 * numbered 0, 1, … in the order of their first cell in storage order (iy, then ix); every other
 * cell is kNoRegion.
 *
 * The region adjacency graph links two regions when the shortest 4-connected path between them
 * through cells of no region is at most max_link_distance_m long; its step is the difference of the
 * regions' median heights.
 */
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rampart/common/geometry.hpp"
#include "rampart/map/elevation_map.hpp"

namespace rampart::terrain {

/**
 * What the current robot configuration can drive over without help. The design library will supply
 * one per configuration; the defaults fit a SMORES-EP cluster driving on its wheels (see
 * docs/characterization.md for the reasoning behind each value).
 */
struct RobotCapability {
  std::string name = "smores-ep-wheels";
  /** Highest step the configuration drives over, metres: well under one 80 mm block (about a third
   * of the module's wheel-to-top height), so a one-block ledge already needs help. */
  double max_step_m = 0.025;
  /** Steepest slope it drives up, radians (20°); a 45° wedge needs a cluster of 3 or more (paper
   * §III-B). */
  double max_slope_rad = 20.0 * kPi / 180.0;
  /** Radius of the disc the robot's centre needs free around it, metres: half of one 80 mm module,
   * the narrowest side a cluster can present to an edge. */
  double footprint_radius_m = 0.04;
  /** Smallest region worth reporting, m² (of eroded area, i.e. where the centre can be). */
  double min_region_area_m2 = 0.01;
  /** Height smoothing radius before slope and step (suppresses sensor noise), metres. */
  double smoothing_radius_m = 0.01;
  /** Two regions are adjacent when at most this far apart through non-region cells, metres (a
   * bridge is at most 480 mm long). */
  double max_link_distance_m = 0.48;

  /** @throws InputError naming the field for a non-finite, negative (or, where required, zero)
   * value. */
  void Validate() const;
};

/** Region id of a cell that belongs to no region. */
inline constexpr std::int32_t kNoRegion = -1;

/** One traversable region. */
struct Region {
  std::int32_t id = kNoRegion;
  std::int64_t cells = 0;      ///< number of cells
  double area_m2 = 0;          ///< cells * resolution²
  double height_m = 0;         ///< median height of its cells
  Position2 centroid_m{0, 0};  ///< mean of its cell centres, world frame
  Position2 min_m{0, 0};       ///< lower-left corner of its bounding box
  Position2 max_m{0, 0};       ///< upper-right corner of its bounding box
};

/** An edge of the region adjacency graph (first < second). */
struct RegionLink {
  std::int32_t first = kNoRegion;
  std::int32_t second = kNoRegion;
  double distance_m = 0;  ///< length of the shortest path between them through non-region cells
  double step_m = 0;      ///< height(second) - height(first)
};

/** Why a cell is not traversable (for pictures and diagnostics). */
enum class CellClass : std::uint8_t {
  kTraversable = 0,  ///< in a region
  kUnknown,          ///< too little data around it
  kSteep,            ///< slope above the limit
  kStep,             ///< step to a neighbour above the limit
  kEroded,           ///< traversable but too close to an obstacle for the footprint
  kSmall,            ///< in a component below the minimum area
};

/** The segmentation of one map. Cells use the map's storage order (iy * size_x + ix). */
struct RegionMap {
  int size_x = 0;
  int size_y = 0;
  double resolution_m = 1;
  Position2 origin_m{0, 0};
  RobotCapability capability;
  std::vector<std::int32_t> cell_region;  ///< region id per cell, kNoRegion if none
  std::vector<CellClass> cell_class;      ///< why, per cell
  std::vector<Region> regions;            ///< indexed by id
  std::vector<RegionLink> links;          ///< sorted by (first, second)

  /** Region id of cell (ix, iy); kNoRegion outside the map. */
  std::int32_t RegionAt(int ix, int iy) const {
    if (ix < 0 || iy < 0 || ix >= size_x || iy >= size_y) return kNoRegion;
    return cell_region[static_cast<std::size_t>(iy) * size_x + ix];
  }
  /** Region id of the cell containing world position @p p; kNoRegion outside. */
  std::int32_t RegionAt(const Position2& p) const;
};

/**
 * Segments @p map into traversable regions for @p capability (steps 1–6 above) and builds the
 * adjacency graph. A map with no traversable cell gives an empty region list (not an error).
 * @throws InputError if the capability is invalid.
 */
RegionMap SegmentRegions(const map::ElevationMap& map, const RobotCapability& capability = {});

}  // namespace rampart::terrain
