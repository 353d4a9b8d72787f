// Experiment II's perception-side recovery end to end: `rampart run` on a scenario of
// tests/integration/data, then the verdict and the recoveries in mission.json. A camera mounted
// off, long or short, is scripted in tests/integration/scripted_test.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

struct MissionRun {
  testing::CliResult cli;
  nlohmann::json log;
};

MissionRun RunScenario(const std::string& scenario, const std::vector<std::string>& extra) {
  MissionRun r;
  const std::filesystem::path dir = testing::TempDir() / "out";
  std::vector<std::string> args = {"run", (testing::SourceDir() / scenario).string(), "--out",
                                   dir.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = testing::RunCli(args);
  std::ifstream in(dir / "mission.json");
  if (in) r.log = nlohmann::json::parse(in);
  return r;
}

std::vector<std::string> Summaries(const nlohmann::json& log, const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& e : log["events"])
    if (e["kind"] == kind) out.push_back(e["summary"]);
  return out;
}

bool Any(const std::vector<std::string>& texts, const std::string& part) {
  for (const std::string& t : texts)
    if (t.find(part) != std::string::npos) return true;
  return false;
}

// Tables 24 cm apart and only the paper's three pieces (a bridge for up to 20 cm): the recovery
// looks again, finds no camera bias to blame (or cannot see the near edge past its own pieces),
// and the honest verdict stays: cannot be completed, nothing built.
TEST(RecalibrateCamera, AGapTrulyTooWideForThePiecesStaysCannotBeCompleted) {
  const MissionRun dut = RunScenario("tests/integration/data/gap-too-wide-for-the-pieces.yaml", {});
  EXPECT_EQ(dut.cli.exit_code, 3) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Any(Summaries(dut.log, "recovery"), "recovery (recalibrate_camera)"));
  EXPECT_FALSE(Any(Summaries(dut.log, "perception"), "recalibrated by the felt edge"));
  EXPECT_TRUE(dut.log["structures"].empty());
  EXPECT_EQ(dut.log["verdict"]["outcome"], "cannot_complete");
  EXPECT_NE(std::string(dut.log["verdict"]["reason"]).find("no bridge can be generated for 0.240"),
            std::string::npos)
      << dut.log["verdict"]["reason"];
}

}  // namespace
}  // namespace rampart
