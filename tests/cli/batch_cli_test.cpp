// `rampart batch` as a user runs it: progress on stderr (runs done, successes, time left), silent
// under the global --quiet; --json with the table and every run's outcome; the table on stdout the
// same with or without them.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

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

// --json's "codes" against its "outcomes": every run's code counted once, in the row of its code
// and outcome, with its seed in run-list order; most runs first; each row a line of the table
void ExpectCodesOfTheOutcomes(const nlohmann::json& j) {
  ASSERT_TRUE(j.contains("codes")) << j.dump();
  std::map<std::pair<std::string, std::string>, std::vector<std::uint64_t>> seeds;
  for (const auto& o : j["outcomes"]) {
    ASSERT_TRUE(o.contains("code")) << o.dump();
    EXPECT_FALSE(o["code"].get<std::string>().empty()) << o.dump();
    seeds[{o["code"], o["outcome"]}].push_back(o["seed"]);
  }
  ASSERT_EQ(j["codes"].size(), seeds.size()) << j["codes"].dump();
  int last = INT32_MAX;
  for (const auto& row : j["codes"]) {
    const auto it = seeds.find({row["code"], row["outcome"]});
    ASSERT_NE(it, seeds.end()) << row.dump();
    EXPECT_EQ(row["seeds"].get<std::vector<std::uint64_t>>(), it->second) << row.dump();
    EXPECT_EQ(row["runs"], it->second.size()) << row.dump();
    EXPECT_LE(row["runs"].get<int>(), last) << "most runs first: " << j["codes"].dump();
    last = row["runs"].get<int>();
    const std::regex line("\n" + row["code"].get<std::string>() + " +" +
                          std::to_string(row["runs"].get<int>()) + "  " +
                          row["outcome"].get<std::string>() + " +" +
                          std::to_string(it->second.front()) + "[,\n]");
    EXPECT_TRUE(std::regex_search(j["table"].get<std::string>(), line))
        << row.dump() << "\n"
        << j["table"].get<std::string>();
  }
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
  ExpectCodesOfTheOutcomes(j);
}

TEST(BatchCli, TheJsonAndTheTableGroupTheRunsByTheirEndingCode) {
  // the gap is wider than any bridge of the library: every seed ends "cannot", goal_unreachable
  const fs::path json = testing::TempDir() / "codes.json";
  const auto r = RunCli({"--quiet", "batch", Scenario("gap-too-wide.yaml"), "--runs", "2", "--seed",
                         "1", "--jobs", "2", "--json", json.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const auto& o : j["outcomes"]) {
    EXPECT_EQ(o["outcome"], "cannot_complete") << o.dump();
    EXPECT_EQ(o["code"], "goal_unreachable") << o.dump();
  }
  ASSERT_EQ(j["codes"].size(), 1u) << j.dump();
  EXPECT_EQ(j["codes"][0], nlohmann::json::parse(R"({"code": "goal_unreachable",
      "outcome": "cannot_complete", "runs": 2, "share": 1.0, "seeds": [1, 2]})"));
  EXPECT_NE(r.out.find("\nending code        runs  outcome          seeds\n"
                       "goal_unreachable      2  cannot_complete  1, 2\n"),
            std::string::npos)
      << r.out;
  ExpectCodesOfTheOutcomes(j);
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
  ExpectCodesOfTheOutcomes(j);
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
