/** @file
 * Finding the ceiling of an indoor 3D scan, so that an elevation map shows the floor and what
 * stands on it rather than the ceiling over them (map core, no adapter needed).
 *
 * The occupied area of a scan is binned by height (kCeilingBin_m slices): each occupied voxel
 * counts its footprint once, shared among the slices it spans, so a horizontal layer counts its
 * area and a wall its footprint per voxel layer. A ceiling is the topmost slice that is dense — at
 * least kCeilingPeakFraction of the densest slice — when it lies at least kMinCeilingHeight_m above
 * the floor (the lowest slice with kFloorPeakFraction of the densest) and stands out from the walls
 * between them (at least kCeilingOverWalls times the median slice between floor + 0.5 m and it).
 * The layer extends downwards and upwards over the adjacent slices still denser than twice that
 * median (a ceiling's uneven or noisy underside, lamps flush with it). Cutting at the layer's
 * bottom keeps everything below it: walls, shelves, desks, the floor.
 */
#pragma once

#include <map>
#include <optional>

namespace rampart::map {

inline constexpr double kCeilingBin_m = 0.1;
inline constexpr double kMinCeilingHeight_m = 1.8;  ///< above the floor: lower layers are furniture
inline constexpr double kCeilingPeakFraction = 0.25;
inline constexpr double kFloorPeakFraction = 0.1;
inline constexpr double kCeilingOverWalls = 3.0;
inline constexpr double kIndoorCut_m = 2.0;  ///< the highest cut over the floor

struct Ceiling {
  double bottom_m = 0;       ///< the layer's lowest slice, its lower edge
  double top_m = 0;          ///< the layer's highest slice, its upper edge
  double floor_m = 0;        ///< centre of the floor slice
  double cut_m = 0;          ///< min(bottom_m, floor_m + kIndoorCut_m): drop what is above
  double area_m2 = 0;        ///< occupied horizontal area in the layer
  double area_fraction = 0;  ///< of the whole scan's occupied area
};

/** Slices counted: z within ±kMaxCeilingSlice slices (±104.8576 km) of z = 0; the part of a voxel
 * beyond is not counted, so that Detect's table of slices stays bounded whatever a file claims. */
inline constexpr long kMaxCeilingSlice = 1L << 20;

/** Collects occupied volume by height, then finds the ceiling. */
class CeilingDetector {
 public:
  /** An occupied voxel from @p z_bottom_m to @p z_top_m with footprint @p area_m2. Takes time
   * logarithmic in the number of slices, whatever the voxel's height. */
  void Add(double z_bottom_m, double z_top_m, double area_m2);
  /** The ceiling, or nullopt when no slice qualifies (an outdoor scan, a scan of a table top). */
  std::optional<Ceiling> Detect() const;

 private:
  std::map<long, double> area_;  ///< slice index (floor(z / kCeilingBin_m)) -> area, m²
  /** Whole slices a voxel fills: area per slice added from the first key on, removed from the
   * second (a difference table, summed up in Detect). */
  std::map<long, double> full_;
  long lowest_ = 0, highest_ = -1;  ///< the slices with area (none while highest_ < lowest_)
};

}  // namespace rampart::map
