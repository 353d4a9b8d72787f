#include "rampart/common/file.hpp"

#include <gtest/gtest.h>

#include "rampart/common/error.hpp"
#include "support/test_support.hpp"

namespace rampart {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, LeavesNothingBehindWhenNotCommitted) {
  const fs::path dir = testing::TempDir();
  const fs::path target = dir / "out.txt";
  {
    AtomicFile dut(target);
    std::ofstream(dut.temp_path()) << "partial";
    EXPECT_TRUE(fs::exists(dut.temp_path()));
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicFile, ReplacesTheTargetOnCommit) {
  const fs::path target = testing::TempDir() / "sub" / "out.txt";
  WriteFileAtomically(target, "first");
  WriteFileAtomically(target, "second");
  EXPECT_EQ(ReadFileToString(target), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(target.parent_path()), fs::directory_iterator()),
            1);
}

TEST(AtomicFile, AFailingWriterLeavesTheOldFile) {
  const fs::path target = testing::TempDir() / "out.txt";
  WriteFileAtomically(target, "good");
  EXPECT_THROW(WriteFileAtomically(target,
                                   [](std::ostream& os) {
                                     os << "half";
                                     throw InputError("stopped");
                                   }),
               InputError);
  EXPECT_EQ(ReadFileToString(target), "good");
}

TEST(ReadFileToString, NamesAMissingFile) {
  try {
    ReadFileToString("/nonexistent/map.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/map.yaml: no such file");
  }
}

TEST(LowerExtension, IgnoresCase) {
  EXPECT_EQ(LowerExtension("a/b.YAML"), "yaml");
  EXPECT_EQ(LowerExtension("a/b"), "");
  EXPECT_EQ(LowerExtension("x.tar.gz"), "gz");
}

}  // namespace
}  // namespace rampart
