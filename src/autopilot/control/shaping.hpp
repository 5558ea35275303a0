#pragma once
// Kinematic input shaping after ArduPilot's AP_Math/control: a square-root controller (linear near the target,
// constant-deceleration far away) and jerk-limited shaping of a (position, velocity, acceleration) target.
// All functions are pure; units are whatever the caller uses consistently (here metres and seconds).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace skyweave::autopilot {

using Vec2 = Eigen::Vector2d;

/// Rate that closes `error`: p * error near zero, sqrt(2 a |error|) beyond a / p^2 (a = second_order_limit).
/// With dt > 0 the result never overshoots the error within one step.
// inline: about five calls in every 400 Hz loop, from three files, each only ~28 instructions (issue 12)
inline double sqrt_controller(double error, double p, double second_order_limit, double dt) {
  double rate;
  if (second_order_limit <= 0.0) {
    rate = error * p;
  } else if (p <= 0.0) {
    rate = std::copysign(std::sqrt(2.0 * second_order_limit * std::fabs(error)), error);
  } else {
    const double linear_dist = second_order_limit / (p * p);
    if (std::fabs(error) > linear_dist) {
      rate = std::copysign(std::sqrt(2.0 * second_order_limit * (std::fabs(error) - 0.5 * linear_dist)), error);
    } else {
      rate = error * p;
    }
  }
  if (dt > 0.0) {
    const double max_rate = std::fabs(error) / dt;
    rate = std::min(std::max(rate, -max_rate), max_rate);
  }
  return rate;
}
/// The same along the error vector (the length is shaped, the direction kept).
// inline: update_xy and the 2-D velocity shaping call it every loop (issue 12)
inline Vec2 sqrt_controller(const Vec2& error, double p, double second_order_limit, double dt) {
  const double len = error.norm();
  if (len <= 0.0) return Vec2::Zero();
  return error * (sqrt_controller(len, p, second_order_limit, dt) / len);
}
/// Inverse of sqrt_controller: the error that yields `output`; with output = speed it is the stopping distance.
double inv_sqrt_controller(double output, double p, double second_order_limit);

/// Moves `accel` towards `accel_target` by at most jerk_max * dt.
// the scalar shapers are inline: the vertical axis runs them every loop with constant feed-forward and limit_total
// arguments, and a call with thirteen arguments costs more than the arithmetic (issue 12)
inline void shape_accel(double accel_target, double& accel, double jerk_max, double dt) {
  if (dt <= 0.0 || jerk_max <= 0.0) return;
  accel += std::min(std::max(accel_target - accel, -jerk_max * dt), jerk_max * dt);
}
void shape_accel(const Vec2& accel_target, Vec2& accel, double jerk_max, double dt);

/// Jerk-limited acceleration that brings velocity `vel` to `vel_target` (plus feed-forward accel).
inline void shape_vel_accel(double vel_target, double accel_ff, double vel, double& accel, double accel_min,
                            double accel_max, double jerk_max, double dt, bool limit_total) {
  if (accel_min >= 0.0 || accel_max <= 0.0 || jerk_max <= 0.0) return;
  const double vel_error = vel_target - vel;
  const double k = jerk_max / (vel_error > 0.0 ? accel_max : -accel_min);
  double a = std::min(std::max(sqrt_controller(vel_error, k, jerk_max, dt), accel_min), accel_max) + accel_ff;
  if (limit_total) a = std::min(std::max(a, accel_min), accel_max);
  shape_accel(a, accel, jerk_max, dt);
}
void shape_vel_accel(const Vec2& vel_target, const Vec2& accel_ff, const Vec2& vel, Vec2& accel,
                     double accel_max, double jerk_max, double dt, bool limit_total);

/// Jerk-limited acceleration that brings (pos, vel) to (pos_target, vel_target) within the speed limits
/// vel_min <= v <= vel_max (vel_min <= 0) and acceleration limits accel_min < 0 < accel_max.
inline void shape_pos_vel_accel(double pos_target, double vel_target, double accel_ff, double pos, double vel,
                                double& accel, double vel_min, double vel_max, double accel_min, double accel_max,
                                double jerk_max, double dt, bool limit_total) {
  if (vel_min > 0.0 || vel_max < 0.0 || accel_min >= 0.0 || accel_max <= 0.0 || jerk_max <= 0.0) return;
  const double error = pos_target - pos;
  // ArduPilot AP_Math/control.cpp shape_pos_vel_accel: the square-root controller closes the position error with
  // half the acceleration limit that stops at the target (and half the gain), so the velocity stage that follows
  // has room to brake; this is what holds ArduCopter's 5 m take-off climb to a 1.8 m/s peak
  const double accel_lim = error > 0.0 ? -accel_min : accel_max;
  const double k = 0.5 * jerk_max / accel_lim;
  double v = sqrt_controller(error, k, 0.5 * accel_lim, dt);
  if (vel_min < 0.0 || vel_max > 0.0) v = std::min(std::max(v, vel_min), vel_max);
  v += vel_target;
  if (limit_total) v = std::min(std::max(v, vel_min), vel_max);
  shape_vel_accel(v, accel_ff, vel, accel, accel_min, accel_max, jerk_max, dt, limit_total);
}
void shape_pos_vel_accel(const Vec2& pos_target, const Vec2& vel_target, const Vec2& accel_ff, const Vec2& pos,
                         const Vec2& vel, Vec2& accel, double vel_max, double accel_max, double jerk_max,
                         double dt, bool limit_total);

/// Integrates a kinematic target forward by dt (constant acceleration over the step).
// inline: both run before every shaping call, a handful of multiplies each (issue 12; -ffp-contract=off keeps
// the rounding of the out-of-line version). The 2-D one is forced: GCC kept it out of line (~12 instructions of
// call and Eigen argument handling a loop).
inline void update_pos_vel_accel(double& pos, double& vel, double accel, double dt) {
  pos += vel * dt + 0.5 * accel * dt * dt;
  vel += accel * dt;
}
[[gnu::always_inline]] inline void update_pos_vel_accel(Vec2& pos, Vec2& vel, const Vec2& accel, double dt) {
  pos += vel * dt + 0.5 * accel * dt * dt;
  vel += accel * dt;
}

/// Limits |accel| to accel_max, giving braking along `vel` priority over the cross-track part.
void limit_accel_braking_first(const Vec2& vel, Vec2& accel, double accel_max);

}  // namespace skyweave::autopilot
