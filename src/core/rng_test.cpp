#include "skyweave/core/rng.hpp"

#include <gtest/gtest.h>

namespace skyweave {

TEST(RngStreams, SameNameSameStreamIndependentOfOrder) {
  RngStreams a(42), b(42);
  Rng other = a.derive("something/else");
  (void)other.next_u64();
  Rng x = a.derive("net/wifi", 3);
  Rng y = b.derive("net/wifi", 3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(x.next_u64(), y.next_u64());
}

TEST(RngStreams, DifferentNamesIndicesAndSeedsDiffer) {
  RngStreams s(1);
  EXPECT_NE(s.derive("a").next_u64(), s.derive("b").next_u64());
  EXPECT_NE(s.derive("a", 1).next_u64(), s.derive("a", 2).next_u64());
  EXPECT_NE(RngStreams(1).derive("a").next_u64(), RngStreams(2).derive("a").next_u64());
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(7);
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double g = r.normal();
    nsum += g;
    nsum2 += g * g;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12, 0.005);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsum2 / n, 1.0, 0.02);
}

TEST(Rng, BelowIsInRange) {
  Rng r(9);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) ++counts[r.below(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace skyweave
