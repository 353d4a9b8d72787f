#include "rampart/viz/map_render.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rampart/common/error.hpp"
#include "rampart/viz/canvas.hpp"

namespace rampart::viz {

namespace {

constexpr int kMargin = 12;
constexpr int kLegendWidth = 110;
constexpr int kBottomBand = 44;

// A "round" length (1, 2 or 5 times a power of ten) close to @p target_m.
double RoundLength(double target_m) {
  const double p = std::pow(10.0, std::floor(std::log10(target_m)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= target_m) return m * p;
  }
  return p;
}

std::string FormatLength(double m) {
  if (m >= 1.0) return fmt::format("{:g} m", m);
  if (m >= 0.01) return fmt::format("{:g} cm", m * 100);
  return fmt::format("{:g} mm", m * 1000);
}

}  // namespace

map::RgbImage RenderElevationMap(const map::ElevationMap& m, const MapRenderOptions& o,
                                 MapFrame* frame_out) {
  RAMPART_THROW_IF(m.num_cells() == 0, SourceLocation{"map"}, "cannot render an empty map");
  const map::HeightStats stats = m.Stats();
  RAMPART_THROW_IF(stats.known == 0 && !(o.height_min_m && o.height_max_m), SourceLocation{"map"},
                   "every cell is unknown: nothing to render");
  double hmin = o.height_min_m.value_or(stats.min_m);
  double hmax = o.height_max_m.value_or(stats.max_m);
  if (!(hmax > hmin)) hmax = hmin + 1e-3;

  const int longest = std::max(m.size_x(), m.size_y());
  const int ppc = o.pixels_per_cell.value_or(std::clamp(1000 / std::max(1, longest), 1, 32));
  RAMPART_THROW_IF(ppc < 1 || ppc > 64, SourceLocation{"pixels per cell"},
                   "must be in 1..64, got {}", ppc);
  const int map_w = m.size_x() * ppc, map_h = m.size_y() * ppc;
  const int width = kMargin + map_w + kMargin + (o.legend ? kLegendWidth : 0);
  const int height =
      kMargin + std::max(map_h, o.legend ? 160 : 0) + (o.scale_bar ? kBottomBand : kMargin);
  map::RgbImage img(width, height, 255, 255, 255);

  MapFrame frame;
  frame.x0 = kMargin;
  frame.y0 = kMargin;
  frame.pixels_per_cell = ppc;
  frame.size_x = m.size_x();
  frame.size_y = m.size_y();
  frame.resolution_m = m.resolution();
  frame.origin = m.origin();

  // cells: ramp colour, shaded by the slope towards a light from the upper left
  const double res = m.resolution();
  for (int iy = 0; iy < m.size_y(); ++iy) {
    for (int ix = 0; ix < m.size_x(); ++ix) {
      const float h = m.at(ix, iy);
      const int px = frame.x0 + ix * ppc;
      const int py = frame.y0 + (m.size_y() - 1 - iy) * ppc;
      if (!std::isfinite(h)) {
        // checker of 4-pixel squares (or one per cell when cells are larger)
        const int sq = std::max(4, ppc);
        for (int y = 0; y < ppc; ++y) {
          for (int x = 0; x < ppc; ++x) {
            const bool dark = (((px + x) / sq) + ((py + y) / sq)) % 2 == 0;
            const Rgb c = dark ? kUnknownDark : kUnknownLight;
            img.Set(px + x, py + y, c.r, c.g, c.b);
          }
        }
        continue;
      }
      Rgb c = HeightColor((h - hmin) / (hmax - hmin));
      if (o.hillshade) {
        auto at = [&](int x, int y) {
          if (x < 0 || y < 0 || x >= m.size_x() || y >= m.size_y()) return h;
          const float v = m.at(x, y);
          return std::isfinite(v) ? v : h;
        };
        const double gx = (at(ix + 1, iy) - at(ix - 1, iy)) / (2 * res);
        const double gy = (at(ix, iy + 1) - at(ix, iy - 1)) / (2 * res);
        // light from the north-west, 45 degrees up
        const double n_dot_l = (gx * 0.5 - gy * 0.5 + 0.7071) / std::sqrt(1 + gx * gx + gy * gy);
        const double shade = std::clamp(0.55 + 0.45 * n_dot_l / 0.7071, 0.35, 1.15);
        c.r = static_cast<std::uint8_t>(std::clamp(c.r * shade, 0.0, 255.0));
        c.g = static_cast<std::uint8_t>(std::clamp(c.g * shade, 0.0, 255.0));
        c.b = static_cast<std::uint8_t>(std::clamp(c.b * shade, 0.0, 255.0));
      }
      FillRect(img, px, py, ppc, ppc, c);
    }
  }
  DrawRect(img, frame.x0 - 1, frame.y0 - 1, map_w + 2, map_h + 2, kBlack);

  if (o.legend) {
    const int lx = kMargin + map_w + kMargin;
    const int top = kMargin + 12, bar_h = std::max(120, std::min(map_h - 40, 400));
    DrawText(img, lx, kMargin, "height", kBlack);
    for (int y = 0; y < bar_h; ++y) {
      const Rgb c = HeightColor(1.0 - static_cast<double>(y) / (bar_h - 1));
      FillRect(img, lx, top + y, 16, 1, c);
    }
    DrawRect(img, lx - 1, top - 1, 18, bar_h + 2, kBlack);
    for (int k = 0; k <= 4; ++k) {
      const double t = k / 4.0;
      const int y = top + static_cast<int>(std::lround((1 - t) * (bar_h - 1)));
      FillRect(img, lx + 16, y, 4, 1, kBlack);
      DrawText(img, lx + 23, y - 3, fmt::format("{:.2f} m", hmin + t * (hmax - hmin)), kBlack);
    }
    const int uy = top + bar_h + 10;
    for (int y = 0; y < 12; ++y) {
      for (int x = 0; x < 16; ++x) {
        const Rgb c = ((x / 4 + y / 4) % 2 == 0) ? kUnknownDark : kUnknownLight;
        img.Set(lx + x, uy + y, c.r, c.g, c.b);
      }
    }
    DrawRect(img, lx - 1, uy - 1, 18, 14, kBlack);
    DrawText(img, lx + 23, uy + 2, "unknown", kBlack);
  }

  if (o.scale_bar) {
    const double map_w_m = m.size_x() * res;
    const double bar_m = RoundLength(map_w_m / 4);
    const int bar_px = std::max(1, static_cast<int>(std::lround(bar_m / res * ppc)));
    const int by = kMargin + map_h + 14;
    FillRect(img, kMargin, by, bar_px, 5, kBlack);
    FillRect(img, kMargin, by - 4, 2, 13, kBlack);
    FillRect(img, kMargin + bar_px - 2, by - 4, 2, 13, kBlack);
    DrawText(img, kMargin + bar_px + 8, by - 1, FormatLength(bar_m), kBlack);
    const std::string info =
        fmt::format("{} x {} cells, {:g} cm", m.size_x(), m.size_y(), res * 100);
    const int ix = std::max(kMargin + bar_px + 80, kMargin + map_w - TextWidth(info));
    DrawText(img, ix, by - 1, info, kBlack);
  }
  if (frame_out) *frame_out = frame;
  return img;
}

void WriteElevationPng(const std::filesystem::path& path, const map::ElevationMap& map,
                       const MapRenderOptions& options) {
  map::WritePngRgb(path, RenderElevationMap(map, options));
}

}  // namespace rampart::viz
