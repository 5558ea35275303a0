#include "land_detector.hpp"

#include <cmath>

namespace skyweave::autopilot {
namespace {

constexpr double kTriggerS = 1.0;       // LAND_DETECTOR_TRIGGER_SEC
constexpr double kMaybeTriggerS = 0.2;  // LAND_DETECTOR_MAYBE_TRIGGER_SEC
constexpr double kAccelMax = 1.0;       // LAND_DETECTOR_ACCEL_MAX, m/s^2
constexpr double kClimbMax = 1.0;       // LAND_DETECTOR_VEL_Z_MAX, m/s
constexpr double kAccelFilterHz = 1.0;  // LAND_DETECTOR_ACCEL_LPF_CUTOFF

}  // namespace

void LandDetector::set_land_complete(bool v) {
  land_complete_ = v;
  counter_s_ = 0.0;
  if (v) land_complete_maybe_ = true;
}

bool LandDetector::update(const LandDetectorInputs& in, double dt_s) {
  const double alpha = dt_s / (dt_s + 1.0 / (2.0 * 3.14159265358979323846 * kAccelFilterHz));
  accel_filtered_ += alpha * (in.accel_ned_m_s2 - accel_filtered_);
  const bool before = land_complete_;
  if (!in.armed) {
    land_complete_ = true;
    counter_s_ = 0.0;
  } else if (land_complete_) {
    // a flying throttle without a takeoff in progress means we are not landed after all
    if (!in.taking_off && in.throttle_unlimited && in.throttle_out > 0.5 * in.hover_throttle) {
      land_complete_ = false;
      counter_s_ = 0.0;
    }
  } else {
    const bool stationary = accel_filtered_.norm() <= kAccelMax;
    const bool slow = std::fabs(in.climb_rate_m_s) < kClimbMax;
    if (in.motor_at_lower_limit && in.throttle_mix_at_min && stationary && slow) {
      counter_s_ += dt_s;
      if (counter_s_ >= kTriggerS) land_complete_ = true;
    } else {
      counter_s_ = 0.0;
    }
  }
  land_complete_maybe_ = land_complete_ || counter_s_ >= kMaybeTriggerS;
  return before != land_complete_;
}

}  // namespace skyweave::autopilot
