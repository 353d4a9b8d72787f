/** @file
 * Rendering an ElevationMap as a picture: heights on a colour ramp with hillshading, unknown cells
 * as a grey checker, a legend of the ramp in metres and a scale bar. North (+y) is up.
 */
#pragma once

#include <filesystem>
#include <optional>

#include "rampart/map/elevation_map.hpp"
#include "rampart/map/png.hpp"

namespace rampart::viz {

struct MapRenderOptions {
  /** Pixels per map cell; by default chosen so the map is about 1000 pixels on its long side. */
  std::optional<int> pixels_per_cell;
  /** Range of the colour ramp; by default the map's known height range. */
  std::optional<double> height_min_m, height_max_m;
  bool hillshade = true;
  bool legend = true;     ///< the ramp with its heights, to the right of the map
  bool scale_bar = true;  ///< a bar of a round length under the map
};

/** Where the map lies in a rendered picture, so callers can draw over it (regions, features,
 * paths). */
struct MapFrame {
  int x0 = 0, y0 = 0;  ///< pixel of the map's upper-left corner (min x, max y)
  int pixels_per_cell = 1;
  int size_x = 0, size_y = 0;
  double resolution_m = 1;
  Position2 origin{0, 0};
  /** Pixel (column, row) of a world position. */
  Eigen::Vector2d ToPixel(const Position2& p) const {
    const double s = pixels_per_cell / resolution_m;
    return {x0 + (p.x() - origin.x()) * s, y0 + (size_y * resolution_m - (p.y() - origin.y())) * s};
  }
};

/**
 * Renders @p map. @p frame, when given, receives where the map lies in the picture.
 * @throws InputError if the map is empty or has no known cell and no explicit height range.
 */
map::RgbImage RenderElevationMap(const map::ElevationMap& map, const MapRenderOptions& options = {},
                                 MapFrame* frame = nullptr);

/** Renders and writes a PNG atomically. */
void WriteElevationPng(const std::filesystem::path& path, const map::ElevationMap& map,
                       const MapRenderOptions& options = {});

}  // namespace rampart::viz
