#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "planner/recovery_internal.hpp"
#include "planner/recovery_policies_internal.hpp"

namespace rampart::planner::internal {
namespace {

using Correction = RecoveryBudget::Correction;

void ExpectWellFormed(const RecoveryPolicy& p) {
  EXPECT_FALSE(p.name.empty());
  EXPECT_EQ(p.name.find(' '), std::string_view::npos) << p.name;
  EXPECT_FALSE(p.situation.empty()) << p.name;
  EXPECT_TRUE(p.cap == kSharedCap || p.cap > 0) << p.name << ": cap " << p.cap;
  EXPECT_FALSE(p.parameters.empty()) << p.name << " has no parameter";
  std::set<std::string_view> names;
  for (const PolicyParameter& q : p.parameters) {
    EXPECT_FALSE(q.name.empty()) << p.name;
    EXPECT_FALSE(q.unit.empty()) << p.name << " " << q.name;
    EXPECT_GE(q.error_model.size(), 20u) << p.name << " " << q.name << ": no error model";
    EXPECT_GT(q.value, 0) << p.name << " " << q.name;
    EXPECT_TRUE(names.insert(q.name).second) << p.name << ": " << q.name << " twice";
  }
}

TEST(RecoveryPolicies, EveryKindHasOneWellFormedRowWithAUniqueName) {
  ASSERT_EQ(RecoveryPolicies().size(), kRecoveryKinds);
  ASSERT_EQ(ConfirmPolicies().size(), kConfirmKinds);
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < kRecoveryKinds; ++i) {
    const auto kind = static_cast<RecoveryKind>(i);
    const RecoveryPolicy& p = PolicyOf(kind);
    SCOPED_TRACE(std::string(p.name));
    ExpectWellFormed(p);
    EXPECT_NE(p.use, PolicyUse::kConfirmation) << "a confirmation is never counted";
    EXPECT_TRUE(names.insert(p.name).second) << "named twice";
    // the name looks the kind up again: the mission log's kind strings map to the table
    ASSERT_TRUE(RecoveryKindNamed(p.name).has_value());
    EXPECT_EQ(*RecoveryKindNamed(p.name), kind);
  }
  for (std::size_t i = 0; i < kConfirmKinds; ++i) {
    const RecoveryPolicy& p = PolicyOf(static_cast<ConfirmKind>(i));
    SCOPED_TRACE(std::string(p.name));
    ExpectWellFormed(p);
    EXPECT_EQ(p.use, PolicyUse::kConfirmation);
    EXPECT_TRUE(names.insert(p.name).second) << "named twice";
    EXPECT_FALSE(RecoveryKindNamed(p.name).has_value()) << "a confirmation is not a recovery";
  }
  EXPECT_FALSE(RecoveryKindNamed("retry_crossbridge").has_value()) << "names are exact";
  EXPECT_FALSE(RecoveryKindNamed("").has_value());
}

TEST(RecoveryPolicies, TheMissionLogsKindStringsAreTheTables) {
  // the kind strings mission.json's recoveries store and events carry (docs/mission-log.md)
  EXPECT_EQ(PolicyOf(RecoveryKind::kRetryTurn).name, "retry_turn");
  EXPECT_EQ(PolicyOf(RecoveryKind::kRetryCrossBridge).name, "retry_crossBridge");
  EXPECT_EQ(PolicyOf(RecoveryKind::kFeltEdgeCorrected).name, "felt_edge_corrected");
  EXPECT_EQ(PolicyOf(RecoveryKind::kStraightToZone).name, "straight_to_zone");
  EXPECT_EQ(PolicyOf(ConfirmKind::kSightGap).name, "sight_gap");
  EXPECT_EQ(RetryOfTraverse("climbRamp"), RecoveryKind::kRetryClimbRamp);
  EXPECT_EQ(RetryOfTraverse("crossBridge"), RecoveryKind::kRetryCrossBridge);
  EXPECT_THROW(RetryOfTraverse("climb"), std::invalid_argument);
}

TEST(RecoveryPolicies, ARetrysBoundIsTheMissionOptionsDefault) {
  int retries = 0;
  for (const RecoveryPolicy& p : RecoveryPolicies()) {
    for (const PolicyParameter& q : p.parameters) {
      if (q.name != "MissionOptions::max_retries") continue;
      EXPECT_EQ(q.value, MissionOptions{}.max_retries) << p.name;
      ++retries;
    }
  }
  EXPECT_GE(retries, 7) << "the retries of the behaviours name their bound";
}

TEST(RecoveryPolicies, OnlyThePlacementTheRampsBackOffThePlanAndTheStanceAreNormalLoopCorrections) {
  std::set<std::string_view> corrections;
  for (const RecoveryPolicy& p : RecoveryPolicies())
    if (p.use == PolicyUse::kCorrection) corrections.insert(p.name);
  EXPECT_EQ(corrections, (std::set<std::string_view>{"retry_place", "ramp_back_off", "replan",
                                                     "turned_stance"}));
}

TEST(RecoveryBudget, EnforcesEachPolicysOwnCapUnderTheSharedOne) {
  MissionOptions o;  // recovery on, max_retries 3: the shared cap is 12 of each kind
  std::map<std::string, int> store;
  RecoveryBudget dut(o, store);
  EXPECT_EQ(dut.Cap(RecoveryKind::kRetryTurn), 12);
  EXPECT_EQ(dut.Cap(RecoveryKind::kRelookDrawer), 2);
  EXPECT_EQ(dut.Cap(RecoveryKind::kReplaceRamp), 3);
  EXPECT_EQ(dut.Cap(RecoveryKind::kStraightToZone), 1);
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(dut.TryTake(RecoveryKind::kRelookDrawer)) << k;
  EXPECT_FALSE(dut.Allows(RecoveryKind::kRelookDrawer));
  EXPECT_FALSE(dut.TryTake(RecoveryKind::kRelookDrawer));
  EXPECT_EQ(store.at("relook_drawer"), 2) << "a refused recovery is not counted";
  EXPECT_EQ(dut.Taken(RecoveryKind::kRelookDrawer), 2);
  // another kind's count is its own
  EXPECT_TRUE(dut.Allows(RecoveryKind::kEarlierLedge));
  EXPECT_EQ(dut.Taken(RecoveryKind::kEarlierLedge), 0);
  int retries = 0;
  while (dut.TryTake(RecoveryKind::kRetryTurn)) ++retries;
  EXPECT_EQ(retries, 12);
  EXPECT_EQ(store.at("retry_turn"), 12);
  EXPECT_EQ(store.size(), 2u) << "only taken kinds are in the store";

  // a smaller shared cap bounds a policy's own: max_retries 0 allows none
  o.max_retries = 0;
  EXPECT_EQ(dut.Cap(RecoveryKind::kReplaceRamp), 0);
  EXPECT_FALSE(dut.TryTake(RecoveryKind::kReplaceRamp));
  o.max_retries = 1;  // 4 each: replace_ramp's own 3 still binds, retry_climb's 4 does
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(dut.TryTake(RecoveryKind::kReplaceRamp)) << k;
  EXPECT_FALSE(dut.TryTake(RecoveryKind::kReplaceRamp));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(dut.TryTake(RecoveryKind::kRetryClimb)) << k;
  EXPECT_FALSE(dut.TryTake(RecoveryKind::kRetryClimb));
}

TEST(RecoveryBudget, WithRecoveryOffRefusesEveryRecoveryButAllowsCorrectionsWithinTheirBound) {
  MissionOptions o;
  o.recovery = false;
  std::map<std::string, int> store;
  RecoveryBudget dut(o, store);
  for (std::size_t i = 0; i < kRecoveryKinds; ++i) {
    const auto kind = static_cast<RecoveryKind>(i);
    EXPECT_FALSE(dut.Allows(kind)) << PolicyOf(kind).name;
    EXPECT_FALSE(dut.TryTake(kind)) << PolicyOf(kind).name;
    const Correction c = dut.Correct(kind, /*within_bound=*/true);
    EXPECT_EQ(c, PolicyOf(kind).use == PolicyUse::kCorrection ? Correction::kCorrection
                                                              : Correction::kRefused)
        << PolicyOf(kind).name;
    EXPECT_EQ(dut.Correct(kind, /*within_bound=*/false), Correction::kRefused)
        << PolicyOf(kind).name;
  }
  EXPECT_TRUE(store.empty()) << "nothing is counted with recovery off";
}

TEST(RecoveryBudget, WithRecoveryOnACorrectionIsARecoveryUnderItsCap) {
  MissionOptions o;
  o.max_retries = 1;  // 4 of each kind
  std::map<std::string, int> store;
  RecoveryBudget dut(o, store);
  // the caller's bound is the recovery-off one: with recovery on the budget's cap decides
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(dut.Correct(RecoveryKind::kReplan, /*within_bound=*/false), Correction::kRecovery);
  EXPECT_EQ(dut.Correct(RecoveryKind::kReplan, true), Correction::kRefused);
  EXPECT_EQ(store.at("replan"), 4);
}

TEST(RecoveryBudget, AFrameTheBeliefRejectedIsCountedPastTheCap) {
  MissionOptions o;
  o.max_retries = 1;
  std::map<std::string, int> store;
  RecoveryBudget dut(o, store);
  for (int k = 0; k < 6; ++k) dut.Take(RecoveryKind::kRejectFrame);
  EXPECT_EQ(store.at("reject_frame"), 6);
  EXPECT_FALSE(dut.Allows(RecoveryKind::kRejectFrame));
}

TEST(RecoveryPolicies, TheMarkdownTableHasARowForEveryKind) {
  const std::string table = PolicyTableMarkdown();
  std::istringstream in(table);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) rows += line.rfind("| `", 0) == 0 ? 1 : 0;
  EXPECT_EQ(rows, static_cast<int>(kRecoveryKinds + kConfirmKinds));
  EXPECT_NE(table.find("| `relook_drawer` | recovery | perceive | 2 |"), std::string::npos);
  EXPECT_NE(table.find("| `retry_turn` | recovery | act | shared |"), std::string::npos);
  EXPECT_NE(table.find("`kPlaceCorrections` = 2 count"), std::string::npos);
}

// docs/planner.md shows the registry as the code has it: the block between its two markers is
// PolicyTableMarkdown's output (when they differ, the code's table is written to
// $TMPDIR/recovery-policies.md, to paste between the markers).
TEST(RecoveryPolicies, TheDocumentedTableIsTheCodes) {
  const char* root = std::getenv("RAMPART_SOURCE_DIR");
  const std::filesystem::path doc =
      std::filesystem::path(root ? root : ".") / "docs" / "planner.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::string begin = "<!-- recovery-policies: begin -->\n";
  const std::string end = "<!-- recovery-policies: end -->";
  const std::size_t b = s.find(begin), e = s.find(end);
  ASSERT_NE(b, std::string::npos) << doc << ": no " << begin;
  ASSERT_NE(e, std::string::npos) << doc << ": no " << end;
  ASSERT_LT(b, e);
  const std::string want = PolicyTableMarkdown();
  if (s.substr(b + begin.size(), e - b - begin.size()) != want) {
    const std::filesystem::path out =
        std::filesystem::temp_directory_path() / "recovery-policies.md";
    std::ofstream(out) << want;
    ADD_FAILURE() << "docs/planner.md's registry table differs from the code's: " << out;
  }
}

}  // namespace
}  // namespace rampart::planner::internal
