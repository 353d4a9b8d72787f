#include "rampart/viz/region_render.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <vector>

#include "rampart/common/error.hpp"

namespace rampart::viz {

Rgb RegionColor(std::int32_t id) {
  static constexpr Rgb kPalette[] = {
      {31, 119, 180}, {255, 127, 14}, {44, 160, 44},   {148, 103, 189}, {140, 86, 75},
      {23, 190, 207}, {188, 189, 34}, {127, 127, 127}, {0, 90, 50},     {90, 0, 140}};
  constexpr int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((id % n) + n) % n];
}

void DrawRegions(map::RgbImage& img, const MapFrame& f, const terrain::RegionMap& r) {
  RAMPART_DEMAND(r.size_x == f.size_x && r.size_y == f.size_y, "regions {}x{} for a frame {}x{}",
                 r.size_x, r.size_y, f.size_x, f.size_y);
  const int ppc = f.pixels_per_cell;
  for (int iy = 0; iy < r.size_y; ++iy) {
    for (int ix = 0; ix < r.size_x; ++ix) {
      const std::int32_t id = r.RegionAt(ix, iy);
      if (id == terrain::kNoRegion) continue;
      const Rgb c = RegionColor(id);
      const int px = f.x0 + ix * ppc, py = f.y0 + (r.size_y - 1 - iy) * ppc;
      for (int y = 0; y < ppc; ++y) {
        for (int x = 0; x < ppc; ++x) BlendPixel(img, px + x, py + y, c, 0.45);
      }
    }
  }
  DrawRegionLabels(img, f, r);
}

void DrawRegionLabels(map::RgbImage& img, const MapFrame& f, const terrain::RegionMap& r) {
  // each label on a cell of its region: the centroid, or the region's cell nearest to it (a floor
  // around a table has its centroid on the table)
  std::vector<Position2> at(r.regions.size());
  std::vector<double> best(r.regions.size(), std::numeric_limits<double>::infinity());
  for (int iy = 0; iy < r.size_y; ++iy) {
    for (int ix = 0; ix < r.size_x; ++ix) {
      const std::int32_t id = r.RegionAt(ix, iy);
      if (id == terrain::kNoRegion) continue;
      const Position2 c = r.origin_m + Position2(ix + 0.5, iy + 0.5) * r.resolution_m;
      const double d = (c - r.regions[id].centroid_m).squaredNorm();
      if (d < best[id]) {
        best[id] = d;
        at[id] = c;
      }
    }
  }
  for (const terrain::Region& region : r.regions) {
    const Eigen::Vector2d p = f.ToPixel(at[region.id]);
    const std::string label = fmt::format("{}", region.id);
    const int w = TextWidth(label, 2);
    const int x = static_cast<int>(std::lround(p.x())) - w / 2;
    const int y = static_cast<int>(std::lround(p.y())) - 7;
    FillRect(img, x - 2, y - 2, w + 3, 14 + 4, kWhite);
    DrawText(img, x, y, label, kBlack, 2);
  }
}

map::RgbImage RenderRegions(const map::ElevationMap& m, const terrain::RegionMap& r,
                            const MapRenderOptions& o, MapFrame* frame_out) {
  MapFrame frame;
  map::RgbImage img = RenderElevationMap(m, o, &frame);
  DrawRegions(img, frame, r);
  if (frame_out) *frame_out = frame;
  return img;
}

void WriteRegionsPng(const std::filesystem::path& path, const map::ElevationMap& m,
                     const terrain::RegionMap& r, const MapRenderOptions& o) {
  map::WritePngRgb(path, RenderRegions(m, r, o));
}

}  // namespace rampart::viz
