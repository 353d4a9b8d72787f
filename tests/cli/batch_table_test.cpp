// The batch table's "ending code" rows (cli::CodeRowsOf, FormatCodes, BatchJson's "codes") from
// given runs, without running a mission: one row per code and outcome, the counts, the seeds in
// run-list order, most runs first and equal counts in the order of planner::kEndReasons.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "batch.hpp"

namespace rampart::cli {
namespace {

BatchRun Ended(std::uint64_t seed, const std::string& outcome, const std::string& code,
               const std::string& category) {
  BatchRun r;
  r.item = static_cast<std::size_t>(seed - 1);
  r.seed = seed;
  r.scenario = "experiment1.yaml";
  r.outcome = outcome;
  r.code = code;
  r.category = category;
  r.reason = code + " (particulars)";
  r.judgement = outcome == "completed" ? "completed" : "failed";
  return r;
}

// seeds 1-12: 3 done, 3 climb_failed, 2 no_site, 2 drive_failed, 1 error, 1 time_limit
std::vector<BatchRun> Runs() {
  return {Ended(1, "completed", "done", "success"),
          Ended(2, "failed", "climb_failed", "perception"),
          Ended(3, "error", "error", "error"),
          Ended(4, "cannot_complete", "no_site", "cannot"),
          Ended(5, "failed", "drive_failed", "hardware"),
          Ended(6, "completed", "done", "success"),
          Ended(7, "failed", "climb_failed", "hardware"),
          Ended(8, "failed", "drive_failed", "hardware"),
          Ended(9, "cannot_complete", "no_site", "cannot"),
          Ended(10, "failed", "time_limit", "navigation"),
          Ended(11, "failed", "climb_failed", "perception"),
          Ended(12, "completed", "done", "success")};
}

TEST(BatchCodes, OneRowPerCodeWithItsCountOutcomeAndSeedsMostRunsFirst) {
  const std::vector<BatchTable::CodeRow> rows = CodeRowsOf(Runs());
  ASSERT_EQ(rows.size(), 6u);
  // 3 runs each: done before climb_failed (kDone is declared first); 2 each: drive_failed before
  // no_site (their declaration order); 1 each: time_limit, then error (no EndReason) last
  const std::vector<std::string> codes = {"done",    "climb_failed", "drive_failed",
                                          "no_site", "time_limit",   "error"};
  const std::vector<std::string> outcomes = {"completed",       "failed", "failed",
                                             "cannot_complete", "failed", "error"};
  const std::vector<int> counts = {3, 3, 2, 2, 1, 1};
  const std::vector<std::vector<std::uint64_t>> seeds = {{1, 6, 12}, {2, 7, 11}, {5, 8},
                                                         {4, 9},     {10},       {3}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].code, codes[i]) << i;
    EXPECT_EQ(rows[i].outcome, outcomes[i]) << rows[i].code;
    EXPECT_EQ(rows[i].runs, counts[i]) << rows[i].code;
    EXPECT_EQ(rows[i].seeds, seeds[i]) << rows[i].code;
  }
}

TEST(BatchCodes, ACodeEndingInTwoOutcomesHasARowForEach) {
  const std::vector<BatchTable::CodeRow> rows =
      CodeRowsOf({Ended(1, "failed", "no_site", "navigation"),
                  Ended(2, "cannot_complete", "no_site", "cannot"),
                  Ended(3, "cannot_complete", "no_site", "cannot")});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].outcome, "cannot_complete");
  EXPECT_EQ(rows[0].seeds, (std::vector<std::uint64_t>{2, 3}));
  EXPECT_EQ(rows[1].outcome, "failed");
  EXPECT_EQ(rows[1].seeds, (std::vector<std::uint64_t>{1}));
}

TEST(BatchCodes, NoRunsNoRowsAndNoText) {
  EXPECT_TRUE(CodeRowsOf({}).empty());
  EXPECT_EQ(FormatCodes(BatchTable{}), "");
}

TEST(BatchCodes, TheTableShowsTheRowsAndTheFirstSeedsThenAnEllipsis) {
  std::vector<BatchRun> runs = Runs();
  // seeds 13-20 also climb_failed: 11 in all, more than the row lists
  for (std::uint64_t s = 13; s <= 20; ++s)
    runs.push_back(Ended(s, "failed", "climb_failed", "hardware"));
  const BatchPlan plan = ScenarioBatch("experiment1.yaml", 20, 1, 1, RunSettings{});
  const BatchTable table = TableOf(plan, runs);
  ASSERT_EQ(table.codes.size(), 6u);
  EXPECT_EQ(table.codes[0].code, "climb_failed");
  EXPECT_EQ(table.codes[0].runs, 11);
  EXPECT_EQ(table.codes[0].seeds.size(), 11u) << "every seed kept; only the text shortens";
  ASSERT_GT(table.codes[0].seeds.size(), kShownSeeds);
  EXPECT_EQ(FormatCodes(table),
            "ending code    runs  outcome          seeds\n"
            "climb_failed     11  failed           2, 7, 11, 13, 14, 15, …\n"
            "done              3  completed        1, 6, 12\n"
            "drive_failed      2  failed           5, 8\n"
            "no_site           2  cannot_complete  4, 9\n"
            "time_limit        1  failed           10\n"
            "error             1  error            3\n");
  // in the table text, after the outcome rows and before the failure lines
  const std::string text = FormatBatchTable(table);
  const std::size_t codes = text.find("ending code"), first_failure = text.find("  seed ");
  ASSERT_NE(codes, std::string::npos) << text;
  EXPECT_LT(text.find("setup "), codes) << text;
  EXPECT_LT(codes, first_failure) << text;

  // --json: every row with all its seeds and its share, every outcome with its code
  const nlohmann::ordered_json j = BatchJson(plan, table, runs, 1);
  ASSERT_TRUE(j.contains("codes")) << j.dump();
  const auto& rows = j["codes"];
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0]["code"], "climb_failed");
  EXPECT_EQ(rows[0]["outcome"], "failed");
  EXPECT_EQ(rows[0]["runs"], 11);
  EXPECT_DOUBLE_EQ(rows[0]["share"].get<double>(), 11.0 / 20.0);
  EXPECT_EQ(rows[0]["seeds"].get<std::vector<std::uint64_t>>(),
            (std::vector<std::uint64_t>{2, 7, 11, 13, 14, 15, 16, 17, 18, 19, 20}));
  EXPECT_EQ(rows[5]["code"], "error");
  ASSERT_EQ(j["outcomes"].size(), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i)
    EXPECT_EQ(j["outcomes"][i]["code"], runs[i].code) << i;
  EXPECT_NE(j["table"].get<std::string>().find(FormatCodes(table)), std::string::npos);
}

}  // namespace
}  // namespace rampart::cli
