#include "rampart/common/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rampart {
namespace {

TEST(Rng, SameSeedGivesTheSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Normal(), y = b.Normal(), z = c.Normal();
    EXPECT_EQ(x, y);
    differs |= (x != z);
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, StreamIsFixedAcrossPlatforms) {
  // std::mt19937_64's 10000th output is fixed by the C++ standard; our draws build on it.
  std::mt19937_64 reference(5489u);
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ull);
  Rng dut(5489u);
  EXPECT_EQ(dut.NextU64(), std::mt19937_64(5489u)());
}

TEST(Rng, NormalHasTheRequestedMoments) {
  Rng dut(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = dut.Normal(2.0, 0.5);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 0.01);
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.01);
}

TEST(Rng, UniformIntCoversTheClosedRangeEvenly) {
  Rng dut(1);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 60000; ++i) {
    const auto v = dut.UniformInt(-2, 3);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 3);
    ++counts[v + 2];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, ForkedStreamsAreIndependentOfLaterParentDraws) {
  Rng parent1(9), parent2(9);
  Rng child1 = parent1.Fork(3);
  Rng child2 = parent2.Fork(3);
  parent1.Uniform01();  // drawing from one parent does not shift its child
  EXPECT_EQ(child1.NextU64(), child2.NextU64());
  Rng other = Rng(9).Fork(4);
  EXPECT_NE(Rng(9).Fork(3).NextU64(), other.NextU64());
}

}  // namespace
}  // namespace rampart
