// The PARAM protocol as ArduPilot speaks it (MAVLink "Parameter Protocol"; libraries/GCS_MAVLink/GCS_Param.cpp):
// PARAM_REQUEST_LIST -> banner STATUSTEXTs, then
// every parameter as PARAM_VALUE (index 0..N-1, count N), paced per step; PARAM_REQUEST_READ by name or index;
// PARAM_SET stores and broadcasts the new value with index 65535; unknown names and NaN/Inf get no reply.
// Writing SRn_<stream> re-rates that stream on channel n at once.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "copter_impl.hpp"

namespace skyweave::autopilot {
namespace {

constexpr size_t kParamsPerStep = 8;  // 3200 PARAM_VALUE/s at 400 Hz: a full download in well under a second

// SRn_ suffixes in table order and their MAV_DATA_STREAM ids
struct SrStream {
  const char* suffix;
  uint8_t stream_id;
};
constexpr SrStream kSrStreams[] = {{"RAW_SENS", 1}, {"EXT_STAT", 2}, {"RC_CHAN", 3}, {"RAW_CTRL", 4},
                                   {"POSITION", 6}, {"EXTRA1", 10},  {"EXTRA2", 11}, {"EXTRA3", 12}};

}  // namespace

mavlink::ParamValue Copter::Impl::param_value(size_t index, bool broadcast_index) const {
  const Params& p = vehicle.params();
  mavlink::ParamValue m;
  mavlink::set_string(m.param_id, p.def(index).name);
  m.param_value = static_cast<float>(p.value(index));
  m.param_type = static_cast<uint8_t>(p.def(index).type);
  m.param_count = static_cast<uint16_t>(p.count());
  m.param_index = broadcast_index ? 65535 : static_cast<uint16_t>(index);
  return m;
}

void Copter::Impl::handle_param_request_list(Channel& ch) {
  // banner first, as ArduPilot does on a parameter download
  for (const char* line : {"ArduCopter V4.6.3 (skyweave)", "skyweave SITL-compatible quad", "Frame: QUAD/PLUS"}) {
    mavlink::Statustext t;
    t.severity = static_cast<uint8_t>(Severity::Info);
    mavlink::set_string(t.text, line);
    ch.sender.send(t, ch.outbox);
  }
  ch.param_next = 0;
  ch.param_sending = true;
}

void Copter::Impl::handle_param_request_read(Channel& ch, const mavlink::ParamRequestRead& m) {
  const Params& p = vehicle.params();
  std::optional<size_t> idx;
  if (m.param_index >= 0) {
    if (static_cast<size_t>(m.param_index) < p.count()) idx = static_cast<size_t>(m.param_index);
  } else {
    idx = p.find(mavlink::get_string(m.param_id));
  }
  if (!idx) return;  // unknown: no reply
  ch.sender.send(param_value(*idx, false), ch.outbox);
}

void Copter::Impl::handle_param_set(const mavlink::ParamSet& m) {
  Params& p = vehicle.params();
  const std::string name = mavlink::get_string(m.param_id);
  const auto idx = p.find(name);
  if (!idx || !std::isfinite(m.param_value)) return;  // no reply
  if (p.def(*idx).read_only) {
    vehicle.send_text(Severity::Warning, "Param write denied (" + name + ")");
  } else {
    p.set(*idx, m.param_value);
    apply_stream_param(name, p.value(*idx));
  }
  broadcast(param_value(*idx, true));
}

void Copter::Impl::apply_stream_param(const std::string& name, double value) {
  // SRn_<stream>: n is the channel id
  if (name.size() < 5 || name.compare(0, 2, "SR") != 0 || name[3] != '_') return;
  const int n = name[2] - '0';
  Channel* ch = channel(n);
  if (ch == nullptr) return;
  const std::string suffix = name.substr(4);
  for (const SrStream& s : kSrStreams) {
    if (suffix == s.suffix) {
      const uint16_t rate = static_cast<uint16_t>(std::clamp(value, 0.0, 400.0));
      ch->streams.request_stream(s.stream_id, rate, rate > 0, vehicle.now());
    }
  }
}

void Copter::Impl::pump_param_lists() {
  const size_t n = vehicle.params().count();
  for (auto& ch : channels) {
    if (!ch->param_sending) continue;
    for (size_t k = 0; k < kParamsPerStep && ch->param_next < n; ++k) {
      ch->sender.send(param_value(ch->param_next++, false), ch->outbox);
    }
    if (ch->param_next >= n) ch->param_sending = false;
  }
}

}  // namespace skyweave::autopilot
