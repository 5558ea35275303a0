#include <algorithm>

#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {
constexpr double kBrakeDecel = 7.5;  // BRAKE_MODE_DECEL_RATE 750 cm/s^2
}

bool ModeBrake::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  const double speed = s.state().velocity_ned_m_s.head<2>().norm();
  s.position.set_max_speed_accel_xy(std::max(speed, 1.0), kBrakeDecel);
  s.position.set_max_speed_accel_z(v_.tun().wp_speed_dn_m_s, v_.tun().wp_speed_up_m_s, kBrakeDecel);
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  return true;
}

void ModeBrake::run() {
  ControlStack& s = stack();
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  s.position.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), v_.dt());
  s.position.input_vel_z(0.0, v_.dt());
  run_position_controllers(s.attitude.target_yaw_rad(), false);
}

}  // namespace skyweave::autopilot
