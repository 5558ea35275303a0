#pragma once
// Per-channel telemetry scheduling: which message goes out how often. Starts from skyweave's default profile
// (HEARTBEAT 1 Hz, GLOBAL_POSITION_INT and ATTITUDE 10 Hz, VFR_HUD 4 Hz, SYS_STATUS and GPS_RAW_INT 2 Hz,
// EXTENDED_SYS_STATE 1 Hz); REQUEST_DATA_STREAM / SRn_* set whole ArduPilot streams (ArduPilot GCS_MAVLINK streamRates) and
// SET_MESSAGE_INTERVAL overrides single messages. Integer nanoseconds only; iteration in message-id order.
#include <cstdint>
#include <optional>
#include <vector>

#include "skyweave/core/time.hpp"

namespace skyweave::autopilot {

/// ArduPilot stream groups (MAV_DATA_STREAM).
enum class StreamGroup : uint8_t {
  None = 0, RawSensors = 1, ExtendedStatus = 2, RcChannels = 3, RawController = 4, Position = 6,
  Extra1 = 10, Extra2 = 11, Extra3 = 12,
};

class TelemetryStreams {
 public:
  TelemetryStreams();

  /// REQUEST_DATA_STREAM: stream id 0 = all streams; rate 0 or stop disables.
  void request_stream(uint8_t stream_id, uint16_t rate_hz, bool start, SimTime now);
  /// SET_MESSAGE_INTERVAL semantics: 0 -> back to the stream/default rate, -1 -> off, > 0 -> that interval
  /// (clamped to 1 ms .. 60 s). Returns false for messages that cannot be streamed or other negative values.
  bool set_interval_us(uint32_t msgid, double interval_us, SimTime now);
  /// MESSAGE_INTERVAL reply value: the current interval in us, -1 when disabled, 0 when not streamable.
  int32_t interval_us(uint32_t msgid) const;
  bool streamable(uint32_t msgid) const;
  /// Stream group of a message (None for interval-only messages).
  static StreamGroup group_of(uint32_t msgid);

  /// True when poll() at `now` would send something.
  bool due(SimTime now) const { return now >= next_due_; }
  /// When poll() will next send something (SimTime::max() when every message is off).
  SimTime next_due() const { return next_due_; }
  /// Calls send(msgid) for every message due at `now` and reschedules it.
  template <class F>
  void poll(SimTime now, F&& send) {
    if (!due(now)) return;
    SimTime next = SimTime::max();
    for (Entry& e : entries_) {
      const int64_t iv = effective_ns(e);
      if (iv <= 0) continue;
      if (now >= e.next_due) {
        send(e.msgid);
        e.next_due = e.next_due + Duration::ns(iv);
        if (e.next_due <= now) e.next_due = now + Duration::ns(iv);
      }
      if (e.next_due < next) next = e.next_due;
    }
    next_due_ = next;
  }

 private:
  struct Entry {
    uint32_t msgid;
    StreamGroup group;
    int64_t stream_ns;    // from the default profile or the stream request; 0 = off
    int64_t override_ns;  // SET_MESSAGE_INTERVAL: -1 none, 0 off, > 0 interval
    SimTime next_due;
  };
  static int64_t effective_ns(const Entry& e) { return e.override_ns >= 0 ? e.override_ns : e.stream_ns; }
  Entry* find(uint32_t msgid);
  const Entry* find(uint32_t msgid) const;
  void reschedule(Entry& e, SimTime now);

  std::vector<Entry> entries_;
  SimTime next_due_;
};

}  // namespace skyweave::autopilot
