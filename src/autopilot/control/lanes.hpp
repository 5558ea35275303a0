#pragma once
// Two doubles per SSE2 instruction (GCC vector extensions) for the attitude controller's roll and pitch lanes and
// the motor mixer's motor pairs. Each lane computes exactly what the scalar code beside it does, with the same
// correctly rounded operations in the same order, so the results are the same bits (issue 12: the roll and pitch
// halves of the attitude controller were two copies of one computation). The helpers keep std::min/std::max's
// operand order (which NaN or signed zero wins), which is also what SSE2's minpd/maxpd compute, so GCC emits those.
#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "control/half_angle.hpp"
#include "control/shaping.hpp"

namespace skyweave::autopilot::lanes {

using V2 = double __attribute__((vector_size(16)));
using M2 = long __attribute__((vector_size(16)));  // a V2 comparison's lanes: -1 true, 0 false

inline V2 splat(double v) { return V2{v, v}; }
/// std::max(a, b) in each lane: b only when a < b (a NaN a is kept, a NaN b loses).
inline V2 max(V2 a, V2 b) { return a < b ? b : a; }
/// std::min(a, b) in each lane: b only when b < a.
inline V2 min(V2 a, V2 b) { return b < a ? b : a; }
/// std::min(std::max(v, lo), hi), the scalar code's clamp.
inline V2 clamp(V2 v, V2 lo, V2 hi) { return min(max(v, lo), hi); }

inline V2 sign_bits() { return std::bit_cast<V2>(M2{INT64_MIN, INT64_MIN}); }
/// std::fabs: the sign bit cleared.
inline V2 fabs(V2 v) { return std::bit_cast<V2>(std::bit_cast<M2>(v) & ~std::bit_cast<M2>(sign_bits())); }
/// std::copysign(magnitude, sign): magnitude's bits but the sign bit, which is sign's.
inline V2 copysign(V2 magnitude, V2 sign) {
  const M2 s = std::bit_cast<M2>(sign_bits());
  return std::bit_cast<V2>((std::bit_cast<M2>(magnitude) & ~s) | (std::bit_cast<M2>(sign) & s));
}
/// std::sqrt in each lane (correctly rounded either way; sqrtpd sets no errno, a negative lane gives a NaN).
inline V2 sqrt(V2 v) {
#if defined(__SSE2__)
  return std::bit_cast<V2>(_mm_sqrt_pd(std::bit_cast<__m128d>(v)));
#else
  return V2{std::sqrt(v[0]), std::sqrt(v[1])};
#endif
}

/// HalfAngleSinCos for two angles (the roll and pitch targets), kept while both are bit for bit the same; when both
/// half angles are within the series' range (lean targets always are) the two series go through one vector sum.
class HalfAngleSinCosPair {
 public:
  void set(double angle_a_rad, double angle_b_rad) {
    const uint64_t bits_a = std::bit_cast<uint64_t>(angle_a_rad), bits_b = std::bit_cast<uint64_t>(angle_b_rad);
    if (valid_ && bits_a == bits_a_ && bits_b == bits_b_) return;
    valid_ = true;
    bits_a_ = bits_a;
    bits_b_ = bits_b;
    const V2 half = V2{angle_a_rad, angle_b_rad} * 0.5;
    if (std::fabs(half[0]) <= kHalfAngleSeriesMaxRad && std::fabs(half[1]) <= kHalfAngleSeriesMaxRad) {
      series_sin_cos(half, sin_, cos_);
    } else {  // HalfAngleSinCos::set lane by lane
      for (int i = 0; i < 2; ++i) {
        if (std::fabs(half[i]) <= kHalfAngleSeriesMaxRad) {
          double s = 0.0, c = 0.0;
          autopilot::series_sin_cos(half[i], s, c);
          sin_[i] = s;
          cos_[i] = c;
        } else {
          cos_[i] = std::cos(half[i]);
          sin_[i] = std::sin(half[i]);
        }
      }
    }
  }
  /// Lane 0 the first angle's, lane 1 the second's.
  V2 sin() const { return sin_; }
  V2 cos() const { return cos_; }

 private:
  bool valid_ = false;
  uint64_t bits_a_ = 0, bits_b_ = 0;
  V2 sin_{0.0, 0.0}, cos_{1.0, 1.0};
};

/// sqrt_controller (shaping.hpp) on two errors with their own second-order limits and a shared gain and dt: the
/// same branches as lane masks (both sides worked out, the taken one kept).
inline V2 sqrt_controller(V2 error, double p, V2 second_order_limit, double dt) {
  if (!(p > 0.0)) {  // the p <= 0 branch (never with ATC_INPUT_TC's gain): lane by lane
    return V2{autopilot::sqrt_controller(error[0], p, second_order_limit[0], dt),
              autopilot::sqrt_controller(error[1], p, second_order_limit[1], dt)};
  }
  const V2 zero = splat(0.0);
  const V2 abs_error = lanes::fabs(error);
  const V2 linear_dist = second_order_limit / (p * p);
  const V2 root =
      lanes::copysign(lanes::sqrt(2.0 * second_order_limit * (abs_error - 0.5 * linear_dist)), error);
  // second_order_limit <= 0 (or NaN, whose linear_dist is NaN too) takes the linear branch
  V2 rate = ((second_order_limit > zero) & (abs_error > linear_dist)) ? root : error * p;
  if (dt > 0.0) {
    const V2 max_rate = abs_error / dt;
    rate = lanes::min(lanes::max(rate, -max_rate), max_rate);
  }
  return rate;
}

}  // namespace skyweave::autopilot::lanes
