// rampart task compile|synth: exit codes, outputs, errors, no partial files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rampart/common/file.hpp"
#include "rampart/synth/parse.hpp"
#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

using ::testing::HasSubstr;
using testing::RunCli;

std::string Data(const std::string& rel) { return (testing::SourceDir() / rel).string(); }

TEST(TaskCli, CompileSummarizesAndWritesASlugsinFileSynthReads) {
  const auto dir = testing::TempDir();
  const auto out = dir / "e1.slugsin";
  const auto dut = RunCli({"task", "compile", Data("data/tasks/experiment1.task"), "--library",
                           Data("data/library/smores-ep.yaml"), "--slugsin", out.string()});
  ASSERT_EQ(dut.exit_code, 0) << dut.err;
  EXPECT_THAT(dut.out, HasSubstr("sensors: pink_drawer, drawer_open, on_drawer"));
  EXPECT_THAT(dut.out, HasSubstr("SYS_LIVENESS 1"));
  const auto synth = RunCli({"synth", out.string(), "--semantics", "robotics"});
  EXPECT_EQ(synth.exit_code, 0) << synth.err;
  EXPECT_THAT(synth.out, HasSubstr("realizable"));
  EXPECT_NO_THROW(synth::LoadSpecification(out));
}

TEST(TaskCli, SynthWritesTheControllerInEveryFormat) {
  const auto dir = testing::TempDir();
  for (const char* ext : {"json", "aut", "dot"}) {
    const auto out = dir / (std::string("e2.") + ext);
    const auto dut = RunCli({"task", "synth", Data("data/tasks/experiment2.task"), "--check",
                             "--controller", out.string()});
    ASSERT_EQ(dut.exit_code, 0) << dut.err;
    EXPECT_EQ(dut.out.substr(0, 11), "realizable\n");
    EXPECT_THAT(dut.out, HasSubstr("checked"));
    EXPECT_TRUE(std::filesystem::exists(out)) << ext;
  }
  const auto aut = ReadFileToString(dir / "e2.aut");
  EXPECT_THAT(aut, HasSubstr("State 0 with rank 0 -> <goal_seen:0"));
}

TEST(TaskCli, UnrealizableTaskIsExitZeroWithAnExplanationAndNoController) {
  const auto dir = testing::TempDir();
  const auto task = dir / "never.task";
  std::ofstream(task) << "sensors: goal\nactions: go\nvisit goal\n";
  const auto out = dir / "never.json";
  const auto dut = RunCli({"task", "synth", task.string(), "--explain", "-o", out.string()});
  EXPECT_EQ(dut.exit_code, 0) << dut.err;
  EXPECT_EQ(dut.out.substr(0, 13), "unrealizable\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TaskCli, BadTaskIsExitTwoWithFileLineAndNoOutput) {
  const auto dir = testing::TempDir();
  const auto task = dir / "bad.task";
  std::ofstream(task) << "sensors: pink_drawer\nactions: a\nDo a if and only if you are sensing "
                         "pink_drawr\n";
  const auto out = dir / "bad.slugsin";
  const auto dut = RunCli({"task", "compile", task.string(), "--slugsin", out.string()});
  EXPECT_EQ(dut.exit_code, 2);
  EXPECT_THAT(dut.err, HasSubstr("bad.task:3:"));
  EXPECT_THAT(dut.err, HasSubstr("did you mean 'pink_drawer'?"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TaskCli, MissingTaskAndBadOutputExtensionAreExitTwo) {
  EXPECT_EQ(RunCli({"task", "compile", "/nonexistent.task"}).exit_code, 2);
  const auto dut = RunCli({"task", "synth", Data("data/tasks/experiment2.task"), "-o", "x.txt"});
  EXPECT_EQ(dut.exit_code, 2);
  EXPECT_THAT(dut.err, HasSubstr("unknown output format '.txt'"));
}

}  // namespace
}  // namespace rampart
