/** @file
 * One entry point for every map file rampart reads, chosen by extension (target
 * rampart::map_convert):
 * `.yaml` native maps, `.pcd`/`.ply` point clouds (PCL adapter), `.bt`/`.ot` OctoMaps (OctoMap
 * adapter).
 */
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rampart/map/elevation_map.hpp"
#include "rampart/map/point_cloud.hpp"

namespace rampart::map {

struct LoadOptions {
  std::optional<double> resolution_m;  ///< clouds: default 0.02 m; OctoMaps: default leaf size
  std::optional<double> z_min_m;
  std::optional<double> z_max_m;
  bool level_floor = false;  ///< clouds: fit and level the dominant floor plane first
  CellHeightRule rule = CellHeightRule::kLowestClusterTop;
  int min_points_per_cell = 3;
  /** OctoMaps without z_max_m: find the ceiling and cut it (OctoMapOptions::cut_ceiling); what was
   * found is logged (info, stderr). Point clouds and native maps ignore it. */
  bool cut_ceiling = false;
};

/** Extensions LoadMap accepts in this build (depends on the adapters compiled in). */
std::vector<std::string> SupportedMapExtensions();

/**
 * Loads any supported map file. Options that do not apply to the format (e.g. --level-floor for a
 * .yaml) are rejected rather than ignored.
 * @throws InputError naming the file for an unsupported extension or any problem of the reader.
 */
ElevationMap LoadMap(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace rampart::map
