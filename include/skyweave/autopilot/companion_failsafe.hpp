#pragma once
// What the built-in flight controller does when its companion computer goes silent (CopterConfig, the scenario's
// `companion_failsafe:`; docs/scenario-format.md).
#include <cstdint>

#include "skyweave/core/time.hpp"

namespace skyweave::autopilot {

/// The lost-companion failsafe: skyweave's own setting (no ArduPilot parameter), from the scenario's
/// `companion_failsafe:`. ArduCopter has no failsafe of its own for a companion computer; the nearest is the GCS
/// failsafe (ArduCopter/events.cpp failsafe_gcs_check: FS_GCS_ENABLE, FS_GCS_TIMEOUT), which watches the HEARTBEATs
/// of one system id (SYSID_MYGCS). This is that check watching the vehicle's onboard computer instead (its own system
/// id, MAV_TYPE_ONBOARD_CONTROLLER), so a ground station's failsafe stays as configured. PX4's counterpart is the
/// offboard-loss failsafe (COM_OF_LOSS_T, COM_OBL_RC_ACT), which watches the offboard setpoint stream.
struct CompanionFailsafe {
  enum class Action : uint8_t { Off, Land, Rtl };  // RTL falls back to LAND when RTL cannot start, as FS_GCS_ENABLE 1
  Action action = Action::Land;
  Duration timeout = Duration::s(5);  // silence longer than this triggers it (FS_GCS_TIMEOUT's default)
};

}  // namespace skyweave::autopilot
