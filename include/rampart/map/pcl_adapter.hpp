/** @file
 * PCL adapter (target rampart::map_pcl, built when RAMPART_WITH_PCL): PCD and PLY files in, and
 * floor levelling for clouds taken in a camera frame.
 */
#pragma once

#include <filesystem>

#include "rampart/map/point_cloud.hpp"

namespace rampart::map {

/**
 * Reads the x, y, z of every point of a .pcd (ascii, binary or binary_compressed) or .ply file.
 * @throws InputError naming the file if it is missing, of another extension, truncated or corrupt.
 */
PointCloud ReadPointCloud(const std::filesystem::path& path);

struct FloorFit {
  Eigen::Vector4d plane;      ///< n·p + d = 0 with |n| = 1, n pointing up after levelling
  std::size_t inliers = 0;    ///< points of the whole cloud within the RANSAC threshold
  Eigen::Matrix4d transform;  ///< applied to the cloud: puts the plane at z = 0, normal +z
};

struct LevelOptions {
  double distance_threshold_m = 0.03;  ///< RANSAC inlier distance
  int max_iterations = 1000;
  std::uint64_t seed = 1;                 ///< RANSAC is randomised; seeded for reproducibility
  std::size_t max_ransac_points = 30000;  ///< RANSAC sees an even subsample of at most this many
};

/**
 * Finds the dominant floor plane by RANSAC and transforms @p cloud in place so that the floor is z
 * = 0 and its normal is +z. "Dominant floor" is the plane with the most inliers among those not
 * close to vertical; its normal is turned to point towards the side holding most points above it
 * (the room).
 * @throws InputError if no plane with enough support is found.
 */
FloorFit LevelFloor(PointCloud& cloud, const LevelOptions& options = {});

}  // namespace rampart::map
