// Hostile inputs through the command line: deep nesting and huge size claims end with exit 2 and
// "rampart: error: FILE:LINE:COL: …", never with a crash (139) or an out-of-memory kill.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "rampart/config.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunCli;

std::string Repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

fs::path Write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(LimitsCli, TaskWith200000NestedParenthesesIsRefused) {
  const fs::path task = Write(
      testing::TempDir() / "deep.task",
      "sensors: s\nactions: a\nalways " + Repeat("(", 200000) + "a" + Repeat(")", 200000) + "\n");
  const auto r = RunCli({"task", "compile", task.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rampart: error: " + task.string() +
                               ":3:1008: formula nested too deeply (limit 1000)"));
}

TEST(LimitsCli, SlugsinWith300000PrefixOperatorsIsRefused) {
  const fs::path spec =
      Write(testing::TempDir() / "deep.slugsin",
            "[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("| ", 300000) + Repeat("b' ", 300001) + "\n");
  const auto r = RunCli({"synth", spec.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rampart: error: " + spec.string() +
                               ":4:2001: formula nested too deeply (limit 1000)"));
}

TEST(LimitsCli, StructuredSpecWithALongChainIsRefused) {
  // no recursion in the parser, but validation, encoding and destruction recurse over the result
  const fs::path spec = Write(testing::TempDir() / "chain.structuredslugs",
                              "[OUTPUT]\nb\n[SYS_TRANS]\n" + Repeat("b' & ", 300000) + "b'\n");
  const auto r = RunCli({"synth", spec.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rampart: error: " + spec.string() +
                               ":4:4999: formula nested too deeply (limit 1000)"));
}

TEST(LimitsCli, DeepMissionLogIsRefusedBeforeTheViewerIsWritten) {
  const fs::path dir = testing::TempDir();
  const std::string head = "{\"format\": \"rampart-mission\", \"x\": ";
  const fs::path log =
      Write(dir / "deep.json", head + Repeat("[", 100000) + Repeat("]", 100000) + "}\n");
  const auto r = RunCli({"view", (dir / "viewer").string(), "--log", log.string(), "--no-serve"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // the opening brace is level 1; the 1000th '[' is level 1001
  EXPECT_THAT(r.err, HasSubstr("rampart: error: " + log.string() +
                               ":1:" + std::to_string(head.size() + 1000) +
                               ": JSON nested too deeply (limit 1000)"));
  EXPECT_FALSE(fs::exists(dir / "viewer" / "mission.json"));
}

TEST(LimitsCli, ScenarioWithTooManyObjectsIsRefused) {
  const fs::path dir = testing::TempDir();
  Write(dir / "t.task", "actions: a\nvisit a\n");
  const fs::path scenario = Write(
      dir / "many.yaml", "name: many\ntask: t.task\nworld:\n  objects:\n" +
                             Repeat("    - {type: box}\n", 10001) + "robot: {pose: [0, 0, 0]}\n");
  const auto r = RunCli({"sim", "render", scenario.string(), (dir / "out.png").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rampart: error: " + scenario.string() +
                               ":5:5: 'objects' lists 10001 objects (limit 10000)"));
  EXPECT_FALSE(fs::exists(dir / "out.png"));
}

#if RAMPART_WITH_PCL
TEST(LimitsCli, PointCloudHeaderClaimingATrillionPointsIsRefused) {
  const fs::path pcd = Write(testing::TempDir() / "huge.pcd",
                             "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                             "WIDTH 1000000\nHEIGHT 1000000\nVIEWPOINT 0 0 0 1 0 0 0\n"
                             "POINTS 1000000000000\nDATA binary\n");
  const auto r = RunCli({"map", "info", pcd.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rampart: error: " + pcd.string() +
                               ": 1000000000000 points is more than this reader accepts"));
}
#endif

}  // namespace
}  // namespace rampart
