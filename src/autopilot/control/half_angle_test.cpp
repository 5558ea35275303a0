#include "control/half_angle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "control/bits_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using testing_bits::same_bits;
// distance in units in the last place between two finite doubles of the same sign
int64_t ulps(double a, double b) {
  return std::llabs(static_cast<int64_t>(std::bit_cast<uint64_t>(a)) - static_cast<int64_t>(std::bit_cast<uint64_t>(b)));
}

TEST(HalfAngleSinCos, SeriesIsWithinTwoUlpsOfLibmOverItsWholeRange) {
  int64_t worst = 0;
  for (int k = -30000; k <= 30000; ++k) {
    const double x = kHalfAngleSeriesMaxRad * k / 30000.0;
    double s = 0.0, c = 0.0;
    series_sin_cos(x, s, c);
    if (x != 0.0) worst = std::max(worst, ulps(s, std::sin(x)));
    worst = std::max(worst, ulps(c, std::cos(x)));
  }
  EXPECT_LE(worst, 2);
  for (double tiny : {1e-300, -1e-300, 5e-324, 1e-9}) {
    double s = 0.0, c = 0.0;
    series_sin_cos(tiny, s, c);
    EXPECT_TRUE(same_bits(s, std::sin(tiny))) << tiny;
    EXPECT_EQ(c, 1.0);
  }
}

TEST(HalfAngleSinCos, GivesCosAndSinOfHalfTheAngleAsItChanges) {
  HalfAngleSinCos h;
  for (double a : {0.3, 0.3, -1.2, 1e-300, 0.0, -0.0, -0.0, 0.0, 3.0, 3.0, -2.5, 1.5, 1.5000001, -1.6}) {
    h.set(a);
    EXPECT_LE(ulps(h.cos(), std::cos(a * 0.5)), 2) << a;
    if (a != 0.0) {
      EXPECT_LE(ulps(h.sin(), std::sin(a * 0.5)), 2) << a;
    } else {
      EXPECT_TRUE(same_bits(h.sin(), std::sin(a * 0.5))) << a;  // the sign of a zero angle's sine
    }
    if (std::fabs(a * 0.5) > kHalfAngleSeriesMaxRad) {  // libm beyond the series' range
      EXPECT_TRUE(same_bits(h.cos(), std::cos(a * 0.5))) << a;
      EXPECT_TRUE(same_bits(h.sin(), std::sin(a * 0.5))) << a;
    }
  }
  h.set(NAN);
  EXPECT_TRUE(std::isnan(h.cos()) && std::isnan(h.sin()));
  h.set(0.7);
  double s = 0.0, c = 0.0;
  series_sin_cos(0.35, s, c);
  EXPECT_TRUE(same_bits(h.sin(), s) && same_bits(h.cos(), c));
}

}  // namespace
}  // namespace skyweave::autopilot
