// rampart map info | convert | render
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/map/io.hpp"
#include "rampart/viz/map_render.hpp"

namespace rampart::cli {

namespace {

struct MapArgs {
  std::string input, output;
  std::optional<double> resolution, z_min, z_max;
  bool level_floor = false;
  bool keep_ceiling = false;
  std::string rule = "lowest-cluster";
  int min_points = 3;
  std::optional<int> pixels_per_cell;
  bool no_legend = false;
  bool json = false;
};

void AddLoadFlags(CLI::App* cmd, MapArgs* a) {
  cmd->add_option(
      "--resolution", a->resolution,
      "Cell side of the map in metres (point clouds: default 0.02; OctoMaps: the leaf size)");
  cmd->add_option("--z-min", a->z_min, "Drop points/voxels below this height, metres");
  cmd->add_option("--z-max", a->z_max,
                  "Drop points/voxels above this height (ceiling cut), metres; OctoMaps without "
                  "it: the ceiling is detected and cut (docs/maps.md)");
  cmd->add_flag("--keep-ceiling", a->keep_ceiling,
                "OctoMaps: keep every voxel (no ceiling detection, no cut)");
  cmd->add_flag(
      "--level-floor", a->level_floor,
      "Point clouds: fit the dominant floor plane (RANSAC) and make it z = 0 first; use for "
      "camera-frame clouds");
  cmd->add_option(
         "--cell-height", a->rule,
         "Point clouds: height of a cell from its points, 'lowest-cluster' (top of the lowest "
         "dense cluster, ignores overhangs) or 'highest'")
      ->check(CLI::IsMember({"lowest-cluster", "highest"}));
  cmd->add_option("--min-points", a->min_points,
                  "Point clouds: cells with fewer points stay unknown")
      ->check(CLI::PositiveNumber);
}

map::LoadOptions ToLoadOptions(const MapArgs& a) {
  map::LoadOptions o;
  o.resolution_m = a.resolution;
  o.z_min_m = a.z_min;
  o.z_max_m = a.z_max;
  RAMPART_THROW_IF(a.keep_ceiling && a.z_max, SourceLocation{"--keep-ceiling"},
                   "contradicts --z-max (a cut): give one of them");
  o.cut_ceiling = !a.keep_ceiling && !a.z_max;
  o.level_floor = a.level_floor;
  o.rule =
      a.rule == "highest" ? map::CellHeightRule::kHighest : map::CellHeightRule::kLowestClusterTop;
  o.min_points_per_cell = a.min_points;
  return o;
}

int Info(const MapArgs& a) {
  const map::ElevationMap m = map::LoadMap(a.input, ToLoadOptions(a));
  const map::HeightStats s = m.Stats();
  if (a.json) {
    const nlohmann::ordered_json j = {{"file", a.input},
                                      {"size", {m.size_x(), m.size_y()}},
                                      {"resolution_m", m.resolution()},
                                      {"origin_m", {m.origin().x(), m.origin().y()}},
                                      {"extent_m", {m.length().x(), m.length().y()}},
                                      {"height_min_m", s.min_m},
                                      {"height_max_m", s.max_m},
                                      {"unknown_fraction", s.unknown_fraction()},
                                      {"layers", m.LayerNames()}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }
  std::printf("file:        %s\n", a.input.c_str());
  std::printf("size:        %d x %d cells\n", m.size_x(), m.size_y());
  std::printf("resolution:  %g m\n", m.resolution());
  std::printf("extent:      x %.3f .. %.3f m, y %.3f .. %.3f m (%.2f x %.2f m)\n", m.origin().x(),
              m.max_corner().x(), m.origin().y(), m.max_corner().y(), m.length().x(),
              m.length().y());
  std::printf("heights:     %.3f .. %.3f m\n", s.min_m, s.max_m);
  std::printf("unknown:     %.1f %% of cells\n", 100.0 * s.unknown_fraction());
  const auto layers = m.LayerNames();
  if (!layers.empty())
    std::printf("layers:      %s\n", fmt::format("{}", fmt::join(layers, ", ")).c_str());
  return 0;
}

int Convert(const MapArgs& a) {
  const std::string ext = LowerExtension(a.output);
  RAMPART_THROW_IF(
      ext != "yaml" && ext != "yml", SourceLocation{a.output},
      "the output must be a native map .yaml (a .png of the same name is written beside "
      "it), got '.{}'",
      ext);
  const auto t0 = std::chrono::steady_clock::now();
  const map::ElevationMap m = map::LoadMap(a.input, ToLoadOptions(a));
  const map::HeightStats s = m.Stats();
  RAMPART_THROW_IF(s.known == 0, SourceLocation{a.input}, "the converted map is all unknown");
  map::WriteNativeMap(a.output, m);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("wrote %s: %d x %d cells at %g m, heights %.3f .. %.3f m, %.1f %% unknown (%.2f s)\n",
              a.output.c_str(), m.size_x(), m.size_y(), m.resolution(), s.min_m, s.max_m,
              100.0 * s.unknown_fraction(), secs);
  return 0;
}

int Render(const MapArgs& a) {
  RAMPART_THROW_IF(LowerExtension(a.output) != "png", SourceLocation{a.output},
                   "the output must be a .png");
  if (LowerExtension(a.input) == "yaml" || LowerExtension(a.input) == "yml") {
    // the native map's own height image is <stem>.png beside it: never draw over it
    const std::filesystem::path own = std::filesystem::path(a.input).replace_extension(".png");
    std::error_code ec;
    RAMPART_THROW_IF(std::filesystem::equivalent(own, a.output, ec), SourceLocation{a.output},
                     "is the height image of {}; choose another output name", a.input);
  }
  const map::ElevationMap m = map::LoadMap(a.input, ToLoadOptions(a));
  viz::MapRenderOptions o;
  o.pixels_per_cell = a.pixels_per_cell;
  o.legend = !a.no_legend;
  viz::WriteElevationPng(a.output, m, o);
  std::printf("wrote %s (%d x %d cells)\n", a.output.c_str(), m.size_x(), m.size_y());
  return 0;
}

}  // namespace

void AddMapCommands(CLI::App& app, Action* action) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* map = app.add_subcommand("map", "Elevation maps: inspect, convert from scans, render");
  map->require_subcommand(1);

