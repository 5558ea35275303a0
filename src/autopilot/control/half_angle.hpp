#pragma once
// cos and sin of half an angle, kept from the last call while the angle is bit for bit the same: the attitude
// controller's targets often hold still for many loops (the yaw target nearly always), and each pair costs a sincos.
// The comparison is on the bits, so -0.0 and 0.0 (whose sines differ in sign) are different angles and a NaN angle
// is worked out every time.
// Half angles up to kSeriesMaxRad (lean targets: ANGLE_MAX is at most 80 deg) are summed from their Taylor series,
// to within an ulp or two of libm (the terms left off are below 1e-19): plain multiplications and additions (the
// components build with -ffp-contract=off) give the same bits on every machine, where glibc picks an FMA or a
// non-FMA sincos by CPU, and cost half a sincos (issue 12). Larger half angles (a turned-round yaw) call libm.
#include <bit>
#include <cmath>
#include <cstdint>

namespace skyweave::autopilot {

/// Half angles (radians) at most this large are summed from their Taylor series.
inline constexpr double kHalfAngleSeriesMaxRad = 0.75;

/// sin and cos of |x| <= kHalfAngleSeriesMaxRad by their Taylor series in x^2 (Horner): sin to x^17, cos to x^18,
/// so the first term left off is below 0.75^19 / 19! ~ 4e-20, a thousandth of an ulp of the result.
/// T is double, or a GCC vector of doubles (control/lanes.hpp: two angles at once, each lane these operations).
template <class T>
inline void series_sin_cos(T x, T& sin_x, T& cos_x) {
  const T z = x * x;
  sin_x = x * (1.0 + z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0 + z * (1.0 / 362880.0 +
          z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0 +
          z * (1.0 / 355687428096000.0)))))))));
  cos_x = 1.0 + z * (-0.5 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0 + z * (-1.0 / 3628800.0 +
          z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0 +
          z * (-1.0 / 6402373705728000.0)))))))));
}

class HalfAngleSinCos {
 public:
  void set(double angle_rad) {
    const uint64_t bits = std::bit_cast<uint64_t>(angle_rad);
    if (valid_ && bits == bits_) return;
    valid_ = true;
    bits_ = bits;
    const double half = angle_rad * 0.5;
    if (std::fabs(half) <= kHalfAngleSeriesMaxRad) {
      series_sin_cos(half, sin_, cos_);
    } else {
      cos_ = std::cos(half);
      sin_ = std::sin(half);
    }
  }
  double cos() const { return cos_; }
  double sin() const { return sin_; }

 private:
  bool valid_ = false;
  uint64_t bits_ = 0;
  double cos_ = 1.0, sin_ = 0.0;
};

}  // namespace skyweave::autopilot
