#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace rampart::testing {

namespace {
std::atomic<int> g_warnings{0};
std::atomic<int> g_expect_depth{0};
int g_count_at_expect = 0;
}  // namespace

int WarningsSoFar() { return g_warnings.load(); }
bool WarningsExpected() { return g_expect_depth.load() > 0; }
void ResetWarnings() { g_warnings = 0; }
void CountWarning() { ++g_warnings; }

ExpectWarnings::ExpectWarnings() {
  ++g_expect_depth;
  g_count_at_expect = g_warnings.load();
}
ExpectWarnings::~ExpectWarnings() {
  // warnings seen while expected are not held against the test
  g_warnings = g_count_at_expect;
  --g_expect_depth;
}
int ExpectWarnings::count() const { return g_warnings.load() - g_count_at_expect; }

std::filesystem::path SourceDir() { return RAMPART_SOURCE_DIR; }

std::filesystem::path TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "global";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const std::filesystem::path dir = std::filesystem::path(RAMPART_BINARY_DIR) / "test-tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace rampart::testing
