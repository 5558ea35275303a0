#pragma once
// MAVLink's standard-modes service (AVAILABLE_MODES 435, CURRENT_MODE 436, AVAILABLE_MODES_MONITOR 437): lets a
// ground station list the flight modes this flight controller really has instead of its built-in ArduCopter
// list (QGC asks with REQUEST_MESSAGE(435, index) at connect, ArduCopter mode.h).
#include <cstdint>

#include "skyweave/mavlink/codec.hpp"
#include "telemetry_service.hpp"

namespace skyweave::autopilot {

class Vehicle;

/// Sends AVAILABLE_MODES for mode `index` (1-based), or for every mode when index is 0. False (nothing sent)
/// for an index past the last mode.
bool send_available_modes(const Vehicle& v, uint32_t index, mavlink::Sender& sender, mavlink::FrameBuffer& out);
mavlink::CurrentMode make_current_mode(const Vehicle& v);
/// The set of modes never changes at run time, so the monitor's sequence number stays 0.
inline mavlink::AvailableModesMonitor make_available_modes_monitor() { return {}; }

/// The service: answers REQUEST_MESSAGE(AVAILABLE_MODES, index) (CURRENT_MODE and AVAILABLE_MODES_MONITOR are
/// ordinary telemetry built with the functions above).
class StandardModes {
 public:
  StandardModes(const Vehicle& vehicle, TelemetryService& telemetry);
  StandardModes(const StandardModes&) = delete;
  StandardModes& operator=(const StandardModes&) = delete;

 private:
  /// REQUEST_MESSAGE param2: the 1-based mode index, 0 = all modes.
  MavResult request_available_modes(Channel& ch, const CommandRequest& cmd) const;

  const Vehicle& vehicle_;
};

}  // namespace skyweave::autopilot
