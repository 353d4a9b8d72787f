// `rampart batch` as a user runs it: progress on stderr (runs done, successes, time left), silent
// under the global --quiet; --json with the table and every run's outcome; the table on stdout the
// same with or without them.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "rampart/common/file.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

std::string Scenario(const std::string& name) {
  return (testing::SourceDir() / "data/scenarios" / name).string();
}

// Experiment I without recovery: a short run, and about three in four runs fail at these rates, so
// the table has failures of several categories to compare
const std::vector<std::string> kBatch = {
    "batch", Scenario("experiment1.yaml"), "--runs", "4", "--seed", "1", "--no-recovery", "--jobs",
    "2"};

std::vector<std::string> With(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

int Successes(const std::string& table) {
  std::smatch m;
  if (!std::regex_search(table, m, std::regex("\nsuccess +([0-9]+) "))) return -1;
  return std::stoi(m[1]);
}

TEST(BatchCli, ProgressLinesCountRunsAndSuccessesAndTheTableIsUnchangedByJson) {
  const fs::path json = testing::TempDir() / "batch.json";
  const auto plain = RunCli(kBatch);
  const auto r = RunCli(With(kBatch, {"--json", json.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, plain.out) << "--json leaves the table on stdout as it was";

  // not a terminal: plain lines, the last one the whole batch with the table's successes
  const std::regex line(
      "experiment1\\.yaml: ([0-9]+)/4 runs, ([0-9]+) success(es)?, [0-9hms]+ elapsed");
  int lines = 0, last_done = 0, last_successes = -1;
  for (auto it = std::sregex_iterator(r.err.begin(), r.err.end(), line);
       it != std::sregex_iterator(); ++it) {
    ++lines;
    const int done = std::stoi((*it)[1]);
    EXPECT_GT(done, last_done) << "runs done only grow: " << r.err;
    last_done = done;
    last_successes = std::stoi((*it)[2]);
  }
  EXPECT_GE(lines, 2) << r.err;
  EXPECT_EQ(last_done, 4) << r.err;
  EXPECT_EQ(last_successes, Successes(r.out)) << r.err << r.out;
  EXPECT_NE(r.err.find("left"), std::string::npos)
      << "a time-left estimate while runs remain: " << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no carriage returns outside a terminal";

  // --json: the same table, every run's outcome
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["table"], r.out);
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["first_seed"], 1);
  EXPECT_EQ(j["recovery"], false);
  ASSERT_EQ(j["outcomes"].size(), 4u);
  int successes = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& o = j["outcomes"][i];
    EXPECT_EQ(o["seed"], 1 + i);
    EXPECT_TRUE(o["outcome"] == "completed" || o["outcome"] == "failed" ||
                o["outcome"] == "cannot_complete")
        << o.dump();
    EXPECT_FALSE(o["reason"].get<std::string>().empty()) << o.dump();
    EXPECT_GT(o["t_s"].get<double>(), 0) << o.dump();
    successes += o["category"] == "success";
    if (o["category"] != "success") {
      // each failure of the table, with its seed, category and reason
      const std::string row = "  seed " + std::to_string(1 + i) + ": " +
                              o["category"].get<std::string>() + ": " +
                              o["reason"].get<std::string>() + "\n";
      EXPECT_NE(r.out.find(row), std::string::npos) << row << r.out;
    }
  }
  EXPECT_EQ(successes, j["counts"]["success"]["runs"]);
  EXPECT_EQ(successes, Successes(r.out));
}

