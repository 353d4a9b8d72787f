// `rampart map …` as a user runs it: outputs, exit codes, messages, and no partial files on
// failure.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rampart/common/file.hpp"
#include "rampart/config.hpp"
#include "rampart/map/io.hpp"
#include "rampart/map/png.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

fs::path Real(const std::string& name) { return testing::SourceDir() / "data" / "real" / name; }

bool DirHoldsOnly(const fs::path& dir, std::size_t n) {
  return static_cast<std::size_t>(
             std::distance(fs::directory_iterator(dir), fs::directory_iterator())) == n;
}

TEST(MapCli, HelpExplainsEveryCommand) {
  const auto r = RunCli({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("map"), std::string::npos);
  const auto c = RunCli({"map", "convert", "--help"});
  EXPECT_EQ(c.exit_code, 0);
  for (const char* flag :
       {"--resolution", "--z-min", "--z-max", "--level-floor", "--cell-height"}) {
    EXPECT_NE(c.out.find(flag), std::string::npos) << flag;
  }
}

#if RAMPART_WITH_OCTOMAP
TEST(MapCli, ConvertWithNoFlagsCutsTheOfficeCeilingAndSaysWhere) {
  const fs::path dir = testing::TempDir();
  const auto cut =
      RunCli({"map", "convert", Real("freiburg1_360.bt").string(), (dir / "office.yaml").string()});
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  EXPECT_NE(cut.err.find("ceiling detected at 2.80 to 3.00 m"), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("voxels above z = 2.05 m left out"), std::string::npos) << cut.err;
  EXPECT_LE(map::ReadNativeMap(dir / "office.yaml").Stats().max_m, 2.1f);

  const auto keep = RunCli({"map", "convert", Real("freiburg1_360.bt").string(),
                            (dir / "whole.yaml").string(), "--keep-ceiling"});
  ASSERT_EQ(keep.exit_code, 0) << keep.err;
  EXPECT_EQ(keep.err.find("ceiling"), std::string::npos) << "no detection asked: " << keep.err;
  EXPECT_GT(map::ReadNativeMap(dir / "whole.yaml").Stats().max_m, 2.9f);

  // an explicit cut: no detection either
  const auto z = RunCli({"map", "convert", Real("freiburg1_360.bt").string(),
                         (dir / "z.yaml").string(), "--z-max", "1.5"});
  ASSERT_EQ(z.exit_code, 0) << z.err;
  EXPECT_EQ(z.err.find("ceiling"), std::string::npos) << z.err;

  const auto both = RunCli({"map", "convert", Real("freiburg1_360.bt").string(),
                            (dir / "both.yaml").string(), "--keep-ceiling", "--z-max", "2"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--keep-ceiling"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(dir / "both.yaml"));
}

TEST(MapCli, ConvertsTheOfficeOctoMapAndRendersIt) {
  const fs::path dir = testing::TempDir();
  const auto conv = RunCli({"map", "convert", Real("freiburg1_360.bt").string(),
                            (dir / "office.yaml").string(), "--z-max", "2.0"});
  ASSERT_EQ(conv.exit_code, 0) << conv.err;
  EXPECT_NE(conv.out.find("wrote"), std::string::npos);
  const map::ElevationMap m = map::ReadNativeMap(dir / "office.yaml");
  EXPECT_LE(m.Stats().max_m, 2.05f);

  const auto info = RunCli({"map", "info", (dir / "office.yaml").string(), "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_DOUBLE_EQ(j.at("resolution_m").get<double>(), 0.02);
  EXPECT_EQ(j.at("size")[0].get<int>(), m.size_x());
  EXPECT_LE(j.at("height_max_m").get<double>(), 2.05);

  const auto render =
      RunCli({"map", "render", (dir / "office.yaml").string(), (dir / "pic.png").string()});
  ASSERT_EQ(render.exit_code, 0) << render.err;
  const map::RgbImage pic = map::ReadPngRgb(dir / "pic.png");
  EXPECT_GT(pic.width, m.size_x());
  EXPECT_GT(pic.height, m.size_y());
}
#endif

TEST(MapCli, MissingFileIsExitTwoWithOneClearLine) {
  const fs::path dir = testing::TempDir();
  const auto r = RunCli({"map", "convert", "/nonexistent/scan.pcd", (dir / "o.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rampart: error: /nonexistent/scan.pcd: no such file\n");
  EXPECT_TRUE(DirHoldsOnly(dir, 0));
}

TEST(MapCli, WrongExtensionIsNamed) {
  const fs::path dir = testing::TempDir();
  WriteFileAtomically(dir / "scan.xyz", "1 2 3\n");
  const auto r = RunCli({"map", "info", (dir / "scan.xyz").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unsupported map format '.xyz'"), std::string::npos) << r.err;
}

TEST(MapCli, CorruptInputsLeaveNoOutputBehind) {
  const fs::path dir = testing::TempDir();
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // a truncated OctoMap, PCD, PLY and PNG map
  const std::string bt = ReadFileToString(Real("freiburg1_360.bt"));
  WriteFileAtomically(dir / "cut.bt", bt.substr(0, bt.size() / 3));
  const std::string pcd = ReadFileToString(Real("room_scan1.pcd"));
  WriteFileAtomically(dir / "cut.pcd", pcd.substr(0, pcd.size() / 2));
  WriteFileAtomically(dir / "bad.ply",
                      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n1 2 3\n4 5\n");
  WriteFileAtomically(dir / "garbage.bt",
                      "# Octomap OcTree binary file\nid OcTree\nsize 99\nres 0.1\n"
                      "data\n\x01\x02\x03");
  // a valid tree of one occupied leaf 32 768 cells a side: a grid beyond map::kMaxOctoMapCells
  WriteFileAtomically(dir / "coarse.bt",
                      std::string("# Octomap OcTree binary file\nid OcTree\nsize 2\nres 0.1\n"
                                  "data\n\x02\x00",
                                  61));
  for (const char* name : {"cut.bt", "cut.pcd", "bad.ply", "garbage.bt", "coarse.bt"}) {
    const auto r = RunCli({"map", "convert", (dir / name).string(), (out / "m.yaml").string()});
    const bool needs_adapter = std::string(name).find(".bt") != std::string::npos
                                   ? !RAMPART_WITH_OCTOMAP
                                   : !RAMPART_WITH_PCL;
    if (needs_adapter) continue;
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("rampart: error: " + (dir / name).string() + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(DirHoldsOnly(out, 0)) << name;
  }
}

#if RAMPART_WITH_PCL
TEST(MapCli, ACloudTooWideForItsResolutionIsRefusedBeforeTheGridIsMade) {
  const fs::path dir = testing::TempDir();
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // three points on the floor and one stray point 2 km away: 100 001 x 100 001 cells at 2 cm
  WriteFileAtomically(dir / "far.pcd",
                      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\n"
                      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0 0 0\n"
                      "0.01 0 0\n0 0.01 0\n2000 2000 0\n");
  const auto r = RunCli({"map", "convert", (dir / "far.pcd").string(), (out / "m.yaml").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "rampart: error: " + (dir / "far.pcd").string() +
                       ": the points span 2000 x 2000 m, a grid of 100001 x 100001 cells at 0.02 "
                       "m: more than the 16777216 cells a point cloud is gridded into "
                       "(map::kMaxCloudGridCells); a coarser --resolution or a --z-min/--z-max "
                       "crop makes it smaller\n");
  EXPECT_TRUE(DirHoldsOnly(out, 0));
  // at 1 m the same cloud is a grid of 2001 x 2001 cells
  const auto coarse = RunCli({"map", "convert", (dir / "far.pcd").string(),
                              (out / "m.yaml").string(), "--resolution", "1"});
  EXPECT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_EQ(map::ReadNativeMap(out / "m.yaml").size_x(), 2001);
}
#endif

TEST(MapCli, BadFlagsAreExitTwo) {
  const fs::path dir = testing::TempDir();
  EXPECT_EQ(RunCli({"map", "convert", Real("room_scan1.pcd").string(), (dir / "m.yaml").string(),
                    "--resolution", "-1"})
                .exit_code,
            2);
  EXPECT_EQ(RunCli({"map", "convert", Real("room_scan1.pcd").string(), (dir / "m.yaml").string(),
                    "--cell-height", "median"})
                .exit_code,
            2);
  EXPECT_EQ(RunCli({"map", "frobnicate"}).exit_code, 2);
  EXPECT_EQ(RunCli({"map", "render", Real("room_scan1.pcd").string(), (dir / "m.jpg").string()})
                .exit_code,
            2);
  EXPECT_TRUE(DirHoldsOnly(dir, 0));
}

TEST(MapCli, ANativeMapRejectsCloudOptions) {
  const fs::path dir = testing::TempDir();
  map::ElevationMap m(3, 3, 0.1);
  m.Fill(0.0f);
  map::WriteNativeMap(dir / "m.yaml", m);
  const auto r = RunCli({"map", "info", (dir / "m.yaml").string(), "--level-floor"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not to a native .yaml map"), std::string::npos) << r.err;
}

TEST(MapCli, RefusesToRenderOverTheMapsOwnHeightImage) {
  const fs::path dir = testing::TempDir();
  map::ElevationMap m(3, 3, 0.1);
  m.Fill(0.0f);
  map::WriteNativeMap(dir / "m.yaml", m);
  const std::string before = ReadFileToString(dir / "m.png");
  const auto r = RunCli({"map", "render", (dir / "m.yaml").string(), (dir / "m.png").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(ReadFileToString(dir / "m.png"), before);
}

}  // namespace
}  // namespace rampart
