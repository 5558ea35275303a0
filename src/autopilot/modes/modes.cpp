#include "modes/modes.hpp"

namespace skyweave::autopilot {

std::vector<std::unique_ptr<Mode>> make_modes(Vehicle& v) {
  std::vector<std::unique_ptr<Mode>> modes;
  modes.push_back(std::make_unique<ModeStabilize>(v));
  modes.push_back(std::make_unique<ModeAltHold>(v));
  modes.push_back(std::make_unique<ModeAuto>(v));
  modes.push_back(std::make_unique<ModeGuided>(v));
  modes.push_back(std::make_unique<ModeLoiter>(v));
  modes.push_back(std::make_unique<ModeRtl>(v));
  modes.push_back(std::make_unique<ModeCircle>(v));
  modes.push_back(std::make_unique<ModeLand>(v));
  modes.push_back(std::make_unique<ModePosHold>(v));
  modes.push_back(std::make_unique<ModeBrake>(v));
  return modes;
}

}  // namespace skyweave::autopilot