TEST(BatchCli, TheGlobalQuietSilencesTheProgress) {
  const auto r = RunCli(With({"--quiet"}, {"batch", Scenario("no-build.yaml"), "--runs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("no-build.yaml: 2 runs"), std::string::npos) << r.out;
}

TEST(BatchCli, AJsonPathInAMissingDirectoryIsExit2BeforeAnyRun) {
  const fs::path json = testing::TempDir() / "no-such-dir" / "batch.json";
  const auto r = RunCli(With(kBatch, {"--json", json.string()}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--json: the directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "") << "no table";
  EXPECT_EQ(r.err.find("runs,"), std::string::npos) << "no run started: " << r.err;
  EXPECT_FALSE(fs::exists(json));
}

TEST(BatchCli, AGeneratedBatchWritesEachRunsJudgementAndScenarioFileToJson) {
  const fs::path tmp = testing::TempDir();
  const fs::path worlds = tmp / "worlds", json = tmp / "generated.json";
  const auto r = RunCli({"batch", "--generate", "gap", "--runs", "2", "--seed", "3", "--jobs", "2",
                         "--fault-scale", "0", "--no-recovery", "--worlds", worlds.string(),
                         "--json", json.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the progress of the generated batch, as for a scenario
  EXPECT_NE(r.err.find("gap worlds from seed 3: 2/2 runs"), std::string::npos) << r.err;
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["table"], r.out) << "--json's table is stdout, the closing line of worlds too";
  EXPECT_NE(r.out.find("\nfeasible worlds completed: "), std::string::npos) << r.out;
  EXPECT_EQ(j["generate"], "gap");
  EXPECT_EQ(j["worlds"], worlds.string());
  EXPECT_EQ(j["runs"], 2);
  EXPECT_EQ(j["first_seed"], 3);
  EXPECT_EQ(j["fault_scale"], 0.0);
  EXPECT_FALSE(j.contains("scenario")) << "a generated batch has no one scenario";
  ASSERT_EQ(j["outcomes"].size(), 2u);
  const std::set<std::string> judgements = {"completed",    "false_completed",  "confirmed_cannot",
                                            "false_cannot", "cannot_unchecked", "expectation_wrong",
                                            "failed"};
  std::map<std::string, int> by_judgement;
  int feasible = 0, feasible_completed = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& o = j["outcomes"][i];
    const std::uint64_t seed = 3 + i;
    EXPECT_EQ(o["seed"], seed) << o.dump();
    // the world's file, written beside its task, and the answer it states
    const fs::path file = worlds / ("gap-" + std::to_string(seed) + ".yaml");
    EXPECT_EQ(o["scenario"], file.string()) << o.dump();
    EXPECT_TRUE(fs::is_regular_file(file)) << file;
    const std::string text = ReadFileToString(file);
    ASSERT_TRUE(o["expect"] == "complete" || o["expect"] == "cannot") << o.dump();
    EXPECT_NE(text.find("expect: " + o["expect"].get<std::string>()), std::string::npos) << text;
    const std::string judgement = o["judgement"].get<std::string>();
    EXPECT_TRUE(judgements.count(judgement)) << o.dump();
    ++by_judgement[judgement];
    if (o["expect"] == "complete") {
      ++feasible;
      feasible_completed += judgement == "completed";
      EXPECT_NE(judgement, "confirmed_cannot") << o.dump();
    }
    // the judgement follows the verdict: completed (confirmed or false), cannot, failed
    if (o["outcome"] == "cannot_complete") {
      EXPECT_TRUE(judgement == "confirmed_cannot" || judgement == "false_cannot") << o.dump();
    } else if (o["outcome"] == "completed") {
      EXPECT_TRUE(judgement == "completed" || judgement == "expectation_wrong") << o.dump();
    } else {
      EXPECT_TRUE(judgement == "failed" || judgement == "false_completed") << o.dump();
    }
    // every run that did not end right is listed with its file, as the table prints it
    const std::string row = "  " + file.string() + " (seed " + std::to_string(seed) +
                            "): " + o["category"].get<std::string>() + ": " +
                            o["reason"].get<std::string>();
    const bool right = judgement == "completed" || judgement == "confirmed_cannot";
    EXPECT_EQ(r.out.find(row) != std::string::npos, !right) << row << "\n" << r.out;
  }
  for (const std::string& k : judgements) {
    const int n = by_judgement.count(k) ? by_judgement[k] : 0;
    EXPECT_EQ(j["judgements"][k]["runs"], n) << k;
  }
  EXPECT_EQ(j["worlds_summary"]["feasible"], feasible);
  EXPECT_EQ(j["worlds_summary"]["feasible_completed"], feasible_completed);
  EXPECT_EQ(j["worlds_summary"]["infeasible"], 2 - feasible);
}

TEST(BatchCli, AGeneratedBatchWithAJsonPathInAMissingDirectoryDrawsNoWorld) {
  const fs::path tmp = testing::TempDir();
  const fs::path worlds = tmp / "worlds", json = tmp / "no-such-dir" / "generated.json";
  const auto r = RunCli({"batch", "--generate", "gap", "--runs", "2", "--worlds", worlds.string(),
                         "--json", json.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--json: the directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(worlds)) << "no world drawn";
}

}  // namespace
}  // namespace rampart
