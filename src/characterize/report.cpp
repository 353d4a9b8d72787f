#include "rampart/characterize/report.hpp"

#include "rampart/terrain/report.hpp"

namespace rampart::characterize {

nlohmann::json CharacterizationToJson(const Characterization& c, const terrain::RegionMap& regions,
                                      std::span<const Template> templates) {
  nlohmann::json features = nlohmann::json::array();
  for (const Feature& f : c.features) {
    const Template& t = templates[f.template_index];
    features.push_back(
        {{"template", f.template_name},
         {"kind", t.kind},
         {"structure", t.structure},
         {"x", f.pose.x()},
         {"y", f.pose.y()},
         {"yaw", f.pose.yaw()},
         {"score", f.score},
         {"regions", {f.first_region, f.second_region}},
         {"ends_m",
          {{f.first_end_m.x(), f.first_end_m.y()}, {f.second_end_m.x(), f.second_end_m.y()}}},
         {"orientation", f.orientation},
         {"log_likelihood", f.log_likelihood},
         {"refined",
          {{"status", ToString(f.refined.status)},
           {"ok", f.refined.ok()},
           {"x", f.refined.pose.x()},
           {"y", f.refined.pose.y()},
           {"yaw", f.refined.pose.yaw()},
           {"template_yaw", f.refined.template_yaw_rad},
           {"log_likelihood", f.refined.log_likelihood},
           {"edge_points", f.refined.edge_points},
           {"edge_rms_m", f.refined.edge_rms_m}}}});
  }
  nlohmann::json groups = nlohmann::json::array();
  for (const FeatureGroup& g : c.groups) {
    groups.push_back({{"template", g.template_name},
                      {"regions", {g.first_region, g.second_region}},
                      {"best_score", g.best_score},
                      {"features", g.members},
                      {"refined_feature", g.refined_member ? nlohmann::json(*g.refined_member)
                                                           : nlohmann::json(nullptr)}});
  }
  nlohmann::json tmpls = nlohmann::json::array();
  for (const Template& t : templates) {
    tmpls.push_back({{"name", t.name},
                     {"kind", t.kind},
                     {"structure", t.structure},
                     {"cells", t.size()},
                     {"cell_size_m", t.cell_m},
                     {"source", t.source}});
  }
  const SearchStats& s = c.stats;
  return {{"features", features},
          {"groups", groups},
          {"regions", terrain::RegionsToJson(regions)},
          {"links", terrain::LinksToJson(regions)},
          {"templates", tmpls},
          {"stats",
           {{"poses_total", s.poses_total},
            {"poses_evaluated", s.poses_evaluated},
            {"cells_evaluated", s.cells_evaluated},
            {"map_cells", s.map_cells},
            {"templates", s.templates},
            {"orientations", s.orientations},
            {"threads", s.threads},
            {"seconds", s.seconds},
            {"refined", s.refined},
            {"refine_seconds", s.refine_seconds}}}};
}

}  // namespace rampart::characterize
