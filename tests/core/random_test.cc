#include "cfplan/core/random.h"

#include <cmath>

#include <gtest/gtest.h>

namespace cfplan {
namespace {

TEST(RandomGenerator, SameSeedSameSequence) {
  RandomGenerator a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.Uniform01();
    EXPECT_EQ(x, b.Uniform01());
    differs |= (x != c.Uniform01());
  }
  EXPECT_TRUE(differs);
}

TEST(RandomGenerator, Uniform01IsInRangeWithRightMean) {
  RandomGenerator g(7);
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = g.Uniform01();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
  }
  // Standard error of the mean is 1/sqrt(12 n) ~ 9e-4; 5 sigma.
  EXPECT_NEAR(sum / n, 0.5, 5 * 9.2e-4);
}

TEST(RandomGenerator, UniformIndexCoversAllValues) {
  RandomGenerator g(1);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 50000; ++i) ++counts[g.UniformIndex(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);  // ~5.6 sigma of a binomial(50000, 0.2).
}

TEST(RandomGenerator, NormalHasUnitVariance) {
  RandomGenerator g(3);
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = g.Normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sum2 / n, 1.0, 0.03);
}

}  // namespace
}  // namespace cfplan
