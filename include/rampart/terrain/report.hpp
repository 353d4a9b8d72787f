/** @file
 * The regions of a RegionMap as JSON (the `rampart regions --json` and `rampart characterize
 * --json` formats; docs/characterization.md describes every field).
 */
#pragma once

#include <nlohmann/json.hpp>

#include "rampart/terrain/regions.hpp"

namespace rampart::terrain {

/** {"id", "cells", "area_m2", "height_m", "centroid_m": [x, y], "bbox_m": [x0, y0, x1, y1]}. */
nlohmann::json RegionToJson(const Region& region);
/** The list of regions, in id order. */
nlohmann::json RegionsToJson(const RegionMap& regions);
/** The adjacency graph: [{"regions": [a, b], "distance_m", "step_m"}]. */
nlohmann::json LinksToJson(const RegionMap& regions);
/** The capability record used. */
nlohmann::json CapabilityToJson(const RobotCapability& capability);

}  // namespace rampart::terrain
