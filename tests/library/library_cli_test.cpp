// rampart library check, rampart structures list|design: outputs, exit codes, no partial files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rampart/characterize/template.hpp"
#include "rampart/common/file.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

using ::testing::HasSubstr;
using testing::RunCli;

TEST(LibraryCli, CheckReportsTheShippedLibrary) {
  const auto dut = RunCli({"library", "check"});
  ASSERT_EQ(dut.exit_code, 0) << dut.err;
  EXPECT_THAT(dut.out, HasSubstr("design library 'smores-ep'"));
  EXPECT_THAT(dut.out, HasSubstr("7 configurations"));
  EXPECT_THAT(dut.out, HasSubstr("no behaviour satisfies action 'climb_drawer'"));
  EXPECT_THAT(dut.out, HasSubstr("ok: consistent"));
}

TEST(LibraryCli, CheckOfABadLibraryIsExitTwoWithFileAndLine) {
  const auto dir = testing::TempDir();
  const auto lib = dir / "bad.yaml";
  std::ofstream(lib) << "name: bad\nconfigurations:\n  - {name: A, modules: 1, footprint_m: [1, "
                        "1]}\nreconfigurations:\n  - {from: A, to: B}\n";
  const auto dut = RunCli({"library", "check", lib.string()});
  EXPECT_EQ(dut.exit_code, 2);
  EXPECT_THAT(dut.err, HasSubstr("bad.yaml:5:"));
  EXPECT_THAT(dut.err, HasSubstr("reconfiguration to unknown configuration 'B'"));
}

TEST(StructuresCli, ListShowsEveryShippedStructure) {
  const auto dut = RunCli({"structures", "list"});
  ASSERT_EQ(dut.exit_code, 0) << dut.err;
  for (const char* s : {"ramp-80", "ramp-160", "ramp-240", "bridge-80", "bridge-160", "bridge-240",
                        "bridge-320", "bridge-400"}) {
    EXPECT_THAT(dut.out, HasSubstr(s));
  }
}

TEST(StructuresCli, DesignALedgeRampVerifiesAndWritesItsTemplate) {
  const auto dir = testing::TempDir();
  const auto tpl = dir / "ledge.yaml";
  const auto st = dir / "ramp.yaml";
  const auto dut = RunCli({"structures", "design", "--ledge", "0.24", "--verify", "--template-out",
                           tpl.string(), "--structure-out", st.string()});
  ASSERT_EQ(dut.exit_code, 0) << dut.err;
  EXPECT_THAT(dut.out, HasSubstr("bill of materials: 3 block(s), 3 wedge(s)"));
  EXPECT_THAT(dut.out, HasSubstr("ideal builder: built, 6 pieces placed"));
  EXPECT_EQ(characterize::LoadTemplate(tpl).name, "ledge-240mm");
  EXPECT_THAT(ReadFileToString(st), HasSubstr("template: ledge-240mm"));
}

TEST(StructuresCli, DesignAGapBridgeFromTheMaterialsAvailable) {
  const auto dut =
      RunCli({"structures", "design", "--gap", "0.30", "--blocks", "3", "--wedges", "2"});
  ASSERT_EQ(dut.exit_code, 0) << dut.err;
  EXPECT_THAT(dut.out, HasSubstr("bill of materials: 3 block(s), 2 wedge(s)"));
  EXPECT_THAT(dut.out, HasSubstr("0.400 m long"));
}

TEST(StructuresCli, RefusalsAreExitTwoAndWriteNothing) {
  const auto dir = testing::TempDir();
  const auto tpl = dir / "never.yaml";
  const auto wide =
      RunCli({"structures", "design", "--gap", "0.5", "--template-out", tpl.string()});
  EXPECT_EQ(wide.exit_code, 2);
  EXPECT_THAT(wide.err, HasSubstr("cannot carry three modules at their centre"));
  const auto few = RunCli(
      {"structures", "design", "--ledge", "0.24", "--blocks", "1", "--template-out", tpl.string()});
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_THAT(few.err, HasSubstr("only 1 block(s) available"));
  EXPECT_FALSE(std::filesystem::exists(tpl));
  const auto both = RunCli({"structures", "design", "--ledge", "0.2", "--gap", "0.2"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_THAT(both.err, HasSubstr("exactly one of --ledge"));
}

}  // namespace
}  // namespace rampart
