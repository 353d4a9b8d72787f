// The normal loop's corrections with recovery off (docs/planner.md "Always on"): a stated error at
// a stated point, sensor and odometry noise only (`--fault-scale 0 --no-recovery`), and the mission
// still ends as the world says it should, because looking after acting and correcting is part of
// the loop, not a recovery.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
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

}  // namespace
}  // namespace rampart
