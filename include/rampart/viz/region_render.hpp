/** @file
 * Pictures of traversable regions (terrain::RegionMap) over a rendered elevation map: each region
 * tinted with its own colour and labelled with its id at its centroid; cells of no region keep the
 * map colours.
 */
#pragma once

#include <filesystem>

#include "rampart/terrain/regions.hpp"
#include "rampart/viz/canvas.hpp"
#include "rampart/viz/map_render.hpp"

namespace rampart::viz {

/** A distinct colour for region @p id (a fixed palette, cycled). */
Rgb RegionColor(std::int32_t id);

/** Tints the cells of every region in @p img (rendered with @p frame) and writes the ids.
 * @pre @p regions has the size of the map @p frame was rendered from. */
void DrawRegions(map::RgbImage& img, const MapFrame& frame, const terrain::RegionMap& regions);

/** Writes each region's id at its centroid (DrawRegions does too; call again after drawing over
 * it). */
void DrawRegionLabels(map::RgbImage& img, const MapFrame& frame, const terrain::RegionMap& regions);

/** Renders @p map and draws its regions. */
map::RgbImage RenderRegions(const map::ElevationMap& map, const terrain::RegionMap& regions,
                            const MapRenderOptions& options = {}, MapFrame* frame = nullptr);

/** Renders and writes a PNG atomically. */
void WriteRegionsPng(const std::filesystem::path& path, const map::ElevationMap& map,
                     const terrain::RegionMap& regions, const MapRenderOptions& options = {});

}  // namespace rampart::viz
