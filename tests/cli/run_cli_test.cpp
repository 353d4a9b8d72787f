// `rampart run/batch --fault-scale S` as a user runs it: a bad value is exit 2 naming the flag;
// S = 0 injects no fault; a larger S injects more (the calibration's lever, docs/simulation.md).
#include "support/run_cli.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

fs::path Scenario(const std::string& name) {
  return testing::SourceDir() / "data/scenarios" / name;
}

/** The shipped no-build world (a short run: drive to a goal on the robot's own table) with one
 * frequent fault declared, written to a temporary directory. */
fs::path NoBuildWithGlare(const fs::path& dir) {
  std::ifstream in(Scenario("no-build.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("task: \\.\\./tasks/"),
                            "task: " + (testing::SourceDir() / "data/tasks").string() + "/");
  text = std::regex_replace(text, std::regex("faults: \\[\\]"),
                            "faults:\n  - {kind: perception.missed_detection, probability: 0.1}");
  const fs::path p = dir / "no-build-glare.yaml";
  std::ofstream(p) << text;
  return p;
}

int FaultEvents(const fs::path& mission_json) {
  std::ifstream in(mission_json);
  if (!in) return -1;
  const nlohmann::json log = nlohmann::json::parse(in);
  int n = 0;
  for (const auto& e : log["events"]) n += e["kind"] == "fault" ? 1 : 0;
  return n;
}

TEST(RunCli, ANegativeFaultScaleIsExit2NamingTheFlagAndWhatIsExpected) {
  for (const char* command : {"run", "batch"}) {
    const auto r = RunCli({command, Scenario("experiment2.yaml").string(), "--fault-scale", "-1"});
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("--fault-scale: expected a finite number >= 0"), std::string::npos)
        << command << ": " << r.err;
    EXPECT_EQ(r.out.find("runs"), std::string::npos) << "no table printed: " << r.out;
  }
}

TEST(RunCli, AFaultScaleThatIsNotANumberIsExit2NamingTheFlag) {
  const auto r = RunCli({"batch", Scenario("experiment2.yaml").string(), "--fault-scale", "lots"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--fault-scale"), std::string::npos) << r.err;
}

TEST(RunCli, FaultScaleZeroInjectsNoFaultAndTheScenariosRatesDo) {
  const fs::path tmp = testing::TempDir();  // fresh for this test: one call
  const fs::path scenario = NoBuildWithGlare(tmp);
  const fs::path none = tmp / "none", some = tmp / "some";
  const auto r0 =
      RunCli({"run", scenario.string(), "--fault-scale", "0", "--out", none.string(), "--quiet"});
  ASSERT_TRUE(fs::exists(none / "mission.json")) << r0.err;
  EXPECT_EQ(FaultEvents(none / "mission.json"), 0);
  const auto r1 = RunCli({"run", scenario.string(), "--out", some.string(), "--quiet"});
  ASSERT_TRUE(fs::exists(some / "mission.json")) << r1.err;
  EXPECT_GT(FaultEvents(some / "mission.json"), 0)
      << "at the scenario's rate (1 frame in 10 with glare) the same run logs faults";
}

}  // namespace
}  // namespace rampart
