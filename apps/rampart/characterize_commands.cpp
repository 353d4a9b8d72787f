// rampart regions | characterize (paper §III-A)
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rampart/characterize/report.hpp"
#include "rampart/characterize/search.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/terrain/regions.hpp"
#include "rampart/terrain/report.hpp"
#include "rampart/viz/feature_render.hpp"
#include "rampart/viz/region_render.hpp"

namespace rampart::cli {

namespace {

struct CharArgs {
  std::string map;
  std::optional<std::string> json, png;
  std::optional<double> resolution, z_min, z_max;
  // robot capability
  std::optional<double> max_step, max_slope_deg, footprint, min_area;
  // search
  std::vector<std::string> templates;
  double alpha = 0.95;
  int orientations = 36;
  int stride = 1;
  int threads = 2;
  bool reference = false;
  std::string refine = "groups";
};

void AddMapFlags(CLI::App* cmd, CharArgs* a) {
  cmd->add_option("MAP", a->map, "Map file (.yaml, .pcd, .ply, .bt, .ot)")->required();
  cmd->add_option("--resolution", a->resolution,
                  "Cell side in metres when converting a point cloud or OctoMap");
  cmd->add_option("--z-min", a->z_min, "Drop points/voxels below this height, metres");
  cmd->add_option("--z-max", a->z_max,
                  "Drop points/voxels above this height (ceiling cut), metres");
  cmd->add_option("--max-step", a->max_step,
                  "Highest step the robot drives over, metres (default 0.025)");
  cmd->add_option("--max-slope", a->max_slope_deg,
                  "Steepest slope the robot drives up, degrees (default 20)");
  cmd->add_option("--footprint-radius", a->footprint,
                  "Free radius the robot's centre needs, metres (default 0.04)");
  cmd->add_option("--min-area", a->min_area, "Smallest region kept, m^2 (default 0.01)");
}

void RequireExtension(const std::optional<std::string>& path, const char* ext, const char* flag) {
  if (!path) return;
  RAMPART_THROW_IF(LowerExtension(*path) != ext, SourceLocation{*path}, "{} must name a .{} file",
                   flag, ext);
}

map::ElevationMap Load(const CharArgs& a) {
  map::LoadOptions o;
  o.resolution_m = a.resolution;
  o.z_min_m = a.z_min;
  o.z_max_m = a.z_max;
  return map::LoadMap(a.map, o);
}

terrain::RobotCapability Capability(const CharArgs& a) {
  terrain::RobotCapability c;
  if (a.max_step) c.max_step_m = *a.max_step;
  if (a.max_slope_deg) c.max_slope_rad = *a.max_slope_deg * kPi / 180.0;
  if (a.footprint) c.footprint_radius_m = *a.footprint;
  if (a.min_area) c.min_region_area_m2 = *a.min_area;
  c.Validate();
  return c;
}

void PrintRegions(const terrain::RegionMap& r) {
  std::printf("%zu traversable region%s\n", r.regions.size(), r.regions.size() == 1 ? "" : "s");
  for (const terrain::Region& g : r.regions) {
    std::printf("  region %3d: %8.3f m2 at height %6.3f m, centre (%.2f, %.2f)\n", g.id, g.area_m2,
                g.height_m, g.centroid_m.x(), g.centroid_m.y());
  }
  for (const terrain::RegionLink& l : r.links) {
    std::printf("  link %d - %d: %.2f m apart, step %+.3f m\n", l.first, l.second, l.distance_m,
                l.step_m);
  }
}

int Regions(const CharArgs& a) {
  RequireExtension(a.json, "json", "--json");
  RequireExtension(a.png, "png", "--png");
  const map::ElevationMap m = Load(a);
  const terrain::RegionMap r = terrain::SegmentRegions(m, Capability(a));
  if (r.regions.empty()) spdlog::warn("{}: no traversable region", a.map);
  PrintRegions(r);
  if (a.json) {
    const nlohmann::json j = {{"map", a.map},
                              {"capability", terrain::CapabilityToJson(r.capability)},
                              {"regions", terrain::RegionsToJson(r)},
                              {"links", terrain::LinksToJson(r)}};
    WriteFileAtomically(*a.json, j.dump(2) + "\n");
  }
  if (a.png) viz::WriteRegionsPng(*a.png, m, r);
  return 0;
}

int Characterize(const CharArgs& a) {
  RequireExtension(a.json, "json", "--json");
  RequireExtension(a.png, "png", "--png");
  std::vector<std::filesystem::path> paths(a.templates.begin(), a.templates.end());
  const std::vector<characterize::Template> templates =
      paths.empty() ? characterize::LoadShippedTemplates() : characterize::LoadTemplates(paths);
  characterize::SearchOptions o;
  o.alpha = a.alpha;
  o.orientations = a.orientations;
  o.position_stride = a.stride;
  o.threads = a.threads;
  o.refine = a.refine == "off"   ? characterize::RefineMode::kOff
             : a.refine == "all" ? characterize::RefineMode::kAll
                                 : characterize::RefineMode::kGroups;
  o.Validate();
  const map::ElevationMap m = Load(a);
  const terrain::RegionMap r = terrain::SegmentRegions(m, Capability(a));
  const characterize::Characterization c =
      a.reference ? characterize::CharacterizeReference(m, r, templates, o)
                  : characterize::Characterize(m, r, templates, o);
  std::printf("%zu regions, %zu features in %zu groups (%zu templates, %d orientations, %.3f s)\n",
              r.regions.size(), c.features.size(), c.groups.size(), templates.size(),
              o.orientations, c.stats.seconds);
  if (o.refine != characterize::RefineMode::kOff) {
    std::printf("refinement: %llu features refined in %.3f s\n",
                static_cast<unsigned long long>(c.stats.refined), c.stats.refine_seconds);
  }
  for (const characterize::FeatureGroup& g : c.groups) {
    const characterize::Feature& best = c.features[g.members.front()];
    std::printf("  %-12s regions %d -> %d: %zu features, best %.3f at (%.3f, %.3f) yaw %.0f deg\n",
                g.template_name.c_str(), g.first_region, g.second_region, g.members.size(),
                g.best_score, best.pose.x(), best.pose.y(), best.pose.yaw() * 180.0 / kPi);
    if (g.refined_member) {
      const characterize::RefinedPose& p = c.features[*g.refined_member].refined;
      std::printf(
          "  %-12s   refined (feature %zu): (%.4f, %.4f) yaw %.2f deg, %d edge points, "
          "rms %.1f mm\n",
          "", *g.refined_member, p.pose.x(), p.pose.y(), p.pose.yaw() * 180.0 / kPi, p.edge_points,
          p.edge_rms_m * 1000);
    } else if (o.refine != characterize::RefineMode::kOff) {
      std::printf("  %-12s   not refined: %s\n", "", characterize::ToString(best.refined.status));
    }
  }
  if (a.json) {
    nlohmann::json j = characterize::CharacterizationToJson(c, r, templates);
    j["map"] = a.map;
    j["capability"] = terrain::CapabilityToJson(r.capability);
    j["alpha"] = o.alpha;
    WriteFileAtomically(*a.json, j.dump(2) + "\n");
  }
  if (a.png) viz::WriteCharacterizationPng(*a.png, m, r, templates, c);
  return 0;
}

int Templates(const CharArgs& a) {
  std::vector<std::filesystem::path> paths(a.templates.begin(), a.templates.end());
  const std::vector<characterize::Template> templates =
      paths.empty() ? characterize::LoadShippedTemplates() : characterize::LoadTemplates(paths);
  for (const characterize::Template& t : templates) {
    std::printf("%-12s %-6s for %-12s %2d x %d cells of %3.0f mm  %s\n", t.name.c_str(),
                t.kind.c_str(), t.structure.c_str(), t.nx, t.ny, t.cell_m * 1000, t.source.c_str());
    if (a.png) viz::WriteTemplatePng(std::filesystem::path(*a.png) / (t.name + ".png"), t);
  }
  return 0;
}

}  // namespace

void AddCharacterizeCommands(CLI::App& app, Action* action) {
  auto args = std::make_shared<CharArgs>();

  CLI::App* regions = app.add_subcommand(
      "regions", "Segment a map into the regions the robot drives on without help (paper §III-A)");
  AddMapFlags(regions, args.get());
  regions->add_option("--json", args->json, "Write the regions and their adjacency as JSON");
  regions->add_option("--png", args->png, "Write a picture of the regions");
  regions->callback([=] { *action = [=] { return Regions(*args); }; });

  CLI::App* ch = app.add_subcommand(
      "characterize",
      "Find where a structure would link two regions: ledges and gaps (paper §III-A)");
  AddMapFlags(ch, args.get());
  ch->add_option("--templates", args->templates,
                 "Template files or directories (default: the shipped set, data/templates)");
  ch->add_option("--alpha", args->alpha, "Accept when P > alpha^M (default 0.95)");
  ch->add_option("--orientations", args->orientations, "Orientations on [0, 360) (default 36)");
  ch->add_option("--stride", args->stride, "Candidate positions every N map cells (default 1)");
  ch->add_option("--threads", args->threads, "Worker threads (default 2)");
  ch->add_flag("--reference", args->reference,
               "Use the plain reference loop instead of the fast search (same result, slower)");
  ch->add_option("--refine", args->refine,
                 "Sub-cell pose refinement: off, groups (a representative per group), all "
                 "(every feature) (default groups)")
      ->check(CLI::IsMember({"off", "groups", "all"}));
  ch->add_option("--json", args->json, "Write features, groups, regions and statistics as JSON");
  ch->add_option("--png", args->png, "Write a picture: regions, features red, first ends pink");
  ch->callback([=] { *action = [=] { return Characterize(*args); }; });

  CLI::App* tl =
      app.add_subcommand("templates", "List feature templates; draw them with --png-dir");
  tl->add_option("TEMPLATES", args->templates,
                 "Template files or directories (default: the shipped set)");
  tl->add_option("--png-dir", args->png, "Write <name>.png, a picture of each template, here");
  tl->callback([=] { *action = [=] { return Templates(*args); }; });
}

}  // namespace rampart::cli
