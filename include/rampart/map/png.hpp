/** @file
 * PNG images in and out (libpng): 16-bit grey for height images, 8-bit RGB for renders.
 *
 * Readers check the header before allocating: an image wider or taller than kMaxPngSide pixels, or
 * with more than kMaxPngPixels pixels, is rejected as corrupt rather than allocated.
 */
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace rampart::map {

inline constexpr int kMaxPngSide = 1 << 15;
inline constexpr std::int64_t kMaxPngPixels = std::int64_t{1} << 28;

/** Row 0 is the top of the image. */
struct Gray16Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> pixels;  ///< row-major, width * height
  std::uint16_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  std::uint16_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/** Row 0 is the top of the image. */
struct RgbImage {
  RgbImage() = default;
  RgbImage(int w, int h, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0);
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes a pixel
  std::uint8_t* at(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
  void Set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = at(x, y);
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
};

/**
 * Reads a greyscale PNG as 16-bit values (8-bit images are scaled by 257 so 255 -> 65535).
 * @throws InputError naming the file if it is missing, not a PNG, truncated, not greyscale, or
 * absurdly large.
 */
Gray16Image ReadPngGray16(const std::filesystem::path& path);
/** Reads any PNG as 8-bit RGB (grey is replicated, alpha dropped, 16-bit reduced). */
RgbImage ReadPngRgb(const std::filesystem::path& path);

/** Writes atomically. @throws InputError if the file cannot be written. */
void WritePngGray16(const std::filesystem::path& path, const Gray16Image& image);
void WritePngRgb(const std::filesystem::path& path, const RgbImage& image);

}  // namespace rampart::map
