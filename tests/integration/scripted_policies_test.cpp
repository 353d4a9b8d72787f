// Recovery policies of the registry (src/planner/recovery_policies.cpp) on scripted situations:
// a shipped world with no random fault (`--fault-scale 0`: the sensor and odometry noise only)
// and one stated error (`script:`, docs/simulation.md "Scripted faults") that calls for the
// policy; the policy's recovery event appears in mission.json, and what it achieves is checked
// against the world (where the pieces truly lie, the world's check of the verdict). Neither the
// seed's trajectory nor the exact list of recoveries is asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "scripted_run.hpp"

namespace rampart {
namespace {

using testing::Events;
using testing::ExpectCompletedAsTheWorldConfirms;
using testing::ExpectOnlyTheScriptedFault;
using testing::RunScripted;
using testing::RunScriptedFrom;
using testing::RunSituation;
using testing::ScriptedRun;
using testing::Situation;

/** The recovery events of policy @p action, in order. */
std::vector<std::string> RecoveriesOf(const nlohmann::json& log, const std::string& action) {
  std::vector<std::string> out;
  for (const auto& e : Events(log, "recovery"))
    if (e["action"] == action) out.push_back(e["summary"]);
  return out;
}

/** The bridge built is bridge-160 of the three pieces, all of them truly at the tables' height. */
void ExpectTheLongBridgeOnTheTables(const nlohmann::json& log) {
  ASSERT_EQ(log["structures"].size(), 1u);
  EXPECT_EQ(log["structures"][0]["library_entry"], "bridge-160");
  testing::ExpectTheBridgeOnTheTables(log);
}

/** How many structure events say @p part. */
int StructureEvents(const nlohmann::json& log, const std::string& part) {
  int n = 0;
  for (const auto& e : Events(log, "structure"))
    n += std::string(e["summary"]).find(part) != std::string::npos ? 1 : 0;
  return n;
}

/** The shift along the gap's axis a felt_edge event states ("felt +0.086 m along"). */
double FeltShift(const std::string& summary) {
  const std::regex shift(R"(felt ([-+0-9.]+) m along the gap's axis)");
  std::smatch m;
  if (!std::regex_search(summary, m, shift)) {
    ADD_FAILURE() << "no shift in: " << summary;
    return 0;
  }
  return std::stod(m[1]);
}

// Experiment II, the robot believing its front camera 5 cm further back along its axis than it
// is (a camera mounted short, as perception.camera_miscalibration): the map puts both edges of
// the gap about 5 cm nearer, and the map's widening a little more. The drive towards the gap
// stops where the wheels feel the drop, 5-10 cm beyond the near edge the map shows; the bridge
// moves with the felt edge (felt_edge), so its near end rests on the near table and its far end
// reaches the far one, and the robot crosses it. Without the policy the bridge is set where the
// map puts the gap, short by the camera's error.
TEST(ScriptedPolicy, TheBridgeMovesWithTheNearEdgeTheWheelsFeltBeyondTheMapsEdge) {
  const ScriptedRun dut =
      RunScripted("experiment2.yaml", "  - {kind: camera_mount, along: -0.05}\n");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "perception.camera_miscalibration");
  const std::vector<std::string> felt = RecoveriesOf(dut.log, "felt_edge");
  ASSERT_FALSE(felt.empty());
  // the wheels felt the edge beyond the map's by the camera's 5 cm, within the policy's window
  EXPECT_GE(FeltShift(felt.front()), 0.04) << felt.front();
  EXPECT_LE(FeltShift(felt.front()), 0.10) << felt.front();
  ExpectTheLongBridgeOnTheTables(dut.log);
  ExpectCompletedAsTheWorldConfirms(dut);
}

// Experiment II, the front camera believed 3 cm further back along its axis than it is (mounted
// short, as perception.camera_miscalibration): the first map, from the robot's start, joins the
// tables into one region, and the drive to the zone stops where the wheels feel the drop. The map
// of the look around there shows the goal beyond a region the robot's does not join, and no gap
// feature between them: the edge the robot stopped at lies nearer than the camera's 0.6 m minimum
// range and was never seen from there. The robot looks again from 0.75 m further back
// (reperceive); that map shows the gap, the bridge is built on it and crossed, with no map of
// fresh frames alone (fresh_map) needed. Without the policy that map is the next step.
TEST(ScriptedPolicy, NoFeatureWhereTheRobotStoppedAtTheGapIsSeenFromFurtherBack) {
  const ScriptedRun dut =
      RunScripted("experiment2.yaml", "  - {kind: camera_mount, along: -0.03}\n");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "perception.camera_miscalibration");
  const std::vector<std::string> looks = RecoveriesOf(dut.log, "reperceive");
  ASSERT_EQ(looks.size(), 1u);
  EXPECT_NE(looks[0].find("no feature where the way is blocked"), std::string::npos) << looks[0];
  EXPECT_TRUE(RecoveriesOf(dut.log, "fresh_map").empty()) << "the look from further back sufficed";
  ExpectTheLongBridgeOnTheTables(dut.log);
  ExpectCompletedAsTheWorldConfirms(dut);
}

