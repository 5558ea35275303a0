// POSHOLD (ArduCopter mode_poshold.cpp, simplified to its three phases): with the roll/pitch sticks out of
// their centre the pilot flies lean angles directly (as in ALT_HOLD); when they are released the vehicle
// brakes, leaning against its velocity (up to PHLD_BRAKE_ANGLE, slewed at PHLD_BRAKE_RATE deg/s) until it is
// nearly still (or 3 s pass), then holds that position with the loiter controller. Altitude: the pilot's
// climb rate, as in LOITER; NAV_TAKEOFF works as in LOITER.
#include <algorithm>
#include <cmath>

#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kStickDeadband = 0.05;  // of full deflection
constexpr double kStillSpeedMS = 0.2;
constexpr double kMaxBrakeS = 3.0;
}  // namespace

bool ModePosHold::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  user_takeoff_active_ = false;
  phase_ = Phase::Hold;
  return true;
}

void ModePosHold::run() {
  ControlStack& s = stack();
  double roll = 0, pitch = 0, yaw_rate = 0;
  pilot_lean_and_yaw(roll, pitch, yaw_rate);
  const double climb = pilot_climb_rate();
  if (!manual_altitude_ground_logic(climb)) return;
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  manual_altitude_vertical(climb);
  update_phase();
  if (phase_ == Phase::Brake && run_brake(yaw_rate)) return;
  if (phase_ == Phase::Pilot) {
    s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(roll, pitch, yaw_rate, v_.dt());
    // keep the horizontal controller following so braking and holding start from the present state
    s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
    return;
  }
  // hold: the loiter controller at the point where braking ended
  const Tunables& t = v_.tun();
  s.position.set_max_speed_accel_xy(t.loit_speed_m_s, t.loit_brk_accel_m_s2);
  s.position.input_vel_accel_xy(Vec2::Zero(), Vec2::Zero(), v_.dt());
  const Vec2 rp = s.position.update_xy(s.state(), v_.heading(), v_.dt());
  s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(rp.x(), rp.y(), yaw_rate, v_.dt());
}

void ModePosHold::update_phase() {
  // sticks out: the pilot flies; released: brake from the lean the pilot left
  const PilotInput& p = v_.pilot();
  const bool sticks = p.valid && (std::fabs(p.roll) > kStickDeadband || std::fabs(p.pitch) > kStickDeadband);
  if (sticks) {
    phase_ = Phase::Pilot;
  } else if (phase_ == Phase::Pilot) {
    phase_ = Phase::Brake;
    brake_since_ = v_.now();
    brake_roll_rad_ = stack().attitude.target_roll_rad();
    brake_pitch_rad_ = stack().attitude.target_pitch_rad();
  }
}

void ModePosHold::slew_brake_lean() {
  const double yaw = v_.yaw_rad();
  const double dt = v_.dt();
  const Vec3& v = stack().state().velocity_ned_m_s;
  const double fwd = v.x() * std::cos(yaw) + v.y() * std::sin(yaw);
  const double right = -v.x() * std::sin(yaw) + v.y() * std::cos(yaw);
  const double max_angle = std::clamp(v_.params().get(ParamId::PHLD_BRAKE_ANGLE), 0.0, 4500.0) / 100.0 * kPi / 180.0;
  const double rate = std::clamp(v_.params().get(ParamId::PHLD_BRAKE_RATE), 4.0, 12.0) * kPi / 180.0;
  // lean against the motion in proportion to the speed, with ArduCopter's gain (15 rate + 95) / 100
  // centi-degrees per cm/s, slewed at the brake rate
  const double gain_rad_per_m_s = (15.0 * v_.params().get(ParamId::PHLD_BRAKE_RATE) + 95.0) * 0.01 * kPi / 180.0;
  const double want_pitch = std::clamp(gain_rad_per_m_s * fwd, -max_angle, max_angle);
  const double want_roll = -std::clamp(gain_rad_per_m_s * right, -max_angle, max_angle);
  brake_pitch_rad_ += std::clamp(want_pitch - brake_pitch_rad_, -rate * dt, rate * dt);
  brake_roll_rad_ += std::clamp(want_roll - brake_roll_rad_, -rate * dt, rate * dt);
}

bool ModePosHold::run_brake(double yaw_rate) {
  ControlStack& s = stack();
  slew_brake_lean();
  const bool still = s.state().velocity_ned_m_s.head<2>().norm() < kStillSpeedMS;
  if (still || v_.now() - brake_since_ >= Duration::from_seconds(kMaxBrakeS)) {
    // braking is over: hold from here (the caller runs the hold this same period)
    phase_ = Phase::Hold;
    s.position.init_xy(s.state(), brake_roll_rad_, brake_pitch_rad_);
    return false;
  }
  s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(brake_roll_rad_, brake_pitch_rad_, yaw_rate, v_.dt());
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  return true;
}

}  // namespace skyweave::autopilot
