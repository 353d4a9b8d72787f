// Generated worlds: every one accepted by the scenario reader, its stated answer the one its
// geometry and materials give, the same seed the same bytes, constructed cases with known answers.
#include "rampart/sim/generate.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "../sim/sim_test_support.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/sim/scenario.hpp"
#include "rampart/sim/simulator.hpp"
#include "rampart/sim/world.hpp"
#include "support/test_support.hpp"

namespace rampart::sim {
namespace {

GenerateOptions Shipped() {
  GenerateOptions o;
  o.base_dir = rampart::testing::SourceDir() / "data" / "tasks";
  return o;
}

/** The fixed solid of the object called @p name. */
const Solid& Named(const Scenario& s, const std::string& name) {
  for (const Solid& f : s.world.fixed)
    if (f.object >= 0 && s.world.object_names[f.object] == name) return f;
  throw std::runtime_error("no object " + name);
}

int Count(const Scenario& s, SolidKind kind) {
  int n = 0;
  for (const PieceSpec& p : s.world.pieces) n += p.kind == kind;
  return n;
}

const Label& Goal(const Scenario& s) {
  for (const Label& l : s.world.labels)
    if (l.is_goal_zone) return l;
  throw std::runtime_error("no goal zone");
}

/** Whether @p p lies inside @p box's footprint, @p inset inside its sides. */
bool Inside(const Solid& box, const Eigen::Vector3d& p, double inset) {
  const Pose2 frame(box.center.x(), box.center.y(), box.yaw_rad);
  const Position2 q = frame.ToBody(Position2(p.x(), p.y()));
  return std::abs(q.x()) <= box.size_m.x() / 2 - inset &&
         std::abs(q.y()) <= box.size_m.y() / 2 - inset;
}

/** The gap between two tables along the first's axis, as the reader built them. */
double GapBetween(const Solid& a, const Solid& b) {
  const Position2 axis(std::cos(a.yaw_rad), std::sin(a.yaw_rad));
  return std::abs((b.center - a.center).dot(axis)) - (a.size_m.x() + b.size_m.x()) / 2;
}

constexpr int kWorlds = 300;

TEST(GeneratedWorlds, EveryWorldOfEveryFamilyIsAcceptedByTheReaderAndStatesItsAnswer) {
  const GenerateOptions o = Shipped();
  for (const WorldFamily f : AllWorldFamilies()) {
    std::map<bool, int> answers;
    for (int seed = 1; seed <= kWorlds; ++seed) {
      const GeneratedWorld g = GenerateWorld(f, static_cast<std::uint64_t>(seed), o);
      SCOPED_TRACE(g.name);
      const Scenario s = ParseScenario(g.yaml, g.name + ".yaml", o.base_dir);
      ASSERT_TRUE(s.expect.has_value());
      EXPECT_EQ(s.expect->feasible, g.answer.feasible);
      EXPECT_EQ(s.expect->reason, g.answer.reason);
      EXPECT_FALSE(g.answer.reason.empty());
      EXPECT_EQ(s.name, g.name);
      EXPECT_EQ(s.seed, static_cast<std::uint64_t>(seed));
      EXPECT_EQ(s.materials.size(), s.world.pieces.size());
      ++answers[g.answer.feasible];
    }
    // every family but none holds both answers; none is feasible by construction
    if (f == WorldFamily::kNone) {
      EXPECT_EQ(answers[true], kWorlds) << WorldFamilyName(f);
    } else {
      EXPECT_GT(answers[true], kWorlds / 10) << WorldFamilyName(f);
      EXPECT_GT(answers[false], kWorlds / 20) << WorldFamilyName(f);
    }
  }
}

TEST(GeneratedWorlds, AGapWorldsAnswerIsTheOneItsTablesAndPiecesGive) {
  // the answer recomputed from the world the reader built: the gap between its tables, the
  // pieces on the near one; and the same a centimetre either way (no world at the threshold)
  const GenerateOptions o = Shipped();
  for (int seed = 1; seed <= kWorlds; ++seed) {
    const GeneratedWorld g = GenerateWorld(WorldFamily::kGap, static_cast<std::uint64_t>(seed), o);
    SCOPED_TRACE(g.name);
    const Scenario s = ParseScenario(g.yaml, g.name + ".yaml", o.base_dir);
    const Solid& near = Named(s, "near_table");
    const Solid& far = Named(s, "far_table");
    const double gap = GapBetween(near, far);
    EXPECT_GE(gap, o.gap_min_m - 0.002);
    EXPECT_LE(gap, o.gap_max_m + 0.002);
    const int wedges = Count(s, SolidKind::kWedge), blocks = Count(s, SolidKind::kBlock);
    EXPECT_LE(wedges, o.max_pieces_per_kind);
    EXPECT_LE(blocks, o.max_pieces_per_kind);
    // the margin less the millimetre the written centres are rounded to, along either axis
    const double m = o.answer_margin_m - 0.0015;
    for (const double d : {-m, 0.0, m})
      EXPECT_EQ(AnswerGap(gap + d, wedges, blocks).feasible, s.expect->feasible) << gap + d;
    // the robot and every piece on the near table, the goal on the far one
    EXPECT_NEAR(s.robot.z_m, near.size_m.z(), 1e-9);
    for (const PiecePose& p : s.world.initial_pieces) {
      EXPECT_NEAR(p.z_bottom_m, near.size_m.z(), 1e-9);
      EXPECT_TRUE(Inside(near, {p.center.x(), p.center.y(), 0}, 0.0));
    }
    const Label& goal = Goal(s);
    EXPECT_NEAR(goal.center.z(), far.size_m.z(), 1e-9);
    EXPECT_TRUE(Inside(far, goal.center, 0.17));
  }
}

TEST(GeneratedWorlds, ALedgeWorldsGoalIsOnItsPlatformAndTheRobotOnTheFloor) {
  const GenerateOptions o = Shipped();
  for (int seed = 1; seed <= kWorlds; ++seed) {
    const GeneratedWorld g =
        GenerateWorld(WorldFamily::kLedge, static_cast<std::uint64_t>(seed), o);
    SCOPED_TRACE(g.name);
    const Scenario s = ParseScenario(g.yaml, g.name + ".yaml", o.base_dir);
    const Solid& platform = Named(s, "platform");
    const double h = platform.size_m.z();
    EXPECT_GE(h, o.ledge_min_m);
    EXPECT_LE(h, o.ledge_max_m);
    EXPECT_NEAR(Goal(s).center.z(), h, 1e-9);
    EXPECT_TRUE(Inside(platform, Goal(s).center, 0.17));
    EXPECT_NEAR(s.robot.z_m, 0.0, 1e-9);
    // loose pieces lie on the floor; only an assembled ramp's stand on blocks
    int wedges = 0, blocks = 0;
    bool stacked = false;
    for (std::size_t i = 0; i < s.world.pieces.size(); ++i) {
      stacked |= s.world.initial_pieces[i].z_bottom_m > 1e-6;
      (s.world.pieces[i].kind == SolidKind::kWedge ? wedges : blocks) += 1;
    }
    // with every piece loose the answer is AnswerLedge's on the counts
    if (!stacked && g.yaml.find("assembled") == std::string::npos) {
      EXPECT_EQ(AnswerLedge(h, s.robot.modules, wedges, blocks).feasible, s.expect->feasible);
    }
  }
}

TEST(GeneratedWorlds, TheSameSeedGivesTheSameBytesAndAnotherSeedAnotherWorld) {
  const GenerateOptions o = Shipped();
  for (const WorldFamily f : AllWorldFamilies()) {
    const GeneratedWorld a = GenerateWorld(f, 42, o), b = GenerateWorld(f, 42, o);
    EXPECT_EQ(a.yaml, b.yaml) << WorldFamilyName(f);
    EXPECT_EQ(a.redraws, b.redraws);
    EXPECT_NE(a.yaml, GenerateWorld(f, 43, o).yaml) << WorldFamilyName(f);
  }
}

TEST(GeneratedWorlds, AWorldsBytesDoNotDependOnThePlatform) {
  // FNV-1a of the text of gap world 1, produced by this code and reviewed (the file's first
  // lines below): a standard library whose distributions or formatting differed would change it
  const GeneratedWorld g = GenerateWorld(WorldFamily::kGap, 1, Shipped());
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : g.yaml) h = (h ^ c) * 1099511628211ull;
  EXPECT_EQ(g.yaml.substr(0, g.yaml.find("world:")),
            "# A generated world (rampart scenario generate gap --seed 1; "
            "docs/generated-worlds.md):\n"
            "# a 0.111 m gap between two 0.229 m surfaces; 2 wedges and 4 blocks on the "
            "robot's.\n"
            "name: gap-1\nseed: 1\ntask: experiment2.task\ntime_limit_s: 1800\nexpect: "
            "complete\nexpect_reason: \"a bridge of two wedges and 0 blocks (160 mm) rests at "
            "least 20 mm on each side of the 0.111 m gap\"\n");
  EXPECT_EQ(h, 13031061210821092706ull) << g.yaml;
}

TEST(GeneratedWorlds, ASixtyCentimetreGapIsCannot) {
  EXPECT_FALSE(AnswerGap(0.60, 6, 6).feasible);
  EXPECT_NE(AnswerGap(0.60, 6, 6).reason.find("480 mm"), std::string::npos);
  GenerateOptions o = Shipped();
  o.gap_min_m = o.gap_max_m = 0.60;
  for (int seed = 1; seed <= 30; ++seed) {
    const GeneratedWorld g = GenerateWorld(WorldFamily::kGap, static_cast<std::uint64_t>(seed), o);
    EXPECT_FALSE(g.answer.feasible) << g.name;
    EXPECT_NE(g.yaml.find("expect: cannot\n"), std::string::npos);
  }
}

TEST(GeneratedWorlds, ASixteenCentimetreGapWithTwoWedgesAndABlockIsComplete) {
  EXPECT_TRUE(AnswerGap(0.16, 2, 1).feasible);
  EXPECT_NE(AnswerGap(0.16, 2, 1).reason.find("1 block (240 mm)"), std::string::npos);
  // one piece fewer: cannot
  EXPECT_FALSE(AnswerGap(0.16, 2, 0).feasible);
  EXPECT_FALSE(AnswerGap(0.16, 1, 1).feasible);
  // generated at 16 cm: complete exactly when two wedges and a block are there
  GenerateOptions o = Shipped();
  o.gap_min_m = o.gap_max_m = 0.16;
  int complete = 0;
  for (int seed = 1; seed <= 30; ++seed) {
    const GeneratedWorld g = GenerateWorld(WorldFamily::kGap, static_cast<std::uint64_t>(seed), o);
    const Scenario s = ParseScenario(g.yaml, g.name + ".yaml", o.base_dir);
    const bool pieces = Count(s, SolidKind::kWedge) >= 2 && Count(s, SolidKind::kBlock) >= 1;
    EXPECT_EQ(g.answer.feasible, pieces) << g.name;
    complete += g.answer.feasible;
  }
  EXPECT_GT(complete, 0);
}

TEST(GeneratedWorlds, GapAnswersFollowTheBridgeRules) {
  EXPECT_TRUE(AnswerGap(0.025, 0, 0).feasible);  // rolled over
  EXPECT_FALSE(AnswerGap(0.035, 0, 0).feasible);
  EXPECT_TRUE(AnswerGap(0.12, 2, 0).feasible);  // two wedges: 160 mm, 20 mm each side
  EXPECT_FALSE(AnswerGap(0.125, 2, 0).feasible);
  EXPECT_TRUE(AnswerGap(0.44, 2, 6).feasible);  // 480 mm
  EXPECT_FALSE(AnswerGap(0.445, 2, 6).feasible);
  EXPECT_FALSE(AnswerGap(0.30, 2, 2).feasible);  // 320 mm spans 0.28
  EXPECT_TRUE(AnswerGap(0.30, 2, 3).feasible);
}

// The answer and the planner must agree on which gaps a bridge spans: for every width from the
// narrowest gap template's 40 mm (narrower, down to the wheels' 30 mm, the answer also calls for a
// bridge) to 440 mm, and every number of blocks, a gap the answer calls bridgeable with two wedges
// and k blocks has a shipped gap template whose range holds it, and a shipped bridge of those
// pieces that rests at least kMinBridgeSupport_m on each side of it; one the answer calls cannot
// has no such bridge.
TEST(GeneratedWorlds, EveryBridgeableGapHasAShippedTemplateAndBridge) {
  const library::StructureLibrary lib = library::StructureLibrary::LoadShipped();
  const std::vector<characterize::Template> templates = characterize::LoadShippedTemplates();
  int bridgeable = 0;
  for (int mm = 40; mm <= 460; mm += 5) {
    const double w = mm / 1000.0;
    for (int k = 0; k <= 6; ++k) {
      library::Materials have;
      have.wedges = 2;
      have.blocks = k;
      const bool feasible = AnswerGap(w, 2, k).feasible;
      const auto bridges = lib.CandidatesFor("gap", w, have);
      EXPECT_EQ(!bridges.empty(), feasible) << mm << " mm, " << k << " blocks";
      for (const library::Structure* b : bridges)
        EXPECT_GE((b->length_m - w) / 2, library::kMinBridgeSupport_m - 1e-9) << b->name;
      if (!feasible) continue;
      ++bridgeable;
      bool in_range = false;
      for (const characterize::Template& t : templates) {
        if (t.kind != "gap") continue;
        int cells = 0;
        for (int i = 0; i < t.nx; ++i) cells += t.symbols[t.CellIndex({i, 0})] == 'G';
        in_range |= w >= (cells - 1) * t.cell_m - 1e-9 && w <= (cells + 1) * t.cell_m + 1e-9;
      }
      EXPECT_TRUE(in_range) << mm << " mm: no shipped gap template accepts it";
    }
  }
  EXPECT_GT(bridgeable, 100);
  EXPECT_TRUE(AnswerGap(0.43, 2, 4).feasible);  // the widest bridge, 480 mm, over 430 mm
  EXPECT_NE(lib.Find("bridge-400"), nullptr);
}

TEST(GeneratedWorlds, LedgeAnswersFollowTheRampAndClimbingRules) {
  EXPECT_TRUE(AnswerLedge(0.16, 3, 2, 1).feasible);  // Experiment I's ramp, from loose pieces
  EXPECT_FALSE(AnswerLedge(0.16, 3, 1, 1).feasible);
  EXPECT_TRUE(AnswerLedge(0.16, 3, 0, 0, 2).feasible);  // the assembled ramp-160
  EXPECT_FALSE(AnswerLedge(0.24, 3, 0, 0, 2).feasible);
  EXPECT_TRUE(AnswerLedge(0.24, 3, 3, 3).feasible);  // ramp-240
  EXPECT_TRUE(AnswerLedge(0.06, 4, 0, 0).feasible);  // Proboscis
  EXPECT_FALSE(AnswerLedge(0.06, 3, 0, 0).feasible);
  EXPECT_TRUE(AnswerLedge(0.06, 3, 1, 0).feasible);   // one wedge, top 2 cm above
  EXPECT_FALSE(AnswerLedge(0.03, 3, 6, 6).feasible);  // a wedge would stand 5 cm above it
  // the step climbRamp takes at the ramp's top: 15 mm up, 20 mm down
  EXPECT_TRUE(AnswerLedge(0.174, 3, 2, 1).feasible);
  EXPECT_FALSE(AnswerLedge(0.18, 3, 2, 1).feasible);  // 2 cm above ramp-160's top
  EXPECT_FALSE(AnswerLedge(0.13, 3, 2, 1).feasible);  // 3 cm below it
  EXPECT_FALSE(AnswerLedge(0.13, 3, 6, 6).feasible);  // and 5 cm above ramp-80's
  EXPECT_NE(AnswerLedge(0.13, 3, 6, 6)
                .reason.find("within the step climbRamp takes (0.015 m up, 0.020 m down)"),
            std::string::npos);
}

// The answer's ramp rule is the simulator's physics: a wedge set against a platform and climbed
// with climbRamp gets onto it when RampTopReaches says so. The simulator's own edges in this
// geometry lie a few millimetres beyond the rule's (14 mm up: the robot's height lags its 20 Hz
// ticks on the slope; 25 mm down), inside the centimetre by which a generated world's deciding
// height stays clear of the rule's edges, so the heights here stay 5 mm or more inside or 10 mm
// or more outside the rule's window.
TEST(GeneratedWorlds, TheRampRuleIsWhatTheSimulatorsClimbRampDoes) {
  for (const double h : {0.045, 0.05, 0.065, 0.07, 0.08, 0.09, 0.105, 0.11, 0.12}) {
    SCOPED_TRACE(h);
    const Scenario s = testing::Parse(testing::ScenarioText(
        "    - {type: wedge, name: ramp, center: [0.5, 0], tag: 4}\n" +
            fmt::format("    - {{type: box, name: platform, center: [0.79, 0], size: [0.5, 0.6, "
                        "{}]}}\n",
                        h),
        "{pose: [0.2, 0, 0], modules: 3}"));
    Simulator dut(s);
    const planner::BehaviourStatus st =
        dut.RunToCompletion(planner::ClimbRamp{Pose2(0.3, 0, 0), 0.4});
    EXPECT_EQ(st.succeeded(), RampTopReaches(1, h)) << st.message;
    EXPECT_EQ(std::abs(dut.TrueZ() - h) < 1e-6, RampTopReaches(1, h));
  }
}

TEST(GeneratedWorlds, DrawerAnswersFollowTheTask) {
  DrawerQuestion exp1;  // Experiment I: a 16 cm full drawer, the second at 20-34 cm, ramp-160
  exp1.lowest_bottom_m = 0.0;
  exp1.lowest_height_m = exp1.lowest_contents_m = 0.16;
  exp1.second_bottom_m = 0.20;
  exp1.second_height_m = 0.14;
  exp1.assembled_wedges = 2;
  EXPECT_TRUE(AnswerDrawer(exp1).feasible);
  DrawerQuestion empty = exp1;  // Experiment I's variant
  empty.lowest_contents_m = 0.0;
  EXPECT_FALSE(AnswerDrawer(empty).feasible);
  EXPECT_NE(AnswerDrawer(empty).reason.find("empty"), std::string::npos);
  DrawerQuestion high = exp1;  // the second drawer's front above the arm's reach from the top
  high.second_bottom_m = 0.36;
  EXPECT_FALSE(AnswerDrawer(high).feasible);
  // contents 2 cm under the top: ramp-160 ends 2.3 cm above them (too deep a drop from the
  // side), but 0.3 mm above the front panel's top, whose 2 cm down onto them the wheels take
  DrawerQuestion lip = exp1;
  lip.lowest_bottom_m = 0.01;
  lip.lowest_height_m = 0.147;
  lip.lowest_contents_m = 0.127;
  EXPECT_TRUE(AnswerDrawer(lip).feasible);
  EXPECT_NE(AnswerDrawer(lip).reason.find("over the front panel's top (0.157 m)"),
            std::string::npos);
  // contents 1.7 cm under a 12.3 cm top: one wedge's top 2.6 cm under the contents, 4.3 cm under
  // the panel; ramp-160's 5.4 cm above them: no ramp's top meets either
  DrawerQuestion low = exp1;
  low.lowest_bottom_m = 0.008;
  low.lowest_height_m = 0.115;
  low.lowest_contents_m = 0.098;
  low.second_bottom_m = 0.132;
  low.wedges = 3;
  low.blocks = 6;
  EXPECT_FALSE(AnswerDrawer(low).feasible);
  low.lowest_contents_m = 0.108;  // 11.6 cm from the floor: under the panel's 12.3 cm
  EXPECT_FALSE(AnswerDrawer(low).feasible);
  low.lowest_height_m = low.lowest_contents_m = 0.087;  // 9.5 cm, flush: 1.5 cm above a wedge
  EXPECT_TRUE(AnswerDrawer(low).feasible);
}

TEST(GeneratedWorlds, ADrawerWorldsLabelLiesWhollyOnTheSurfaceItIsStuckOn) {
  // the renderer paints a label within 4 mm of its plane only: a label before the desk's face
  // where no drawer's front is would never be seen
  const GenerateOptions o = Shipped();
  for (int seed = 1; seed <= kWorlds; ++seed) {
    const GeneratedWorld g =
        GenerateWorld(WorldFamily::kDrawer, static_cast<std::uint64_t>(seed), o);
    SCOPED_TRACE(g.name);
    const Scenario s = ParseScenario(g.yaml, g.name + ".yaml", o.base_dir);
    ASSERT_EQ(s.world.desks.size(), 1u);
    const Desk& desk = s.world.desks[0];
    const Label* label = nullptr;
    for (const Label& l : s.world.labels)
      if (!l.is_goal_zone) label = &l;
    ASSERT_NE(label, nullptr);
    const Position2 q = Pose2(desk.center.x(), desk.center.y(), desk.yaw_rad)
                            .ToBody(Position2(label->center.x(), label->center.y()));
    const double z = label->center.z(), h = label->half_v_m;
    EXPECT_NEAR(h, 0.03, 1e-9);
    EXPECT_LE(z + h, desk.size_m.z());
    bool within_a_front = false, overlaps_a_front = false;
    for (const Drawer& d : desk.drawers) {
      within_a_front |= z - h >= d.bottom_m - 1e-6 && z + h <= d.bottom_m + d.height_m + 1e-6;
      overlaps_a_front |= z + h > d.bottom_m + 1e-6 && z - h < d.bottom_m + d.height_m - 1e-6;
    }
    if (std::abs(q.x() - (desk.size_m.x() / 2 + 0.02)) < 0.002) {
      EXPECT_TRUE(within_a_front) << "on a front's plane at z " << z;
    } else {
      EXPECT_NEAR(q.x(), desk.size_m.x() / 2, 0.002) << "on neither the fronts nor the face";
      EXPECT_FALSE(overlaps_a_front) << "on the face, partly behind a front, at z " << z;
    }
  }
}

TEST(GeneratedWorlds, TheLabelIsMovedTheLeastOntoOneSurface) {
  const std::vector<std::pair<double, double>> fronts{{0.0, 0.16}, {0.20, 0.34}, {0.36, 0.50}};
  // centre on a front, overhanging its top: moved down onto it
  LabelPlacement p = LabelOnASurface(0.49, 0.03, fronts, 0.72);
  EXPECT_TRUE(p.on_front);
  EXPECT_NEAR(p.z_m, 0.47, 1e-9);
  // above every front: on the face, where drawn
  p = LabelOnASurface(0.60, 0.03, fronts, 0.72);
  EXPECT_FALSE(p.on_front);
  EXPECT_NEAR(p.z_m, 0.60, 1e-9);
  // above the fronts but overlapping the top one: moved up clear of it
  p = LabelOnASurface(0.51, 0.03, fronts, 0.72);
  EXPECT_FALSE(p.on_front);
  EXPECT_NEAR(p.z_m, 0.53, 1e-9);
  // in a 2 cm gap between fronts, the top one reaching the desk's top: onto the nearer front
  p = LabelOnASurface(0.345, 0.03, fronts, 0.52);
  EXPECT_TRUE(p.on_front);
  EXPECT_NEAR(p.z_m, 0.31, 1e-9);
}

TEST(GeneratedWorlds, UnknownFamiliesAndImpossibleRangesAreInputErrors) {
  EXPECT_EQ(rampart::testing::InputErrorOf([] { ParseWorldFamily("bridge"); }),
            "unknown world family 'bridge' (known: gap, ledge, drawer, two-structures, none)");
  GenerateOptions o = Shipped();
  o.gap_min_m = 7;
  o.gap_max_m = 8;
  EXPECT_NE(rampart::testing::InputErrorOf([&] {
              GenerateWorld(WorldFamily::kGap, 1, o);
            }).find("does not fit in a 6 m room"),
            std::string::npos);
  o = Shipped();
  o.ledge_min_m = 0.2;
  o.ledge_max_m = 0.1;
  EXPECT_NE(rampart::testing::InputErrorOf([&] { CheckGenerateOptions(o); }).find("ledge heights"),
            std::string::npos);
}

TEST(GeneratedWorlds, RedrawsAreCountedAndTooManyAreReportedWithTheLastProblem) {
  // a seed whose first draws are rejected, allowed one redraw fewer than it takes
  GenerateOptions o = Shipped();
  std::uint64_t seed = 1;
  GeneratedWorld g = GenerateWorld(WorldFamily::kGap, seed, o);
  while (g.redraws == 0 && seed < 100) g = GenerateWorld(WorldFamily::kGap, ++seed, o);
  ASSERT_GT(g.redraws, 0);
  o.max_redraws = g.redraws - 1;
  const std::string e =
      rampart::testing::InputErrorOf([&] { GenerateWorld(WorldFamily::kGap, seed, o); });
  EXPECT_NE(e.find(fmt::format("gap worlds: no valid world in {} draws", g.redraws)),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("the last problem: "), std::string::npos) << e;
}

TEST(ScenarioExpectation, IsReadAndBadValuesNameTheLine) {
  const std::filesystem::path dir = rampart::testing::TempDir();
  { std::ofstream(dir / "t.task") << "visit goal\n"; }
  const std::string head =
      "name: t\ntask: t.task\nworld:\n  objects: []\nrobot: {pose: [0, 0, 0]}\n";
  const Scenario s =
      ParseScenario(head + "expect: cannot\nexpect_reason: \"too wide\"\n", "s.yaml", dir);
  ASSERT_TRUE(s.expect.has_value());
  EXPECT_FALSE(s.expect->feasible);
  EXPECT_EQ(s.expect->reason, "too wide");
  EXPECT_FALSE(ParseScenario(head, "s.yaml", dir).expect.has_value());
  EXPECT_EQ(rampart::testing::InputErrorOf(
                [&] { ParseScenario(head + "expect: maybe\n", "s.yaml", dir); }),
            "s.yaml:6:9: expect must be 'complete' or 'cannot', got 'maybe'");
  EXPECT_EQ(rampart::testing::InputErrorOf(
                [&] { ParseScenario(head + "expect_reason: why\n", "s.yaml", dir); }),
            "s.yaml:6:16: 'expect_reason' without 'expect' (complete or cannot)");
}

}  // namespace
}  // namespace rampart::sim