/** The gap's near and far edges along x: the facing sides of the world's two tables
 * (mission.json's world, axis-aligned, the near one at smaller x). */
std::pair<double, double> GapEdges(const nlohmann::json& log) {
  std::vector<std::pair<double, double>> tables;  // (min x, max x)
  for (const auto& o : log["world"]["objects"]) {
    if (o["kind"] != "table") continue;
    const double cx = o["pose"][0], hx = double(o["size_m"][0]) / 2;
    tables.emplace_back(cx - hx, cx + hx);
  }
  if (tables.size() != 2u) {
    ADD_FAILURE() << "not two tables in the world";
    return {0, 0};
  }
  if (tables[1].first < tables[0].first) std::swap(tables[0], tables[1]);
  return {tables[0].second, tables[1].first};
}

// Experiment II, the wheels slip 13 cm forward, unseen by odometry, on the second drive carrying
// the whole bridge: the drive to the release stance after the gap was seen again (sight_gap), so
// the bridge goes down where the estimate says, 13 cm too far: on the far table, its near end
// beyond the near edge. The look after the release does not fit the gap's edges and the bridge
// stays; the crossing stops at the drop before the bridge. The edge the wheels felt there lies
// before the bridge's near end as seen now: the bridge is lifted by its near piece and set back
// along its axis (replace_bridge), rests on both tables, and is crossed. Without the policy every
// crossing stops at the same drop and the run fails.
TEST(ScriptedPolicy, ABridgeSetDownBeyondTheNearEdgeIsLiftedAndSetBackAcrossTheGap) {
  const ScriptedRun dut = RunScripted("experiment2.yaml",
                                      "  - {kind: wheel_slip, drive: 2, carrying: [wedge_a, "
                                      "wedge_b, block_a], move: [0.13, 0, 0]}\n");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "navigation.drift");
  const std::vector<std::string> replaced = RecoveriesOf(dut.log, "replace_bridge");
  ASSERT_EQ(replaced.size(), 1u);
  EXPECT_NE(replaced[0].find("before the bridge-160's near end"), std::string::npos) << replaced[0];
  ExpectTheLongBridgeOnTheTables(dut.log);
  // the bridge truly spans the gap: its near end over the near table, its far end over the far
  // one (a piece's centre is 4 cm from its ends along the bridge)
  const auto [near_edge, far_edge] = GapEdges(dut.log);
  double x0 = 1e9, x1 = -1e9;
  for (const auto& p : dut.log["timeline"].back()["pieces"]) {
    x0 = std::min(x0, double(p["pose"][0]) - 0.04);
    x1 = std::max(x1, double(p["pose"][0]) + 0.04);
  }
  EXPECT_LT(x0, near_edge - 0.02) << "the near end rests on the near table";
  EXPECT_GT(x1, far_edge + 0.02) << "the far end rests on the far table";
  EXPECT_GE(StructureEvents(dut.log, "crossed bridge-160"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

// Experiment II, a 10 cm box set down on the robot's table (as a person would) once the robot
// carries the block to the bridge's site, beside the stance the assembly planned for placing it:
// the site was chosen on a map without it. The front camera sees it on the way; the stance's
// cell is then inside its inflation, and no path reaches it. The arm places wherever the target
// lies ahead of it, so the block is placed from a stance as far from its target on another
// bearing (turned_stance), and so is the wedge after it. Without the policy every replan meets
// the same blocked stance and the run fails there.
TEST(ScriptedPolicy, APlacingStanceABoxWasSetDownBesideIsTurnedAboutTheTarget) {
  const ScriptedRun dut = RunSituation(
      "experiment2.yaml",
      Situation{"",
                "    - {type: box, name: crate, center: [-0.77, 0.13, 0.74], size: [0.1, 0.1, "
                "0.1]}\n",
                "  - {kind: appear, object: crate, drive: 1, carrying: [block_a]}\n"});
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Events(dut.log, "fault").empty()) << "the world changes; nothing errs";
  const std::vector<std::string> turned = RecoveriesOf(dut.log, "turned_stance");
  ASSERT_FALSE(turned.empty());
  EXPECT_NE(turned[0].find("(its cell is blocked)"), std::string::npos) << turned[0];
  ExpectTheLongBridgeOnTheTables(dut.log);
  // no piece stands inside the box: the placements came from the turned stances
  for (const auto& p : dut.log["timeline"].back()["pieces"]) {
    const double x = p["pose"][0], y = p["pose"][1];
    EXPECT_FALSE(std::abs(x + 0.77) < 0.09 && std::abs(y - 0.13) < 0.09) << p["id"];
  }
  EXPECT_GE(StructureEvents(dut.log, "crossed bridge-160"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

// A platform 7.5 cm high (tests/integration/data/low-platform.yaml) reached by a ramp of one
// wedge, the wheels slipping 3.5 cm forward, unseen by odometry, on the drive to the placing
// stance: the wedge's far end comes down over the platform's top and the wedge rests on it whole,
// its foot a 7.5 cm step no climb takes (every climb stops at it). The tags seen after the
// release show the wedge 7.5 cm above the robot's ground (ramp_at_ledge); the edge fitted beside
// it in fresh frames says how far back it must go, and it is set back and climbed. Without the
// confirmation the climb fails at the step.
TEST(ScriptedPolicy, ARampSetRidingUpItsLedgeIsSetBackAgainstTheEdgeAndClimbed) {
  const ScriptedRun dut = RunScriptedFrom(
      testing::SourceDir() / "tests/integration/data/low-platform.yaml",
      "  - {kind: wheel_slip, drive: 2, carrying: [wedge_a], move: [0.035, 0, 0]}\n");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "navigation.drift");
  std::vector<std::string> confirmed;
  for (const auto& e : Events(dut.log, "perception")) {
    const std::string summary = e["summary"];
    if (summary.rfind("confirm (ramp_at_ledge)", 0) == 0) confirmed.push_back(summary);
  }
  ASSERT_EQ(confirmed.size(), 1u);
  EXPECT_NE(confirmed[0].find("rides its ledge"), std::string::npos) << confirmed[0];
  EXPECT_NE(confirmed[0].find("back along its axis"), std::string::npos) << confirmed[0];
  EXPECT_EQ(StructureEvents(dut.log, "ramp-80 set back"), 1);
  // the wedge truly on the floor, its top short of the platform's face (y = -0.45) by no more
  // than the 3 cm the wheels bridge
  ASSERT_FALSE(dut.log["timeline"].empty());
  const auto& pieces = dut.log["timeline"].back()["pieces"];
  ASSERT_EQ(pieces.size(), 1u);
  const auto& pose = pieces[0]["pose"];
  EXPECT_NEAR(double(pose[2]), 0.0, 1e-6);
  const double top_y = double(pose[1]) + 0.04 * std::sin(double(pose[5]));
  EXPECT_LT(top_y, -0.45);
  EXPECT_GT(top_y, -0.45 - 0.03);
  EXPECT_GE(StructureEvents(dut.log, "climbed ramp-80"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

// taller-ledge (ramp-240 from six loose pieces at a 24 cm platform), with recovery off, the
// wheels slipping 3 cm forward, unseen by odometry, on the drive to the placing stance carrying
// the assembled ramp: the ramp's top, aimed 1.5 cm short of the face from an estimate now 3 cm
// behind the truth, would go 1.5 cm into the platform's side, and the release is refused ("the
// target is occupied"). That refusal is the measurement that the ledge lies nearer than the
// estimate has it: the ramp, still held, is set 1 cm back and released again (ramp_back_off, a
// correction of the normal loop) until it is accepted, its top then within 1 cm of the face, and
// climbed. Without the correction the run ends at the first refusal.
TEST(ScriptedPolicy, ARampRefusedByItsLedgeIsSetBackAndReleasedAgainWithoutRecovery) {
  const ScriptedRun dut = RunScripted(
      "taller-ledge.yaml",
      "  - {kind: wheel_slip, drive: 2, carrying: [wedge_a, wedge_b, wedge_c, block_a, block_b, "
      "block_c], move: [0.03, 0, 0]}\n",
      {"--no-recovery"});
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "navigation.drift");
  int backed_off = 0;
  for (const auto& e : Events(dut.log, "note")) {
    const std::string summary = e["summary"];
    if (summary.rfind("correction (ramp_back_off)", 0) == 0) ++backed_off;
  }
  // 1.5 cm into the face: two steps of 1 cm (the first leaves 0.5 cm in)
  EXPECT_GE(backed_off, 1);
  EXPECT_LE(backed_off, 3);
  EXPECT_TRUE(Events(dut.log, "recovery").empty());
  // the ramp truly on the floor before the platform's face (x = 1.10): its highest wedge's far
  // end short of it by no more than the 3 cm the wheels bridge
  ASSERT_FALSE(dut.log["timeline"].empty());
  double top_x = -1.0;
  for (const auto& p : dut.log["timeline"].back()["pieces"]) {
    const auto& pose = p["pose"];
    if (p["id"] == "wedge_c") top_x = double(pose[0]) + 0.04 * std::cos(double(pose[5]));
    if (p["id"] == "wedge_a") {
      EXPECT_NEAR(double(pose[2]), 0.0, 1e-6);
    }
  }
  EXPECT_LT(top_x, 1.10);
  EXPECT_GT(top_x, 1.10 - 0.03);
  EXPECT_GE(StructureEvents(dut.log, "climbed ramp-240"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

}  // namespace
}  // namespace rampart
