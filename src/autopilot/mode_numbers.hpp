#pragma once
// ArduCopter flight-mode numbers (HEARTBEAT.custom_mode; ArduCopter mode.h Mode::Number). The modes this autopilot
// implements, with their names, are the rows of the mode table (modes/mode_table.hpp).
#include <cstdint>

namespace skyweave::autopilot {

enum class ModeNumber : uint32_t {
  Stabilize = 0, Acro = 1, AltHold = 2, Auto = 3, Guided = 4, Loiter = 5, Rtl = 6, Circle = 7, Land = 9,
  Drift = 11, Sport = 13, Flip = 14, AutoTune = 15, PosHold = 16, Brake = 17, Throw = 18, AvoidAdsb = 19,
  GuidedNoGps = 20, SmartRtl = 21, FlowHold = 22, Follow = 23, ZigZag = 24, SystemId = 25, AutoRotate = 26,
  AutoRtl = 27, Turtle = 28,
};

}  // namespace skyweave::autopilot
