#include "rampart/map/png.hpp"

#include <png.h>

#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"

namespace rampart::map {

RgbImage::RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  }
}

namespace {

// libpng reports errors through a callback that must not return; we longjmp back to the setjmp in
// the reading function, which holds only trivially-destructible state between setjmp and the read
// calls.
struct ErrorState {
  char message[256] = {0};
};

void OnPngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", msg);
  png_longjmp(png, 1);
}
void OnPngWarning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

enum class Want { kGray16, kRgb8 };

// Decodes into `out16` or `out8`, already sized by the caller's lambda once the header is known.
// Returns an empty string on success, the problem otherwise.
std::string Decode(std::FILE* fp, Want want, int* width, int* height,
                   std::vector<std::uint16_t>* out16, std::vector<std::uint8_t>* out8) {
  png_byte sig[8];
  if (std::fread(sig, 1, 8, fp) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    return "not a PNG file (bad signature)";
  }
  ErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError, OnPngWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  std::vector<png_bytep>* rows = new std::vector<png_bytep>();  // freed on both paths below
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    delete rows;
    return std::string("corrupt or truncated PNG: ") + state.message;
  }
  png_init_io(png, fp);
  png_set_sig_bytes(png, 8);
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (static_cast<std::int64_t>(w) * h > kMaxPngPixels) {
    png_destroy_read_struct(&png, &info, nullptr);
    delete rows;
    return "image of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is too large";
  }
  if (want == Want::kGray16) {
    if (color != PNG_COLOR_TYPE_GRAY && color != PNG_COLOR_TYPE_GRAY_ALPHA) {
      png_destroy_read_struct(&png, &info, nullptr);
      delete rows;
      return "expected a greyscale PNG (a height image), got a colour image";
    }
    if (color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_strip_alpha(png);
    if (depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (depth <= 8) png_set_expand_16(png);
    if constexpr (std::endian::native == std::endian::little)
      png_set_swap(png);  // PNG is big-endian
  } else {
    if (depth == 16) png_set_strip_16(png);
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) {
      if (depth < 8) png_set_expand_gray_1_2_4_to_8(png);
      png_set_gray_to_rgb(png);
    }
    if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  }
  png_read_update_info(png, info);
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  rows->resize(h);
  if (want == Want::kGray16) {
    out16->assign(static_cast<std::size_t>(w) * h, 0);
    for (png_uint_32 y = 0; y < h; ++y) {
      (*rows)[y] = reinterpret_cast<png_bytep>(out16->data() + static_cast<std::size_t>(y) * w);
    }
  } else {
    out8->assign(static_cast<std::size_t>(w) * h * 3, 0);
    for (png_uint_32 y = 0; y < h; ++y)
      (*rows)[y] = out8->data() + static_cast<std::size_t>(y) * w * 3;
  }
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  delete rows;
  return {};
}

FilePtr OpenForReading(const std::filesystem::path& path) {
  RequireRegularFile(path);
  FilePtr fp(std::fopen(path.c_str(), "rb"));
  RAMPART_THROW_IF(!fp, SourceLocation{path.string()}, "cannot open: {}", std::strerror(errno));
  return fp;
}

std::string Encode(std::FILE* fp, int width, int height, int bit_depth, int color_type,
                   const std::uint8_t* data, std::size_t row_bytes, bool swap16) {
  ErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError, OnPngWarning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return std::string("PNG encoding failed: ") + state.message;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  if (swap16 && std::endian::native == std::endian::little) png_set_swap(png);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(data + static_cast<std::size_t>(y) * row_bytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

void WritePng(const std::filesystem::path& path, int width, int height, int bit_depth,
              int color_type, const std::uint8_t* data, std::size_t row_bytes, bool swap16) {
  RAMPART_THROW_IF(width <= 0 || height <= 0, SourceLocation{path.string()},
                   "cannot write an empty {} x {} image", width, height);
  AtomicFile file(path);
  {
    FilePtr fp(std::fopen(file.temp_path().c_str(), "wb"));
    RAMPART_THROW_IF(!fp, SourceLocation{path.string()}, "cannot open for writing: {}",
                     std::strerror(errno));
    const std::string problem =
        Encode(fp.get(), width, height, bit_depth, color_type, data, row_bytes, swap16);
    RAMPART_THROW_IF(!problem.empty(), SourceLocation{path.string()}, "{}", problem);
    RAMPART_THROW_IF(std::fflush(fp.get()) != 0, SourceLocation{path.string()}, "write failed: {}",
                     std::strerror(errno));
  }
  file.Commit();
}

}  // namespace

Gray16Image ReadPngGray16(const std::filesystem::path& path) {
  FilePtr fp = OpenForReading(path);
  Gray16Image img;
  const std::string problem =
      Decode(fp.get(), Want::kGray16, &img.width, &img.height, &img.pixels, nullptr);
  RAMPART_THROW_IF(!problem.empty(), SourceLocation{path.string()}, "{}", problem);
  return img;
}

RgbImage ReadPngRgb(const std::filesystem::path& path) {
  FilePtr fp = OpenForReading(path);
  RgbImage img;
  const std::string problem =
      Decode(fp.get(), Want::kRgb8, &img.width, &img.height, nullptr, &img.rgb);
  RAMPART_THROW_IF(!problem.empty(), SourceLocation{path.string()}, "{}", problem);
  return img;
}

void WritePngGray16(const std::filesystem::path& path, const Gray16Image& image) {
  RAMPART_DEMAND(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height);
  WritePng(path, image.width, image.height, 16, PNG_COLOR_TYPE_GRAY,
           reinterpret_cast<const std::uint8_t*>(image.pixels.data()),
           static_cast<std::size_t>(image.width) * 2, /*swap16=*/true);
}

void WritePngRgb(const std::filesystem::path& path, const RgbImage& image) {
  RAMPART_DEMAND(image.rgb.size() == static_cast<std::size_t>(image.width) * image.height * 3);
  WritePng(path, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, image.rgb.data(),
           static_cast<std::size_t>(image.width) * 3, /*swap16=*/false);
}

}  // namespace rampart::map
