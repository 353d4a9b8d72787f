#include "rampart/library/structure.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "rampart/common/error.hpp"
#include "rampart/common/units.hpp"
#include "rampart/library/builder.hpp"
#include "rampart/synth/check.hpp"
#include "rampart/synth/synthesis.hpp"
#include "support/test_support.hpp"

namespace rampart::library {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

void ExpectSamePieces(const Structure& a, const Structure& b) {
  ASSERT_EQ(a.pieces.size(), b.pieces.size()) << a.name << " vs " << b.name;
  for (std::size_t i = 0; i < a.pieces.size(); ++i) {
    EXPECT_EQ(a.pieces[i].kind, b.pieces[i].kind) << i;
    EXPECT_NEAR(a.pieces[i].x_m, b.pieces[i].x_m, 1e-9) << i;
    EXPECT_NEAR(a.pieces[i].y_m, b.pieces[i].y_m, 1e-9) << i;
    EXPECT_NEAR(a.pieces[i].z_m, b.pieces[i].z_m, 1e-9) << i;
    EXPECT_NEAR(std::cos(a.pieces[i].yaw_rad), std::cos(b.pieces[i].yaw_rad), 1e-9) << i;
  }
}

TEST(StructureLibrary, ShipsRampsForEveryLedgeTemplateAndThePapersBridge) {
  const StructureLibrary dut = StructureLibrary::LoadShipped();
  for (const auto& t : characterize::LoadShippedTemplates()) {
    const Structure* s = dut.ForTemplate(t.name);
    ASSERT_NE(s, nullptr) << t.name;
    EXPECT_EQ(s->name, t.structure) << "template " << t.name << " names its structure";
  }
  const Structure* bridge = dut.Find("bridge-160");
  ASSERT_NE(bridge, nullptr);
  EXPECT_EQ(bridge->Bill().wedges, 2);
  EXPECT_EQ(bridge->Bill().blocks, 1);
  EXPECT_NEAR(bridge->Bill().mass_kg, 2 * 0.142 + 0.162, 1e-12);
  EXPECT_NEAR(bridge->length_m, 0.24, 1e-12);
}

TEST(StructureLibrary, GeneratedStructuresEqualTheHandWrittenOnes) {
  const StructureLibrary shipped = StructureLibrary::LoadShipped();
  for (const double h : {0.08, 0.16, 0.24}) {
    const Structure dut = DesignRamp(h, {});
    ExpectSamePieces(dut, *shipped.Find(fmt::format("ramp-{:.0f}", h * 1000)));
  }
  for (const double w : {0.08, 0.16, 0.24, 0.32}) {
    const Structure dut = DesignBridge(w, {});
    ExpectSamePieces(dut, *shipped.Find(fmt::format("bridge-{:.0f}", w * 1000)));
  }
}

TEST(StructureLibrary, CandidatesAreTheStructuresThatFitTheFeatureAndTheMaterials) {
  const StructureLibrary dut = StructureLibrary::LoadShipped();
  Materials experiment2;  // two wedges and one block (paper §IV-B)
  experiment2.blocks = 1;
  experiment2.wedges = 2;
  const auto gap = dut.CandidatesFor("gap", 0.16, experiment2);
  ASSERT_EQ(gap.size(), 1u);
  EXPECT_EQ(gap[0]->name, "bridge-160");
  EXPECT_TRUE(dut.CandidatesFor("gap", 0.30, experiment2).empty());
  const auto ledge = dut.CandidatesFor("ledge", 0.15, Materials{});
  ASSERT_EQ(ledge.size(), 1u);
  EXPECT_EQ(ledge[0]->name, "ramp-160");
  // ramp-160 serves a ledge 20 mm below its top to 15 mm above it, and no ramp one between
  // ramp-160's window and ramp-240's
  ASSERT_EQ(dut.CandidatesFor("ledge", 0.140, Materials{}).size(), 1u);
  ASSERT_EQ(dut.CandidatesFor("ledge", 0.175, Materials{}).size(), 1u);
  EXPECT_TRUE(dut.CandidatesFor("ledge", 0.135, Materials{}).empty());
  EXPECT_TRUE(dut.CandidatesFor("ledge", 0.180, Materials{}).empty());
  EXPECT_TRUE(dut.CandidatesFor("ledge", 0.215, Materials{}).empty());
  ASSERT_EQ(dut.CandidatesFor("ledge", 0.220, Materials{}).size(), 1u);
  EXPECT_EQ(dut.CandidatesFor("ledge", 0.220, Materials{})[0]->name, "ramp-240");
  EXPECT_EQ(dut.CandidatesFor("ledge", 0, Materials{}).size(), 3u);
  EXPECT_EQ(dut.CandidatesFor("ledge", 0, Materials{})[0]->name, "ramp-80");  // fewest pieces
}

// A bridge is offered only for a gap it rests on by the library's minimum support on both sides
// (kMinBridgeSupport_m, the planner's check too): never one as long as the gap.
TEST(StructureLibrary, OffersABridgeOnlyForGapsItRestsOnWithSupportOnBothSides) {
  const StructureLibrary dut = StructureLibrary::LoadShipped();
  for (const Structure& s : dut.structures()) {
    if (s.kind != StructureKind::kBridge) continue;
    SCOPED_TRACE(s.name);
    EXPECT_GE(s.support_m, kMinBridgeSupport_m - 1e-12);
    // placed as the library places it (centred over the gap's middle, the feature frame's
    // origin), the pieces' own faces reach at least the minimum support beyond both edges of the
    // widest gap it is offered for, -span / 2 and +span / 2
    double near_end = 1e9, far_end = -1e9;
    for (const Piece& p : s.pieces) {
      const double x = s.placement.structure_in_feature.x() + p.x_m;
      near_end = std::min(near_end, x - s.geometry.block_side_m / 2);
      far_end = std::max(far_end, x + s.geometry.block_side_m / 2);
    }
    EXPECT_LE(near_end, -s.span_m / 2 - kMinBridgeSupport_m + 1e-9);
    EXPECT_GE(far_end, s.span_m / 2 + kMinBridgeSupport_m - 1e-9);
    EXPECT_NEAR(far_end + near_end, 0.0, 1e-9) << "centred over the gap";
  }
  for (int mm = 10; mm <= 460; mm += 5) {
    const double gap = mm / 1000.0;
    SCOPED_TRACE(gap);
    for (const Structure* c : dut.CandidatesFor("gap", gap, Materials{}))
      EXPECT_GE((c->length_m - gap) / 2, kMinBridgeSupport_m - 1e-9) << c->name;
  }
  Materials two_wedges;
  two_wedges.wedges = 2;
  two_wedges.blocks = 0;
  // bridge-80 is two wedges, 16 cm long: it spans 12 cm, not a 16 cm gap
  const Structure* b80 = dut.Find("bridge-80");
  ASSERT_NE(b80, nullptr);
  EXPECT_NEAR(b80->span_m, 0.12, 1e-9);
  EXPECT_TRUE(dut.CandidatesFor("gap", 0.16, two_wedges).empty());
  EXPECT_TRUE(dut.CandidatesFor("gap", 0.13, two_wedges).empty());
  const auto fits = dut.CandidatesFor("gap", 0.12, two_wedges);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_EQ(fits[0]->name, "bridge-80");
  // the generator's bridge for a gap is offered by the library for that gap, with the default
  // options (the same minimum support) and for every gap up to the widest one it generates
  for (int mm = 20; mm <= 400; mm += 10) {
    const double gap = mm / 1000.0;
    SCOPED_TRACE(gap);
    StructureLibrary generated;
    generated.Add(DesignBridge(gap, {}));
    EXPECT_EQ(generated.CandidatesFor("gap", gap, Materials{}).size(), 1u);
  }
}

// The generator's minimum support is an option: asked for more, it rests a bridge further on both
// sides (a longer bridge for the same gap), and the library then holds it to that option too
TEST(DesignBridge, RestsTheSupportItIsAskedForOnBothSides) {
  DesignOptions wide;
  wide.min_support_m = 0.06;
  const Structure standard = DesignBridge(0.16, {});
  const Structure longer = DesignBridge(0.16, {}, wide);
  EXPECT_GE(standard.support_m, kMinBridgeSupport_m - 1e-9);
  EXPECT_GE(longer.support_m, 0.06 - 1e-9);
  EXPECT_GT(longer.length_m, standard.length_m + 0.04);
  StructureLibrary dut;
  dut.Add(standard);
  // bridge-160's 0.24 m leaves 4 cm a side on a 16 cm gap: enough for 2 cm, not for 6 cm
  EXPECT_EQ(dut.CandidatesFor("gap", 0.16, Materials{}).size(), 1u);
  EXPECT_TRUE(dut.CandidatesFor("gap", 0.16, Materials{}, wide).empty());
}

TEST(StructureLibrary, ABridgeWhoseSpanClaimsItsWholeLengthIsNotOfferedForAGapThatLong) {
  // a structure added by hand whose span_m says it spans gaps as long as itself
  Structure wide = DesignBridge(0.08, {});
  wide.name = "claims-its-length";
  wide.span_m = wide.length_m;
  wide.support_m = 0;
  StructureLibrary dut;
  dut.Add(wide);
  EXPECT_TRUE(dut.CandidatesFor("gap", wide.length_m, Materials{}).empty());
  EXPECT_TRUE(dut.CandidatesFor("gap", wide.length_m - 2 * kMinBridgeSupport_m + 0.005, Materials{})
                  .empty());
  EXPECT_EQ(dut.CandidatesFor("gap", wide.length_m - 2 * kMinBridgeSupport_m, Materials{}).size(),
            1u);
}

TEST(DesignRamp, RampsAcrossHeightsAreBuildableWithTheRightBillAndIncline) {
  int built = 0;
  for (int mm = 20; mm <= 720; mm += 5) {
    const double h = mm / 1000.0;
    SCOPED_TRACE(h);
    const int n = static_cast<int>(std::lround(h / 0.08));
    // the cluster takes a step of 15 mm up or 20 mm down at the ramp's top, no more
    const bool reaches = h - n * 0.08 <= 0.015 + 1e-9 && n * 0.08 - h <= 0.020 + 1e-9;
    if (!reaches) {
      EXPECT_THAT(ErrorOf([&] { DesignRamp(h, {}); }),
                  HasSubstr("no ramp of 0.08 m wedges reaches"));
      continue;
    }
    ++built;
    const Structure dut = DesignRamp(h, {});
    EXPECT_EQ(dut.Bill().wedges, n);
    EXPECT_EQ(dut.Bill().blocks, n * (n - 1) / 2);
    EXPECT_LE(dut.incline_rad, DegToRad(45) + 1e-12);
    EXPECT_LE(h - dut.height_m, 0.015 + 1e-12);
    EXPECT_LE(dut.height_m - h, 0.020 + 1e-12);
    EXPECT_NEAR(dut.length_m, n * 0.08, 1e-12);
    EXPECT_TRUE(CheckStructure(dut).empty());
    // its template accepts the ledge it was designed for
    const characterize::Template& t = dut.feature;
    EXPECT_EQ(t.kind, "ledge");
    const characterize::Likelihood& top =
        t.cells[static_cast<std::size_t>(t.CellIndex(t.second_end))];
    EXPECT_GE(top.Evaluate(h), 0.5 - 1e-9);  // inside its band, or on its edge
    EXPECT_GT(top.Evaluate(n * 0.08), 0.95);
    EXPECT_LT(top.Evaluate(n * 0.08 + 0.08), 0.05);
    EXPECT_LT(top.Evaluate(n * 0.08 - 0.08), 0.05);
    // placed with its top against the ledge, approached from 0.4 m behind its foot
    EXPECT_NEAR(dut.placement.structure_in_feature.x(), -dut.length_m, 1e-12);
    EXPECT_NEAR(dut.placement.approach_in_feature.x(), -dut.length_m - 0.4, 1e-12);
    EXPECT_EQ(dut.placement.traverse_action, "climbRamp");
  }
  // 8 heights (every 5 mm of the 35 mm window) for each ramp of 1-8 wedges, and 0.70-0.72 m for 9
  EXPECT_EQ(built, 8 * 8 + 5);
}

TEST(DesignBridge, BridgesAcrossWidthsRestOnBothSidesAndAreAtMost480mm) {
  for (int mm = 20; mm <= 400; mm += 20) {
    const double w = mm / 1000.0;
    SCOPED_TRACE(w);
    const Structure dut = DesignBridge(w, {});
    EXPECT_EQ(dut.Bill().wedges, 2);
    EXPECT_NEAR(dut.length_m, (dut.Bill().blocks + 2) * 0.08, 1e-12);
    EXPECT_LE(dut.length_m, 0.48 + 1e-12);
    EXPECT_GE(dut.span_m, w);
    EXPECT_GE(dut.support_m, 0.02 - 1e-12);
    EXPECT_NEAR(dut.length_m, dut.span_m + 2 * dut.support_m, 1e-12);
    // the fewest blocks: one block less would not rest on both sides
    if (dut.Bill().blocks > 0) {
      EXPECT_LT(dut.length_m - 0.08, dut.span_m + 2 * 0.02 - 1e-9);
    }
    EXPECT_TRUE(CheckStructure(dut).empty());
    EXPECT_EQ(dut.feature.kind, "gap");
    EXPECT_NEAR(dut.placement.structure_in_feature.x(), -dut.length_m / 2, 1e-12);
    EXPECT_EQ(dut.placement.traverse_action, "crossBridge");
  }
}

TEST(DesignBridge, ThePapersGapGetsThePapersBridge) {
  const Structure dut = DesignBridge(0.16, {});
  EXPECT_EQ(dut.Bill().blocks, 1);
  EXPECT_EQ(dut.Bill().wedges, 2);
  EXPECT_EQ(dut.pieces[0].kind, PieceKind::kWedge);
  EXPECT_EQ(dut.pieces[1].kind, PieceKind::kBlock);
  EXPECT_EQ(dut.pieces[2].kind, PieceKind::kWedge);
}

TEST(DesignBridge, RefusesBridgesLongerThan480mm) {
  EXPECT_THAT(ErrorOf([] { DesignBridge(0.45, {}); }),
              HasSubstr("--gap: a bridge over a 0.45 m gap"));
  EXPECT_THAT(ErrorOf([] { DesignBridge(0.45, {}); }),
              HasSubstr("bridges longer than 0.48 m cannot carry three modules"));
  EXPECT_NO_THROW(DesignBridge(0.40, {}));
}

TEST(DesignRamp, RefusesSteepWedgesMissingMaterialsAndNonsense) {
  Materials steep;
  steep.geometry.wedge_run_m = 0.04;
  EXPECT_THAT(ErrorOf([&] { DesignRamp(0.16, steep); }),
              HasSubstr("63.4° incline: no cluster drives up an incline steeper than 45°"));
  EXPECT_THAT(ErrorOf([&] { DesignBridge(0.16, steep); }), HasSubstr("steeper than 45°"));
  Materials few;
  few.blocks = 2;
  few.wedges = 5;
  EXPECT_THAT(ErrorOf([&] { DesignRamp(0.24, few); }),
              HasSubstr("a ramp for 0.24 m needs 3 block(s) and 3 wedge(s); only 2 block(s) "
                        "available"));
  Materials none;
  none.wedges = 1;
  EXPECT_THAT(ErrorOf([&] { DesignBridge(0.16, none); }), HasSubstr("only 1 wedge(s) available"));
  EXPECT_THAT(ErrorOf([] { DesignRamp(-0.1, {}); }), HasSubstr("must be a positive number"));
  EXPECT_THAT(ErrorOf([] { DesignRamp(0.015, {}); }), HasSubstr("climbs without a ramp"));
  EXPECT_THAT(ErrorOf([] { DesignRamp(0.03, {}); }),
              HasSubstr("the nearest top, 0.08 m, leaves a step of more than the 0.015 m up or "
                        "0.02 m down"));
  EXPECT_THAT(ErrorOf([] { DesignBridge(0, {}); }), HasSubstr("must be a positive number"));
}

TEST(AssemblyPlan, IsARealizableControllerThatPassesTheIndependentCheck) {
  const Structure s = DesignRamp(0.24, {});
  const synth::Specification dut = s.AssemblyPlan();
  synth::SynthesisOptions o;
  o.semantics = synth::InitSemantics::kRobotics;
  const auto r = synth::Synthesize(dut, o);
  ASSERT_TRUE(r.realizable);
  const auto check = synth::CheckStrategy(dut, *r.strategy, o.semantics);
  EXPECT_TRUE(check.ok()) << check.ToString();
  // each piece picked up, then placed, in the assembly order: the ground level first, farthest
  // first (up the ramp), then the level above it
  const std::vector<AssemblyStep> steps = s.Steps();
  ASSERT_EQ(steps.size(), 2 * s.pieces.size());
  std::vector<int> placed;
  for (std::size_t i = 0; i < steps.size(); i += 2) {
    EXPECT_EQ(steps[i].piece, steps[i + 1].piece);
    const bool block = s.pieces[static_cast<std::size_t>(steps[i].piece)].kind == PieceKind::kBlock;
    EXPECT_EQ(steps[i].action, block ? "pickUpBlock" : "pickUpWedge");
    EXPECT_EQ(steps[i + 1].action, block ? "placeBlock" : "placeWedge");
    placed.push_back(steps[i].piece);
  }
  EXPECT_EQ(placed, s.AssemblyOrder());
  for (std::size_t i = 1; i < placed.size(); ++i) {
    const Piece& a = s.pieces[static_cast<std::size_t>(placed[i - 1])];
    const Piece& b = s.pieces[static_cast<std::size_t>(placed[i])];
    EXPECT_TRUE(a.z_m < b.z_m - 1e-9 || (std::abs(a.z_m - b.z_m) < 1e-9 && a.x_m > b.x_m))
        << "piece " << placed[i - 1] << " before " << placed[i];
  }
}

TEST(IdealBuilder, BuildsEveryGeneratedStructureInPlanOrder) {
  std::vector<Structure> all;
  for (int mm = 80; mm <= 480; mm += 80) all.push_back(DesignRamp(mm / 1000.0, {}));
  for (int mm = 40; mm <= 400; mm += 40) all.push_back(DesignBridge(mm / 1000.0, {}));
  std::uint64_t seed = 7;
  for (const Structure& s : all) {
    SCOPED_TRACE(s.name);
    Materials exact;
    exact.blocks = s.Bill().blocks;
    exact.wedges = s.Bill().wedges;
    const BuildReport dut = BuildWithIdealBuilder(s, exact, ++seed);
    EXPECT_TRUE(dut.ok()) << (dut.problems.empty() ? "" : dut.problems.front());
    ASSERT_EQ(dut.placed.size(), s.pieces.size());
    EXPECT_EQ(dut.placed, s.AssemblyOrder());
    EXPECT_EQ(dut.actions.size(), s.Steps().size());
    EXPECT_GE(dut.controller_steps, static_cast<int>(s.Steps().size()));
  }
}

TEST(IdealBuilder, CatchesAPieceThatWouldFloatAndStockThatRunsOut) {
  Structure s = DesignRamp(0.16, {});
  s.pieces[2].z_m = 0.16;  // the top wedge a block's side too high: it rests on nothing
  const BuildReport floating = BuildWithIdealBuilder(s, {});
  EXPECT_FALSE(floating.ok());
  ASSERT_FALSE(floating.problems.empty());
  EXPECT_THAT(floating.problems.front(), HasSubstr("rests on nothing"));
  EXPECT_FALSE(CheckStructure(s).empty());

  const Structure bridge = DesignBridge(0.16, {});
  Materials short_of_wedges;
  short_of_wedges.wedges = 1;
  const BuildReport dut = BuildWithIdealBuilder(bridge, short_of_wedges);
  EXPECT_FALSE(dut.ok());
  EXPECT_THAT(dut.problems.front(), HasSubstr("no wedge left in stock"));
}

TEST(CheckStructure, RejectsOverlapsUnjoinedPiecesAndLongBridges) {
  Structure s = DesignBridge(0.16, {});
  s.pieces[1].x_m = 0.10;  // overlaps the first wedge
  EXPECT_THAT(CheckStructure(s),
              ::testing::Contains(HasSubstr("piece 1 (wedge) overlaps piece 2 (block)")));
  // the far wedge goes down first; its magnet face turned away from the block, the block set
  // against it joins nothing
  Structure t = DesignBridge(0.16, {});
  t.pieces[2].yaw_rad = 0;
  EXPECT_THAT(CheckStructure(t).front(), HasSubstr("piece 2 (block) joins no piece"));
  Structure u = DesignBridge(0.16, {});
  u.length_m = 0.56;
  EXPECT_THAT(CheckStructure(u).front(), HasSubstr("cannot carry three modules"));
}

TEST(Templates, GeneratedTemplatesRoundTripThroughTheCharacterizationFormat) {
  for (const Structure& s : {DesignRamp(0.40, {}), DesignBridge(0.30, {})}) {
    const characterize::Template& t = s.feature;
    const characterize::Template dut = characterize::ParseTemplate(TemplateToYaml(t), "again");
    EXPECT_EQ(dut.name, t.name);
    EXPECT_EQ(dut.structure, s.name);
    ASSERT_EQ(dut.size(), t.size());
    EXPECT_EQ(dut.symbols, t.symbols);
    EXPECT_TRUE((dut.reference == t.reference).all());
    EXPECT_TRUE((dut.second_end == t.second_end).all());
    for (int k = 0; k < t.size(); ++k) {
      for (const double h : {-0.1, 0.0, 0.08, 0.4}) {
        EXPECT_DOUBLE_EQ(dut.cells[static_cast<std::size_t>(k)].Evaluate(h),
                         t.cells[static_cast<std::size_t>(k)].Evaluate(h));
      }
    }
  }
}

TEST(Templates, GeneratedGapTemplateMatchesTheShippedOneForThePapersGap) {
  const characterize::Template dut = DesignBridge(0.16, {}).feature;
  const characterize::Template shipped =
      characterize::LoadTemplate(characterize::ShippedTemplateDir() / "gap-160.yaml");
  EXPECT_EQ(dut.symbols, shipped.symbols);
  EXPECT_DOUBLE_EQ(dut.cell_m, shipped.cell_m);
}

TEST(StructureFiles, AreWrittenAndReadBack) {
  const Structure s = DesignBridge(0.30, {});
  const auto dir = testing::TempDir();
  std::ofstream(dir / "bridge.yaml") << StructureToYaml(s);
  std::ofstream(dir / "gap.yaml") << TemplateToYaml(s.feature);
  const StructureLibrary dut = StructureLibrary::Load(
      {dir / "bridge.yaml"}, characterize::LoadTemplates({dir / "gap.yaml"}));
  ASSERT_EQ(dut.structures().size(), 1u);
  ExpectSamePieces(dut.structures()[0], s);
  EXPECT_NEAR(dut.structures()[0].span_m, s.span_m, 1e-12);
}

TEST(StructureFiles, BadFilesNameTheFileLineAndProblem) {
  const auto dir = testing::TempDir();
  const auto templates = characterize::LoadShippedTemplates();
  auto load = [&](const std::string& text) {
    std::ofstream(dir / "s.yaml") << text;
    return ErrorOf([&] { StructureLibrary::Load({dir / "s.yaml"}, templates); });
  };
  const std::string head = "name: s\nkind: bridge\ntemplate: gap-160\ntarget_m: 0.16\n";
  EXPECT_THAT(load("name: s\nkind: bridge\ntemplate: gap-999\ntarget_m: 0.16\npieces: []\n"),
              HasSubstr("s.yaml:3:11: unknown template 'gap-999'"));
  EXPECT_THAT(load("name: s\nkind: ramp\ntemplate: gap-160\ntarget_m: 0.16\npieces: []\n"),
              HasSubstr("a ramp augments a ledge but template 'gap-160' is of kind 'gap'"));
  EXPECT_THAT(load(head + "pieces:\n  - {kind: plank, at: [0, 0, 0]}\n"),
              HasSubstr("s.yaml:6:12: unknown piece kind 'plank'"));
  EXPECT_THAT(load(head + "pieces:\n  - {kind: block, at: [0.04, 0, 0.08]}\n"),
              HasSubstr("s.yaml:6:5: structure 's' cannot be built: piece 1 (block) at z = 0.080 "
                        "m rests on nothing"));
  EXPECT_THAT(load(head + "pieces:\n  - {kind: wedge, at: [0.04, 0, 0]}\n"),
              HasSubstr("rests only"));
  EXPECT_THAT(load(head + "colour: red\npieces: []\n"), HasSubstr("colour"));
}

// Found by fuzzing: a flow map used as a key made yaml-cpp throw past the reader.
TEST(StructureFiles, AMapUsedAsAKeyIsBadInputNotACrash) {
  const auto path = testing::SourceDir() / "tests/data/library/structure-map-as-key.yaml";
  const std::string e =
      ErrorOf([&] { StructureLibrary::Load({path}, characterize::LoadShippedTemplates()); });
  EXPECT_THAT(e, HasSubstr("structure-map-as-key.yaml:10:"));
}

TEST(DesignLibrary, AMapUsedAsAKeyIsBadInputNotACrash) {
  const std::string e = ErrorOf([] {
    DesignLibrary::Parse("name: x\nconfigurations:\n  - {name: A, [1, 2]: 3}\n", "k.yaml");
  });
  EXPECT_THAT(e, HasSubstr("k.yaml:3:"));
}

}  // namespace
}  // namespace rampart::library
