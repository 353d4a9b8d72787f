#include "rampart/viz/feature_render.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rampart::viz {

namespace {

// Fills the convex polygon @p v (pixel coordinates) by testing pixel centres against its edges.
void FillConvex(map::RgbImage& img, const std::array<Eigen::Vector2d, 4>& v, Rgb c, double alpha) {
  double x0 = v[0].x(), x1 = v[0].x(), y0 = v[0].y(), y1 = v[0].y();
  for (const auto& p : v) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  const int px0 = std::max(0, static_cast<int>(std::floor(x0)));
  const int px1 = std::min(img.width - 1, static_cast<int>(std::ceil(x1)));
  const int py0 = std::max(0, static_cast<int>(std::floor(y0)));
  const int py1 = std::min(img.height - 1, static_cast<int>(std::ceil(y1)));
  for (int y = py0; y <= py1; ++y) {
    for (int x = px0; x <= px1; ++x) {
      const Eigen::Vector2d q(x + 0.5, y + 0.5);
      bool pos = false, neg = false;
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector2d e = v[(i + 1) % 4] - v[i];
        const Eigen::Vector2d d = q - v[i];
        const double cross = e.x() * d.y() - e.y() * d.x();
        pos |= cross > 0;
        neg |= cross < 0;
      }
      if (!(pos && neg)) BlendPixel(img, x, y, c, alpha);
    }
  }
}

// The four pixel corners of the template cell centred at @p center_m, rotated by @p yaw.
std::array<Eigen::Vector2d, 4> CellCorners(const MapFrame& f, const Position2& center_m, double yaw,
                                           double cell_m) {
  const Pose2 pose(center_m, yaw);
  const double h = cell_m / 2;
  return {f.ToPixel(pose * Position2(-h, -h)), f.ToPixel(pose * Position2(h, -h)),
          f.ToPixel(pose * Position2(h, h)), f.ToPixel(pose * Position2(-h, h))};
}

}  // namespace

void DrawFeatures(map::RgbImage& img, const MapFrame& f,
                  std::span<const characterize::Template> templates,
                  const characterize::Characterization& result) {
  // red cells first, then every first end in pink on top so the directions stay visible
  for (const characterize::Feature& feature : result.features) {
    const characterize::Template& t = templates[feature.template_index];
    for (const Position2& c : characterize::FeatureCellCenters(t, feature)) {
      FillConvex(img, CellCorners(f, c, feature.template_yaw_rad, t.cell_m), kFeatureRed, 0.6);
    }
  }
  for (const characterize::Feature& feature : result.features) {
    const characterize::Template& t = templates[feature.template_index];
    const std::vector<Position2> cells = characterize::FeatureCellCenters(t, feature);
    FillConvex(img,
               CellCorners(f, cells[t.CellIndex(t.first_end)], feature.template_yaw_rad, t.cell_m),
               kFeaturePink, 1.0);
  }
}

map::RgbImage RenderCharacterization(const map::ElevationMap& m, const terrain::RegionMap& r,
                                     std::span<const characterize::Template> templates,
                                     const characterize::Characterization& result,
                                     const MapRenderOptions& o) {
  MapFrame frame;
  map::RgbImage img = RenderElevationMap(m, o, &frame);
  DrawRegions(img, frame, r);
  DrawFeatures(img, frame, templates, result);
  return img;
}

void WriteCharacterizationPng(const std::filesystem::path& path, const map::ElevationMap& m,
                              const terrain::RegionMap& r,
                              std::span<const characterize::Template> templates,
                              const characterize::Characterization& result,
                              const MapRenderOptions& o) {
  map::WritePngRgb(path, RenderCharacterization(m, r, templates, result, o));
}

}  // namespace rampart::viz
