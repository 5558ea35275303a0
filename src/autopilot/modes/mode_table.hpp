#pragma once
// The one table keyed by ArduCopter flight-mode number (HEARTBEAT.custom_mode): for every mode this autopilot
// implements, its ArduCopter name, its MAV_STANDARD_MODE and how to build it. Vehicle builds its modes from it
// (in table order, which is mode-number order and the AVAILABLE_MODES order); Mode::name(), Vehicle::find_mode
// and the standard-modes service read it. Add a mode here and nowhere else.
#include <cstdint>
#include <memory>
#include <span>

#include "mode_numbers.hpp"

namespace skyweave::autopilot {

class Mode;
class Vehicle;

/// MAV_STANDARD_MODE values of the ArduCopter modes that have one (ArduPilot Copter mode.h).
enum class StandardMode : uint8_t {
  NonStandard = 0, PositionHold = 1, Orbit = 2, AltitudeHold = 4, SafeRecovery = 5, Mission = 6, Land = 7,
};

struct ModeInfo {
  ModeNumber number;
  const char* name;  // ArduCopter's name ("GUIDED"), as in HEARTBEAT-decoding ground stations and STATUSTEXTs
  StandardMode standard_mode;
  std::unique_ptr<Mode> (*make)(Vehicle&);
};

/// Every implemented mode, in mode-number order.
std::span<const ModeInfo> mode_table();
/// The row for `number`, or nullptr when this autopilot has no such mode.
const ModeInfo* find_mode_info(uint32_t number);

}  // namespace skyweave::autopilot
