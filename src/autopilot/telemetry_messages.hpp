#pragma once
// Builds the telemetry messages from the vehicle's state (the simulated EKF is perfect: values are truth),
// with ArduCopter's field conventions (ArduPilot GCS_Common.cpp; units per MAVLink common.xml). One sender per
// message id, in a table (telemetry_messages.cpp: the stream messages; telemetry_extra.cpp: the less frequent ones).
#include <cstdint>
#include <span>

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

/// Where one channel's telemetry goes.
struct TelemetryOut {
  mavlink::Sender& sender;
  mavlink::FrameBuffer& out;
  template <class M>
  bool send(const M& msg) {
    sender.send(msg, out);
    return true;
  }
};

/// One message's sender: encodes it for the vehicle now; false if it cannot be produced now (nothing sent).
struct TelemetryEntry {
  uint32_t msgid;
  bool (*send)(const Vehicle&, TelemetryCache&, TelemetryOut&);
};

mavlink::Heartbeat make_heartbeat(const Vehicle& v);
/// MAV_LANDED_STATE as ArduCopter reports it.
uint8_t landed_state(const Vehicle& v);

/// Message ids send_telemetry() can build.
bool telemetry_supported(uint32_t msgid);

/// Encodes message `msgid` for the vehicle now into `out`. Returns false if skyweave cannot produce that message.
bool send_telemetry(uint32_t msgid, const Vehicle& v, TelemetryCache& cache, mavlink::Sender& sender,
                    mavlink::FrameBuffer& out);

/// telemetry_extra.cpp: HOME_POSITION, AUTOPILOT_VERSION, BATTERY_STATUS, MISSION_CURRENT, ...
std::span<const TelemetryEntry> extra_telemetry_entries();

}  // namespace skyweave::autopilot
