/** @file
 * Pictures of a characterization in the style of the paper's Figure 4: the map, its regions, and
 * every feature's template cells in red with the cell of its first end in pink (which shows its
 * direction: for a ledge, the bottom).
 */
#pragma once

#include <filesystem>
#include <span>

#include "rampart/characterize/search.hpp"
#include "rampart/viz/region_render.hpp"

namespace rampart::viz {

inline constexpr Rgb kFeatureRed{220, 30, 30};
inline constexpr Rgb kFeaturePink{255, 130, 200};

/** Draws every feature of @p result over @p img (rendered with @p frame). */
void DrawFeatures(map::RgbImage& img, const MapFrame& frame,
                  std::span<const characterize::Template> templates,
                  const characterize::Characterization& result);

/** Renders the map, its regions and the features. */
map::RgbImage RenderCharacterization(const map::ElevationMap& map,
                                     const terrain::RegionMap& regions,
                                     std::span<const characterize::Template> templates,
                                     const characterize::Characterization& result,
                                     const MapRenderOptions& options = {});

/** Renders and writes a PNG atomically. */
void WriteCharacterizationPng(const std::filesystem::path& path, const map::ElevationMap& map,
                              const terrain::RegionMap& regions,
                              std::span<const characterize::Template> templates,
                              const characterize::Characterization& result,
                              const MapRenderOptions& options = {});

}  // namespace rampart::viz
