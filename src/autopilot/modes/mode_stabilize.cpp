#include <algorithm>
#include <cmath>

#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// ArduCopter get_pilot_desired_throttle: mid stick gives the hover throttle
double pilot_throttle_curve(double stick, double hover) {
  stick = std::clamp(stick, 0.0, 1.0);
  const double expo = std::clamp(-(hover - 0.5) / 0.375, -0.5, 1.0);
  return stick * (1.0 - expo) + expo * stick * stick * stick;
}

}  // namespace

bool ModeStabilize::init(bool /*ignore_checks*/, std::string& /*reason*/) { return true; }

void ModeStabilize::run() {
  ControlStack& s = stack();
  const PilotInput& p = v_.pilot();
  const double angle_max = v_.tun().angle_max_rad;
  const double roll = std::clamp(p.roll, -1.0, 1.0) * angle_max;
  const double pitch = std::clamp(p.pitch, -1.0, 1.0) * angle_max;
  const double yaw_rate = std::clamp(p.yaw, -1.0, 1.0) * v_.params().get(ParamId::PILOT_Y_RATE) * kDegToRad;
  const bool throttle_zero = !p.valid || p.throttle <= 0.0;

  if (!v_.armed()) {
    s.motors.set_desired_spool(DesiredSpool::ShutDown);
  } else if (throttle_zero) {
    s.motors.set_desired_spool(DesiredSpool::GroundIdle);
  } else {
    s.motors.set_desired_spool(DesiredSpool::ThrottleUnlimited);
  }
  double throttle = pilot_throttle_curve(p.throttle, v_.tun().hover_throttle);
  switch (s.motors.spool_state()) {
    case SpoolState::ShutDown:
    case SpoolState::GroundIdle:
      s.attitude.reset_to(s.state());
      s.attitude.reset_rate_integrators();
      throttle = 0.0;
      break;
    case SpoolState::ThrottleUnlimited:
      if (v_.land_complete() && !s.motors.limits().throttle_lower) v_.set_land_complete(false);
      break;
    default:
      break;
  }
  s.attitude.input_euler_angle_roll_pitch_euler_rate_yaw(roll, pitch, yaw_rate, v_.dt());
  s.throttle = throttle;
  // keep the position controllers following the vehicle so a switch to an automatic mode is smooth
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), throttle, v_.tun().hover_throttle);
}

}  // namespace skyweave::autopilot
