#include "path_meter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace skyweave::engine {
namespace {

TEST(PathMeter, SquareLegsAddLengthAndRightAngles) {
  PathMeter m;
  // 10 m north, 10 m east, 10 m south at 5 cm steps: two 90 degree turns
  auto leg = [&](Vec3 from, Vec3 to) {
    for (int i = 0; i <= 200; ++i) m.sample(from + (to - from) * (i / 200.0), true);
  };
  leg(Vec3(0, 0, -5), Vec3(10, 0, -5));
  leg(Vec3(10, 0, -5), Vec3(10, 10, -5));
  leg(Vec3(10, 10, -5), Vec3(0, 10, -5));
  EXPECT_NEAR(m.length_m(), 30.0, 1.0);
  EXPECT_NEAR(m.turning_deg(), 180.0, 1e-6);
}

TEST(PathMeter, HoverJitterAndClimbsAddNoTurning) {
  PathMeter m;
  for (int i = 0; i <= 100; ++i) m.sample(Vec3(0, 0, -0.1 * i), true);  // climb 10 m
  for (int i = 0; i < 4000; ++i) m.sample(Vec3(0.2 * std::sin(i * 0.7), 0.2 * std::cos(i * 1.3), -10), true);
  EXPECT_NEAR(m.length_m(), 10.0, 1.0);
  EXPECT_EQ(m.turning_deg(), 0.0);
}

TEST(PathMeter, SmoothTurnCountsItsAngle) {
  PathMeter m;
  // a quarter circle of radius 20 m, sampled finely
  for (int i = 0; i <= 1000; ++i) {
    const double a = (M_PI / 2) * i / 1000.0;
    m.sample(Vec3(20 * std::sin(a), 20 * (1 - std::cos(a)), -5), true);
  }
  EXPECT_NEAR(m.length_m(), M_PI * 10, 0.5);
  EXPECT_NEAR(m.turning_deg(), 90.0, 4.0);
}

TEST(PathMeter, OnTheGroundNothingCounts) {
  PathMeter m;
  for (int i = 0; i < 100; ++i) m.sample(Vec3(i, 0, 0), false);
  EXPECT_EQ(m.length_m(), 0.0);
  // a landing ends the heading: the next flight's first leg is no turn
  for (int i = 0; i <= 20; ++i) m.sample(Vec3(i, 0, -5), true);
  m.sample(Vec3(20, 0, 0), false);
  for (int i = 0; i <= 20; ++i) m.sample(Vec3(20, i, -5), true);
  EXPECT_EQ(m.turning_deg(), 0.0);
  EXPECT_NEAR(m.length_m(), 40.0, 2.0);
}

// the plain meter, with the step length tested by its square root alone (PathMeter skips that root when the
// squared length is surely short): both must sum exactly the same path
struct PlainPathMeter {
  double step_m = 1.0;
  std::optional<Vec3> anchor;
  std::optional<Eigen::Vector2d> heading;
  double length_m = 0.0, turning_deg = 0.0;
  void sample(const Vec3& p, bool airborne) {
    if (!airborne) {
      anchor.reset();
      heading.reset();
      return;
    }
    if (!anchor) {
      anchor = p;
      return;
    }
    const Vec3 step = p - *anchor;
    if (step.norm() < step_m) return;
    length_m += step.norm();
    anchor = p;
    const Eigen::Vector2d horizontal = step.head<2>();
    if (horizontal.norm() < 0.5 * step_m) return;
    const Eigen::Vector2d dir = horizontal.normalized();
    if (heading) turning_deg += std::acos(std::clamp(heading->dot(dir), -1.0, 1.0)) * (180.0 / M_PI);
    heading = dir;
  }
};

TEST(PathMeter, SquaredLengthShortcutIsExact) {
  PathMeter m;
  PlainPathMeter plain;
  // steps spread tightly around the 1 m threshold (within a few ulps and within 0.1 %), plus hover jitter
  Vec3 p(0, 0, -5);
  for (int i = 0; i < 20000; ++i) {
    const double len = i % 3 == 0 ? 0.01 * std::sin(i * 0.37)
                                   : std::nextafter(1.0, i % 2 ? 2.0 : 0.0) + 1e-3 * std::sin(i * 1.7) * (i % 5 == 0);
    const double a = i * 0.013;
    const Vec3 next = p + Vec3(len * std::cos(a), len * std::sin(a), 1e-4 * std::cos(i * 0.1));
    m.sample(next, i % 997 != 0);
    plain.sample(next, i % 997 != 0);
    p = next;
  }
  EXPECT_GT(plain.length_m, 1000.0);
  EXPECT_EQ(m.length_m(), plain.length_m);
  EXPECT_EQ(m.turning_deg(), plain.turning_deg);
}

}  // namespace
}  // namespace skyweave::engine
