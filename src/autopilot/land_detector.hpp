#pragma once
// Landing detection after ArduCopter land_detector.cpp: landed once the motors sit at their lower limit with the
// throttle mix at minimum, the vehicle is not accelerating (1 Hz filtered |a| <= 1 m/s^2) and |climb| < 1 m/s, all
// for LAND_DETECTOR_TRIGGER 1 s; "maybe landed" after 0.2 s. Disarmed means landed. Pure: dt passed in.
#include <cmath>

#include "skyweave/core/geo.hpp"

namespace skyweave::autopilot {

struct LandDetectorInputs {
  bool armed = false;
  bool motor_at_lower_limit = false;
  bool throttle_mix_at_min = false;
  bool taking_off = false;            // a takeoff is in progress (land_complete is cleared by it)
  bool throttle_unlimited = false;    // motors fully spooled
  double throttle_out = 0.0;          // thrust fraction
  double hover_throttle = 0.39;
  Vec3 accel_ned_m_s2 = Vec3::Zero(); // kinematic acceleration
  double climb_rate_m_s = 0.0;
};

class LandDetector {
 public:
  /// Returns true when land_complete changed in this call.
  bool update(const LandDetectorInputs& in, double dt_s);
  /// The period of the update_* calls below (the vehicle's loop), and the accelerometer filter's gain for it.
  void set_period(double dt_s) {
    dt_s_ = dt_s;
    alpha_ = dt_s / (dt_s + 1.0 / (2.0 * 3.14159265358979323846 * kAccelFilterHz));
  }
  // update's three cases, inline for the vehicle's loop, which works out only the inputs its case reads (issue 12);
  // each is one period (set_period) long
  /// Disarmed: landed.
  void update_disarmed(const Vec3& accel_ned_m_s2) {
    filter_accel(accel_ned_m_s2);
    land_complete_ = true;
    counter_s_ = 0.0;
    land_complete_maybe_ = true;
  }
  /// Armed and landed: `flying_throttle` is the spooled-up throttle above half hover without a takeoff in progress.
  void update_landed(const Vec3& accel_ned_m_s2, bool flying_throttle) {
    filter_accel(accel_ned_m_s2);
    // a flying throttle without a takeoff in progress means we are not landed after all
    if (flying_throttle) {
      land_complete_ = false;
      counter_s_ = 0.0;
    }
    land_complete_maybe_ = land_complete_ || counter_s_ >= kMaybeTriggerS;
  }
  /// Armed and flying: `throttle_at_min` is the motors at their lower limit with the throttle mix at minimum.
  void update_flying(const Vec3& accel_ned_m_s2, bool throttle_at_min, double climb_rate_m_s) {
    filter_accel(accel_ned_m_s2);
    // (the filtered acceleration's norm only when the throttle condition holds: most loops it does not)
    if (throttle_at_min && std::fabs(climb_rate_m_s) < kClimbMax && accel_filtered_.norm() <= kAccelMax) {
      counter_s_ += dt_s_;
      if (counter_s_ >= kTriggerS) land_complete_ = true;
      land_complete_maybe_ = land_complete_ || counter_s_ >= kMaybeTriggerS;
    } else {
      counter_s_ = 0.0;
      land_complete_maybe_ = land_complete_;  // (no count)
    }
  }
  bool land_complete() const { return land_complete_; }
  bool land_complete_maybe() const { return land_complete_maybe_; }
  void set_land_complete(bool v);

 private:
  static constexpr double kTriggerS = 1.0;       // LAND_DETECTOR_TRIGGER_SEC
  static constexpr double kMaybeTriggerS = 0.2;  // LAND_DETECTOR_MAYBE_TRIGGER_SEC
  static constexpr double kAccelMax = 1.0;       // LAND_DETECTOR_ACCEL_MAX, m/s^2
  static constexpr double kClimbMax = 1.0;       // LAND_DETECTOR_VEL_Z_MAX, m/s
  static constexpr double kAccelFilterHz = 1.0;  // LAND_DETECTOR_ACCEL_LPF_CUTOFF

  /// The 1 Hz low-pass of the acceleration (ArduCopter land_accel_ef_filter), run every loop in every state.
  void filter_accel(const Vec3& accel_ned_m_s2) { accel_filtered_ += alpha_ * (accel_ned_m_s2 - accel_filtered_); }

  bool land_complete_ = true;
  bool land_complete_maybe_ = true;
  double counter_s_ = 0.0;
  double dt_s_ = 0.0, alpha_ = 0.0;  // set_period
  Vec3 accel_filtered_ = Vec3::Zero();
};

}  // namespace skyweave::autopilot
