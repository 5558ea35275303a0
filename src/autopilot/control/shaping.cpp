#include "control/shaping.hpp"

#include <algorithm>
#include <cmath>

namespace skyweave::autopilot {
namespace {

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

void limit_length(Vec2& v, double max_len) {
  const double n2 = v.squaredNorm();
  if (max_len > 0.0 && n2 > max_len * max_len) v *= max_len / std::sqrt(n2);
}

// Rate of change of the sqrt_controller output while the state closes on the target at `rate_state`
// (chain rule on the two branches); zero when moving away. Used to start braking early enough.
double sqrt_controller_rate(double error, double rate_cmd, double rate_state, double p, double limit) {
  if (rate_cmd * rate_state <= 0.0) return 0.0;
  if (limit <= 0.0) return -p * rate_state;
  if (p <= 0.0) return rate_cmd == 0.0 ? 0.0 : -(limit / std::fabs(rate_cmd)) * rate_state;
  if (std::fabs(error) <= limit / (p * p)) return -p * rate_state;
  return rate_cmd == 0.0 ? 0.0 : -(limit / std::fabs(rate_cmd)) * rate_state;
}

}  // namespace

double inv_sqrt_controller(double output, double p, double second_order_limit) {
  if (second_order_limit > 0.0 && p <= 0.0) return output * output / (2.0 * second_order_limit);
  if (second_order_limit <= 0.0) return p > 0.0 ? output / p : 0.0;
  const double linear_rate = second_order_limit / p;
  if (std::fabs(output) < linear_rate) return output / p;
  const double linear_dist = second_order_limit / (p * p);
  const double dist = 0.5 * linear_dist + output * output / (2.0 * second_order_limit);
  return output > 0.0 ? dist : -dist;
}

void shape_accel(const Vec2& accel_target, Vec2& accel, double jerk_max, double dt) {
  if (dt <= 0.0 || jerk_max <= 0.0) return;
  Vec2 delta = accel_target - accel;
  limit_length(delta, jerk_max * dt);
  accel += delta;
}

void shape_vel_accel(const Vec2& vel_target, const Vec2& accel_ff, const Vec2& vel, Vec2& accel,
                     double accel_max, double jerk_max, double dt, bool limit_total) {
  if (accel_max <= 0.0 || jerk_max <= 0.0) return;
  const double k = jerk_max / accel_max;
  Vec2 a = sqrt_controller(Vec2(vel_target - vel), k, jerk_max, dt);
  limit_accel_braking_first(vel, a, accel_max);
  a += accel_ff;
  if (limit_total) limit_length(a, accel_max);
  shape_accel(a, accel, jerk_max, dt);
}

void shape_pos_vel_accel(const Vec2& pos_target, const Vec2& vel_target, const Vec2& accel_ff, const Vec2& pos,
                         const Vec2& vel, Vec2& accel, double vel_max, double accel_max, double jerk_max,
                         double dt, bool limit_total) {
  if (vel_max < 0.0 || accel_max <= 0.0 || jerk_max <= 0.0) return;
  const double k = jerk_max / accel_max;
  const Vec2 error = pos_target - pos;
  const double len = error.norm();
  Vec2 vel_corr = Vec2::Zero();
  if (len > 0.0) {
    const double closing = (vel - vel_target).dot(error) / len;
    double mag = sqrt_controller(len, k, accel_max, dt);
    mag += sqrt_controller_rate(len, mag, closing, k, accel_max) / k;
    if (vel_max > 0.0) mag = clamp(mag, -vel_max, vel_max);
    vel_corr = error * (mag / len);
  }
  Vec2 v = vel_target + vel_corr;
  if (limit_total && vel_max > 0.0) limit_length(v, vel_max);
  Vec2 a = (v - vel) * k;
  limit_accel_braking_first(vel, a, accel_max);
  a += accel_ff;
  if (limit_total) limit_length(a, accel_max);
  shape_accel(a, accel, jerk_max, dt);
}

void limit_accel_braking_first(const Vec2& vel, Vec2& accel, double accel_max) {
  if (accel_max <= 0.0) return;
  // within the limit there is nothing to share out: the along/cross split below would only rebuild the same
  // vector (to rounding). ArduPilot's limit_accel_corner_xy (AP_Math/control.cpp) returns here too; most loops
  // take this exit (issue 12)
  if (accel.squaredNorm() <= accel_max * accel_max) return;
  const double speed = vel.norm();
  if (speed <= 0.0) {
    limit_length(accel, accel_max);
    return;
  }
  limit_length(accel, 2.0 * accel_max);
  const Vec2 dir = vel / speed;
  double along = accel.dot(dir);
  Vec2 cross = accel - dir * along;
  if (along > 0.0) {
    // speeding up: steer first, then use what is left along track
    limit_length(cross, accel_max);
    const double along_max = std::sqrt(std::max(0.0, accel_max * accel_max - cross.squaredNorm()));
    along = std::min(along, along_max);
  } else {
    // braking first
    along = std::max(along, -accel_max);
    limit_length(cross, std::sqrt(std::max(0.0, accel_max * accel_max - along * along)));
  }
  accel = cross + dir * along;
}

}  // namespace skyweave::autopilot
