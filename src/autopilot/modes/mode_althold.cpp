#include "modes/modes.hpp"

namespace skyweave::autopilot {

bool ModeAltHold::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  user_takeoff_active_ = false;
  return true;
}

void ModeAltHold::run() {
  ControlStack& s = stack();
  double roll = 0, pitch = 0, yaw_rate = 0;
  pilot_lean_and_yaw(roll, pitch, yaw_rate);
  const double climb = pilot_climb_rate();
  if (!manual_altitude_ground_logic(climb)) return;
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  manual_altitude_vertical(climb);
  s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(roll, pitch, yaw_rate, v_.dt());
  // horizontal position control is not used; keep it following so a switch to a position mode is smooth
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
}

}  // namespace skyweave::autopilot
