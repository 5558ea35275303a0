#include "control/half_angle.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace skyweave::autopilot {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

TEST(HalfAngleSinCos, GivesExactlyCosAndSinOfHalfTheAngleAsItChanges) {
  HalfAngleSinCos h;
  for (double a : {0.3, 0.3, -1.2, 1e-300, 0.0, -0.0, -0.0, 0.0, 3.0, 3.0, -2.5}) {
    h.set(a);
    EXPECT_TRUE(same_bits(h.cos(), std::cos(a * 0.5))) << a;
    EXPECT_TRUE(same_bits(h.sin(), std::sin(a * 0.5))) << a;  // the sign of a zero angle's sine too
  }
  h.set(NAN);
  EXPECT_TRUE(std::isnan(h.cos()) && std::isnan(h.sin()));
  h.set(0.7);
  EXPECT_TRUE(same_bits(h.sin(), std::sin(0.35)));
}

}  // namespace
}  // namespace skyweave::autopilot
