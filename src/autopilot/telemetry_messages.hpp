#pragma once
// Builds the telemetry messages from the vehicle's state (the simulated EKF is perfect: values are truth),
// with ArduCopter's field conventions (ArduCopter/GCS_MAVLink_Copter.cpp, libraries/GCS_MAVLink/GCS_Common.cpp;
// units as the MAVLink message definitions in common.xml state them).
#include <cstdint>

#include "skyweave/core/geo.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/mavlink/codec.hpp"

namespace skyweave::autopilot {

class Vehicle;

/// Per-step cache of values several messages and channels share (the geodetic position is the costly one).
class TelemetryCache {
 public:
  const GeoPoint& position(const Vehicle& v);
  void invalidate() { valid_ = false; }

 private:
  bool valid_ = false;
  GeoPoint geo_;
};

mavlink::Heartbeat make_heartbeat(const Vehicle& v);
/// MAV_LANDED_STATE as ArduCopter reports it.
uint8_t landed_state(const Vehicle& v);

/// Message ids send_telemetry() can build.
bool telemetry_supported(uint32_t msgid);

/// Encodes message `msgid` for the vehicle now into `out`. Returns false if skyweave cannot produce that message.
bool send_telemetry(uint32_t msgid, const Vehicle& v, TelemetryCache& cache, mavlink::Sender& sender,
                    mavlink::FrameBuffer& out);

// telemetry_extra.cpp: the less frequent messages (HOME_POSITION, AUTOPILOT_VERSION, BATTERY_STATUS, ...)
bool extra_telemetry_supported(uint32_t msgid);
bool send_extra_telemetry(uint32_t msgid, const Vehicle& v, TelemetryCache& cache, mavlink::Sender& sender,
                          mavlink::FrameBuffer& out);

}  // namespace skyweave::autopilot
