// Experiment II's perception-side recovery end to end (session 5): `rampart run` on a scenario of
// tests/integration/data with a fixed seed, then the verdict and the recoveries in mission.json.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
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

// The front camera mapped the far table 5 cm too far (seed 21: +0.050 m along its axis): the gap
// measured 0.22 m where the wheels felt its near edge, wider than the three pieces bridge. The
// camera's own near edge, seen again from 0.8 m, lies ~5 cm past the felt one: the bias is learnt,
// the frames fused again corrected, bridge-160 built, crossed and the goal reached.
TEST(RecalibrateCamera, AGapReadTooWideByAMisMountedCameraIsMeasuredAgainCorrectedAndBridged) {
  const MissionRun dut =
      RunScenario("tests/integration/data/experiment2-camera-off.yaml", {"--seed", "21"});
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Any(Summaries(dut.log, "recovery"), "recovery (recalibrate_camera)"));
  double bias = 0;
  for (const std::string& t : Summaries(dut.log, "perception")) {
    std::smatch m;
    if (std::regex_search(t, m, std::regex("recalibrated by the felt edge: it maps ([-+0-9.]+) m")))
      bias = std::stod(m[1]);
  }
  EXPECT_NEAR(bias, 0.05, 0.02) << "the simulator's fault: 0.050 m along the camera's axis";
  ASSERT_EQ(dut.log["structures"].size(), 1u);
  EXPECT_EQ(dut.log["structures"][0]["library_entry"], "bridge-160");
  EXPECT_EQ(dut.log["verdict"]["outcome"], "completed");
}

// Experiment II at its calibrated rates, seed 145: the camera mounted 5 cm long read the 16 cm
// gap 0.20 m, which bridge-160 still serves (2 cm a side), so the bias was never looked for; the
// bridge, centred on that gap from the felt near edge (2 cm too far) with the arm's encoders off
// 3 cm, fell into the gap at its release. Now the camera is checked against the felt edge before
// building (the bridge at its limit, on remeasure_gap's fresh frames), the gap is taken that much
// narrower and the bridge half of it nearer: bridge-160 is built, crossed and the goal reached.
TEST(RecalibrateCamera, ABridgeAtItsLimitOnAGapReadWideChecksTheCameraBeforeBuilding) {
  const MissionRun dut = RunScenario("data/scenarios/experiment2.yaml", {"--seed", "145"});
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Any(Summaries(dut.log, "recovery"),
                  "recovery (recalibrate_camera): the bridge-160 would rest 0.020 m"));
  double bias = 0, taken = 1.0;
  for (const std::string& t : Summaries(dut.log, "note")) {
    std::smatch m;
    if (std::regex_search(t, m, std::regex("the far edge was mapped ([-+0-9.]+) m too far")))
      bias = std::stod(m[1]);
    if (std::regex_search(t, m, std::regex("the gap taken ([0-9.]+) m wide")))
      taken = std::stod(m[1]);
  }
  EXPECT_GT(bias, 0.015) << "a camera that maps surfaces too far";
  EXPECT_NEAR(taken, 0.20 - bias, 0.002) << "the gap taken narrower by the bias";
  ASSERT_EQ(dut.log["structures"].size(), 1u);
  EXPECT_EQ(dut.log["structures"][0]["library_entry"], "bridge-160");
  EXPECT_EQ(dut.log["verdict"]["outcome"], "completed");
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
