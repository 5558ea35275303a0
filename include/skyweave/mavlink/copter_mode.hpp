#pragma once
// ArduCopter flight-mode numbers (HEARTBEAT.custom_mode): the one place they are defined. They are ArduPilot's,
// not common.xml's: ArduCopter mode.h Mode::Number, published as COPTER_MODE in message_definitions/v1.0/
// ardupilotmega.xml. The autopilot's mode table and the agent's MCU both name these.
#include <cstdint>

namespace skyweave::mavlink {

enum class CopterMode : uint32_t {
  Stabilize = 0, Acro = 1, AltHold = 2, Auto = 3, Guided = 4, Loiter = 5, Rtl = 6, Circle = 7, Land = 9,
  Drift = 11, Sport = 13, Flip = 14, AutoTune = 15, PosHold = 16, Brake = 17, Throw = 18, AvoidAdsb = 19,
  GuidedNoGps = 20, SmartRtl = 21, FlowHold = 22, Follow = 23, ZigZag = 24, SystemId = 25, AutoRotate = 26,
  AutoRtl = 27, Turtle = 28,
};

}  // namespace skyweave::mavlink