  CLI::App* info = map->add_subcommand("info",
                                       "Print a map's size, resolution, extent, height range and "
                                       "unknown fraction");
  info->add_option("FILE", args->input, "Map file (.yaml, .pcd, .ply, .bt, .ot)")->required();
  info->add_flag("--json", args->json, "Print one JSON object instead of text");
  AddLoadFlags(info, args.get());
  info->callback([=] { *action = [=] { return Info(*args); }; });

  CLI::App* convert = map->add_subcommand(
      "convert",
      "Convert a point cloud, OctoMap or native map into a native map (YAML + 16-bit PNG)");
  convert->add_option("IN", args->input, "Input (.pcd, .ply, .bt, .ot, .yaml)")->required();
  convert->add_option("OUT", args->output, "Output .yaml; the .png is written beside it")
      ->required();
  AddLoadFlags(convert, args.get());
  convert->callback([=] { *action = [=] { return Convert(*args); }; });

  CLI::App* render = map->add_subcommand(
      "render",
      "Render a map to a PNG: colour ramp with hillshading, legend, scale bar; unknown cells "
      "as a grey checker");
  render->add_option("MAP", args->input, "Map file (any format map info reads)")->required();
  render->add_option("OUT", args->output, "Output .png")->required();
  render
      ->add_option("--pixels-per-cell", args->pixels_per_cell,
                   "Picture scale (default: about 1000 pixels on the long side)")
      ->check(CLI::Range(1, 64));
  render->add_flag("--no-legend", args->no_legend, "Leave out the colour legend");
  AddLoadFlags(render, args.get());
  render->callback([=] { *action = [=] { return Render(*args); }; });
}

}  // namespace rampart::cli
