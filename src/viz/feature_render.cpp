#include "rampart/viz/feature_render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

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

std::vector<std::size_t> FeaturesToDraw(std::span<const characterize::Template> templates,
                                        const characterize::Characterization& result) {
  std::vector<std::size_t> out;
  for (const characterize::FeatureGroup& g : result.groups) {
    const characterize::Template& t = templates[g.template_index];
    const double spacing = std::min(t.nx, t.ny) * t.cell_m;
    std::vector<Position2> kept;
    for (std::size_t i : g.members) {  // best first
      const Position2 c = result.features[i].pose.translation();
      bool near = false;
      for (const Position2& k : kept) near |= (c - k).norm() < spacing;
      if (near) continue;
      kept.push_back(c);
      out.push_back(i);
    }
  }
  return out;
}

void DrawFeatures(map::RgbImage& img, const MapFrame& f,
                  std::span<const characterize::Template> templates,
                  const characterize::Characterization& result) {
  const std::vector<std::size_t> chosen = FeaturesToDraw(templates, result);
  // red cells first, then every first end in pink on top so the directions stay visible
  for (std::size_t i : chosen) {
    const characterize::Feature& feature = result.features[i];
    const characterize::Template& t = templates[feature.template_index];
    for (const Position2& c : characterize::FeatureCellCenters(t, feature)) {
      FillConvex(img, CellCorners(f, c, feature.template_yaw_rad, t.cell_m), kFeatureRed, 0.45);
    }
  }
  for (std::size_t i : chosen) {
    const characterize::Feature& feature = result.features[i];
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
  DrawRegionLabels(img, frame, r);  // on top of the features
  return img;
}

void WriteCharacterizationPng(const std::filesystem::path& path, const map::ElevationMap& m,
                              const terrain::RegionMap& r,
                              std::span<const characterize::Template> templates,
                              const characterize::Characterization& result,
                              const MapRenderOptions& o) {
  map::WritePngRgb(path, RenderCharacterization(m, r, templates, result, o));
}

namespace {

// The relative height a function prefers, or NaN for a flat (don't care) function.
double PreferredHeight(const characterize::Likelihood& l) {
  using characterize::LikelihoodType;
  switch (l.type) {
    case LikelihoodType::kGaussian:
      return l.a;
    case LikelihoodType::kBand:
      return (l.a + l.b) / 2;
    case LikelihoodType::kRising:
      return l.a + 4 * l.w;
    case LikelihoodType::kFalling:
      return l.a - 4 * l.w;
    case LikelihoodType::kConstant:
      return std::nan("");
  }
  return std::nan("");
}

std::string Describe(const characterize::Likelihood& l) {
  using characterize::LikelihoodType;
  switch (l.type) {
    case LikelihoodType::kGaussian:
      return fmt::format("gaussian mean {:+.3f} sigma {:.3f} m", l.a, l.w);
    case LikelihoodType::kBand:
      return fmt::format("band {:+.3f} .. {:+.3f} m, width {:.3f}", l.a, l.b, l.w);
    case LikelihoodType::kRising:
      return fmt::format("rising above {:+.3f} m, width {:.3f}", l.a, l.w);
    case LikelihoodType::kFalling:
      return fmt::format("falling below {:+.3f} m, width {:.3f}", l.a, l.w);
    case LikelihoodType::kConstant:
      return fmt::format("constant {:.2f}", l.a);
  }
  return "";
}

}  // namespace

map::RgbImage RenderTemplate(const characterize::Template& t, int ppc) {
  // legend entries, one per symbol in order of first appearance
  std::vector<std::pair<char, const characterize::Likelihood*>> legend;
  double lo = 0, hi = 0;
  for (int k = 0; k < t.size(); ++k) {
    bool seen = false;
    for (const auto& e : legend) seen |= e.first == t.symbols[k];
    if (!seen) legend.emplace_back(t.symbols[k], &t.cells[k]);
    const double h = PreferredHeight(t.cells[k]);
    if (std::isfinite(h)) {
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  if (hi - lo < 1e-6) hi = lo + 0.1;
  const int margin = 16, title = 34;
  std::vector<std::string> lines;
  for (const auto& [sym, l] : legend) {
    lines.push_back(fmt::format("{}: {}, unknown {:.2f}", sym, Describe(*l), l->unknown));
  }
  lines.push_back("black: reference   pink: first end   red: second end");
  int text_w = 0;
  for (const auto& s : lines) text_w = std::max(text_w, TextWidth(s, 1));
  const int grid_w = t.nx * ppc, grid_h = t.ny * ppc;
  const int width = std::max(grid_w, text_w) + 2 * margin;
  const int height = title + grid_h + margin + 12 * static_cast<int>(lines.size()) + margin;
  map::RgbImage img(width, height, 255, 255, 255);
  DrawText(img, margin, 8,
           fmt::format("{} ({}, for {}): {} x {} cells of {:g} mm", t.name, t.kind, t.structure,
                       t.nx, t.ny, t.cell_m * 1000),
           kBlack, 1);
  DrawText(img, margin, 20, "first line of the grid at the top; body x to the right", kBlack, 1);
  const auto cell_px = [&](int i, int j) {
    return std::pair<int, int>{margin + i * ppc, title + (t.ny - 1 - j) * ppc};
  };
  for (int j = 0; j < t.ny; ++j) {
    for (int i = 0; i < t.nx; ++i) {
      const int k = j * t.nx + i;
      const auto [x, y] = cell_px(i, j);
      const double h = PreferredHeight(t.cells[k]);
      const Rgb c = std::isfinite(h) ? HeightColor((h - lo) / (hi - lo)) : Rgb{190, 190, 190};
      FillRect(img, x, y, ppc, ppc, c);
      DrawRect(img, x, y, ppc, ppc, kWhite);
      const std::string sym(1, t.symbols[k]);
      FillRect(img, x + ppc / 2 - 7, y + ppc / 2 - 9, 14, 18, kWhite);
      DrawText(img, x + ppc / 2 - 5, y + ppc / 2 - 7, sym, kBlack, 2);
    }
  }
  const auto outline = [&](const map::Index& ij, Rgb c, int inset) {
    const auto [x, y] = cell_px(ij.x(), ij.y());
    for (int d = 0; d < 3; ++d)
      DrawRect(img, x + inset + d, y + inset + d, ppc - 2 * (inset + d), ppc - 2 * (inset + d), c);
  };
  outline(t.first_end, kFeaturePink, 0);
  outline(t.second_end, kFeatureRed, 0);
  outline(t.reference, kBlack, 4);
  const auto [ax, ay] = cell_px(t.first_end.x(), t.first_end.y());
  const auto [bx, by] = cell_px(t.second_end.x(), t.second_end.y());
  DrawLine(img, ax + ppc / 2, ay + ppc - 6, bx + ppc / 2, by + ppc - 6, kBlack, 2);
  DrawLine(img, bx + ppc / 2, by + ppc - 6, bx + ppc / 2 - 8, by + ppc - 11, kBlack, 2);
  DrawLine(img, bx + ppc / 2, by + ppc - 6, bx + ppc / 2 - 8, by + ppc - 1, kBlack, 2);
  int y = title + grid_h + margin;
  for (const auto& s : lines) {
    DrawText(img, margin, y, s, kBlack, 1);
    y += 12;
  }
  return img;
}

void WriteTemplatePng(const std::filesystem::path& path, const characterize::Template& t) {
  map::WritePngRgb(path, RenderTemplate(t));
}

}  // namespace rampart::viz
