// The PCL adapter's reading of PCD and PLY files, and the header checks that keep PCL's readers
// from crashing on bad files (each case below was a crash found by fuzz/map_pcd_fuzz.cpp or
// map_ply_fuzz.cpp).
#include "rampart/map/pcl_adapter.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "map/cloud_header_internal.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "support/test_support.hpp"

namespace rampart::map {
namespace {

namespace fs = std::filesystem;

const char* kPcdHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT "
    "1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n";

TEST(PclAdapter, ReadsAnAsciiPcd) {
  const fs::path p = testing::TempDir() / "tri.pcd";
  WriteFileAtomically(p, std::string(kPcdHeader) + "DATA ascii\n0 0 0\n1 0 0\n0 1 0.5\n");
  const PointCloud dut = ReadPointCloud(p);
  ASSERT_EQ(dut.size(), 3u);
  EXPECT_FLOAT_EQ(dut[2].z(), 0.5f);
}

TEST(PclAdapter, ReadsAnAsciiPly) {
  const fs::path p = testing::TempDir() / "tri.ply";
  WriteFileAtomically(
      p,
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0.5\n");
  const PointCloud dut = ReadPointCloud(p);
  ASSERT_EQ(dut.size(), 3u);
  EXPECT_FLOAT_EQ(dut[1].x(), 1.0f);
}

TEST(PclAdapter, NamesTheFileOfABadCloud) {
  const fs::path p = testing::TempDir() / "empty.pcd";
  WriteFileAtomically(p, "");
  try {
    ReadPointCloud(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ": empty file");
  }
}

TEST(CloudHeader, RejectsWhatCrashedPcl) {
  using internal::CheckPcdHeader;
  EXPECT_EQ(CheckPcdHeader(""), "empty file");
  EXPECT_EQ(CheckPcdHeader(" \n" + std::string(kPcdHeader) + "DATA ascii\n0 0 0\n1 0 0\n0 1 0\n"),
            "blank or indented line in the header");
  EXPECT_EQ(CheckPcdHeader("\v\n" + std::string(kPcdHeader)),
            "blank or indented line in the header");
  EXPECT_EQ(CheckPcdHeader(std::string(kPcdHeader) + "DATA ascii\n0 0 0\n1 0 0\n0 1\n"),
            "point 3 has 2 values, the header promises 3");
  EXPECT_EQ(CheckPcdHeader(std::string(kPcdHeader) + "DATA ascii\n0 0 0\n1 0 0\n"),
            "truncated: 2 points, the header promises 3");
  EXPECT_EQ(CheckPcdHeader(std::string(kPcdHeader) + "DATA binary\n" + std::string(20, '\0')),
            "truncated: 20 bytes of binary data, the header promises 36");
  EXPECT_EQ(CheckPcdHeader("VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\n"
                           "POINTS 1\nDATA ascii\n0 0 0\n"),
            "FIELDS, SIZE, TYPE and COUNT do not list the same number of fields");
  EXPECT_EQ(CheckPcdHeader(std::string(kPcdHeader) + "DATA ascii\n0 0 0\n1 0 0\n0 1 I\n"),
            "point 3 has a value 'I' that is not a number");
  EXPECT_EQ(CheckPcdHeader(std::string(kPcdHeader) + "DATA ascii\n0 0 0\n1 0 0\n0 1 0.5\n"), "");
}

TEST(CloudHeader, ChecksPlyHeaders) {
  using internal::CheckPlyHeader;
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  EXPECT_EQ(CheckPlyHeader(head + std::string(24, '\0')), "");
  EXPECT_EQ(CheckPlyHeader(head + std::string(10, '\0')),
            "truncated: 10 bytes of binary data, the header promises at least 24");
  EXPECT_EQ(CheckPlyHeader("plyyply\n&"), "not a PLY file (expected 'ply' on the first line)");
  EXPECT_EQ(
      CheckPlyHeader("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
      "the vertices have no x, y, z properties");
  EXPECT_EQ(CheckPlyHeader("ply\nformat ascii 1.0\nelement vertex 1\n"),
            "the header has no end_header line");
}

TEST(CloudHeader, RefusesAPlyHeaderLineThatBeginsWithWhiteSpace) {
  // tests/data/map: a fuzzer's input whose header holds "\vobj_info": PCL's PLY parser finds the
  // keyword obj_info, splits the line at spaces and tabs and asserts that the first piece is
  // "obj_info" (an abort)
  const fs::path file = testing::SourceDir() / "tests/data/map/ply-obj-info-vertical-tab.ply";
  try {
    ReadPointCloud(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ": a header line begins with white space: '\v'");
  }
  const std::string body =
      "format ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2 3\n";
  EXPECT_EQ(internal::CheckPlyHeader("ply\n obj_info a\n" + body),
            "a header line begins with white space: ' obj_info a'");
  EXPECT_EQ(internal::CheckPlyHeader("ply\n\vobj_info a\n" + body),
            "a header line begins with white space: '\vobj_info a'");
  EXPECT_EQ(internal::CheckPlyHeader("ply\nobj_info a\n" + body), "");
}

TEST(CloudHeader, RefusesSizeClaimsBeforePclAllocates) {
  using internal::CheckPcdHeader;
  const std::string fields =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nVIEWPOINT 0 0 0 1 0 0 0\n";
  // 10^12 points in a header of 150 bytes
  EXPECT_EQ(CheckPcdHeader(fields + "WIDTH 1000000\nHEIGHT 1000000\nPOINTS 1000000000000\nDATA "
                                    "binary\n"),
            "1000000000000 points is more than this reader accepts");
  // binary_compressed: 10^8 points (1.2 GB unpacked) from 16 bytes of "compressed" data
  auto compressed = [&](std::uint32_t packed, std::uint32_t unpacked, std::size_t present) {
    std::string body(8, '\0');
    std::memcpy(body.data(), &packed, 4);
    std::memcpy(body.data() + 4, &unpacked, 4);
    return fields + "WIDTH 100000000\nHEIGHT 1\nPOINTS 100000000\nDATA binary_compressed\n" + body +
           std::string(present, '\0');
  };
  EXPECT_EQ(CheckPcdHeader(compressed(16, 1'200'000'000, 16)),
            "16 bytes of compressed data cannot unpack to 1200000000 bytes (LZF expands at most 88 "
            "times)");
  // a claim LZF could meet passes the header check (the data itself is PCL's to unpack)
  EXPECT_EQ(CheckPcdHeader(compressed(13'636'364, 1'200'000'000, 13'636'364)), "");
}

}  // namespace
}  // namespace rampart::map
