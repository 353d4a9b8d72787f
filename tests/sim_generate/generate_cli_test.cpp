// `rampart scenario generate` and `rampart batch --generate` as a user runs them: the worlds
// written and runnable, exit 2 with the reason on bad input and no files written.
#include <gtest/gtest.h>

#include <filesystem>

#include "rampart/common/file.hpp"
#include "rampart/sim/scenario.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

TEST(ScenarioGenerateCli, WritesCountWorldsTheReaderAcceptsBesideTheirTasks) {
  const fs::path tmp = testing::TempDir();  // fresh at each call: one for the test
  const fs::path out = tmp / "worlds";
  const auto r = RunCli(
      {"scenario", "generate", "ledge", "--seed", "7", "--count", "3", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"ledge-7.yaml", "ledge-8.yaml", "ledge-9.yaml"}) {
    const sim::Scenario s = sim::LoadScenario(out / name);
    ASSERT_TRUE(s.expect.has_value()) << name;
    EXPECT_NE(r.out.find((out / name).string() + ": expect " +
                         (s.expect->feasible ? "complete" : "cannot")),
              std::string::npos)
        << r.out;
  }
  EXPECT_TRUE(fs::is_regular_file(out / "experiment2.task"));
  EXPECT_FALSE(fs::exists(out / "ledge-10.yaml"));
  EXPECT_NE(r.out.find("3 ledge worlds: "), std::string::npos) << r.out;
  // the same seed again: the same bytes
  const fs::path again = tmp / "again";
  ASSERT_EQ(
      RunCli({"scenario", "generate", "ledge", "--seed", "8", "--out", again.string()}).exit_code,
      0);
  EXPECT_EQ(ReadFileToString(again / "ledge-8.yaml"), ReadFileToString(out / "ledge-8.yaml"));
}

TEST(ScenarioGenerateCli, AnUnknownFamilyOrImpossibleRangesAreExitTwoWithTheReason) {
  const fs::path out = testing::TempDir() / "none";
  auto r = RunCli({"scenario", "generate", "bridge", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "rampart: error: unknown world family 'bridge' (known: gap, ledge, drawer, "
            "two-structures, none)\n");
  r = RunCli(
      {"scenario", "generate", "gap", "--gap-min", "6.5", "--gap-max", "7", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not fit in a 6 m room"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = RunCli({"batch", "--generate", "gap", "--gap-min", "0.3", "--gap-max", "0.2", "--runs", "1",
              "--worlds", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("gap widths: the range [0.3, 0.2] m is empty"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = RunCli({"batch"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give a SCENARIO, or --generate FAMILY"), std::string::npos) << r.err;
}

TEST(ScenarioGenerateCli, ABatchOfGeneratedWorldsSetsEachVerdictAgainstItsWorld) {
  // gaps of 50 cm: no bridge of at most 480 mm spans them; every run must end "cannot", confirmed
  const fs::path out = testing::TempDir() / "wide";
  const auto r = RunCli({"batch", "--generate", "gap", "--gap-min", "0.5", "--gap-max", "0.5",
                         "--runs", "2", "--seed", "3", "--jobs", "2", "--fault-scale", "0",
                         "--no-recovery", "--worlds", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("against the world\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot, confirmed         2  100.0%\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("false cannot              0    0.0%\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("false completed           0    0.0%\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("infeasible worlds ending \"cannot\", confirmed: 2 of 2"), std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::is_regular_file(out / "gap-3.yaml"));
  EXPECT_TRUE(fs::is_regular_file(out / "gap-4.yaml"));
}

}  // namespace
}  // namespace rampart
