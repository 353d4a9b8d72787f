#include "rampart/characterize/template.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "support/test_support.hpp"

namespace rampart::characterize {
namespace {

using ::testing::HasSubstr;

constexpr const char* kGood = R"(name: step
kind: ledge
structure: ramp-test
cell_size_m: 0.05
unknown_likelihood: 0.6
functions:
  F: {type: band, low_m: -0.02, high_m: 0.02, width_m: 0.003}
  T: {type: gaussian, mean_m: 0.16, sigma_m: 0.02}
  R: {type: rising, center_m: 0.1, width_m: 0.01, unknown: 0.9}
  D: {type: falling, center_m: -0.1, width_m: 0.01}
  ".": {type: constant, value: 1}
grid:
  - FF.TT
  - FR.DT
reference: [0, 1]
ends: [[0, 1], [4, 0]]
)";

// Parses @p text expecting an InputError; returns its message.
std::string ErrorOf(const std::string& text) {
  try {
    ParseTemplate(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ParseTemplate, ReadsGridFunctionsReferenceAndEnds) {
  const Template dut = ParseTemplate(kGood, "good.yaml");
  EXPECT_EQ(dut.name, "step");
  EXPECT_EQ(dut.kind, "ledge");
  EXPECT_EQ(dut.structure, "ramp-test");
  EXPECT_EQ(dut.nx, 5);
  EXPECT_EQ(dut.ny, 2);
  EXPECT_DOUBLE_EQ(dut.cell_m, 0.05);
  // the first grid line is the top row (j = 1)
  EXPECT_EQ(dut.symbols[dut.CellIndex({0, 1})], 'F');
  EXPECT_EQ(dut.symbols[dut.CellIndex({1, 0})], 'R');
  EXPECT_EQ(dut.symbols[dut.CellIndex({3, 0})], 'D');
  EXPECT_TRUE((dut.reference == map::Index(0, 0)).all());
  EXPECT_TRUE((dut.first_end == map::Index(0, 0)).all());
  EXPECT_TRUE((dut.second_end == map::Index(4, 1)).all());
  EXPECT_NEAR(dut.EndsYaw(), std::atan2(0.05, 0.20), 1e-12);
  EXPECT_DOUBLE_EQ(dut.cells[dut.CellIndex({1, 0})].unknown, 0.9);  // its own
  EXPECT_DOUBLE_EQ(dut.cells[dut.CellIndex({0, 0})].unknown, 0.6);  // the template's
}

TEST(Likelihood, FunctionsHaveTheDocumentedShapes) {
  const Template t = ParseTemplate(kGood, "good.yaml");
  const Likelihood& gauss = t.cells[t.CellIndex({4, 0})];
  EXPECT_DOUBLE_EQ(gauss.Evaluate(0.16), 1.0);  // unnormalised: peak 1
  EXPECT_NEAR(gauss.Evaluate(0.18), std::exp(-0.5), 1e-12);
  const Likelihood& rising = t.cells[t.CellIndex({1, 0})];
  EXPECT_DOUBLE_EQ(rising.Evaluate(0.1), 0.5);
  EXPECT_GT(rising.Evaluate(0.2), 0.9999);
  const Likelihood& falling = t.cells[t.CellIndex({3, 0})];
  EXPECT_GT(falling.Evaluate(-0.5), 0.9999);
  EXPECT_LT(falling.Evaluate(0.0), 1e-4);
  const Likelihood& band = t.cells[t.CellIndex({0, 0})];
  EXPECT_GT(band.Evaluate(0.0), 0.99);
  EXPECT_NEAR(band.Evaluate(0.02), 0.5, 1e-3);
  EXPECT_LT(band.Evaluate(0.05), 1e-4);
  const Likelihood& any = t.cells[t.CellIndex({2, 0})];
  EXPECT_DOUBLE_EQ(any.Evaluate(42.0), 1.0);
  // Log is log(Evaluate), stable far into the tails, and the bound is above it
  for (const Likelihood* l : {&gauss, &rising, &falling, &band, &any}) {
    for (double h = -1.0; h <= 1.0; h += 0.01) {
      const double v = l->Evaluate(h);
      if (v > 1e-300) {
        EXPECT_NEAR(l->Log(h), std::log(v), 1e-9 * (1 + std::abs(std::log(v))));
      }
      EXPECT_GE(l->LogUpperBound(h), l->Log(h));
      EXPECT_LE(l->LogUpperBound(h), 0.0);
    }
  }
  EXPECT_TRUE(std::isfinite(band.Log(50.0)));
}

TEST(ParseTemplate, RejectsMalformedYamlWithLine) {
  EXPECT_THAT(ErrorOf("name: [unclosed\nkind: x\n"), HasSubstr("bad.yaml:"));
  EXPECT_THAT(ErrorOf("name: [unclosed\nkind: x\n"), HasSubstr("invalid YAML"));
}

TEST(ParseTemplate, RejectsRaggedGridNamingTheRow) {
  const std::string e = ErrorOf(Replace(kGood, "  - FR.DT\n", "  - FR.D\n"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:14:"));
  EXPECT_THAT(e, HasSubstr("ragged grid: this row has 4 cells, the first row has 5"));
}

// kGood with a grid of @p rows rows of @p columns cells (grid rows from line 13)
std::string GridOf(int rows, int columns) {
  std::string grid;
  for (int r = 0; r < rows; ++r)
    grid += "  - " + std::string(static_cast<std::size_t>(columns), 'F') + "\n";
  return Replace(kGood, "  - FF.TT\n  - FR.DT\n", grid);
}

TEST(ParseTemplate, AGridOfMoreCellsThanTheLimitIsRefusedAtTheRowThatPassesIt) {
  const Template at = ParseTemplate(GridOf(64, 64), "ok.yaml");
  EXPECT_EQ(at.size(), static_cast<std::size_t>(kMaxTemplateCells));
  // 64 x 64 fill the limit: row 65 (line 77) is one row too many
  EXPECT_THAT(ErrorOf(GridOf(65, 64)),
              HasSubstr("bad.yaml:77:5: the grid has more than 4096 cells (limit 4096, "
                        "characterize::kMaxTemplateCells)"));
  // one row a million cells long is refused at that row
  EXPECT_THAT(ErrorOf(GridOf(2, 1000000)), HasSubstr("bad.yaml:13:5: the grid has more than 4096"));
}

TEST(ParseTemplate, RejectsUnknownFunctionType) {
  const std::string e = ErrorOf(Replace(kGood, "type: rising", "type: sigmoid"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:9:"));
  EXPECT_THAT(e, HasSubstr("unknown type 'sigmoid'"));
}

TEST(ParseTemplate, RejectsNonPositiveWidthOrSigma) {
  std::string e = ErrorOf(Replace(kGood, "width_m: 0.003", "width_m: 0"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:7:"));
  EXPECT_THAT(e, HasSubstr("width_m must be positive, got 0"));
  e = ErrorOf(Replace(kGood, "sigma_m: 0.02", "sigma_m: -0.02"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:8:"));
  EXPECT_THAT(e, HasSubstr("sigma_m must be positive"));
}

TEST(ParseTemplate, RejectsEndsAndReferenceOutsideTheGrid) {
  std::string e = ErrorOf(Replace(kGood, "ends: [[0, 1], [4, 0]]", "ends: [[0, 1], [5, 0]]"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:16:"));
  EXPECT_THAT(e, HasSubstr("the second end [5, 0] lies outside the 5 x 2 grid"));
  e = ErrorOf(Replace(kGood, "reference: [0, 1]", "reference: [0, 2]"));
  EXPECT_THAT(e, HasSubstr("bad.yaml:15:"));
  EXPECT_THAT(e, HasSubstr("reference [0, 2] lies outside"));
  e = ErrorOf(Replace(kGood, "ends: [[0, 1], [4, 0]]", "ends: [[0, 1]]"));
  EXPECT_THAT(e, HasSubstr("ends must be a list of two cells"));
}

TEST(ParseTemplate, RejectsCellSizeNotPositive) {
  for (const char* bad : {"0", "-0.05", ".nan"}) {
    const std::string e =
        ErrorOf(Replace(kGood, "cell_size_m: 0.05", std::string("cell_size_m: ") + bad));
    EXPECT_THAT(e, HasSubstr("bad.yaml:4:"));
    EXPECT_THAT(e, HasSubstr("cell_size_m must be a positive number of metres"));
  }
}

TEST(ParseTemplate, RejectsUndefinedSymbolsUnknownFieldsAndBadProbabilities) {
  EXPECT_THAT(ErrorOf(Replace(kGood, "  - FF.TT\n", "  - FF?TT\n")),
              HasSubstr("grid symbol '?' is not defined"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "kind: ledge\n", "kind: ledge\ncolour: red\n")),
              HasSubstr("unknown field 'colour'"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "value: 1}", "value: 1.5}")),
              HasSubstr("value must be a probability in [0, 1]"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "high_m: 0.02", "high_m: -0.03")),
              HasSubstr("high_m (-0.03) must be above low_m (-0.02)"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: step\n", "")), HasSubstr("missing field 'name'"));
}

TEST(Template, WithCellSizeRescalesTheTemplate) {
  const Template t = ParseTemplate(kGood, "good.yaml");
  const Template dut = t.WithCellSize(0.10);
  EXPECT_NEAR((dut.CellCenter(dut.second_end) - dut.CellCenter(dut.first_end)).norm(),
              2 * (t.CellCenter(t.second_end) - t.CellCenter(t.first_end)).norm(), 1e-12);
  EXPECT_THROW(t.WithCellSize(0.0), InputError);
}

TEST(LoadTemplates, ShippedSetHasLedgesAndGapsForTheStructureLibrary) {
  const std::vector<Template> dut = LoadShippedTemplates();
  std::vector<std::string> names;
  for (const Template& t : dut) names.push_back(t.name);
  EXPECT_THAT(names, ::testing::UnorderedElementsAre("ledge-80", "ledge-160", "ledge-240", "gap-80",
                                                     "gap-160", "gap-240", "gap-320", "gap-400"));
  for (const Template& t : dut) {
    EXPECT_FALSE(t.structure.empty());
    EXPECT_TRUE(t.kind == "ledge" || t.kind == "gap") << t.name;
    // the ends are the first and last column: yaw 0 in the body frame
    EXPECT_NEAR(t.EndsYaw(), 0.0, 1e-12) << t.name;
    // a bridge spans at most 480 mm: a gap template's supports must be reachable by it
    if (t.kind == "gap") {
      int gap_cells = 0;
      for (int i = 0; i < t.nx; ++i) gap_cells += t.symbols[t.CellIndex({i, 0})] == 'G';
      // (480 mm less the 20 mm each side rests, library::kMinBridgeSupport_m)
      EXPECT_LE((gap_cells + 1) * t.cell_m, 0.48 - 2 * 0.02 + 1e-9) << t.name;
    }
  }
}

TEST(LoadTemplates, RejectsDuplicateNamesAndEmptyDirectories) {
  const auto dir = rampart::testing::TempDir();
  WriteFileAtomically(dir / "a.yaml", kGood);
  WriteFileAtomically(dir / "b.yaml", kGood);
  try {
    LoadTemplates({dir});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("template name 'step' is already used by"));
  }
  std::filesystem::create_directories(dir / "empty");
  EXPECT_THAT(
      [&] {
        try {
          LoadTemplates({dir / "empty"});
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("no template (*.yaml) in this directory"));
  EXPECT_THROW(LoadTemplate(dir / "missing.yaml"), InputError);
}

}  // namespace
}  // namespace rampart::characterize
