// `rampart sim …` as a user runs it: outputs, exit codes, one-line errors with file and line, and
// no partial outputs.
#include <gtest/gtest.h>

#include <fstream>

#include "rampart/map/io.hpp"
#include "rampart/map/png.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

fs::path Scenario(const std::string& name) {
  return testing::SourceDir() / "data" / "scenarios" / name;
}

TEST(SimCli, RendersTheFrontCameraAndFindsThePinkLabel) {
  const fs::path out = testing::TempDir() / "front.png", depth = testing::TempDir() / "depth.png";
  const auto r = RunCli({"sim", "render", Scenario("experiment1.yaml").string(), out.string(),
                         "--depth", depth.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 pink blob(s)"), std::string::npos) << r.out;
  const map::RgbImage img = map::ReadPngRgb(out);
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_EQ(map::ReadPngGray16(depth).width, 320);
}

TEST(SimCli, RendersTheDownwardCameraAndListsTheTagsInView) {
  const fs::path out = testing::TempDir() / "down.png";
  const auto r = RunCli(
      {"sim", "render", Scenario("experiment2.yaml").string(), out.string(), "--camera", "down"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("tag 1 at"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tag 3 at"), std::string::npos) << r.out;
  EXPECT_EQ(map::ReadPngRgb(out).width, 640);
}

TEST(SimCli, MapsTheWorldByLookingAround) {
  const fs::path out = testing::TempDir() / "map.yaml";
  const auto r =
      RunCli({"sim", "map", Scenario("experiment1.yaml").string(), out.string(), "--views", "6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const map::ElevationMap m = map::ReadNativeMap(out);
  EXPECT_GT(m.Stats().known, 1000u);
  // the back wall is 1.2 m tall; the drawers' front (0.72 m) is seen up to the top of the camera's
  // view from 1.1 m away, about 0.52 m
  EXPECT_NEAR(m.Stats().max_m, 1.2, 0.02);
  float front = -1;
  for (double x = 1.70; x <= 1.78; x += 0.01) front = std::max(front, m.HeightNearest({x, 0.0}));
  EXPECT_GT(front, 0.45);
  EXPECT_LT(front, 0.73);
}

TEST(SimCli, ABadScenarioIsOneLineWithFileAndLineAndExitTwo) {
  const fs::path dir = testing::TempDir();
  std::ofstream(dir / "t.task") << "visit goal\n";
  std::ofstream(dir / "bad.yaml") << "task: t.task\nworld:\n  objects:\n"
                                     "    - {type: hovercraft, center: [0, 0]}\n"
                                     "robot: {pose: [1, 1, 0]}\n";
  const fs::path out = dir / "out.png";
  const auto r = RunCli({"sim", "render", (dir / "bad.yaml").string(), out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:4:14: unknown object type 'hovercraft'"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SimCli, AMissingTaskFileIsExitTwo) {
  const fs::path dir = testing::TempDir();
  std::ofstream(dir / "s.yaml")
      << "task: gone.task\nworld: {objects: []}\nrobot: {pose: [0, 0, 0]}\n";
  const auto r = RunCli({"sim", "map", (dir / "s.yaml").string(), (dir / "m.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:1:7: task file 'gone.task' does not exist"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.yaml"));
}

TEST(SimCli, RefusesAnOutputOfTheWrongKind) {
  const auto r = RunCli({"sim", "render", Scenario("experiment2.yaml").string(),
                         (testing::TempDir() / "x.jpg").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("output must be a .png file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rampart
