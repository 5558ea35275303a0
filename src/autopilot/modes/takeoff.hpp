#pragma once
// Automatic takeoff (ArduCopter _AutoTakeoff), shared by GUIDED and AUTO: wait for full spool, slew the throttle
// up over TKOFF_SLEW_TIME until lift-off is detected (throttle >= TKOFF_THR_MAX or measured climb acceleration
// >= half the maximum), then climb with the shaped vertical target to the takeoff altitude while holding position.
// Complete once the shaped target is within the stopping distance of 10 % climb speed and slower than that.
#include "control/shaping.hpp"

namespace skyweave::autopilot {

class Vehicle;

class AutoTakeoff {
 public:
  /// Starts a takeoff to `alt_m` above home, holding the current horizontal position.
  void start(Vehicle& v, double alt_m);
  /// One loop period; the caller has checked armed and auto_armed.
  void run(Vehicle& v, double yaw_rad);
  bool running() const { return running_; }
  bool complete() const { return complete_; }
  double target_alt_m() const { return alt_m_; }
  void stop() { running_ = false; }

 private:
  bool running_ = false;
  bool complete_ = false;
  double alt_m_ = 0.0;
  Vec2 hold_ne_m_ = Vec2::Zero();
};

}  // namespace skyweave::autopilot
