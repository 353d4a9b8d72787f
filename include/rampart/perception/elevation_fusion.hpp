/** @file
 * Depth frames fused into the robot's own ElevationMap, per cell, in the manner of ANYbotics'
 * elevation_mapping (Fankhauser et al., 2014/2018), which the paper's system (§IV, via RTAB-Map and
 * its own characterization maps) stands in for.
 *
 * For each depth pixel (u, v) with depth d the point is p_c = d * K^-1 (u, v, 1) in the camera
 * frame and p_w = T_wc p_c in the world (T_wc: the frame's *estimated* camera pose). Its height
 * variance is sigma_h^2 = (R_wc K^-1 (u, v, 1))_z^2 * sigma(d)^2 + sigma_pose^2 with sigma(d) the
 * sensor's noise model. Within one frame a cell keeps its highest point (a 2.5D map holds the top
 * surface). Across frames a cell with height h and variance s^2 takes a measurement (z, m^2) by the
 * Kalman update h <- (m^2 h + s^2 z) / (s^2 + m^2),   s^2 <- s^2 m^2 / (s^2 + m^2) when its
 * Mahalanobis distance |z - h| / s is below a threshold; otherwise, as elevation_mapping does, the
 * measurement is not fused and the cell's variance grows by a "multi-height" noise, so that a
 * surface that really changed (a drawer pulled out, a block placed) is taken up after a few frames.
 * Layers: heights, map::kVarianceLayer (m^2), map::kCountLayer (measurements fused).
 *
 * Perception never reads the world's truth: only the frame's images and its estimated pose.
 */
#pragma once

#include <cstddef>

#include "rampart/map/elevation_map.hpp"
#include "rampart/planner/sensor_interface.hpp"

namespace rampart::perception {

struct FusionOptions {
  double mahalanobis_threshold = 2.5;
  double multi_height_noise_m2 = 4e-5;  ///< variance added when a measurement disagrees
  double pose_variance_m2 = 1e-6;       ///< height uncertainty from the pose estimate
  double min_variance_m2 = 1e-8;
  int pixel_stride = 1;  ///< fuse every n-th pixel in u and v
};

struct FusionStats {
  std::size_t points = 0;          ///< valid depth pixels used
  std::size_t cells_updated = 0;   ///< cells that took a measurement
  std::size_t cells_rejected = 0;  ///< cells whose measurement disagreed (variance grown instead)
};

/** Fuses frames into a map it does not own. */
class ElevationFusion {
 public:
  /** @p map must outlive this object; its variance and count layers are added if missing. */
  explicit ElevationFusion(map::ElevationMap* map, FusionOptions options = {});

  /** Fuses one frame. @throws InputError if the images' sizes disagree with the intrinsics. */
  FusionStats Fuse(const planner::RgbdFrame& frame);

  const map::ElevationMap& map() const { return *map_; }

 private:
  map::ElevationMap* map_;
  FusionOptions options_;
  // per-frame scratch, allocated once (MuJoCo's habit)
  std::vector<float> frame_height_;
  std::vector<float> frame_variance_;
  std::vector<std::size_t> touched_;
};

}  // namespace rampart::perception
