/** @file
 * ElevationMap: a 2.5D grid of heights, the map every other module of rampart reads.
 *
 * Frames and units (as grid_map_core, but with a lower-left origin as ROS map_server):
 *  - the map lies in the world's horizontal plane; heights are world z in metres; NaN means
 * unknown;
 *  - cell (ix, iy) covers [origin.x + ix*res, origin.x + (ix+1)*res) × [origin.y + iy*res, …): ix
 * grows along +x, iy along +y, and `origin` is the world position of the lower-left corner of cell
 * (0, 0);
 *  - storage is row-major by iy: the linear index of (ix, iy) is iy * size_x + ix.
 *
 * Besides heights a map may carry named float layers of the same shape (e.g. kVarianceLayer,
 * kCountLayer), as grid_map does.
 */
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rampart/common/geometry.hpp"

namespace rampart::map {

/** Cell index (ix, iy): ix along world +x, iy along world +y. */
using Index = Eigen::Array2i;
/** Extent of a map along x and y, metres. */
using Length = Eigen::Array2d;

inline constexpr float kUnknown = std::numeric_limits<float>::quiet_NaN();
/** Standard layer names. */
inline constexpr const char* kVarianceLayer = "variance";  ///< height variance, m^2
inline constexpr const char* kCountLayer = "count";        ///< number of observations fused

/** Summary statistics of the height layer. */
struct HeightStats {
  std::size_t cells = 0;   ///< all cells
  std::size_t known = 0;   ///< cells with a finite height
  float min_m = kUnknown;  ///< lowest known height, NaN if none
  float max_m = kUnknown;  ///< highest known height, NaN if none
  double unknown_fraction() const { return cells ? 1.0 - double(known) / double(cells) : 1.0; }
};

class ElevationMap {
 public:
  /** An empty 0 × 0 map. */
  ElevationMap() = default;
  /**
   * A map of size_x × size_y cells, every height unknown.
   * @throws InputError if resolution_m is not finite and positive, or a size is negative or so
   * large that the map would exceed 2^31 cells.
   */
  ElevationMap(int size_x, int size_y, double resolution_m, const Position2& origin_m = {0, 0});

  /** A map covering at least the rectangle [min, max] (metres), cells aligned to @p min. */
  static ElevationMap Covering(const Position2& min_m, const Position2& max_m, double resolution_m);

  ElevationMap(const ElevationMap&) = default;
  ElevationMap& operator=(const ElevationMap&) = default;
  ElevationMap(ElevationMap&&) noexcept = default;
  ElevationMap& operator=(ElevationMap&&) noexcept = default;

  // --- geometry -------------------------------------------------------------------------------
  int size_x() const { return size_x_; }
  int size_y() const { return size_y_; }
  std::size_t num_cells() const { return static_cast<std::size_t>(size_x_) * size_y_; }
  /** Cell side, metres. */
  double resolution() const { return resolution_; }
  /** World position of the lower-left corner of cell (0, 0). */
  const Position2& origin() const { return origin_; }
  Length length() const { return {size_x_ * resolution_, size_y_ * resolution_}; }
  /** World position of the upper-right corner of the last cell. */
  Position2 max_corner() const { return origin_ + Position2(length().x(), length().y()); }

  bool IsInside(const Index& index) const {
    return index.x() >= 0 && index.y() >= 0 && index.x() < size_x_ && index.y() < size_y_;
  }
  bool IsInside(const Position2& p) const { return IndexAt(p).has_value(); }
  /** The cell containing @p p, or nullopt outside the map. */
  std::optional<Index> IndexAt(const Position2& p) const;
  /** The (possibly outside) cell containing @p p: floor((p - origin) / resolution). */
  Index UncheckedIndexAt(const Position2& p) const {
    return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)),
            static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_))};
  }
  /** World position of the centre of cell @p index (defined outside the map too). */
  Position2 CellCenter(const Index& index) const {
    return {origin_.x() + (index.x() + 0.5) * resolution_,
            origin_.y() + (index.y() + 0.5) * resolution_};
  }
  std::size_t LinearIndex(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * size_x_ + ix;
  }

  // --- heights --------------------------------------------------------------------------------
  /** Height of cell (ix, iy), metres, NaN if unknown. @pre the cell is inside (debug-checked). */
  float at(int ix, int iy) const;
  float& at(int ix, int iy);
  float at(const Index& i) const { return at(i.x(), i.y()); }
  float& at(const Index& i) { return at(i.x(), i.y()); }
  /** All heights, row-major by iy. */
  std::span<const float> heights() const { return heights_; }
  std::span<float> heights() { return heights_; }

  /** Height of the cell containing @p p; NaN outside the map or where unknown. */
  float HeightNearest(const Position2& p) const;
  /**
   * Bilinear interpolation between the four cell centres around @p p. Where some of the four are
   * unknown the known ones are averaged with renormalised weights; NaN when the known ones all have
   * zero weight (e.g. all four unknown) or @p p is outside the map.
   */
  float HeightBilinear(const Position2& p) const;

  void Fill(float height_m);
  HeightStats Stats() const;

  // --- extra layers ---------------------------------------------------------------------------
  bool HasLayer(const std::string& name) const { return layers_.count(name) > 0; }
  /** Adds (or resets) a layer filled with @p value. */
  std::span<float> AddLayer(const std::string& name, float value = kUnknown);
  /** @throws InputError if there is no such layer. */
  std::span<const float> Layer(const std::string& name) const;
  std::span<float> Layer(const std::string& name);
  std::vector<std::string> LayerNames() const;
  void RemoveLayer(const std::string& name) { layers_.erase(name); }

 private:
  int size_x_ = 0;
  int size_y_ = 0;
  double resolution_ = 1.0;
  Position2 origin_ = Position2::Zero();
  std::vector<float> heights_;
  std::map<std::string, std::vector<float>> layers_;
};

}  // namespace rampart::map
