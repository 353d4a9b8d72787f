/** @file
 * Experiment II's perception-side recovery (paper §V-B, §VI): re-calibrating the front camera
 * along its optical axis from a landmark the robot sensed with another sensor — the near edge of
 * the gap its wheels felt as a drop. Pure functions of what the robot perceived, so they are
 * tested without a simulator.
 *
 * The paper (§VI) names the accuracy of feature location as a cause of failure; a front camera
 * whose mounting is off by d along its optical axis maps every surface d further (or nearer)
 * than it is. Seen from one viewpoint facing across a gap, both edges move alike and the width
 * stays; but the belief's working map takes the near edge from where the wheels felt the drop
 * (the cells the camera put past it are forgotten as felt drops), so the gap reads |d| wider or
 * narrower. Comparing the camera's own near edge with the felt one measures d.
 */
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "rampart/planner/navigation.hpp"

namespace rampart::planner {

/** The front camera's error along its optical axis, as estimated from a felt landmark. */
struct CameraAxisBias {
  double bias_m = 0.0;    ///< the camera maps surfaces this much further along its axis (signed)
  double spread_m = 0.0;  ///< median absolute deviation of the per-line estimates
  int lines = 0;          ///< lines across the edge that contributed
};

/** Median of @p v (by value; the mean of the two middle values for an even count).
 * @pre !v.empty() */
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/**
 * The camera's bias along the gap's axis: the median over lines across the near edge of where
 * the camera's fresh map puts the edge (@p camera_edge_m, metres along the axis, one per line
 * on which the edge was found), less where the wheels felt it (@p felt_edge_m, same axis).
 * A camera that maps surfaces d further along its axis puts the edge d further: bias = +d.
 * @returns nullopt when fewer than @p min_lines lines saw the edge, or when the per-line values
 * scatter by more than @p max_spread_m (median absolute deviation: a ragged edge, not a shift).
 */
inline std::optional<CameraAxisBias> EstimateCameraAxisBias(
    const std::vector<double>& camera_edge_m, double felt_edge_m, int min_lines = 5,
    double max_spread_m = 0.02) {
  if (static_cast<int>(camera_edge_m.size()) < min_lines || camera_edge_m.empty())
    return std::nullopt;
  const double med = Median(camera_edge_m);
  std::vector<double> dev;
  dev.reserve(camera_edge_m.size());
  for (const double e : camera_edge_m) dev.push_back(std::abs(e - med));
  const double mad = Median(dev);
  if (mad > max_spread_m) return std::nullopt;
  return CameraAxisBias{med - felt_edge_m, mad, static_cast<int>(camera_edge_m.size())};
}

/**
 * @p world_from_camera (a frame's estimated camera pose; OpenCV axes, z forward) corrected for a
 * camera believed @p bias_m further along its optical axis than it is: moved back by bias_m along
 * its own z. A point at depth z then maps to where a camera truly at the corrected pose sees it.
 */
inline Eigen::Isometry3d CorrectAlongOpticalAxis(const Eigen::Isometry3d& world_from_camera,
                                                 double bias_m) {
  return world_from_camera * Eigen::Translation3d(0.0, 0.0, -bias_m);
}

}  // namespace rampart::planner
