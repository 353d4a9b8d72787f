#include "rampart/terrain/report.hpp"

namespace rampart::terrain {

nlohmann::json RegionToJson(const Region& r) {
  return {{"id", r.id},
          {"cells", r.cells},
          {"area_m2", r.area_m2},
          {"height_m", r.height_m},
          {"centroid_m", {r.centroid_m.x(), r.centroid_m.y()}},
          {"bbox_m", {r.min_m.x(), r.min_m.y(), r.max_m.x(), r.max_m.y()}}};
}

nlohmann::json RegionsToJson(const RegionMap& m) {
  nlohmann::json out = nlohmann::json::array();
  for (const Region& r : m.regions) out.push_back(RegionToJson(r));
  return out;
}

nlohmann::json LinksToJson(const RegionMap& m) {
  nlohmann::json out = nlohmann::json::array();
  for (const RegionLink& l : m.links) {
    out.push_back(
        {{"regions", {l.first, l.second}}, {"distance_m", l.distance_m}, {"step_m", l.step_m}});
  }
  return out;
}

nlohmann::json CapabilityToJson(const RobotCapability& c) {
  return {{"name", c.name},
          {"max_step_m", c.max_step_m},
          {"max_slope_rad", c.max_slope_rad},
          {"footprint_radius_m", c.footprint_radius_m},
          {"min_region_area_m2", c.min_region_area_m2},
          {"smoothing_radius_m", c.smoothing_radius_m},
          {"max_link_distance_m", c.max_link_distance_m}};
}

}  // namespace rampart::terrain
