#include "rampart/perception/elevation_fusion.hpp"

#include <cmath>
#include <limits>

#include "rampart/common/error.hpp"

namespace rampart::perception {

ElevationFusion::ElevationFusion(map::ElevationMap* map, FusionOptions options)
    : map_(map), options_(options) {
  RAMPART_DEMAND(map_ != nullptr);
  if (!map_->HasLayer(map::kVarianceLayer)) map_->AddLayer(map::kVarianceLayer, map::kUnknown);
  if (!map_->HasLayer(map::kCountLayer)) map_->AddLayer(map::kCountLayer, 0.0f);
  frame_height_.assign(map_->num_cells(), -std::numeric_limits<float>::infinity());
  frame_variance_.assign(map_->num_cells(), 0.0f);
  touched_.reserve(map_->num_cells());
}

FusionStats ElevationFusion::Fuse(const planner::RgbdFrame& frame) {
  const planner::CameraIntrinsics& K = frame.intrinsics;
  RAMPART_THROW_IF(frame.depth.width != K.width || frame.depth.height != K.height ||
                       frame.depth.depth_m.size() != std::size_t(K.width) * K.height,
                   SourceLocation{"depth frame"}, "depth image is {}x{}, intrinsics say {}x{}",
                   frame.depth.width, frame.depth.height, K.width, K.height);
  FusionStats stats;
  const Eigen::Matrix3d R = frame.world_from_camera.linear();
  const Eigen::Vector3d t = frame.world_from_camera.translation();
  const int stride = std::max(1, options_.pixel_stride);
  touched_.clear();
  // 1. the highest point of this frame in each cell
  for (int v = 0; v < K.height; v += stride) {
    for (int u = 0; u < K.width; u += stride) {
      const float d = frame.depth.at(u, v);
      if (!std::isfinite(d) || d <= 0) continue;
      const Eigen::Vector3d ray_w = R * K.Ray(u, v);
      const Eigen::Vector3d p = t + static_cast<double>(d) * ray_w;
      const map::Index idx = map_->UncheckedIndexAt(p.head<2>());
      if (!map_->IsInside(idx)) continue;
      ++stats.points;
      const std::size_t i = map_->LinearIndex(idx.x(), idx.y());
      const double sigma = frame.noise.Sigma(d);
      const double var = ray_w.z() * ray_w.z() * sigma * sigma + options_.pose_variance_m2;
      if (frame_height_[i] == -std::numeric_limits<float>::infinity()) touched_.push_back(i);
      if (p.z() > frame_height_[i]) {
        frame_height_[i] = static_cast<float>(p.z());
        frame_variance_[i] = static_cast<float>(var);
      }
    }
  }
  // 2. Kalman update of each touched cell (elevation_mapping's rule for disagreeing measurements)
  std::span<float> heights = map_->heights();
  std::span<float> variance = map_->Layer(map::kVarianceLayer);
  std::span<float> count = map_->Layer(map::kCountLayer);
  for (const std::size_t i : touched_) {
    const double z = frame_height_[i], m2 = frame_variance_[i];
    frame_height_[i] = -std::numeric_limits<float>::infinity();
    if (!std::isfinite(heights[i]) || !std::isfinite(variance[i])) {
      heights[i] = static_cast<float>(z);
      variance[i] = static_cast<float>(m2);
      count[i] = 1;
      ++stats.cells_updated;
      continue;
    }
    const double h = heights[i], s2 = variance[i];
    if (std::abs(z - h) / std::sqrt(s2) > options_.mahalanobis_threshold) {
      variance[i] = static_cast<float>(s2 + options_.multi_height_noise_m2);
      ++stats.cells_rejected;
      continue;
    }
    heights[i] = static_cast<float>((m2 * h + s2 * z) / (s2 + m2));
    variance[i] = static_cast<float>(std::max(options_.min_variance_m2, s2 * m2 / (s2 + m2)));
    count[i] += 1;
    ++stats.cells_updated;
  }
  return stats;
}

}  // namespace rampart::perception
