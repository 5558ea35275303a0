#include "modes/modes.hpp"

namespace skyweave::autopilot {

bool ModeLand::init(bool /*ignore_checks*/, std::string& /*reason*/) {
  ControlStack& s = stack();
  set_wpnav_limits();
  s.position.init_xy(s.state(), s.attitude.target_roll_rad(), s.attitude.target_pitch_rad());
  s.position.init_z(s.state(), s.throttle, v_.tun().hover_throttle);
  return true;
}

void ModeLand::run() { land_run(true); }

}  // namespace skyweave::autopilot
