// CIRCLE (ArduCopter AC_Circle, default CIRCLE_OPTIONS): the centre is CIRCLE_RADIUS ahead of the stopping
// point, the vehicle starts where it is (on the edge) and circles at CIRCLE_RATE deg/s (positive = clockwise
// seen from above), nose to the centre. The angular rate ramps up with the WPNAV_ACCEL tangential limit and
// is capped so the speed stays within WPNAV_SPEED and the centripetal acceleration within WPNAV_ACCEL.
// Altitude: held, or the pilot's climb rate when sticks are in use. Radius 0 turns in place.
#include <algorithm>
#include <cmath>

#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinAngularAccel = 2.0 * kPi / 180.0;  // AC_CIRCLE_ANGULAR_ACCEL_MIN, rad/s^2
}  // namespace

bool ModeCircle::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  set_wpnav_limits();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  const double radius_m = std::max(0.0, v_.params().get(ParamId::CIRCLE_RADIUS)) / 100.0;
  const Vec2 stop = s.position.stopping_point_xy(s.state());
  const double yaw = v_.yaw_rad();
  const Vec2 center = stop + radius_m * Vec2(std::cos(yaw), std::sin(yaw));
  path_.start(center, radius_m, stop);
  if (radius_m <= 0.0) path_.angle_rad = yaw;  // turning in place: the "angle" is the heading
  angular_rate_rad_s_ = 0.0;
  hold_alt_m_ = s.position.stopping_point_z(s.state());  // altitude (m, up)
  return true;
}

double ModeCircle::max_angular_rate_rad_s() const {
  const double rate = std::clamp(v_.params().get(ParamId::CIRCLE_RATE), -90.0, 90.0) * kPi / 180.0;
  const double r = path_.radius_m;
  if (r <= 0.0) return rate;
  const Tunables& t = v_.tun();
  const double cap = std::min(t.wp_speed_m_s / r, std::sqrt(t.wp_accel_m_s2 / r));
  return std::clamp(rate, -cap, cap);
}

void ModeCircle::run() {
  ControlStack& s = stack();
  if (!v_.armed() || !v_.auto_armed() || v_.land_complete()) {
    make_safe_ground_handling();
    return;
  }
  s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  const double dt = v_.dt();

  // ramp towards the allowed rate
  const double target = max_angular_rate_rad_s();
  // AC_Circle: WPNAV_ACCEL along the edge, or the rate itself per second when turning in place
  const double accel =
      std::max(path_.radius_m > 0.0 ? v_.tun().wp_accel_m_s2 / path_.radius_m : std::fabs(target), kMinAngularAccel);
  angular_rate_rad_s_ += std::clamp(target - angular_rate_rad_s_, -accel * dt, accel * dt);
  const double step = angular_rate_rad_s_ * dt;

  // radius 0: the point is the centre, its "angle" the heading
  const Vec2 vel = path_.advance(step, dt);
  s.position.input_pos_xy(path_.point(), dt, vel);
  const double yaw = path_.radius_m > 0.0 ? path_.angle_rad + kPi : path_.angle_rad;  // nose to the centre

  const PilotInput& p = v_.pilot();
  const double climb = pilot_climb_rate();
  if (p.valid && climb != 0.0) {
    s.position.input_vel_z(climb, dt);
    hold_alt_m_ = -s.state().position_ned_m.z();
  } else {
    s.position.input_pos_vel_z(hold_alt_m_, 0.0, dt);
  }
  run_position_controllers(std::remainder(yaw, 2.0 * kPi), true);
}

}  // namespace skyweave::autopilot
