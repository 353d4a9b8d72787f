// The normal loop's corrections with recovery off (docs/planner.md "Always on"): a stated error at
// a stated point, sensor and odometry noise only (`--fault-scale 0 --no-recovery`), and the mission
// still ends as the world says it should, because looking after acting and correcting is part of
// the loop, not a recovery.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

/** `rampart run` of the shipped scenario @p shipped with `script:` @p entries, noise only and
 * recovery off; the mission log, or null. */
nlohmann::json RunWithoutRecovery(const std::string& shipped, const std::string& entries) {
  const std::filesystem::path source = testing::SourceDir() / "data/scenarios" / shipped;
  std::ifstream in(source);
  std::stringstream text;
  const std::regex relative(R"(^(task|library|structures):\s*(\S+)(.*)$)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, relative) && std::filesystem::path(m[2].str()).is_relative())
      line = m[1].str() + ": " + (source.parent_path() / m[2].str()).string() + m[3].str();
    text << line << "\n";
  }
  text << "script:\n" << entries;
  const std::filesystem::path dir = testing::TempDir();
  std::ofstream(dir / shipped) << text.str();
  const testing::CliResult r =
      testing::RunCli({"run", (dir / shipped).string(), "--out", (dir / "out").string(), "--quiet",
                       "--fault-scale", "0", "--no-recovery"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream log(dir / "out" / "mission.json");
  return log ? nlohmann::json::parse(log) : nlohmann::json();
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
