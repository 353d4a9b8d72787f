/** @file
 * Sampling an ElevationMap under a rotated grid — the inner loop of environment characterization.
 *
 * A SampleGrid is nx × ny square cells of side cell_m laid out in a body frame: cell (i, j) has its
 * centre at body position (x0 + i*cell_m, y0 + j*cell_m). Placed at a pose (x, y, yaw), cell (i, j)
 * samples the map at p = (x, y) + R(yaw) * body(i, j).
 *
 * RotatedGridSampler precomputes, for one grid and one yaw, where each sample falls relative to an
 * anchor cell, so that sampling at every cell of the map is a gather of M values with no
 * trigonometry:
 *  - anchor poses sit on cell centres; the nearest cell of sample k is anchor + offset_k, where
 *    offset_k = floor(0.5 + R(yaw) * body_k / resolution) — exactly the cell that contains p,
 * computed once instead of per pose;
 *  - when the whole footprint of offsets lies inside the map the gather is unchecked; near the
 * border out-of-map samples read as NaN.
 */
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rampart/map/elevation_map.hpp"

namespace rampart::map {

struct SampleGrid {
  int nx = 1;                         ///< cells along body x
  int ny = 1;                         ///< cells along body y
  double cell_m = 0.01;               ///< cell side, metres (independent of the map's resolution)
  Position2 first_center_body{0, 0};  ///< body-frame centre of cell (0, 0)

  int size() const { return nx * ny; }
  /** Body-frame centre of cell (i, j). Samples are ordered k = j * nx + i. */
  Position2 CellCenter(int i, int j) const {
    return first_center_body + Position2(i * cell_m, j * cell_m);
  }
  /** A grid centred on the body origin. */
  static SampleGrid Centered(int nx, int ny, double cell_m);
};

class RotatedGridSampler {
 public:
  /**
   * @param map the map to sample; must outlive the sampler and keep its size.
   * @param yaw_rad orientation of the grid's body x axis in the world.
   */
  RotatedGridSampler(const ElevationMap& map, const SampleGrid& grid, double yaw_rad);

  const SampleGrid& grid() const { return grid_; }
  double yaw() const { return yaw_; }
  /** Cell offset (dx, dy) of sample k from the anchor cell. */
  const std::vector<Index>& offsets() const { return offsets_; }
  /** Linear (storage) offset of sample k from the anchor cell's linear index. */
  const std::vector<std::int64_t>& linear_offsets() const { return linear_offsets_; }

  /** Smallest / largest offsets, so callers can tell which anchors need no bounds checks. */
  const Index& min_offset() const { return min_offset_; }
  const Index& max_offset() const { return max_offset_; }
  /** True when every sample of an anchor at @p anchor lies inside the map. */
  bool FootprintInside(const Index& anchor) const {
    return anchor.x() + min_offset_.x() >= 0 && anchor.y() + min_offset_.y() >= 0 &&
           anchor.x() + max_offset_.x() < map_->size_x() &&
           anchor.y() + max_offset_.y() < map_->size_y();
  }

  /** Nearest-cell samples of the grid placed on the centre of cell @p anchor. out.size() ==
   * grid.size(). */
  void SampleAtCell(const Index& anchor, std::span<float> out) const;

  /** Nearest-cell samples of the grid placed at any world position (yaw as constructed). */
  void SampleNearest(const Position2& position, std::span<float> out) const;
  /** Bilinear samples of the grid placed at any world position. */
  void SampleBilinear(const Position2& position, std::span<float> out) const;

 private:
  const ElevationMap* map_;
  SampleGrid grid_;
  double yaw_;
  std::vector<Position2> rotated_;  // R(yaw) * body_k
  std::vector<Index> offsets_;
  std::vector<std::int64_t> linear_offsets_;
  Index min_offset_{0, 0};
  Index max_offset_{0, 0};
};

}  // namespace rampart::map
