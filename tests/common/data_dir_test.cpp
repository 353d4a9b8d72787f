// Where the shipped data are found (rampart/common/data_dir.hpp): the order of the candidates.
#include "rampart/common/data_dir.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

namespace rampart {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("data_dir_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(DataDir, ATestProgramOfTheBuildTreeHasNoInstalledTemplatesBesideIt) {
  // build/tests/... : no share/rampart/templates up to four levels above it
  EXPECT_FALSE(RelocatedDataDir("templates").has_value());
}

TEST(DataDir, TheVariableComesFirstThenThePackageThenTheSourceTreeThenThePrefix) {
  const fs::path source = FreshDir("source") / "templates";
  const fs::path package = FreshDir("package");
  const fs::path installed = "/nonexistent/share/rampart/templates";
  ::unsetenv("RAMPART_DATA_DIR_TEST");
  // nothing exists but the configured prefix's path: that path, for the error to name
  EXPECT_EQ(ShippedDataDir("RAMPART_DATA_DIR_TEST", "templates", source, installed), installed);
  fs::create_directories(source);
  EXPECT_EQ(ShippedDataDir("RAMPART_DATA_DIR_TEST", "templates", source, installed), source);
  // a registered package counts only when it holds the directory
  SetPackageDataDir(package);
  EXPECT_EQ(PackageDataDir(), package);
  EXPECT_EQ(ShippedDataDir("RAMPART_DATA_DIR_TEST", "templates", source, installed), source);
  fs::create_directories(package / "templates");
  EXPECT_EQ(ShippedDataDir("RAMPART_DATA_DIR_TEST", "templates", source, installed),
            package / "templates");
  // an empty variable is unset; a set one wins, whether its directory exists or not
  ::setenv("RAMPART_DATA_DIR_TEST", "", 1);
  EXPECT_EQ(ShippedDataDir("RAMPART_DATA_DIR_TEST", "templates", source, installed),
            package / "templates");
  ::setenv("RAMPART_DATA_DIR_TEST", "/elsewhere/templates", 1);
  EXPECT_EQ(ShippedDataDir("RAMPART_DATA_DIR_TEST", "templates", source, installed),
            fs::path("/elsewhere/templates"));
  ::unsetenv("RAMPART_DATA_DIR_TEST");
}

}  // namespace
}  // namespace rampart
