#pragma once
// Landing detection after ArduCopter land_detector.cpp: landed once the motors sit at their lower limit with the
// throttle mix at minimum, the vehicle is not accelerating (1 Hz filtered |a| <= 1 m/s^2) and |climb| < 1 m/s, all
// for LAND_DETECTOR_TRIGGER 1 s; "maybe landed" after 0.2 s. Disarmed means landed. Pure: dt passed in.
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
  bool land_complete() const { return land_complete_; }
  bool land_complete_maybe() const { return land_complete_maybe_; }
  void set_land_complete(bool v);

 private:
  bool land_complete_ = true;
  bool land_complete_maybe_ = true;
  double counter_s_ = 0.0;
  Vec3 accel_filtered_ = Vec3::Zero();
};

}  // namespace skyweave::autopilot
