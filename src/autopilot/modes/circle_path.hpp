#pragma once
// A point moving around a horizontal circle, shared by CIRCLE mode and AUTO's NAV_LOITER_TURNS. Angles are
// bearings from the centre (0 = north, +pi/2 = east), so a positive rate turns clockwise seen from above,
// as CIRCLE_RATE does in ArduCopter.
#include <cmath>

#include "control/shaping.hpp"  // Vec2

namespace skyweave::autopilot {

struct CirclePath {
  Vec2 center_ne_m = Vec2::Zero();
  double radius_m = 0.0;
  double angle_rad = 0.0;  // bearing of the moving point from the centre
  double turned_rad = 0.0;  // total angle travelled, either way

  /// Starts on the edge nearest to `from_ne_m` (north of the centre when it is the centre).
  void start(const Vec2& center, double radius, const Vec2& from_ne_m) {
    center_ne_m = center;
    radius_m = radius;
    turned_rad = 0.0;
    angle_rad = 0.0;
    const Vec2 d = from_ne_m - center;
    if (d.norm() > 0.1) angle_rad = std::atan2(d.y(), d.x());
  }
  Vec2 point() const { return center_ne_m + radius_m * Vec2(std::cos(angle_rad), std::sin(angle_rad)); }
  /// Moves the point by `step_rad`; returns the velocity (NE m/s) of moving it that far in `dt_s`.
  Vec2 advance(double step_rad, double dt_s) {
    angle_rad += step_rad;
    turned_rad += std::fabs(step_rad);
    const Vec2 tangent(-std::sin(angle_rad), std::cos(angle_rad));
    return tangent * (radius_m * step_rad / dt_s);
  }
};

}  // namespace skyweave::autopilot
