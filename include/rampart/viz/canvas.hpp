/** @file
 * Drawing primitives on an RGB image (rampart::map::RgbImage; row 0 at the top): rectangles, lines,
 * 5 x 7 bitmap text, and the colour ramp used for heights.
 */
#pragma once

#include <cstdint>
#include <string_view>

#include "rampart/map/png.hpp"

namespace rampart::viz {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
/** Unknown cells: a mid grey checker so they cannot be mistaken for any height. */
inline constexpr Rgb kUnknownLight{200, 200, 200};
inline constexpr Rgb kUnknownDark{150, 150, 150};

void FillRect(map::RgbImage& img, int x, int y, int w, int h, Rgb c);
void DrawRect(map::RgbImage& img, int x, int y, int w, int h, Rgb c);
/** Bresenham line, @p thickness pixels wide. */
void DrawLine(map::RgbImage& img, int x0, int y0, int x1, int y1, Rgb c, int thickness = 1);
/** Blends @p c over the pixel with opacity @p alpha in [0, 1]. */
void BlendPixel(map::RgbImage& img, int x, int y, Rgb c, double alpha);

/** Text with its top-left corner at (x, y); each glyph is 6 * scale pixels wide, 7 * scale tall. */
void DrawText(map::RgbImage& img, int x, int y, std::string_view text, Rgb color, int scale = 1);
int TextWidth(std::string_view text, int scale = 1);

/** Perceptually ordered colour ramp (viridis-like, dark blue to yellow) at t in [0, 1]. */
Rgb HeightColor(double t);

}  // namespace rampart::viz
