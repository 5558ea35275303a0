#pragma once
// cos and sin of half an angle, kept from the last call while the angle is bit for bit the same: the attitude
// controller's targets often hold still for many loops (the yaw target nearly always), and each pair costs a sincos.
// The comparison is on the bits, so -0.0 and 0.0 (whose sines differ in sign) are different angles and a NaN angle
// is worked out every time: the results are exactly those of calling cos and sin.
#include <bit>
#include <cmath>
#include <cstdint>

namespace skyweave::autopilot {

class HalfAngleSinCos {
 public:
  void set(double angle_rad) {
    const uint64_t bits = std::bit_cast<uint64_t>(angle_rad);
    if (valid_ && bits == bits_) return;
    valid_ = true;
    bits_ = bits;
    cos_ = std::cos(angle_rad * 0.5);
    sin_ = std::sin(angle_rad * 0.5);
  }
  double cos() const { return cos_; }
  double sin() const { return sin_; }

 private:
  bool valid_ = false;
  uint64_t bits_ = 0;
  double cos_ = 1.0, sin_ = 0.0;
};

}  // namespace skyweave::autopilot
