// The structure's assembly plan drives its construction, end to end: `rampart run` logs the
// plan's controller, its states step by step as each construction action is confirmed, and the
// viewer's timeline shows it while it runs (docs/mission-log.md, docs/planner.md).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

nlohmann::json RunLog(const std::string& scenario, const std::vector<std::string>& extra) {
  const std::filesystem::path dir = testing::TempDir() / "out";
  std::vector<std::string> args = {"run", (testing::SourceDir() / scenario).string(), "--out",
                                   dir.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const testing::CliResult r = testing::RunCli(args);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(dir / "mission.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json();
}

const nlohmann::json* ControllerNamed(const nlohmann::json& log, const std::string& id) {
  for (const auto& c : log["controllers"])
    if (c["id"] == id) return &c;
  return nullptr;
}

/** The true propositions of each state of controller @p c. */
std::map<int, std::set<std::string>> TrueIn(const nlohmann::json& c) {
  std::map<int, std::set<std::string>> out;
  for (const auto& s : c["states"])
    out[s["id"].get<int>()] = s["true"].get<std::set<std::string>>();
  return out;
}

TEST(AssemblyPlan, ABridgeIsBuiltStepByStepAsItsPlanSaysAndEachPlacementIsSeenFirst) {
  // noise only: the bridge is built at the site from its three pieces
  const nlohmann::json log = RunLog("data/scenarios/experiment2.yaml", {"--fault-scale", "0"});
  ASSERT_TRUE(log.is_object());
  ASSERT_EQ(log["verdict"]["outcome"], "completed");
  ASSERT_EQ(log["structures"].size(), 1u);
  const nlohmann::json& structure = log["structures"][0];
  ASSERT_EQ(structure["assembly_plan"], "assembly-0");
  const nlohmann::json* plan = ControllerNamed(log, "assembly-0");
  ASSERT_NE(plan, nullptr);
  EXPECT_EQ((*plan)["kind"], "assembly");
  const auto truth = TrueIn(*plan);
  const std::size_t pieces = structure["pieces"].size();

  // the plan's states as the run entered them: step 0, 1, … 2·pieces, then complete
  std::vector<std::pair<double, int>> entered;
  for (const auto& e : log["events"])
    if (e["kind"] == "controller_state" && e["controller"] == "assembly-0")
      entered.emplace_back(e["t_s"].get<double>(), e["state"].get<int>());
  ASSERT_EQ(entered.size(), 2 * pieces + 1);
  for (std::size_t i = 0; i < entered.size(); ++i) {
    const std::set<std::string>& on = truth.at(entered[i].second);
    EXPECT_TRUE(on.count("step=" + std::to_string(i))) << "state " << entered[i].second;
    EXPECT_EQ(on.count("complete") > 0, i + 1 == entered.size());
    if (i + 1 < entered.size()) {
      // a pick-up, then its placement, alternately
      EXPECT_TRUE(on.count(i % 2 == 0 ? "pickUpWedge" : "placeWedge") ||
                  on.count(i % 2 == 0 ? "pickUpBlock" : "placeBlock"))
          << "state " << entered[i].second;
    }
  }
  // each placement is done only after the robot looked at the piece placed: between the state
  // that names the placement and the one after it lies a piece event "placed" (seen where it
  // landed) or, for a piece whose tag is out of view after the release (a wedge's incline seen
  // from behind), the look's perception event saying it was not seen (what: "lost")
  for (std::size_t i = 1; i + 1 < entered.size(); i += 2) {
    bool looked = false;
    for (const auto& e : log["events"]) {
      if (e["t_s"] < entered[i].first || e["t_s"] > entered[i + 1].first) continue;
      if (e["kind"] == "piece" && e["phase"] == "placed") looked = true;
      if (e["kind"] == "perception" && e.value("what", "") == "lost" &&
          std::string(e["summary"]).find("not seen afterwards") != std::string::npos)
        looked = true;
    }
    EXPECT_TRUE(looked) << "placement step " << i / 2 << " done at " << entered[i + 1].first
                        << " s without a look at the placed piece";
  }
  // the timeline shows the plan while it runs, and not before
  bool shown_before = false, shown_during = false;
  for (const auto& s : log["timeline"]) {
    bool has = false;
    for (const auto& c : s["controllers"]) has |= c["controller"] == "assembly-0";
    if (s["t_s"] < entered.front().first) shown_before |= has;
    if (s["t_s"] > entered.front().first && s["t_s"] < entered.back().first) shown_during |= has;
  }
  EXPECT_FALSE(shown_before);
  EXPECT_TRUE(shown_during);
}

TEST(AssemblyPlan, ARampFoundAssembledCompletesItsPlanAtOnce) {
  // Experiment I: the ramp is fetched assembled (paper §V-A)
  const nlohmann::json log = RunLog("data/scenarios/experiment1.yaml", {"--fault-scale", "0"});
  ASSERT_TRUE(log.is_object());
  ASSERT_EQ(log["verdict"]["outcome"], "completed");
  ASSERT_FALSE(log["structures"].empty());
  const nlohmann::json* plan = ControllerNamed(log, log["structures"][0]["assembly_plan"]);
  ASSERT_NE(plan, nullptr);
  std::vector<double> times;
  std::vector<std::string> summaries;
  for (const auto& e : log["events"])
    if (e["kind"] == "controller_state" && e["controller"] == (*plan)["id"]) {
      times.push_back(e["t_s"].get<double>());
      summaries.push_back(e["summary"].get<std::string>());
    }
  ASSERT_EQ(times.size(), 2 * log["structures"][0]["pieces"].size() + 1);
  EXPECT_DOUBLE_EQ(times.front(), times.back());
  for (std::size_t i = 1; i < summaries.size(); ++i)
    EXPECT_NE(summaries[i].find("stands assembled"), std::string::npos) << summaries[i];
}

}  // namespace
}  // namespace rampart
