#include <cmath>

#include "modes/modes.hpp"

namespace skyweave::autopilot {

bool ModeLoiter::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  user_takeoff_active_ = false;
  return true;
}

void ModeLoiter::run() {
  ControlStack& s = stack();
  const Tunables& t = v_.tun();
  double roll = 0, pitch = 0, yaw_rate = 0;
  pilot_lean_and_yaw(roll, pitch, yaw_rate);
  const double climb = pilot_climb_rate();
  if (!manual_altitude_ground_logic(climb)) return;
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  // sticks -> desired velocity in the body frame, rotated to NE; released sticks brake at LOIT_BRK_ACCEL
  const PilotInput& p = v_.pilot();
  const double fwd = p.valid ? -std::clamp(p.pitch, -1.0, 1.0) : 0.0;
  const double right = p.valid ? std::clamp(p.roll, -1.0, 1.0) : 0.0;
  const double yaw = v_.yaw_rad();
  const Vec2 vel(t.loit_speed_m_s * (fwd * std::cos(yaw) - right * std::sin(yaw)),
                 t.loit_speed_m_s * (fwd * std::sin(yaw) + right * std::cos(yaw)));
  const bool sticks = vel.norm() > 1e-6;
  s.position.set_max_speed_accel_xy(t.loit_speed_m_s, sticks ? t.loit_accel_m_s2 : t.loit_brk_accel_m_s2);
  s.position.input_vel_accel_xy(vel, Vec2::Zero(), v_.dt());
  manual_altitude_vertical(climb);
  const Vec2 rp = s.position.update_xy(s.state(), v_.heading(), v_.dt());
  s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(rp.x(), rp.y(), yaw_rate, v_.dt());
}

}  // namespace skyweave::autopilot
