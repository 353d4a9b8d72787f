// The normal loop's corrections with recovery off (docs/planner.md "Always on"): a stated error at
// a stated point, sensor and odometry noise only (`--fault-scale 0 --no-recovery`), and the mission
// still ends as the world says it should, because looking after acting and correcting is part of
// the loop, not a recovery.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "scripted_run.hpp"

namespace rampart {
namespace {

/** The shipped scenario @p shipped with `script:` @p entries, noise only and recovery off: its
 * mission log, or null. */
nlohmann::json RunWithoutRecovery(const std::string& shipped, const std::string& entries) {
  const testing::ScriptedRun r = testing::RunScripted(shipped, entries, {"--no-recovery"});
  EXPECT_EQ(r.cli.exit_code, 0) << r.cli.out << r.cli.err;
  return r.log;
}

int Notes(const nlohmann::json& log, const std::string& prefix) {
  int n = 0;
  for (const auto& e : log["events"])
    if (e["summary"].get<std::string>().rfind(prefix, 0) == 0) ++n;
  return n;
}

// The block of the bridge is set down 4 cm short of where the arm put it (its first placement):
// seen off its target, it is picked up and placed again, and the bridge is built and crossed.
TEST(NormalLoop, APieceSetDownOffItsTargetIsPlacedAgainWithRecoveryOff) {
  const nlohmann::json log = RunWithoutRecovery(
      "experiment2.yaml",
      "  - {kind: displace_piece, piece: block_a, when: placement, n: 1, move: [-0.04, 0, 0]}\n");
  ASSERT_TRUE(log.is_object());
  EXPECT_GE(Notes(log, "correction (retry_place)"), 1);
  EXPECT_EQ(log["verdict"]["outcome"], "completed") << log["verdict"]["reason"];
  EXPECT_EQ(log["verdict"]["judgement"], "completed");
  // no recovery was taken: the correction is the loop's own
  for (const auto& e : log["events"]) EXPECT_NE(e["kind"], "recovery") << e["summary"];
}

/** no-build.yaml (the 0.25 m zone centred at 0.65, 0 on the robot's 2 m table) with the robot
 * starting at @p pose instead, noise only and recovery off: its mission log, or null. */
nlohmann::json RunNoBuildFrom(const std::string& pose) {
  const std::filesystem::path source = testing::SourceDir() / "data/scenarios/no-build.yaml";
  std::ifstream in(source);
  std::stringstream text;
  text << in.rdbuf();
  std::string world = std::regex_replace(text.str(), std::regex(R"(pose: \[-0\.62, 0\.0, 0\])"),
                                         "pose: [" + pose + "]");
  world = std::regex_replace(world, std::regex(R"(task: \.\./tasks/)"),
                             "task: " + (source.parent_path() / "../tasks/").string());
  const std::filesystem::path dir = testing::TempDir();
  std::ofstream(dir / "near-zone.yaml") << world;
  const testing::CliResult r =
      testing::RunCli({"run", (dir / "near-zone.yaml").string(), "--out", (dir / "out").string(),
                       "--quiet", "--fault-scale", "0", "--no-recovery"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream log(dir / "out" / "mission.json");
  return log ? nlohmann::json::parse(log) : nlohmann::json();
}

/** The robot truly ends inside the world's zone (0.65, 0; 0.25 m square), and the planner
 * looked at the zone whole from a stance before the goal test. */
void ExpectSeenWholeAndInside(const nlohmann::json& log) {
  ASSERT_TRUE(log.is_object());
  EXPECT_EQ(log["verdict"]["outcome"], "completed") << log["verdict"]["reason"];
  EXPECT_EQ(log["verdict"]["judgement"], "completed");
  EXPECT_GE(Notes(log, "confirm (see_zone_whole)"), 1);
  ASSERT_FALSE(log["timeline"].empty());
  const auto& pose = log["timeline"].back()["pose"];
  EXPECT_NEAR(double(pose[0]), 0.65, 0.125);
  EXPECT_NEAR(double(pose[1]), 0.0, 0.125);
  for (const auto& e : log["events"]) EXPECT_NE(e["kind"], "recovery") << e["summary"];
}

// The robot starts 0.55 m before the zone's centre, facing it: the zone's near half lies inside
// the camera's 0.6 m minimum range, so no frame from there or nearer sees it whole (no extent, no
// goal test). The robot backs off to see it whole, then drives in.
TEST(NormalLoop, AZoneOnTheRobotsTableNearerThanTheCamerasRangeIsSeenWholeFromFurtherBack) {
  ExpectSeenWholeAndInside(RunNoBuildFrom("0.10, 0.0, 0"));
}

// The robot starts 0.35 m from the zone's centre: all of it lies inside the camera's minimum
// range (pink pixels with no depth at all, so no label): the depthless blob's ray on the robot's
// ground gives the stance to look from.
TEST(NormalLoop, AZoneWhollyInsideTheCamerasRangeAtTheStartIsFoundFromFurtherBack) {
  ExpectSeenWholeAndInside(RunNoBuildFrom("0.30, 0.05, 20"));
}

}  // namespace
}  // namespace rampart
