/** @file
 * Pictures of a characterization in the style of the paper's Figure 4: the map, its regions, and
 * every feature's template cells in red with the cell of its first end in pink (which shows its
 * direction: for a ledge, the bottom).
 */
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "rampart/characterize/search.hpp"
#include "rampart/viz/region_render.hpp"

namespace rampart::viz {

inline constexpr Rgb kFeatureRed{220, 30, 30};
inline constexpr Rgb kFeaturePink{255, 130, 200};

/**
 * The features worth drawing: per group, best first, each feature whose centre is at least the
 * template's width (its shorter side) from every one already chosen — the paper's figure shows a
 * few features along an edge, not the hundreds of overlapping poses the exhaustive search accepts
 * there.
 */
std::vector<std::size_t> FeaturesToDraw(std::span<const characterize::Template> templates,
                                        const characterize::Characterization& result);

/** Draws the features FeaturesToDraw picks over @p img (rendered with @p frame): template cells in
 * red, the first end's cell in pink. */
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

/**
 * A picture of a template for documentation: one square per cell coloured by the height its
 * function prefers (grey: don't care), its symbol, the reference cell outlined in black, the first
 * end in pink and the second in red, an arrow from first to second end, and a legend of the
 * functions.
 */
map::RgbImage RenderTemplate(const characterize::Template& tmpl, int pixels_per_cell = 40);

/** Renders and writes a PNG atomically. */
void WriteTemplatePng(const std::filesystem::path& path, const characterize::Template& tmpl);

}  // namespace rampart::viz
