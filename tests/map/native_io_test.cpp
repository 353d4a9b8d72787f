#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/random.hpp"
#include "rampart/map/io.hpp"
#include "rampart/map/png.hpp"
#include "support/test_support.hpp"

namespace rampart::map {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const fs::path& yaml) {
  try {
    ReadNativeMap(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

ElevationMap SampleMap() {
  ElevationMap m(37, 23, 0.01, Position2(-3.8, -4.7));
  Rng rng(5);
  for (auto& h : m.heights()) {
    h = rng.Bernoulli(0.1) ? kUnknown : static_cast<float>(rng.Uniform(-0.5, 2.0));
  }
  m.at(0, 0) = -0.5f;  // the extremes of the range
  m.at(1, 0) = 2.0f;
  return m;
}

TEST(NativeMap, RoundTripsWithinHalfAQuantum) {
  const fs::path dir = testing::TempDir();
  const ElevationMap original = SampleMap();
  WriteNativeMap(dir / "office.yaml", original);
  EXPECT_TRUE(fs::exists(dir / "office.png"));
  const ElevationMap dut = ReadNativeMap(dir / "office.yaml");
  ASSERT_EQ(dut.size_x(), original.size_x());
  ASSERT_EQ(dut.size_y(), original.size_y());
  EXPECT_DOUBLE_EQ(dut.resolution(), 0.01);
  EXPECT_DOUBLE_EQ(dut.origin().x(), -3.8);
  EXPECT_DOUBLE_EQ(dut.origin().y(), -4.7);
  const double q = NativeQuantum(-0.5, 2.0);
  EXPECT_NEAR(q, 2.5 / 65534, 1e-12);
  for (std::size_t i = 0; i < dut.num_cells(); ++i) {
    const float a = original.heights()[i], b = dut.heights()[i];
    if (std::isnan(a)) {
      EXPECT_TRUE(std::isnan(b)) << i;
    } else {
      EXPECT_NEAR(b, a, q / 2 + 1e-6) << i;
    }
  }
}

TEST(NativeMap, ImageRowZeroIsTheLargestY) {
  const fs::path dir = testing::TempDir();
  ElevationMap m(2, 3, 0.1);
  m.Fill(0.0f);
  m.at(0, 2) = 1.0f;  // top-left of the picture
  WriteNativeMap(dir / "m.yaml", m);
  const Gray16Image png = ReadPngGray16(dir / "m.png");
  EXPECT_EQ(png.at(0, 0), 65535);
  EXPECT_EQ(png.at(0, 2), 1);
}

TEST(NativeMap, ReadsTheIssueExampleWithRosStyleOrigin) {
  const fs::path dir = testing::TempDir();
  Gray16Image png;
  png.width = 2;
  png.height = 1;
  png.pixels = {0, 65535};
  WritePngGray16(dir / "office.png", png);
  WriteFileAtomically(dir / "office.yaml",
                      "image: office.png\nresolution: 0.01\norigin: [-3.8, -4.7, 0.0]\n"
                      "height_min: -0.5\nheight_max: 2.0\n");
  const ElevationMap dut = ReadNativeMap(dir / "office.yaml");
  EXPECT_TRUE(std::isnan(dut.at(0, 0)));
  EXPECT_FLOAT_EQ(dut.at(1, 0), 2.0f);
}

class NativeMapBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir();
    ElevationMap m(4, 4, 0.1);
    m.Fill(0.5f);
    WriteNativeMap(dir_ / "good.yaml", m);
  }
  fs::path Yaml(const std::string& text) {
    const fs::path p = dir_ / "bad.yaml";
    WriteFileAtomically(p, text);
    return p;
  }
  fs::path dir_;
};

TEST_F(NativeMapBadInput, NamesAMissingField) {
  const fs::path p = Yaml("image: good.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\n");
  EXPECT_EQ(ErrorOf(p), p.string() + ":1:1: missing field 'height_max'");
}

TEST_F(NativeMapBadInput, NamesAWrongTypedFieldWithItsLine) {
  const fs::path p =
      Yaml("image: good.png\nresolution: fine\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_EQ(ErrorOf(p), p.string() + ":2:13: field 'resolution' must be a number, got 'fine'");
}

TEST_F(NativeMapBadInput, RejectsANonPositiveResolution) {
  const fs::path p =
      Yaml("image: good.png\nresolution: -0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_EQ(
      ErrorOf(p),
      p.string() + ":2:13: resolution must be a positive number of metres per cell, got -0.1");
  const fs::path z =
      Yaml("image: good.png\nresolution: 0\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_NE(ErrorOf(z).find("resolution must be a positive"), std::string::npos);
}

TEST_F(NativeMapBadInput, RejectsAnEmptyHeightRange) {
  const fs::path p =
      Yaml("image: good.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 1\nheight_max: 1\n");
  EXPECT_NE(ErrorOf(p).find("height_max (1) must be a number greater than height_min (1)"),
            std::string::npos);
}

TEST_F(NativeMapBadInput, RejectsARotatedOrigin) {
  const fs::path p =
      Yaml("image: good.png\nresolution: 0.1\norigin: [0, 0, 0.5]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_NE(ErrorOf(p).find("yaw must be 0"), std::string::npos);
}

TEST_F(NativeMapBadInput, NamesAMissingImage) {
  const fs::path p =
      Yaml("image: none.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_EQ(ErrorOf(p), (dir_ / "none.png").string() + ": no such file");
}

TEST_F(NativeMapBadInput, NamesATruncatedImage) {
  const std::string bytes = ReadFileToString(dir_ / "good.png");
  WriteFileAtomically(dir_ / "cut.png", bytes.substr(0, bytes.size() / 2));
  const fs::path p =
      Yaml("image: cut.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  const std::string e = ErrorOf(p);
  EXPECT_EQ(e.rfind((dir_ / "cut.png").string() + ": corrupt or truncated PNG", 0), 0u) << e;
}

TEST_F(NativeMapBadInput, RejectsAFileThatIsNotAPng) {
  WriteFileAtomically(dir_ / "text.png", "this is not an image at all");
  const fs::path p =
      Yaml("image: text.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_EQ(ErrorOf(p), (dir_ / "text.png").string() + ": not a PNG file (bad signature)");
}

TEST_F(NativeMapBadInput, RejectsAColourImage) {
  WritePngRgb(dir_ / "rgb.png", RgbImage(3, 3, 10, 20, 30));
  const fs::path p =
      Yaml("image: rgb.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_NE(ErrorOf(p).find("expected a greyscale PNG"), std::string::npos);
}

TEST_F(NativeMapBadInput, RejectsAHeaderClaimingAnAbsurdSize) {
  // a valid PNG whose IHDR claims 100000 x 100000 pixels (CRC fixed up so only the size is wrong)
  std::string bytes = ReadFileToString(dir_ / "good.png");
  auto put32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  };
  put32(16, 100000);
  put32(20, 100000);
  // CRC-32 over chunk type + data (bytes 12..28)
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 12; i < 29; ++i) {
    crc ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  put32(29, crc ^ 0xffffffffu);
  WriteFileAtomically(dir_ / "huge.png", bytes);
  const fs::path p =
      Yaml("image: huge.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  const std::string e = ErrorOf(p);
  EXPECT_EQ(e.rfind((dir_ / "huge.png").string() + ":", 0), 0u) << e;
  EXPECT_TRUE(e.find("too large") != std::string::npos || e.find("corrupt") != std::string::npos)
      << e;
}

TEST_F(NativeMapBadInput, RejectsAMapThatIsAllUnknown) {
  Gray16Image png;
  png.width = png.height = 3;
  png.pixels.assign(9, 0);
  WritePngGray16(dir_ / "empty.png", png);
  const fs::path p =
      Yaml("image: empty.png\nresolution: 0.1\norigin: [0, 0]\nheight_min: 0\nheight_max: 1\n");
  EXPECT_NE(ErrorOf(p).find("every cell of the map is unknown"), std::string::npos);
}

TEST_F(NativeMapBadInput, RejectsMalformedYaml) {
  const fs::path p = Yaml("image: [unclosed\n");
  const std::string e = ErrorOf(p);
  EXPECT_EQ(e.rfind(p.string() + ":", 0), 0u) << e;
  EXPECT_NE(e.find("invalid YAML"), std::string::npos) << e;
}

TEST(NativeMapWrite, RefusesHeightsOutsideAnExplicitRange) {
  const fs::path dir = testing::TempDir();
  ElevationMap m(2, 2, 0.1);
  m.Fill(3.0f);
  NativeWriteOptions o;
  o.height_min_m = 0.0;
  o.height_max_m = 2.0;
  EXPECT_THROW(WriteNativeMap(dir / "m.yaml", m, o), InputError);
  EXPECT_FALSE(fs::exists(dir / "m.yaml"));
  EXPECT_FALSE(fs::exists(dir / "m.png"));
}

// A PNG that is only a signature and an IHDR chunk claiming @p width x @p height pixels.
std::string PngHeader(std::uint32_t width, std::uint32_t height) {
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  // IHDR: width, height, bit depth 16, colour type 0 (grey), compression, filter, interlace
  auto crc32 = [](const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char c : bytes) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
  };
  const std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string("\x10\0\0\0\0", 5);
  // an empty IDAT ends png_read_info, which is where the reader checks the size
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + ihdr + be32(crc32(ihdr)) + be32(0) +
         "IDAT" + be32(crc32("IDAT"));
}

TEST(NativeMap, RefusesPngHeadersClaimingHugeImagesBeforeAllocating) {
  const fs::path dir = testing::TempDir();
  WriteFileAtomically(dir / "m.yaml",
                      "image: m.png\nresolution: 0.02\norigin: [0, 0]\nheight_min: 0\n"
                      "height_max: 1\n");
  // 10^12 pixels: beyond kMaxPngSide on each side (libpng's user limit)
  WriteFileAtomically(dir / "m.png", PngHeader(1'000'000, 1'000'000));
  EXPECT_EQ(ErrorOf(dir / "m.yaml"),
            (dir / "m.png").string() + ": corrupt or truncated PNG: Invalid IHDR data");
  // each side allowed, but 30000 x 30000 is more than kMaxPngPixels
  WriteFileAtomically(dir / "m.png", PngHeader(30'000, 30'000));
  EXPECT_EQ(ErrorOf(dir / "m.yaml"),
            (dir / "m.png").string() + ": image of 30000 x 30000 pixels is too large");
}

}  // namespace
}  // namespace rampart::map
