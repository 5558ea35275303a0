#pragma once
// Telemetry on every link: each channel's streams (REQUEST_DATA_STREAM, SRn_* parameters, SET_MESSAGE_INTERVAL /
// GET_MESSAGE_INTERVAL), one-off messages (REQUEST_MESSAGE, REQUEST_AUTOPILOT_CAPABILITIES, GET_HOME_POSITION)
// and the periodic output of one step. Messages come from the sender table in telemetry_messages.hpp.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "channel.hpp"
#include "command_service.hpp"
#include "message_router.hpp"
#include "telemetry_messages.hpp"
#include "telemetry_streams.hpp"

namespace skyweave::autopilot {

class Vehicle;

class TelemetryService {
 public:
  TelemetryService(const Vehicle& vehicle, MessageRouter& router, CommandService& commands);
  TelemetryService(const TelemetryService&) = delete;
  TelemetryService& operator=(const TelemetryService&) = delete;

  /// Answers REQUEST_MESSAGE for a message that needs the request's parameters (e.g. AVAILABLE_MODES' index).
  using Responder = std::function<MavResult(Channel&, const CommandRequest&)>;
  void add_responder(uint32_t msgid, Responder responder);

  void open(int channel_id) {
    links_.open(channel_id);
    recheck_ = true;
  }
  void close(int channel_id) { links_.close(channel_id); }
  /// The vehicle moved: cached derived values (geodetic position) are stale.
  void invalidate_cache() { cache_.invalidate(); }
  /// Sends `msgid` on `ch` now.
  void send_now(Channel& ch, uint32_t msgid);
  /// Sends `msgid` on every open channel at the next emit().
  void queue_everywhere(uint32_t msgid);
  /// SRn_<stream> parameter written: re-rates that stream on channel n (ArduPilot's per-link stream rates).
  void apply_stream_param(const std::string& name, double value);
  /// End of a step on `ch`: queued messages, then every stream message due at `now`. Inline: most loops nothing
  /// is queued or due, and that costs two compares.
  void emit(Channel& ch, SimTime now) {
    Link* link = links_.find(ch.id);
    if (link != nullptr && (!link->queued.empty() || link->streams.due(now))) emit_due(ch, *link, now);
  }
  /// False when emit() at `now` would send nothing on any channel: nothing queued, no stream due. Then a step
  /// skips the emit() calls (most loops: the fastest default stream is 10 Hz, one loop in 40).
  bool any_due(SimTime now) const { return recheck_ || now >= next_due_; }
  /// After emit() on every open channel: when any_due() next has to look (what is queued or re-rated since sets
  /// recheck_ again).
  void reschedule();

 private:
  struct Link {
    TelemetryStreams streams;
    std::vector<uint32_t> queued;  // one-off messages to send at the next emit()
  };
  void register_commands(CommandService& commands);
  MavResult request_message(Channel& ch, const CommandRequest& cmd);
  MavResult queue(Channel& ch, uint32_t msgid);
  void emit_due(Channel& ch, Link& link, SimTime now);

  const Vehicle& vehicle_;
  TelemetryCache cache_;
  PerChannel<Link> links_;
  std::map<uint32_t, Responder> responders_;
  // the earliest next_due of all links' streams, unless recheck_ (a link opened, a message queued, a stream
  // re-rated since the last reschedule())
  bool recheck_ = true;
  SimTime next_due_;
};

}  // namespace skyweave::autopilot
