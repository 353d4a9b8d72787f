// The shipped scenarios end to end (paper §V): `rampart run` with the scenario's own seed, then the
// verdict against the world's own check of it (outcome and judgement), the exit status and the
// decisions the world calls for (the structure, its pieces, where the robot truly ends). A
// situation a recovery is for is scripted in scripted_test.cpp, not found by replaying a seed.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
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

struct ScenarioRun {
  testing::CliResult cli;
  nlohmann::json log;
  std::filesystem::path dir;
};

ScenarioRun RunScenario(const std::string& scenario, const std::vector<std::string>& extra = {}) {
  ScenarioRun r;
  r.dir = testing::TempDir() / "out";
  std::vector<std::string> args = {"run", (testing::SourceDir() / scenario).string(), "--out",
                                   r.dir.string(), "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = testing::RunCli(args);
  std::ifstream in(r.dir / "mission.json");
  if (in) r.log = nlohmann::json::parse(in);
  return r;
}

std::vector<nlohmann::json> Events(const nlohmann::json& log, const std::string& kind) {
  std::vector<nlohmann::json> out;
  for (const auto& e : log["events"]) {
    if (e["kind"] == kind) out.push_back(e);
  }
  return out;
}

bool SchemaValid(const std::filesystem::path& log) {
  const std::string cmd =
      "python3 -c \"import json,jsonschema,sys; "
      "jsonschema.validate(json.load(open(sys.argv[1])), "
      "json.load(open(sys.argv[2])))\" '" +
      log.string() + "' '" + (testing::SourceDir() / "docs/mission-log.schema.json").string() + "'";
  return std::system(cmd.c_str()) == 0;
}

/** The last true pose of the timeline lies inside the world's goal zone (an axis-aligned or
 * rotated rectangle: its pose and size_m in mission.json come from the scenario's world). */
void ExpectEndsInsideTheGoalZone(const nlohmann::json& log) {
  const nlohmann::json* zone = nullptr;
  for (const auto& o : log["world"]["objects"])
    if (o["kind"] == "goal_zone") zone = &o;
  ASSERT_NE(zone, nullptr) << "the log carries the goal zone";
  ASSERT_FALSE(log["timeline"].empty());
  const auto& p = log["timeline"].back()["pose"];
  const double zx = (*zone)["pose"][0], zy = (*zone)["pose"][1], zyaw = (*zone)["pose"][5];
  const double dx = double(p[0]) - zx, dy = double(p[1]) - zy;
  const double u = std::cos(zyaw) * dx + std::sin(zyaw) * dy;
  const double v = -std::sin(zyaw) * dx + std::cos(zyaw) * dy;
  EXPECT_LE(std::abs(u), double((*zone)["size_m"][0]) / 2)
      << "true final x " << p[0] << " vs the zone centred at " << zx;
  EXPECT_LE(std::abs(v), double((*zone)["size_m"][1]) / 2)
      << "true final y " << p[1] << " vs the zone centred at " << zy;
  EXPECT_NEAR(double(p[2]), double((*zone)["pose"][2]), 0.02) << "on the zone's surface";
}

/** The verdict is @p outcome and the world's judgement of it agrees: a "completed" the world
 * confirms (every check holds), a "cannot" the world does not contradict (the shipped worlds state
 * no `expect:`, so it stays unchecked, never a false "cannot"). */
void ExpectTheVerdictTheWorldJudges(const ScenarioRun& r, const std::string& outcome) {
  ASSERT_TRUE(r.log.is_object()) << r.cli.out << r.cli.err;
  const auto& v = r.log["verdict"];
  EXPECT_EQ(v["outcome"], outcome) << v.dump();
  if (outcome == "completed") {
    EXPECT_EQ(v["judgement"], "completed") << v.dump();
    ASSERT_TRUE(v["world_check"].is_object()) << v.dump();
    EXPECT_TRUE(v["world_check"]["confirmed"].get<bool>()) << v["world_check"].dump();
    for (const auto& c : v["world_check"]["checks"])
      EXPECT_TRUE(c["holds"].get<bool>()) << c.dump();
  } else {
    EXPECT_EQ(v["judgement"], "cannot_unchecked") << v.dump();
  }
}

// Experiment I's end: the robot truly stands on the open drawer's top, 16 cm up, and the run
// completed.
void ExpectCompletedOnTheOpenDrawer(const nlohmann::json& log) {
  ASSERT_FALSE(log["timeline"].empty());
  EXPECT_NEAR(double(log["timeline"].back()["pose"][2]), 0.16, 0.01) << "on the open drawer";
  EXPECT_EQ(log["verdict"]["outcome"], "completed");
}

TEST(Experiment2, BuildsTheBridgeFromTheThreePiecesCrossesAndReachesTheGoal) {
  const ScenarioRun dut = RunScenario("data/scenarios/experiment2.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_NE(dut.cli.out.find("verdict: completed"), std::string::npos);
  ASSERT_TRUE(dut.log.is_object());
  EXPECT_EQ(dut.log["verdict"]["outcome"], "completed");
  // the decision: a bridge of the library across a gap feature, from the two wedges and the block
  const auto decisions = Events(dut.log, "structure_decision");
  ASSERT_EQ(decisions.size(), 1u);
  ASSERT_EQ(dut.log["structures"].size(), 1u);
  const auto& s = dut.log["structures"][0];
  EXPECT_EQ(s["kind"], "bridge");
  // the structure library's bridge for a 16 cm gap (paper: two wedges and a block)
  EXPECT_EQ(s["library_entry"], "bridge-160");
  std::vector<std::string> pieces = s["pieces"];
  std::sort(pieces.begin(), pieces.end());
  EXPECT_EQ(pieces, (std::vector<std::string>{"block_a", "wedge_a", "wedge_b"}));
  EXPECT_TRUE(s.contains("placed_pose"));
  const std::string feature = decisions[0]["feature"];
  EXPECT_NE(feature.find("char-"), std::string::npos);
  bool gap = false;
  for (const auto& c : dut.log["characterizations"])
    for (const auto& f : c["features"])
      if (f["id"] == feature) gap = std::string(f["template"]).rfind("gap", 0) == 0;
  EXPECT_TRUE(gap) << "the chosen feature is a gap";
  // reconfigurations: to pick up and place; the shipped design library gives the Arm a
  // climbBridge behaviour (data/library/smores-ep.yaml), so it crosses without going back to Car
  std::vector<std::string> reconf;
  for (const auto& e : Events(dut.log, "reconfiguration"))
    if (e["status"] == "completed")
      reconf.push_back(std::string(e["from"]) + "->" + std::string(e["to"]));
  EXPECT_NE(std::find(reconf.begin(), reconf.end(), "Car->Arm"), reconf.end());
  EXPECT_EQ(std::find(reconf.begin(), reconf.end(), "Arm->Car"), reconf.end());
  // phases in order
  std::vector<std::string> phases;
  for (const auto& e : Events(dut.log, "structure")) phases.push_back(e["phase"]);
  EXPECT_EQ(phases,
            (std::vector<std::string>{"assembly_started", "assembled", "placed", "crossed"}));
  // the paper's loop: the gap resolved (no behaviour crosses it: augment) before the decision;
  // the placed bridge joins the two regions in the belief, and the next resolution takes the
  // way over it before the crossing
  int resolved_gap = -1, decided = -1, joined = -1, way_over = -1, crossed = -1;
  const auto& events = dut.log["events"];
  for (int i = 0; i < static_cast<int>(events.size()); ++i) {
    const std::string kind = events[i]["kind"];
    const std::string text = events[i]["summary"];
    if (kind == "note" && resolved_gap < 0 && text.rfind("resolve go_to_goal: gap", 0) == 0 &&
        text.find("augment") != std::string::npos)
      resolved_gap = i;
    if (kind == "structure_decision") decided = i;
    if (kind == "note" && text.find("joins the two regions") != std::string::npos) joined = i;
    if (kind == "note" && text.find("the belief joins the robot's region") != std::string::npos)
      way_over = i;
    if (kind == "structure" && events[i]["phase"] == "crossed") crossed = i;
  }
  EXPECT_GE(resolved_gap, 0);
  EXPECT_LT(resolved_gap, decided);
  EXPECT_LT(decided, joined);
  EXPECT_LT(joined, way_over);
  EXPECT_LT(way_over, crossed);
  EXPECT_TRUE(std::filesystem::exists(dut.dir / "moments.png"));
  EXPECT_TRUE(std::filesystem::exists(dut.dir / "characterized-0.png"));
  EXPECT_TRUE(SchemaValid(dut.dir / "mission.json"));
  // the goal test: the robot truly ends inside the 25 cm zone (the simulator's truth in the log)
  ExpectEndsInsideTheGoalZone(dut.log);
}

std::vector<std::string> Reconfigurations(const nlohmann::json& log) {
  std::vector<std::string> out;
  for (const auto& e : Events(log, "reconfiguration"))
    if (e["status"] == "completed")
      out.push_back(std::string(e["from"]) + "->" + std::string(e["to"]));
  return out;
}

std::string TemplateOf(const nlohmann::json& log, const std::string& feature) {
  for (const auto& c : log["characterizations"])
    for (const auto& f : c["features"])
      if (f["id"] == feature) return f["template"];
  return "";
}

TEST(Experiment1, OpensTheDrawerFindsTheLedgeCarriesTheRampClimbsAndOpensTheSecondDrawer) {
  const ScenarioRun dut = RunScenario("data/scenarios/experiment1.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_EQ(dut.log["verdict"]["outcome"], "completed");
  // the decision: a ramp for the 16 cm ledge the open drawer's contents make, from the three
  // pieces of the assembled ramp (its block inferred under the upper wedge)
  const auto decisions = Events(dut.log, "structure_decision");
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(TemplateOf(dut.log, decisions[0]["feature"]).rfind("ledge", 0), 0u)
      << decisions[0]["feature"];
  ASSERT_EQ(dut.log["structures"].size(), 1u);
  const auto& s = dut.log["structures"][0];
  EXPECT_EQ(s["kind"], "ramp");
  EXPECT_EQ(s["library_entry"], "ramp-160");
  std::vector<std::string> pieces = s["pieces"];
  std::sort(pieces.begin(), pieces.end());
  EXPECT_EQ(pieces, (std::vector<std::string>{"ramp_block", "ramp_high", "ramp_low"}));
  // fetched assembled: no assembly, then placed and climbed
  std::vector<std::string> phases;
  for (const auto& e : Events(dut.log, "structure")) phases.push_back(e["phase"]);
  EXPECT_EQ(phases, (std::vector<std::string>{"assembled", "placed", "climbed"}));
  // Arm to open the drawers, carry and climb (the library's Arm climbs ramps); Car to inspect
  EXPECT_EQ(Reconfigurations(dut.log), (std::vector<std::string>{"Car->Arm", "Arm->Car"}));
  // the actions of the task controller, in order
  std::vector<std::string> actions;
  for (const auto& e : Events(dut.log, "action"))
    if (e["status"] == "completed") actions.push_back(e["action"]);
  EXPECT_EQ(actions, (std::vector<std::string>{"explore", "open_drawer", "climb_drawer",
                                               "open_second_drawer", "inspect"}));
  // the robot truly ends up on the drawer's contents, 16 cm up
  EXPECT_NEAR(double(dut.log["timeline"].back()["pose"][2]), 0.16, 0.01);
  // the bindings name the drawers (`open_drawer: 1`, `open_drawer: 2`) and the robot opened those:
  // the world check reads how far each is truly open (0.25 m from the floor, 0.08 m from above)
  std::vector<std::string> details;
  for (const auto& c : dut.log["verdict"]["world_check"]["checks"])
    if (c["what"] == "drawer_open") details.push_back(c["detail"]);
  ASSERT_EQ(details.size(), 2u);
  EXPECT_NE(details[0].find("drawer 1 is truly open 0.250 m"), std::string::npos) << details[0];
  EXPECT_NE(details[1].find("drawer 2 is truly open 0.080 m"), std::string::npos) << details[1];
  EXPECT_TRUE(SchemaValid(dut.dir / "mission.json"));
}

TEST(Experiment1Recovery, ARampForADrawerThatCameOutLessIsSetAgainstItAndClimbed) {
  // the world scripts the situation (no faults): the shallow desk's drawer comes out 0.234 m where
  // the robot pulls 0.25 m, so a ramp set by the pull would be short of it. Set by the drawer as
  // perceived (or, when the climb meets the drop at the ramp's top, set again nearer:
  // replace_ramp), the ramp is climbed and the second drawer opened from the first one's contents
  const ScenarioRun dut = RunScenario("tests/integration/data/experiment1-stuck-drawer.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  std::vector<std::string> phases;
  for (const auto& e : Events(dut.log, "structure")) phases.push_back(e["phase"]);
  ASSERT_FALSE(phases.empty());
  EXPECT_EQ(phases.back(), "climbed");
  const auto& checks = dut.log["verdict"]["world_check"]["checks"];
  ASSERT_FALSE(checks.empty());
  EXPECT_NE(std::string(checks[0]["detail"]).find("drawer 1 is truly open 0.234 m"),
            std::string::npos)
      << checks[0]["detail"];
  EXPECT_TRUE(dut.log["verdict"]["world_check"]["confirmed"].get<bool>());
  // the robot truly ends up on the drawer's contents, 16 cm up, and opened drawer 2 from there
  ExpectCompletedOnTheOpenDrawer(dut.log);
  EXPECT_TRUE(SchemaValid(dut.dir / "mission.json"));
}

TEST(Experiment1LabelNearSide, ADriveToTheSecondDrawerStoppedOnItsWayIsTurnedToFaceTheFront) {
  // the world scripts the situation (no faults): the label 0.20 m off the desk's middle, so from
  // drawer 1's contents the stance before drawer 2 lies to the side of where the ramp left the
  // robot, and the drive there stops at the drawer's side before its last turn. Turned to face
  // the front where it stopped, the robot opens drawer 2 at the first attempt.
  const ScenarioRun dut = RunScenario("tests/integration/data/experiment1-label-near-side.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  ExpectCompletedOnTheOpenDrawer(dut.log);
  // the events of open_second_drawer: its drive stopped, then the robot turned (not a look
  // around's turn), then openDrawer succeeded
  bool in_action = false, stopped = false, faced = false, opened = false;
  for (const nlohmann::json& e : Events(dut.log, "behaviour")) {
    const std::string action = e.value("action", "");
    if (action == "open_second_drawer") in_action = true;
    if (!in_action || opened) continue;
    if (e["behaviour"] == "drive" && e["status"] == "failed") stopped = true;
    if (stopped && action == "open_second_drawer" && e["behaviour"] == "turn" &&
        e["status"] == "completed")
      faced = true;
    if (action == "open_second_drawer" && e["behaviour"] == "openDrawer" &&
        e["status"] != "started") {
      EXPECT_EQ(e["status"], "completed") << "openDrawer attempted facing away from the front";
      if (e["status"] == "completed") opened = true;
    }
  }
  EXPECT_TRUE(stopped) << "the situation did not arise: the drive to drawer 2 was not stopped";
  EXPECT_TRUE(faced) << "no turn to the front after the stopped drive";
  EXPECT_TRUE(opened);
  for (const nlohmann::json& e : Events(dut.log, "recovery"))
    EXPECT_NE(e["action"], "retry_open_drawer") << e["summary"];
}

TEST(Experiment1Empty, AnEmptyDrawerMakesNoLedgeSoTheTaskCannotBeCompleted) {
  const ScenarioRun dut = RunScenario("data/scenarios/experiment1-empty.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "cannot_complete");
  ASSERT_EQ(dut.cli.exit_code, 3) << dut.cli.out << dut.cli.err;
  EXPECT_EQ(dut.log["verdict"]["outcome"], "cannot_complete");
  const std::string reason = dut.log["verdict"]["reason"];
  EXPECT_NE(reason.find("no ledge feature"), std::string::npos) << reason;
  EXPECT_NE(reason.find("holds nothing to climb onto"), std::string::npos) << reason;
  EXPECT_EQ(dut.log["verdict"]["code"], "no_ledge");
  // the verdict is characterization's: the map it was taken on holds no ledge feature that
  // starts in the robot's region
  ASSERT_FALSE(dut.log["characterizations"].empty());
  const auto& last = dut.log["characterizations"].back();
  for (const auto& f : last["features"]) {
    const std::string name = f["template"];
    EXPECT_FALSE(name.rfind("ledge", 0) == 0 && f["regions"][0] == last["robot_region"])
        << f.dump().substr(0, 200);
  }
  EXPECT_TRUE(Events(dut.log, "structure_decision").empty());
  EXPECT_TRUE(dut.log["structures"].empty());
  // it did open the drawer (as the Arm) before concluding
  EXPECT_EQ(Reconfigurations(dut.log), (std::vector<std::string>{"Car->Arm"}));
  bool opened = false;
  for (const auto& e : Events(dut.log, "action"))
    opened |= e["action"] == "open_drawer" && e["status"] == "completed";
  EXPECT_TRUE(opened);
  EXPECT_TRUE(SchemaValid(dut.dir / "mission.json"));
}

TEST(NoBuild, AGoalOnTheRobotsOwnTableIsReachedWithoutBuilding) {
  const ScenarioRun dut = RunScenario("data/scenarios/no-build.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Events(dut.log, "structure_decision").empty());
  EXPECT_TRUE(dut.log["structures"].empty());
  EXPECT_TRUE(SchemaValid(dut.dir / "mission.json"));
  ExpectEndsInsideTheGoalZone(dut.log);
}

// The zone 0.7 m ahead on a table too short for any stance 1 m from it (tests/integration/data/
// small-table-zone.yaml): its first sighting has no extent (its near part within the camera's
// 0.6 m minimum range), the 1 m stance on the robot's side lies off the table's end and stops the
// drive at the edge; see_zone_whole looks from the nearer stance on known free ground instead,
// and the robot ends in the zone, as the world says.
TEST(SmallTableZone, AZoneNearerThanTheMinimumRangeIsSeenWholeFromANearerStance) {
  for (const char* seed : {"1", "2"}) {
    SCOPED_TRACE(seed);
    const ScenarioRun dut =
        RunScenario("tests/integration/data/small-table-zone.yaml", {"--seed", seed});
    ExpectTheVerdictTheWorldJudges(dut, "completed");
    ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
    ExpectEndsInsideTheGoalZone(dut.log);
    bool nearer = false;
    for (const nlohmann::json& e : dut.log["events"]) {
      const std::string s = e.value("summary", "");
      if (s.find("see_zone_whole") != std::string::npos &&
          s.find(", 0.88 m from") != std::string::npos)
        nearer = true;
    }
    EXPECT_TRUE(nearer) << "no stance 0.88 m from the zone";
    EXPECT_TRUE(Events(dut.log, "structure_decision").empty());
  }
}

// The drawers' label 7 cm from the desk's side edge, the estimate's heading 5 deg off after the
// label was mapped (a scripted slip on the last turn of the look around, no random fault): the
// robot faces the label and sights it again in fresh frames before it drives to the front, so
// the drive shares the estimate's error and ends before the front, not beside the desk. The
// lowest drawer is opened; it is empty, and the run ends "cannot" as the world says. Without
// the sighting the robot drives 8-9 cm to the side, and no front is in the arm's reach.
TEST(DrawerLabelNearSide, TheLabelIsSightedAgainBeforeTheApproachAndTheDrawerOpens) {
  const ScenarioRun dut =
      RunScenario("tests/integration/data/drawer-label-near-side.yaml", {"--fault-scale", "0"});
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  bool sighted = false, opened = false;
  for (const nlohmann::json& e : dut.log["events"]) {
    const std::string s = e.value("summary", "");
    sighted |= s.find("label sighted again before the approach") != std::string::npos;
    opened |= s.find("drawer 1 pulled open") != std::string::npos;
  }
  EXPECT_TRUE(sighted);
  EXPECT_TRUE(opened);
  EXPECT_EQ(dut.log["verdict"]["outcome"], "cannot_complete") << dut.log["verdict"].dump();
  EXPECT_EQ(dut.log["verdict"]["judgement"], "confirmed_cannot") << dut.log["verdict"].dump();
  EXPECT_EQ(dut.log["verdict"]["code"], "no_ledge") << dut.log["verdict"].dump();
}

// A gap whose two sides meet on the map along the feature's axis (a cell level with both tables at
// its origin, tests/integration/data/experiment2-oblique-edge.yaml) while the terrain keeps them
// two regions: before "no gap to bridge there" is drawn, the gap is seen again in fresh frames from
// before it (remeasure_gap), measured there, and bridged; the robot ends in the zone.
TEST(Experiment2ObliqueEdge, AGapWhoseSidesMeetOnTheMapIsMeasuredAgainInFreshFrames) {
  const ScenarioRun dut = RunScenario("tests/integration/data/experiment2-oblique-edge.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  ExpectEndsInsideTheGoalZone(dut.log);
  const nlohmann::json& events = dut.log["events"];
  std::size_t met = events.size();
  for (std::size_t i = 0; i < events.size() && met == events.size(); ++i) {
    const std::string s = events[i].value("summary", "");
    if (s.find("measured 0.000 m wide") != std::string::npos) met = i;
  }
  ASSERT_LT(met, events.size()) << "the situation did not arise: no gap measured 0 m on the map";
  // the next decision after the reading: the fresh look, not a recovery for a map without a
  // feature (reperceive, fresh_map)
  bool looked = false;
  for (std::size_t i = met + 1; i < events.size() && !looked; ++i) {
    const std::string s = events[i].value("summary", "");
    ASSERT_NE(events[i]["kind"], "recovery") << s;
    if (s.find("confirm (remeasure_gap)") != std::string::npos) looked = true;
  }
  ASSERT_TRUE(looked);
  // measured on the fresh map near the gap's 0.16 m, and bridged
  bool measured = false;
  for (const nlohmann::json& e : Events(dut.log, "note")) {
    const std::string s = e.value("summary", "");
    std::smatch m;
    if (std::regex_search(s, m,
                          std::regex(R"(the fresh look measures the gap ([0-9.]+) m wide)"))) {
      EXPECT_NEAR(std::stod(m[1].str()), 0.16, 0.03) << s;
      measured = true;
    }
  }
  EXPECT_TRUE(measured);
  EXPECT_FALSE(Events(dut.log, "structure_decision").empty());
}

TEST(GapTooWide, EndsCannotBeCompletedWithTheReason) {
  const ScenarioRun dut = RunScenario("data/scenarios/gap-too-wide.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "cannot_complete");
  ASSERT_EQ(dut.cli.exit_code, 3) << dut.cli.out << dut.cli.err;
  EXPECT_EQ(dut.log["verdict"]["outcome"], "cannot_complete");
  EXPECT_NE(std::string(dut.log["verdict"]["reason"]).find("no feature links"), std::string::npos);
  EXPECT_TRUE(dut.log["structures"].empty());
}

// Tables 24 cm apart: the gap is measured, the library's four-piece bridge for it (named by the
// gap it serves) is built from both wedges and both blocks, each piece set against the neighbour
// the robot re-perceived, carried, placed along the gap's squared axis and crossed.
TEST(WideGapBridge, ChoosesBuildsAndCrossesTheFourPieceBridgeForA24cmGap) {
  const ScenarioRun dut = RunScenario("data/scenarios/wide-gap-bridge.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_EQ(dut.log["verdict"]["outcome"], "completed");
  ASSERT_EQ(dut.log["structures"].size(), 1u);
  const auto& s = dut.log["structures"][0];
  EXPECT_EQ(s["library_entry"], "bridge-240");
  std::vector<std::string> pieces = s["pieces"];
  std::sort(pieces.begin(), pieces.end());
  EXPECT_EQ(pieces, (std::vector<std::string>{"block_a", "block_b", "wedge_a", "wedge_b"}));
  // every measurement of the gap is its true width (24 cm) within 2 cm on the map that chose the
  // bridge, and within 3 cm on a second look in fresh frames (from 0.8 m its near edge is sampled
  // about 3 cm apart)
  int measured = 0;
  for (const auto& e : Events(dut.log, "perception")) {
    const std::string text = e["summary"];
    std::smatch m;
    if (std::regex_search(text, m, std::regex("measured ([0-9.]+) m wide"))) {
      EXPECT_NEAR(std::stod(m[1]), 0.24, measured == 0 ? 0.02 : 0.03) << text;
      ++measured;
    }
  }
  EXPECT_GE(measured, 1);
  ExpectEndsInsideTheGoalZone(dut.log);
}

// The pink zone on a 24 cm platform: the ledge measured 0.24 m, ramp-240 (three wedges on stacks
// of 0, 1 and 2 blocks) built from the six pieces lying apart on the floor, each stacked piece set
// on the piece below as re-perceived, carried whole to the ledge, placed and climbed.
TEST(TallerLedge, BuildsTheTallerRampFromSixPiecesAndClimbsToTheGoal) {
  const ScenarioRun dut = RunScenario("data/scenarios/taller-ledge.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  ASSERT_EQ(dut.log["structures"].size(), 1u);
  EXPECT_EQ(dut.log["structures"][0]["library_entry"], "ramp-240");
  EXPECT_EQ(dut.log["structures"][0]["pieces"].size(), 6u);
  std::vector<std::string> phases;
  for (const auto& e : Events(dut.log, "structure")) phases.push_back(e["phase"]);
  EXPECT_EQ(phases,
            (std::vector<std::string>{"assembly_started", "assembled", "placed", "climbed"}));
  ExpectEndsInsideTheGoalZone(dut.log);
}

// Two structures: no feature links the floor to platform B, so the assembled ramp is carried to
// platform A's edge and climbed; there the 16 cm gap is found and bridge-160 built from the pieces
// on A at a site where every piece and stance of its plan lies on A (ChooseSite), crossed to B.
TEST(RampAndBridge, ClimbsOntoTheFirstPlatformThenBridgesToTheGoal) {
  const ScenarioRun dut = RunScenario("data/scenarios/ramp-and-bridge.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  ASSERT_EQ(dut.log["structures"].size(), 2u);
  EXPECT_EQ(dut.log["structures"][0]["kind"], "ramp");
  EXPECT_EQ(dut.log["structures"][1]["kind"], "bridge");
  EXPECT_EQ(dut.log["structures"][0]["library_entry"], "ramp-160");
  EXPECT_EQ(dut.log["structures"][1]["library_entry"], "bridge-160");
  std::vector<std::string> pieces = dut.log["structures"][1]["pieces"];
  std::sort(pieces.begin(), pieces.end());
  EXPECT_EQ(pieces, (std::vector<std::string>{"block_a", "wedge_a", "wedge_b"}));
  std::vector<std::string> phases;
  for (const auto& e : Events(dut.log, "structure")) phases.push_back(e["phase"]);
  EXPECT_EQ(phases, (std::vector<std::string>{"assembled", "placed", "climbed", "assembly_started",
                                              "assembled", "placed", "crossed"}));
  ExpectEndsInsideTheGoalZone(dut.log);
}

// Where the ramp goes against platform A, judged against the world: A's top, 0.8 m x 0.9 m, holds
// the bridge's three pieces near its far half and its sides, and the match of the ledge template
// nearest the goal is at a corner. The ramp is set where the top continues to both sides and
// nothing lies on the strip the climb lands on (LedgeClimbPoint): its axis meets A's face at least
// 20 cm from A's corners, the climb is not stopped (no piece in its way), and from where it lands
// the robot sees and reaches all three pieces of A (the bridge is built from them).
TEST(RampAndBridge, TheRampGoesWhereTheTopHasRoomBesideThePiecesLyingOnIt) {
  const ScenarioRun dut = RunScenario("data/scenarios/ramp-and-bridge.yaml");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  double placed_at = -1;
  for (const auto& e : Events(dut.log, "structure"))
    if (placed_at < 0 && std::string(e["summary"]).rfind("ramp-160 placed", 0) == 0)
      placed_at = e["t_s"];
  ASSERT_GE(placed_at, 0.0);
  const nlohmann::json* at = nullptr;
  for (const auto& t : dut.log["timeline"])
    if (double(t["t_s"]) <= placed_at + 1e-6) at = &t;
  ASSERT_NE(at, nullptr);
  Eigen::Vector2d high(0, 0);
  double yaw = 0;
  for (const auto& p : (*at)["pieces"]) {
    if (p["id"] != "ramp_high") continue;
    high = Eigen::Vector2d(double(p["pose"][0]), double(p["pose"][1]));
    yaw = p["pose"][5];
  }
  // the ramp's axis, as it truly lies, against platform A's corners (centre (1.30, 0), 0.8 m x
  // 0.9 m)
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));
  for (const double cx : {0.90, 1.70}) {
    for (const double cy : {-0.45, 0.45}) {
      const Eigen::Vector2d c = Eigen::Vector2d(cx, cy) - high;
      EXPECT_GT(std::abs(c.x() * u.y() - c.y() * u.x()), 0.20)
          << "the ramp's axis passes within 20 cm of A's corner " << cx << ", " << cy;
    }
  }
  for (const auto& e : Events(dut.log, "behaviour"))
    EXPECT_EQ(std::string(e["summary"]).find("climbRamp failed"), std::string::npos)
        << e["summary"];
  ASSERT_EQ(dut.log["structures"].size(), 2u);
  std::vector<std::string> pieces = dut.log["structures"][1]["pieces"];
  std::sort(pieces.begin(), pieces.end());
  EXPECT_EQ(pieces, (std::vector<std::string>{"block_a", "wedge_a", "wedge_b"}));
}

// A 6 cm platform: the design library's Proboscis climbs ledges up to 7 cm (climbUpLedge), so the
// robot reconfigures, climbs it unaided (the simulator's ClimbLedge) and builds nothing, although
// a wedge lies nearby.
TEST(SmallLedge, ClimbsALedgeTheLibraryClimbsUnaidedAndBuildsNothing) {
  const ScenarioRun dut = RunScenario("data/scenarios/small-ledge.yaml");
  ExpectTheVerdictTheWorldJudges(dut, "completed");
  ASSERT_EQ(dut.cli.exit_code, 0) << dut.cli.out << dut.cli.err;
  EXPECT_EQ(dut.log["verdict"]["outcome"], "completed");
  EXPECT_TRUE(Events(dut.log, "structure_decision").empty());
  EXPECT_TRUE(dut.log["structures"].empty());
  EXPECT_EQ(Reconfigurations(dut.log),
            (std::vector<std::string>{"Car->Proboscis", "Proboscis->Car"}));
  bool climbed = false;
  for (const auto& e : Events(dut.log, "note"))
    climbed |= std::string(e["summary"]).find("climbed the 0.06") != std::string::npos;
  EXPECT_TRUE(climbed);
  // the ledge is in view from the start: the go_to is resolved on the characterized map before
  // any drive (a ledge the Proboscis climbs: reconfigure), so no drive stops at the ledge
  bool resolved = false;
  for (const auto& e : Events(dut.log, "note"))
    resolved |= std::string(e["summary"]).rfind("resolve go_to_goal: ledge", 0) == 0 &&
                std::string(e["summary"]).find("reconfigure to Proboscis") != std::string::npos;
  EXPECT_TRUE(resolved);
  for (const auto& e : Events(dut.log, "behaviour"))
    EXPECT_NE(e["status"], "failed") << e["summary"];
  EXPECT_TRUE(SchemaValid(dut.dir / "mission.json"));
  ExpectEndsInsideTheGoalZone(dut.log);
}

TEST(BadInput, AnUnrealizableTaskIsAVerdictWithItsExplanation) {
  const ScenarioRun dut = RunScenario("tests/integration/data/unrealizable.yaml");
  EXPECT_EQ(dut.cli.exit_code, 3) << dut.cli.out << dut.cli.err;
  EXPECT_NE(dut.cli.out.find("unrealizable"), std::string::npos) << dut.cli.out;
  EXPECT_NE(dut.cli.out.find("go_to_goal"), std::string::npos) << dut.cli.out;
}

TEST(BadInput, AMisspeltPropositionInTheBindingsIsExit2WithTheNearestName) {
  const ScenarioRun dut = RunScenario("tests/integration/data/bad-binding.yaml");
  EXPECT_EQ(dut.cli.exit_code, 2);
  EXPECT_NE(dut.cli.err.find("bad-binding.yaml:14:5"), std::string::npos) << dut.cli.err;
  EXPECT_NE(dut.cli.err.find("did you mean 'in_goal_zone'"), std::string::npos) << dut.cli.err;
  EXPECT_FALSE(std::filesystem::exists(dut.dir / "mission.json"));
}

TEST(BadInput, ASentenceOutsideTheTaskLanguageIsExit2WithFileAndLine) {
  const ScenarioRun dut = RunScenario("tests/integration/data/bad-sentence.yaml");
  EXPECT_EQ(dut.cli.exit_code, 2);
  EXPECT_NE(dut.cli.err.find("bad-sentence.task:2"), std::string::npos) << dut.cli.err;
  EXPECT_FALSE(std::filesystem::exists(dut.dir / "mission.json"));
}

TEST(BadInput, AnUnknownScenarioKeyIsExit2) {
  const ScenarioRun dut = RunScenario("tests/integration/data/unknown-key.yaml");
  EXPECT_EQ(dut.cli.exit_code, 2);
  EXPECT_NE(dut.cli.err.find("flavour"), std::string::npos) << dut.cli.err;
}

// Runs 20 seeds of @p scenario with its default noise and faults and checks that the outcome table
// accounts for every run in the paper's categories (plus its own `cannot` and `error` rows).
void ExpectTwentySeedsAddUp(const std::string& scenario) {
  const testing::CliResult dut =
      testing::RunCli({"batch", (testing::SourceDir() / scenario).string(), "--runs", "20",
                       "--seed", "1", "--jobs", "2"});
  ASSERT_EQ(dut.exit_code, 0) << dut.err;
  int total = 0;
  for (const char* k : {"success", "perception", "navigation", "hardware", "setup"}) {
    const std::regex row(std::string("\\n") + k + "\\s+(\\d+)\\s");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dut.out, m, row)) << k << "\n" << dut.out;
    total += std::stoi(m[1]);
  }
  // runs that ended with a "cannot be completed" verdict (or an input error) have their own rows,
  // printed only when there are some
  for (const char* k : {"cannot", "error"}) {
    const std::regex row(std::string("\\n") + k + "\\s+(\\d+)\\s");
    std::smatch m;
    if (std::regex_search(dut.out, m, row)) total += std::stoi(m[1]);
  }
  EXPECT_EQ(total, 20) << dut.out;
  EXPECT_NE(dut.out.find("20 runs"), std::string::npos);
}

TEST(Batch, TwentySeedsOfExperiment2AddUpInThePapersCategories) {
  ExpectTwentySeedsAddUp("data/scenarios/experiment2.yaml");
}

TEST(Batch, TwentySeedsOfExperiment1AddUpInThePapersCategories) {
  ExpectTwentySeedsAddUp("data/scenarios/experiment1.yaml");
}

}  // namespace
}  // namespace rampart
