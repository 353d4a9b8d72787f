#include "rampart/map/convert.hpp"

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/config.hpp"
#include "rampart/map/io.hpp"
#if RAMPART_WITH_PCL
#include "rampart/map/pcl_adapter.hpp"
#endif
#if RAMPART_WITH_OCTOMAP
#include "rampart/map/octomap_adapter.hpp"
#endif

namespace rampart::map {

std::vector<std::string> SupportedMapExtensions() {
  std::vector<std::string> exts{"yaml", "yml"};
  if (RAMPART_WITH_PCL) exts.insert(exts.end(), {"pcd", "ply"});
  if (RAMPART_WITH_OCTOMAP) exts.insert(exts.end(), {"bt", "ot"});
  return exts;
}

ElevationMap LoadMap(const std::filesystem::path& path, const LoadOptions& o) {
  const std::string ext = LowerExtension(path);
  const SourceLocation where{path.string()};
  if (ext == "yaml" || ext == "yml") {
    RAMPART_THROW_IF(o.resolution_m || o.z_min_m || o.z_max_m || o.level_floor, where,
                     "--resolution, --z-min, --z-max and --level-floor apply to point clouds and "
                     "OctoMaps, not to a native .yaml map");
    return ReadNativeMap(path);
  }
  if (ext == "pcd" || ext == "ply") {
#if RAMPART_WITH_PCL
    PointCloud cloud = ReadPointCloud(path);
    RAMPART_THROW_IF(cloud.empty(), where, "the point cloud has no points");
    if (o.level_floor) {
      const FloorFit fit = LevelFloor(cloud);
      spdlog::info("{}: levelled the floor plane ({} inliers)", path.string(), fit.inliers);
    }
    CloudGridOptions g;
    g.resolution_m = o.resolution_m.value_or(0.02);
    g.z_min_m = o.z_min_m;
    g.z_max_m = o.z_max_m;
    g.rule = o.rule;
    g.min_points_per_cell = o.min_points_per_cell;
    CloudGridStats stats;
    try {
      ElevationMap map = GridPointCloud(cloud, g, &stats);
      RAMPART_THROW_IF(stats.cells_known == 0, where,
                       "no cell has {} or more points: every cell is unknown (try a coarser "
                       "--resolution)",
                       g.min_points_per_cell);
      return map;
    } catch (const InputError& e) {
      if (e.where().source == path.string()) throw;
      // GridPointCloud's "point cloud" is this file; other locations name an option
      throw InputError(where, e.where().source == "point cloud" ? e.problem() : e.what());
    }
#else
    RAMPART_THROW(where, "this build of rampart has no PCL adapter (RAMPART_WITH_PCL=OFF)");
#endif
  }
  if (ext == "bt" || ext == "ot") {
#if RAMPART_WITH_OCTOMAP
    RAMPART_THROW_IF(o.level_floor, where, "--level-floor applies to point clouds, not OctoMaps");
    OctoMapOptions oo;
    oo.resolution_m = o.resolution_m;
    oo.z_min_m = o.z_min_m;
    oo.z_max_m = o.z_max_m;
    oo.cut_ceiling = o.cut_ceiling;
    OctoMapReport report;
    ElevationMap map = ReadOctoMap(path, oo, &report);
    if (report.ceiling) {
      const Ceiling& c = *report.ceiling;
      spdlog::info(
          "{}: ceiling detected at {:.2f} to {:.2f} m ({:.0f} % of the occupied area), floor at "
          "{:.2f} m: voxels above z = {:.2f} m left out (--z-max Z to choose the cut, "
          "--keep-ceiling to keep every voxel)",
          path.string(), c.bottom_m, c.top_m, 100 * c.area_fraction, c.floor_m, c.cut_m);
    } else if (report.ceiling_searched) {
      spdlog::info(
          "{}: no ceiling detected (no dense layer {:.1f} m or more over the floor): "
          "nothing cut (--z-max Z to cut)",
          path.string(), kMinCeilingHeight_m);
    }
    return map;
#else
    RAMPART_THROW(where, "this build of rampart has no OctoMap adapter (RAMPART_WITH_OCTOMAP=OFF)");
#endif
  }
  std::string list;
  for (const auto& e : SupportedMapExtensions()) list += (list.empty() ? "." : ", .") + e;
  RAMPART_THROW(where, "unsupported map format '.{}' (expected one of {})", ext, list);
}

}  // namespace rampart::map
