#include "rampart/map/elevation_map.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "rampart/common/error.hpp"

namespace rampart::map {

ElevationMap::ElevationMap(int size_x, int size_y, double resolution_m, const Position2& origin_m)
    : size_x_(size_x), size_y_(size_y), resolution_(resolution_m), origin_(origin_m) {
  RAMPART_THROW_IF(!(std::isfinite(resolution_m) && resolution_m > 0), SourceLocation{"resolution"},
                   "must be a positive number of metres, got {}", resolution_m);
  RAMPART_THROW_IF(size_x < 0 || size_y < 0, SourceLocation{"map size"},
                   "must not be negative, got {} x {}", size_x, size_y);
  RAMPART_THROW_IF(static_cast<double>(size_x) * size_y > double(1u << 31),
                   SourceLocation{"map size"}, "{} x {} cells is more than 2^31", size_x, size_y);
  RAMPART_THROW_IF(!origin_m.allFinite(), SourceLocation{"origin"}, "must be finite");
  heights_.assign(num_cells(), kUnknown);
}

ElevationMap ElevationMap::Covering(const Position2& min_m, const Position2& max_m,
                                    double resolution_m) {
  RAMPART_THROW_IF(!(std::isfinite(resolution_m) && resolution_m > 0), SourceLocation{"resolution"},
                   "must be a positive number of metres, got {}", resolution_m);
  RAMPART_THROW_IF(
      !(min_m.allFinite() && max_m.allFinite()) || (max_m.array() < min_m.array()).any(),
      SourceLocation{"extent"}, "invalid rectangle [{}, {}] x [{}, {}]", min_m.x(), max_m.x(),
      min_m.y(), max_m.y());
  // at least one cell a side, so that a flat extent (one side 0) counts its other side
  const double nx = std::max(1.0, std::ceil((max_m.x() - min_m.x()) / resolution_m - 1e-9));
  const double ny = std::max(1.0, std::ceil((max_m.y() - min_m.y()) / resolution_m - 1e-9));
  RAMPART_THROW_IF(nx * ny > double(1u << 31) || std::max(nx, ny) > double(INT_MAX),
                   SourceLocation{"extent"},
                   "{:.0f} x {:.0f} cells at {} m is more than 2^31 cells", nx, ny, resolution_m);
  return ElevationMap(static_cast<int>(nx), static_cast<int>(ny), resolution_m, min_m);
}

std::optional<Index> ElevationMap::IndexAt(const Position2& p) const {
  const Index i = UncheckedIndexAt(p);
  if (!IsInside(i)) return std::nullopt;
  return i;
}

float ElevationMap::at(int ix, int iy) const {
  RAMPART_ASSERT(IsInside(Index(ix, iy)));
  return heights_[LinearIndex(ix, iy)];
}

float& ElevationMap::at(int ix, int iy) {
  RAMPART_ASSERT(IsInside(Index(ix, iy)));
  return heights_[LinearIndex(ix, iy)];
}

float ElevationMap::HeightNearest(const Position2& p) const {
  const auto i = IndexAt(p);
  return i ? at(*i) : kUnknown;
}

float ElevationMap::HeightBilinear(const Position2& p) const {
  if (!IsInside(p)) return kUnknown;
  // continuous coordinates in which cell centres are integers
  const double u = (p.x() - origin_.x()) / resolution_ - 0.5;
  const double v = (p.y() - origin_.y()) / resolution_ - 0.5;
  const int ix = static_cast<int>(std::floor(u));
  const int iy = static_cast<int>(std::floor(v));
  const double fx = u - ix, fy = v - iy;
  double sum = 0, wsum = 0;
  for (int dy = 0; dy <= 1; ++dy) {
    for (int dx = 0; dx <= 1; ++dx) {
      const int cx = std::clamp(ix + dx, 0, size_x_ - 1);
      const int cy = std::clamp(iy + dy, 0, size_y_ - 1);
      const float h = heights_[LinearIndex(cx, cy)];
      if (std::isnan(h)) continue;
      const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      sum += w * h;
      wsum += w;
    }
  }
  if (wsum <= 0) return kUnknown;  // every known neighbour has zero weight
  return static_cast<float>(sum / wsum);
}

void ElevationMap::Fill(float height_m) { std::fill(heights_.begin(), heights_.end(), height_m); }

HeightStats ElevationMap::Stats() const {
  HeightStats s;
  s.cells = heights_.size();
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float h : heights_) {
    if (!std::isfinite(h)) continue;
    ++s.known;
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  if (s.known) {
    s.min_m = lo;
    s.max_m = hi;
  }
  return s;
}

std::span<float> ElevationMap::AddLayer(const std::string& name, float value) {
  auto& layer = layers_[name];
  layer.assign(num_cells(), value);
  return layer;
}

std::span<const float> ElevationMap::Layer(const std::string& name) const {
  auto it = layers_.find(name);
  RAMPART_THROW_IF(it == layers_.end(), SourceLocation{"layer"}, "the map has no layer '{}'", name);
  return it->second;
}

std::span<float> ElevationMap::Layer(const std::string& name) {
  auto it = layers_.find(name);
  RAMPART_THROW_IF(it == layers_.end(), SourceLocation{"layer"}, "the map has no layer '{}'", name);
  return it->second;
}

std::vector<std::string> ElevationMap::LayerNames() const {
  std::vector<std::string> names;
  for (const auto& [name, _] : layers_) names.push_back(name);
  return names;
}

}  // namespace rampart::map
