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

/** How many events of kind @p kind have a summary starting with @p prefix. */
int EventsStartingWith(const nlohmann::json& log, const std::string& kind,
                       const std::string& prefix) {
  int n = 0;
  for (const auto& e : Events(log, kind))
    n += std::string(e["summary"]).rfind(prefix, 0) == 0 ? 1 : 0;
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
// map puts the gap, short by the camera's error. (recalibrate_camera, which places the bridge
// from the felt edge before building, is left out: felt_edge is the check at the placement.)
TEST(ScriptedPolicy, TheBridgeMovesWithTheNearEdgeTheWheelsFeltBeyondTheMapsEdge) {
  const ScriptedRun dut =
      RunScripted("experiment2.yaml", "  - {kind: camera_mount, along: -0.05}\n",
                  {"--without", "recalibrate_camera"});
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

// Experiment II, the camera 5 cm short: the map puts the gap's edges nearer (the far one by the
// camera's 5 cm, the near one partly where the wheels felt it), and reads it narrow. Before
// building, the wheels' near edge and remeasure_gap's fresh look (one camera: both edges shifted
// alike, the width the gap's) place the bridge together (recalibrate_camera): the gap taken as
// wide as the fresh look shows it, within 3 cm of its 16 cm, its near edge where it was felt, and
// the camera's bias learnt within 2 cm of its -5 cm. The bridge rests on both tables and is
// crossed; felt_edge, at the placement, then finds nothing to move.
TEST(ScriptedPolicy, TheFeltNearEdgeAndAFreshLookPlaceTheBridgeAndLearnTheCamerasBias) {
  const ScriptedRun dut =
      RunScripted("experiment2.yaml", "  - {kind: camera_mount, along: -0.05}\n");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "perception.camera_miscalibration");
  ASSERT_GE(RecoveriesOf(dut.log, "recalibrate_camera").size(), 1u);
  const std::regex taken(
      R"(the gap taken ([0-9.]+) m wide .*the camera puts the near edge ([-+0-9.]+) m from the felt)");
  double width = 0, bias = 0;
  for (const auto& e : Events(dut.log, "note")) {
    std::smatch m;
    const std::string text = e["summary"];
    if (std::regex_search(text, m, taken)) {
      width = std::stod(m[1]);
      bias = std::stod(m[2]);
    }
  }
  EXPECT_NEAR(width, 0.16, 0.03);
  EXPECT_NEAR(bias, -0.05, 0.02);
  EXPECT_TRUE(RecoveriesOf(dut.log, "felt_edge").empty());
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

// Experiment II, the wheels slip 13 cm forward, unseen by odometry, on the third drive carrying
// the whole bridge (the first is look_behind's, to the far wedge's incline): the drive to the
// release stance after the gap was seen again (sight_gap), so
// the bridge goes down where the estimate says, 13 cm too far: on the far table, its near end
// beyond the near edge. The look after the release does not fit the gap's edges and the bridge
// stays; the crossing stops at the drop before the bridge. The edge the wheels felt there lies
// before the bridge's near end as seen now: the bridge is lifted by its near piece and set back
// along its axis (replace_bridge), rests on both tables, and is crossed. Without the policy every
// crossing stops at the same drop and the run fails.
TEST(ScriptedPolicy, ABridgeSetDownBeyondTheNearEdgeIsLiftedAndSetBackAcrossTheGap) {
  const ScriptedRun dut = RunScripted("experiment2.yaml",
                                      "  - {kind: wheel_slip, drive: 3, carrying: [wedge_a, "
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
  // the wedge truly on the floor, facing one of the platform's two side faces (y = -0.45 and
  // y = +0.45, alike by symmetry: characterization's matches at either serve), its top short of
  // that face by no more than the 3 cm the wheels bridge
  ASSERT_FALSE(dut.log["timeline"].empty());
  const auto& pieces = dut.log["timeline"].back()["pieces"];
  ASSERT_EQ(pieces.size(), 1u);
  const auto& pose = pieces[0]["pose"];
  EXPECT_NEAR(double(pose[2]), 0.0, 1e-6);
  const double top_y = double(pose[1]) + 0.04 * std::sin(double(pose[5]));
  const double face_y = top_y < 0 ? -0.45 : 0.45;
  EXPECT_GT(std::abs(std::sin(double(pose[5]))), 0.95) << "the ramp faces a side face";
  EXPECT_LT(std::sin(double(pose[5])) * face_y, 0) << "the ramp's top is toward its face";
  EXPECT_GT(std::abs(top_y), 0.45);
  EXPECT_LT(std::abs(top_y), 0.45 + 0.03);
  EXPECT_GE(StructureEvents(dut.log, "climbed ramp-80"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

/** The error the mission log states for the last piece placement before the first structure
 * event that says @p placed ("ramp-160 placed at"): how far the arm put that placement off its
 * target, as the robot saw it land. -1 when there is none. */
double PlacementErrorBefore(const nlohmann::json& log, const std::string& placed) {
  const std::regex error(R"(\(error ([0-9.]+) m,)");
  double last = -1;
  for (const auto& e : log["events"]) {
    const std::string summary = e["summary"];
    std::smatch m;
    if (e["kind"] == "piece" && std::regex_search(summary, m, error)) last = std::stod(m[1]);
    if (e["kind"] == "structure" && summary.find(placed) != std::string::npos) return last;
  }
  return -1;
}

// Experiment I, the arm's encoders off for the run by the error model's bound (every placement
// 3 cm along the placed piece and 8 deg turned from where the arm was sent, as
// hardware.encoder_miscalibration): the ramp is fetched assembled, so no placement has shown the
// bias before the one against the 16 cm drawer, higher than the arm lifts from. The ramp is set
// down once where it stands first (trial_set_down); its landing, 3 cm off, teaches the bias, and
// the placement against the drawer lands within a centimetre of its target: the ramp is climbed
// at the first attempt. Without the policy that placement is the first to show the bias: it
// lands 3 cm off, and the ramp has to be picked up and placed again (from the drawer, where a
// ramp riding the front could not be).
TEST(ScriptedPolicy, ARampFetchedAssembledIsSetDownOnceToLearnTheArmsBiasBeforeTheDrawer) {
  const std::string bias = "  - {kind: arm_bias, along: 0.03, yaw_deg: -8}\n";
  const ScriptedRun dut = RunScripted("experiment1.yaml", bias);
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "hardware.encoder_miscalibration");
  const std::vector<std::string> trial = RecoveriesOf(dut.log, "trial_set_down");
  ASSERT_EQ(trial.size(), 1u);
  EXPECT_NE(trial[0].find("0.16 m ledge is higher than the arm lifts from"), std::string::npos)
      << trial[0];
  // the bias learnt from the trial: the placement against the drawer lands on its target, once
  const double at_drawer = PlacementErrorBefore(dut.log, "ramp-160 placed at");
  EXPECT_GE(at_drawer, 0.0);
  EXPECT_LT(at_drawer, 0.01);
  EXPECT_EQ(StructureEvents(dut.log, "ramp-160 placed again"), 0);
  for (const char* again : {"retry_place", "replace_ramp", "retry_climbRamp"})
    EXPECT_TRUE(RecoveriesOf(dut.log, again).empty()) << again;
  EXPECT_EQ(StructureEvents(dut.log, "climbed ramp-160"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);

  // without it the placement against the drawer is the first to show the bias, and is redone
  const ScriptedRun without =
      RunScripted("experiment1.yaml", bias, {"--without", "trial_set_down"});
  ASSERT_TRUE(without.log.is_object()) << without.cli.out << without.cli.err;
  EXPECT_TRUE(RecoveriesOf(without.log, "trial_set_down").empty());
  EXPECT_GT(PlacementErrorBefore(without.log, "ramp-160 placed at"), 0.02);
  EXPECT_GE(RecoveriesOf(without.log, "retry_place").size() +
                RecoveriesOf(without.log, "replace_ramp").size(),
            1u);
}

/** The perception events of mission.json @p log that start "confirm (@p kind)", in order. */
std::vector<std::string> ConfirmationsOf(const nlohmann::json& log, const std::string& kind) {
  std::vector<std::string> out;
  for (const auto& e : Events(log, "perception")) {
    const std::string summary = e["summary"];
    if (summary.rfind("confirm (" + kind + ")", 0) == 0) out.push_back(summary);
  }
  return out;
}

// Experiment II, a 10 cm box set down on the robot's table (as a person would) while the robot
// lifts the assembled bridge, 7.5 cm to the side of the line the crossing starts on, 0.24 m
// before the gap's near edge: the front camera sees nothing nearer than 0.6 m, so the box is
// not on the map where the drive to the crossing's start passes it, and the wheels meet it (an
// edge felt there, marked not driveable). The start 20 cm before the bridge's near end is then
// out of reach; a start further back on the same axis is taken (alternative_stance). Without
// the policy the robot looks around and plans again (replan). The crossing is not asserted: with
// the far wedge looked at after the lift (look_behind) and the bridge moved by the felt edge, the
// structure's foot is then not reached from either start beside the box (docs/RESULTS.md, "Open";
// free_ground is not tried on the way to a foot).
TEST(ScriptedPolicy, ACrossingStartABoxWasSetDownBesideIsTakenFurtherBackOnTheAxis) {
  GTEST_SKIP() << "open gap: the box is set down at a fixed place of the world, but where the "
                  "bridge goes along the gap's edges (gap_side_room, sight_gap, relook_gap) moves "
                  "the crossing's start line by up to 0.16 m, so the box is beside it or not; the "
                  "situation needs a world event placed relative to the bridge as it lies";
  const Situation box{"",
                      "    - {type: box, name: crate, center: [-0.229, 0.097, 0.74], size: [0.04, "
                      "0.04, 0.1]}\n",
                      "  - {kind: appear, object: crate, at_s: 250}\n"};
  const ScriptedRun dut = RunSituation("experiment2.yaml", box);
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Events(dut.log, "fault").empty()) << "the world changes; nothing errs";
  const std::vector<std::string> stances = RecoveriesOf(dut.log, "alternative_stance");
  ASSERT_FALSE(stances.empty());
  EXPECT_NE(stances[0].find("before the structure is out of reach"), std::string::npos)
      << stances[0];
  EXPECT_NE(stances[0].find("(0.26 m before it)"), std::string::npos) << stances[0];
  ExpectTheLongBridgeOnTheTables(dut.log);

  const ScriptedRun without =
      RunSituation("experiment2.yaml", box, {"--without", "alternative_stance"});
  ASSERT_TRUE(without.log.is_object()) << without.cli.out << without.cli.err;
  EXPECT_TRUE(RecoveriesOf(without.log, "alternative_stance").empty());
  EXPECT_GE(RecoveriesOf(without.log, "replan").size(), 1u) << "the start reached another way";
}

// ramp-and-bridge (shipped, no fault): the bridge's pieces lie on platform A, out of the
// downward camera's view from the floor, so the ramp is carried to A and climbed with one of
// the robot's six pieces never seen. On the region the ramp led to, the robot looks around
// (look_on_arrival): that look sees every piece, the bridge is built from the pieces on A and
// crossed. A confirmation is always on: the test fails if the look is not taken.
TEST(ScriptedPolicy, ARegionReachedOverARampWithAPieceUnseenIsLookedAroundFirst) {
  const ScriptedRun dut = RunScripted("ramp-and-bridge.yaml", "");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  EXPECT_TRUE(Events(dut.log, "fault").empty());
  const std::vector<std::string> looks = ConfirmationsOf(dut.log, "look_on_arrival");
  ASSERT_EQ(looks.size(), 1u);
  EXPECT_NE(looks[0].find("on the region ramp-160 led to, 1 of the robot's 6 pieces unseen"),
            std::string::npos)
      << looks[0];
  // the look around right after it sees all six, before any piece of the bridge is picked up
  bool after = false, seen_all = false;
  for (const auto& e : dut.log["events"]) {
    const std::string summary = e["summary"];
    if (summary.rfind("confirm (look_on_arrival)", 0) == 0) after = true;
    if (!after) continue;
    if (summary.rfind("looked around:", 0) == 0) {
      seen_all = summary.find(", 6 pieces seen") != std::string::npos;
      break;
    }
    ASSERT_NE(e["kind"], "piece") << "a piece handled before the look: " << summary;
  }
  EXPECT_TRUE(seen_all);
  EXPECT_GE(StructureEvents(dut.log, "climbed ramp-160"), 1);
  EXPECT_GE(StructureEvents(dut.log, "crossed bridge-160"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

// Experiment I with its label 2.5 cm from the desk's side edge
// (tests/integration/data/experiment1-label-near-side.yaml), the wheels slipping 0.4 m to the
// left, unseen by odometry, as the first drive carrying the ramp ends: from the relocalization's
// viewpoint the label is seen 0.44 m from the map's (within the 0.45 m drift bound) and the
// fronts around it are not fitted, so the robot faces the label and sights the drawers again
// (face_label), and the ramp is set against the drawer and climbed: not yet.
TEST(ScriptedPolicy, DrawersWhoseFrontsAreNotSeenAroundTheLabelAreSightedFacingIt) {
  GTEST_SKIP() << "open gap: face_label acts (the label 0.443 m off, turned -22 deg to face it), "
                  "but the fronts' line then fitted within 0.22 m of a label 2.5 cm from the "
                  "desk's side edge, seen from 0.4 m to the side, is turned -19.5 deg although "
                  "the drift is a pure shift; the ramp goes beside the drawer and every climb "
                  "fails (with a 0.35 m slip face_label does not act and turned_fronts takes "
                  "fronts turned -26.7 deg: the same mis-fit)";
}

// `--without` names a recovery or correction of the registry; anything else is bad input.
TEST(ScriptedPolicy, WithoutNamesOnlyARecoveryOfTheRegistry) {
  const testing::CliResult dut =
      testing::RunCli({"run", (testing::SourceDir() / "data/scenarios/no-build.yaml").string(),
                       "--without", "sight_gap", "--quiet"});
  EXPECT_EQ(dut.exit_code, 2) << dut.out << dut.err;
  EXPECT_NE(dut.err.find("--without: 'sight_gap' is no recovery or correction (expected one of: "
                         "retry_turn, "),
            std::string::npos)
      << dut.err;
}

// Experiment II, the wheels slipping 3.5 cm back, unseen by odometry, as the drive carrying the
// block to its placing stance ends: the block goes down 3.5 cm short of the far wedge, beyond the
// magnets' pull, yet lies where its target, set against the far wedge's sighting from before the
// fetch (or where the arm sent the wedge, when its tag was not seen after the release), says
// (the carried block hid the wedge at the stance; set down, it covers the wedge's tag). That
// joint rests on the estimate from before the fetch and is in doubt: after the lift the robot looks
// at the far wedge from its incline's side (look_behind), sees it still where it lay, sets the rest
// against it (rejoin), and the bridge goes across the gap whole and is crossed. Without the doubt
// the bridge goes onto the gap without its far wedge and every crossing stops at the drop.
TEST(ScriptedPolicy, AFarWedgeWhoseJointWasJudgedOnAnOldSightingIsLookedAtAndRejoined) {
  const ScriptedRun dut =
      RunScripted("experiment2.yaml",
                  "  - {kind: wheel_slip, drive: 1, carrying: [block_a], after_s: 60, "
                  "move: [-0.035, 0, 0]}\n");
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "navigation.drift");
  bool doubted = false;
  for (const auto& e : Events(dut.log, "note"))
    doubted |=
        std::string(e["summary"]).find("joint to piece 2 was judged against") != std::string::npos;
  EXPECT_TRUE(doubted) << "the block's joint, judged on the far wedge's old sighting, in doubt";
  EXPECT_GE(RecoveriesOf(dut.log, "look_behind").size(), 1u);
  EXPECT_GE(RecoveriesOf(dut.log, "rejoin").size(), 1u);
  EXPECT_GE(StructureEvents(dut.log, "crossed bridge-160"), 1);
  ExpectTheLongBridgeOnTheTables(dut.log);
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
  const int backed_off = EventsStartingWith(dut.log, "note", "correction (ramp_back_off)");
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

// ramp-and-bridge with recovery off, the wheels slipping 14 cm away from platform A's face, unseen
// by odometry, on the drive that carries the assembled ramp to where the face is looked at again
// (11 cm ahead and 8.6 cm to the left as the robot heads 52 deg: all of it along the face's
// normal). The fresh frames show the face 14 cm beyond the map's edge (within kLedgeRelookMax_m),
// the ramp is set against the face as seen, and the climb reaches the top. A bound under the
// drift keeps the map's edge: the ramp is set 14 cm short and the climb meets the face.
TEST(ScriptedPolicy, ARampCarriedWithTheEstimateDriftedIsSetAtTheFaceSeenAgain) {
  const ScriptedRun dut =
      RunScripted("ramp-and-bridge.yaml",
                  "  - {kind: wheel_slip, drive: 1, carrying: [ramp_low, ramp_block, ramp_high], "
                  "move: [0.11, 0.086, 0], after_s: 4.0}\n",
                  {"--no-recovery"});
  ASSERT_TRUE(dut.log.is_object()) << dut.cli.out << dut.cli.err;
  ExpectOnlyTheScriptedFault(dut.log, "navigation.drift");
  EXPECT_EQ(EventsStartingWith(dut.log, "perception", "ledge seen again"), 1);
  EXPECT_TRUE(Events(dut.log, "recovery").empty());
  EXPECT_GE(StructureEvents(dut.log, "climbed ramp-160"), 1);
  ExpectCompletedAsTheWorldConfirms(dut);
}

}  // namespace
}  // namespace rampart
