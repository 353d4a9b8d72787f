#include "rampart/viz/canvas.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace rampart::viz {

void FillRect(map::RgbImage& img, int x, int y, int w, int h, Rgb c) {
  const int x1 = std::min(img.width, x + w), y1 = std::min(img.height, y + h);
  for (int yy = std::max(0, y); yy < y1; ++yy) {
    for (int xx = std::max(0, x); xx < x1; ++xx) img.Set(xx, yy, c.r, c.g, c.b);
  }
}

void DrawRect(map::RgbImage& img, int x, int y, int w, int h, Rgb c) {
  FillRect(img, x, y, w, 1, c);
  FillRect(img, x, y + h - 1, w, 1, c);
  FillRect(img, x, y, 1, h, c);
  FillRect(img, x + w - 1, y, 1, h, c);
}

void DrawLine(map::RgbImage& img, int x0, int y0, int x1, int y1, Rgb c, int thickness) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  const int half = thickness / 2;
  for (;;) {
    FillRect(img, x0 - half, y0 - half, thickness, thickness, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

void BlendPixel(map::RgbImage& img, int x, int y, Rgb c, double alpha) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.at(x, y);
  const double a = std::clamp(alpha, 0.0, 1.0);
  p[0] = static_cast<std::uint8_t>(std::lround(p[0] * (1 - a) + c.r * a));
  p[1] = static_cast<std::uint8_t>(std::lround(p[1] * (1 - a) + c.g * a));
  p[2] = static_cast<std::uint8_t>(std::lround(p[2] * (1 - a) + c.b * a));
}

Rgb HeightColor(double t) {
  // viridis, sampled at 9 stops and interpolated linearly
  static constexpr std::array<std::array<double, 3>, 9> kStops{{{68, 1, 84},
                                                                {71, 44, 122},
                                                                {59, 81, 139},
                                                                {44, 113, 142},
                                                                {33, 144, 141},
                                                                {39, 173, 129},
                                                                {92, 200, 99},
                                                                {170, 220, 50},
                                                                {253, 231, 37}}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(i);
  Rgb c;
  c.r = static_cast<std::uint8_t>(std::lround(kStops[i][0] * (1 - f) + kStops[i + 1][0] * f));
  c.g = static_cast<std::uint8_t>(std::lround(kStops[i][1] * (1 - f) + kStops[i + 1][1] * f));
  c.b = static_cast<std::uint8_t>(std::lround(kStops[i][2] * (1 - f) + kStops[i + 1][2] * f));
  return c;
}

}  // namespace rampart::viz
