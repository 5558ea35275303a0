#pragma once
// ArduCopter flight-mode numbers (HEARTBEAT.custom_mode) and their names (ArduCopter/mode.h; COPTER_MODE in
// MAVLink's ardupilotmega.xml).
#include <cstdint>

namespace skyweave::autopilot {

enum class ModeNumber : uint32_t {
  Stabilize = 0, Acro = 1, AltHold = 2, Auto = 3, Guided = 4, Loiter = 5, Rtl = 6, Circle = 7, Land = 9,
  Drift = 11, Sport = 13, Flip = 14, AutoTune = 15, PosHold = 16, Brake = 17, Throw = 18, AvoidAdsb = 19,
  GuidedNoGps = 20, SmartRtl = 21, FlowHold = 22, Follow = 23, ZigZag = 24, SystemId = 25, AutoRotate = 26,
  AutoRtl = 27, Turtle = 28,
};

/// ArduCopter's name for a mode number ("GUIDED"), or nullptr for numbers that are not modes (8, 10, 12, > 28).
const char* mode_name(uint32_t number);

}  // namespace skyweave::autopilot
