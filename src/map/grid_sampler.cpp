#include "rampart/map/grid_sampler.hpp"

#include <algorithm>

#include "rampart/common/error.hpp"

namespace rampart::map {

SampleGrid SampleGrid::Centered(int nx, int ny, double cell_m) {
  SampleGrid g;
  g.nx = nx;
  g.ny = ny;
  g.cell_m = cell_m;
  g.first_center_body = Position2(-(nx - 1) * cell_m / 2.0, -(ny - 1) * cell_m / 2.0);
  return g;
}

RotatedGridSampler::RotatedGridSampler(const ElevationMap& map, const SampleGrid& grid,
                                       double yaw_rad)
    : map_(&map), grid_(grid), yaw_(yaw_rad) {
  RAMPART_DEMAND(grid.nx > 0 && grid.ny > 0 && grid.cell_m > 0, "grid {}x{} cell {}", grid.nx,
                 grid.ny, grid.cell_m);
  const Pose2 rotation(0, 0, yaw_rad);
  const double inv_res = 1.0 / map.resolution();
  rotated_.reserve(grid.size());
  offsets_.reserve(grid.size());
  linear_offsets_.reserve(grid.size());
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Position2 r = rotation * grid.CellCenter(i, j);
      rotated_.push_back(r);
      const Index o(static_cast<int>(std::floor(0.5 + r.x() * inv_res)),
                    static_cast<int>(std::floor(0.5 + r.y() * inv_res)));
      offsets_.push_back(o);
      linear_offsets_.push_back(static_cast<std::int64_t>(o.y()) * map.size_x() + o.x());
    }
  }
  min_offset_ = offsets_.front();
  max_offset_ = offsets_.front();
  for (const Index& o : offsets_) {
    min_offset_ = min_offset_.min(o);
    max_offset_ = max_offset_.max(o);
  }
}

void RotatedGridSampler::SampleAtCell(const Index& anchor, std::span<float> out) const {
  RAMPART_ASSERT(out.size() == offsets_.size());
  const std::span<const float> h = map_->heights();
  if (FootprintInside(anchor)) {
    const std::int64_t base = static_cast<std::int64_t>(map_->LinearIndex(anchor.x(), anchor.y()));
    for (std::size_t k = 0; k < linear_offsets_.size(); ++k) out[k] = h[base + linear_offsets_[k]];
    return;
  }
  for (std::size_t k = 0; k < offsets_.size(); ++k) {
    const Index c = anchor + offsets_[k];
    out[k] = map_->IsInside(c) ? h[map_->LinearIndex(c.x(), c.y())] : kUnknown;
  }
}

void RotatedGridSampler::SampleNearest(const Position2& position, std::span<float> out) const {
  RAMPART_ASSERT(out.size() == rotated_.size());
  for (std::size_t k = 0; k < rotated_.size(); ++k)
    out[k] = map_->HeightNearest(position + rotated_[k]);
}

void RotatedGridSampler::SampleBilinear(const Position2& position, std::span<float> out) const {
  RAMPART_ASSERT(out.size() == rotated_.size());
  for (std::size_t k = 0; k < rotated_.size(); ++k) {
    out[k] = map_->HeightBilinear(position + rotated_[k]);
  }
}

}  // namespace rampart::map
