// `rampart regions`, `rampart characterize` and `rampart templates` as a user runs them: outputs,
// exit codes, messages, and no partial files on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "characterize/scenes.hpp"
#include "rampart/common/file.hpp"
#include "rampart/map/io.hpp"
#include "rampart/map/png.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

fs::path WriteScene(const fs::path& dir, const map::ElevationMap& m) {
  const fs::path p = dir / "scene.yaml";
  map::WriteNativeMap(p, m);
  return p;
}

TEST(CharacterizeCli, FindsTheDrawerLedgeAndWritesJsonAndPng) {
  const fs::path dir = testing::TempDir();
  const fs::path map = WriteScene(dir, testing::DrawerScene(true));
  const auto r = RunCli({"characterize", map.string(), "--json", (dir / "out.json").string(),
                         "--png", (dir / "out.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ledge-160"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(dir / "out.json"));
  ASSERT_FALSE(j.at("features").empty());
  const nlohmann::json& f = j.at("features")[0];
  EXPECT_EQ(f.at("template"), "ledge-160");
  for (const char* key : {"x", "y", "yaw", "score"}) EXPECT_TRUE(f.at(key).is_number()) << key;
  ASSERT_EQ(f.at("regions").size(), 2u);
  EXPECT_GE(j.at("regions").size(), 2u);
  EXPECT_TRUE(j.at("regions")[0].contains("area_m2"));
  EXPECT_TRUE(j.at("regions")[0].contains("height_m"));
  EXPECT_GT(j.at("stats").at("poses_evaluated").get<double>(), 0);
  EXPECT_TRUE(j.at("stats").at("seconds").is_number());
  EXPECT_EQ(j.at("groups").size(), 1u);
  const map::RgbImage png = map::ReadPngRgb(dir / "out.png");
  EXPECT_GT(png.width, 200);
  // the group's refined representative sits on the drawer's front edge (y = 0.9, a cell
  // boundary), facing +y from the floor to the drawer top
  EXPECT_NE(r.out.find("refined (feature "), std::string::npos) << r.out;
  const nlohmann::json& g = j.at("groups")[0];
  ASSERT_TRUE(g.at("refined_feature").is_number()) << g.dump();
  const nlohmann::json& rf = j.at("features")[g.at("refined_feature").get<std::size_t>()];
  const nlohmann::json& refined = rf.at("refined");
  EXPECT_EQ(refined.at("status"), "ok");
  EXPECT_TRUE(refined.at("ok").get<bool>());
  EXPECT_NEAR(refined.at("y").get<double>(), testing::kDrawerFrontY, 0.003);
  EXPECT_NEAR(refined.at("yaw").get<double>(), kPi / 2, 1.0 * kPi / 180);
  EXPECT_GT(refined.at("x").get<double>(), testing::kDrawerX0);
  EXPECT_LT(refined.at("x").get<double>(), testing::kDrawerX1);
  EXPECT_GT(refined.at("edge_points").get<int>(), 0);
  EXPECT_TRUE(refined.at("edge_rms_m").is_number());
  EXPECT_GT(j.at("stats").at("refined").get<int>(), 0);
  // the discrete fields are still there, the refined pose within a search step (1 cm) of them
  EXPECT_LE(std::hypot(refined.at("x").get<double>() - rf.at("x").get<double>(),
                       refined.at("y").get<double>() - rf.at("y").get<double>()),
            0.01 + 1e-9);
}

TEST(CharacterizeCli, RefineOffReportsTheDiscretePosesOnly) {
  const fs::path dir = testing::TempDir();
  const fs::path map = WriteScene(dir, testing::DrawerScene(true));
  const auto r = RunCli(
      {"characterize", map.string(), "--refine", "off", "--json", (dir / "out.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("refined"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(ReadFileToString(dir / "out.json"));
  ASSERT_FALSE(j.at("features").empty());
  for (const nlohmann::json& f : j.at("features")) {
    EXPECT_EQ(f.at("refined").at("status"), "not-run");
    EXPECT_EQ(f.at("refined").at("x"), f.at("x"));
    EXPECT_EQ(f.at("refined").at("yaw"), f.at("yaw"));
  }
  EXPECT_TRUE(j.at("groups")[0].at("refined_feature").is_null());
  EXPECT_EQ(j.at("stats").at("refined"), 0);
  const auto bad = RunCli({"characterize", map.string(), "--refine", "some"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--refine"), std::string::npos) << bad.err;
}

TEST(CharacterizeCli, ReferenceGivesTheSameJsonFeatures) {
  const fs::path dir = testing::TempDir();
  const fs::path map = WriteScene(dir, testing::TwoTablesScene());
  const fs::path tmpl = testing::SourceDir() / "data/templates/gap-160.yaml";
  const auto a = RunCli({"characterize", map.string(), "--templates", tmpl.string(), "--json",
                         (dir / "fast.json").string()});
  const auto b = RunCli({"characterize", map.string(), "--templates", tmpl.string(), "--reference",
                         "--json", (dir / "ref.json").string()});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto fast = nlohmann::json::parse(ReadFileToString(dir / "fast.json"));
  const auto ref = nlohmann::json::parse(ReadFileToString(dir / "ref.json"));
  EXPECT_FALSE(fast.at("features").empty());
  EXPECT_EQ(fast.at("features"), ref.at("features"));
  EXPECT_EQ(fast.at("groups"), ref.at("groups"));
}

TEST(CharacterizeCli, BadTemplateIsExitTwoWithFileAndLineAndNoOutput) {
  const fs::path dir = testing::TempDir();
  const fs::path map = WriteScene(dir, testing::FlatFloorScene());
  const fs::path bad = dir / "bad.yaml";
  WriteFileAtomically(bad,
                      "name: x\nkind: ledge\nstructure: s\ncell_size_m: -1\nfunctions:\n"
                      "  A: {type: constant, value: 1}\ngrid: [AA]\nreference: [0, 0]\n"
                      "ends: [[0, 0], [1, 0]]\n");
  const auto r = RunCli({"characterize", map.string(), "--templates", bad.string(), "--json",
                         (dir / "out.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cell_size_m must be a positive number"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.json"));
  const auto alpha = RunCli({"characterize", map.string(), "--alpha", "1.5"});
  EXPECT_EQ(alpha.exit_code, 2);
  EXPECT_NE(alpha.err.find("alpha must be in (0, 1)"), std::string::npos) << alpha.err;
}

TEST(CharacterizeCli, MapWithoutRegionsWarnsAndWritesAnEmptyResult) {
  const fs::path dir = testing::TempDir();
  map::ElevationMap m(40, 40, 0.02);
  m.Fill(0.0f);
  for (int i = 0; i < 40; i += 2) testing::FillBox(m, i * 0.02, 0, i * 0.02 + 0.02, 0.8, 0.3f);
  const fs::path map = WriteScene(dir, m);  // ridges everywhere: nothing traversable
  const auto r = RunCli({"characterize", map.string(), "--json", (dir / "out.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no traversable region"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(ReadFileToString(dir / "out.json"));
  EXPECT_TRUE(j.at("features").empty());
  EXPECT_TRUE(j.at("regions").empty());
}

TEST(RegionsCli, ListsRegionsAndLinks) {
  const fs::path dir = testing::TempDir();
  const fs::path map = WriteScene(dir, testing::DrawerScene(true));
  const auto r = RunCli({"regions", map.string(), "--json", (dir / "r.json").string(), "--png",
                         (dir / "r.png").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("traversable regions"), std::string::npos);
  const auto j = nlohmann::json::parse(ReadFileToString(dir / "r.json"));
  EXPECT_GE(j.at("regions").size(), 2u);
  EXPECT_FALSE(j.at("links").empty());
  EXPECT_DOUBLE_EQ(j.at("capability").at("footprint_radius_m").get<double>(), 0.04);
  EXPECT_TRUE(fs::exists(dir / "r.png"));
  const auto bad = RunCli({"regions", map.string(), "--max-slope", "95"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("max_slope_rad"), std::string::npos) << bad.err;
  const auto ext = RunCli({"regions", map.string(), "--json", (dir / "r.txt").string()});
  EXPECT_EQ(ext.exit_code, 2);
}

TEST(TemplatesCli, ListsTheShippedTemplatesAndDrawsThem) {
  const fs::path dir = testing::TempDir();
  const auto r = RunCli({"templates", "--png-dir", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"ledge-80", "ledge-160", "ledge-240", "gap-80", "gap-160", "gap-240",
                           "gap-320", "gap-400"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(dir / (std::string(name) + ".png"))) << name;
  }
}

}  // namespace
}  // namespace rampart
