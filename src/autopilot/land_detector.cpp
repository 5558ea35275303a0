#include "land_detector.hpp"

namespace skyweave::autopilot {

void LandDetector::set_land_complete(bool v) {
  land_complete_ = v;
  counter_s_ = 0.0;
  if (v) land_complete_maybe_ = true;
}

bool LandDetector::update(const LandDetectorInputs& in, double dt_s) {
  if (dt_s != dt_s_) set_period(dt_s);
  const bool before = land_complete_;
  if (!in.armed) {
    update_disarmed(in.accel_ned_m_s2);
  } else if (land_complete_) {
    update_landed(in.accel_ned_m_s2, !in.taking_off && in.throttle_unlimited && in.throttle_out > 0.5 * in.hover_throttle);
  } else {
    update_flying(in.accel_ned_m_s2, in.motor_at_lower_limit && in.throttle_mix_at_min, in.climb_rate_m_s);
  }
  return before != land_complete_;
}

}  // namespace skyweave::autopilot
