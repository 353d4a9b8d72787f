#include "rampart/common/error.hpp"

#include <gtest/gtest.h>

namespace rampart {
namespace {

TEST(InputError, NamesFileLineAndColumn) {
  const InputError dut(SourceLocation{"spec.slugsin", 3, 7}, "unknown variable 'x'");
  EXPECT_STREQ(dut.what(), "spec.slugsin:3:7: unknown variable 'x'");
  EXPECT_EQ(dut.problem(), "unknown variable 'x'");
  EXPECT_EQ(dut.where().line, 3);
}

TEST(InputError, OmitsUnknownParts) {
  EXPECT_STREQ(InputError(SourceLocation{"a.yaml", 2}, "bad").what(), "a.yaml:2: bad");
  EXPECT_STREQ(InputError(SourceLocation{"a.yaml"}, "bad").what(), "a.yaml: bad");
  EXPECT_STREQ(InputError("bad flags").what(), "bad flags");
}

TEST(ErrorMacros, ThrowIfFormatsTheMessage) {
  auto f = [](int n) {
    RAMPART_THROW_IF(n < 0, SourceLocation{"--count"}, "must be >= 0, got {}", n);
  };
  EXPECT_NO_THROW(f(1));
  try {
    f(-4);
    FAIL() << "expected a throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--count: must be >= 0, got -4");
  }
}

TEST(ErrorMacros, DemandThrowsInternalErrorWithTheCondition) {
  auto f = [](int n) { RAMPART_DEMAND(n == 2, "n is {}", n); };
  try {
    f(3);
    FAIL() << "expected a throw";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(n == 2)"), std::string::npos) << what;
    EXPECT_NE(what.find("n is 3"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rampart
