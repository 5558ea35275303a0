#include "telemetry_streams.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace skyweave::autopilot {
namespace {

struct StreamDef {
  uint32_t msgid;
  StreamGroup group;
  int64_t default_ns;  // skyweave's default profile for a new channel
};

constexpr int64_t kMs = 1000000;

// sorted by message id
constexpr std::array<StreamDef, 19> kStreamable{{
    {0, StreamGroup::None, 1000 * kMs},            // HEARTBEAT
    {1, StreamGroup::ExtendedStatus, 500 * kMs},   // SYS_STATUS
    {2, StreamGroup::Extra3, 0},                   // SYSTEM_TIME
    {24, StreamGroup::ExtendedStatus, 500 * kMs},  // GPS_RAW_INT
    {29, StreamGroup::RawSensors, 500 * kMs},      // SCALED_PRESSURE (QGC's RAW_SENSORS rate: the SCU's pressure)
    {30, StreamGroup::Extra1, 100 * kMs},          // ATTITUDE
    {32, StreamGroup::Position, 0},                // LOCAL_POSITION_NED
    {33, StreamGroup::Position, 100 * kMs},        // GLOBAL_POSITION_INT
    {36, StreamGroup::RcChannels, 0},              // SERVO_OUTPUT_RAW
    {42, StreamGroup::ExtendedStatus, 0},          // MISSION_CURRENT
    {62, StreamGroup::ExtendedStatus, 0},          // NAV_CONTROLLER_OUTPUT
    {65, StreamGroup::RcChannels, 0},              // RC_CHANNELS
    {74, StreamGroup::Extra2, 250 * kMs},          // VFR_HUD
    {87, StreamGroup::ExtendedStatus, 0},          // POSITION_TARGET_GLOBAL_INT
    {147, StreamGroup::Extra3, 500 * kMs},         // BATTERY_STATUS (the SCU's consumed energy)
    {193, StreamGroup::Extra3, 0},                 // EKF_STATUS_REPORT
    {241, StreamGroup::Extra3, 0},                 // VIBRATION
    {242, StreamGroup::None, 0},                   // HOME_POSITION
    {245, StreamGroup::None, 1000 * kMs},          // EXTENDED_SYS_STATE
}};

}  // namespace

TelemetryStreams::TelemetryStreams() {
  entries_.reserve(kStreamable.size());
  for (const StreamDef& d : kStreamable) entries_.push_back({d.msgid, d.group, d.default_ns, -1, SimTime()});
}

StreamGroup TelemetryStreams::group_of(uint32_t msgid) {
  for (const StreamDef& d : kStreamable) {
    if (d.msgid == msgid) return d.group;
  }
  return StreamGroup::None;
}

TelemetryStreams::Entry* TelemetryStreams::find(uint32_t msgid) {
  for (Entry& e : entries_) {
    if (e.msgid == msgid) return &e;
  }
  return nullptr;
}

const TelemetryStreams::Entry* TelemetryStreams::find(uint32_t msgid) const {
  for (const Entry& e : entries_) {
    if (e.msgid == msgid) return &e;
  }
  return nullptr;
}

bool TelemetryStreams::streamable(uint32_t msgid) const { return find(msgid) != nullptr; }

void TelemetryStreams::reschedule(Entry& e, SimTime now) {
  // a changed rate starts from now, so the first message follows promptly
  e.next_due = now;
  next_due_ = std::min(next_due_, now);
}

void TelemetryStreams::request_stream(uint8_t stream_id, uint16_t rate_hz, bool start, SimTime now) {
  const int64_t ns = (start && rate_hz > 0) ? 1000000000LL / rate_hz : 0;
  for (Entry& e : entries_) {
    if (e.group == StreamGroup::None) continue;
    if (stream_id != 0 && static_cast<uint8_t>(e.group) != stream_id) continue;
    e.stream_ns = ns;
    reschedule(e, now);
  }
}

bool TelemetryStreams::set_interval_us(uint32_t msgid, double interval_us, SimTime now) {
  Entry* e = find(msgid);
  if (e == nullptr || !std::isfinite(interval_us)) return false;  // a NaN interval would survive the clamp below
  if (interval_us == 0.0) {
    e->override_ns = -1;
  } else if (interval_us == -1.0) {
    e->override_ns = 0;
  } else if (interval_us < 0.0) {
    return false;
  } else {
    const double us = std::clamp(interval_us, 1000.0, 60e6);
    e->override_ns = static_cast<int64_t>(us * 1000.0);
  }
  reschedule(*e, now);
  return true;
}

int32_t TelemetryStreams::interval_us(uint32_t msgid) const {
  const Entry* e = find(msgid);
  if (e == nullptr) return 0;
  const int64_t ns = effective_ns(*e);
  return ns > 0 ? static_cast<int32_t>(ns / 1000) : -1;
}

}  // namespace skyweave::autopilot
