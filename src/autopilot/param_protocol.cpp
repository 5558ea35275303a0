#include "param_protocol.hpp"

#include <cmath>
#include <optional>
#include <utility>

#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

constexpr size_t kParamsPerStep = 8;  // 3200 PARAM_VALUE/s at 400 Hz: a full download in well under a second

}  // namespace

ParamProtocol::ParamProtocol(Vehicle& vehicle, MessageRouter& router, ChannelSet& channels)
    : vehicle_(vehicle), channels_(channels) {
  router.on_addressed<mavlink::ParamRequestList>(
      [this](Channel& ch, const mavlink::Frame&, const mavlink::ParamRequestList&) { request_list(ch); });
  router.on_addressed<mavlink::ParamRequestRead>(
      [this](Channel& ch, const mavlink::Frame&, const mavlink::ParamRequestRead& m) { request_read(ch, m); });
  router.on_addressed<mavlink::ParamSet>(
      [this](Channel&, const mavlink::Frame&, const mavlink::ParamSet& m) { set(m); });
}

mavlink::ParamValue ParamProtocol::param_value(size_t index, bool broadcast_index) const {
  const Params& p = vehicle_.params();
  mavlink::ParamValue m;
  mavlink::set_string(m.param_id, p.def(index).name);
  m.param_value = static_cast<float>(p.value(index));
  m.param_type = static_cast<uint8_t>(p.def(index).type);
  m.param_count = static_cast<uint16_t>(p.count());
  m.param_index = broadcast_index ? 65535 : static_cast<uint16_t>(index);
  return m;
}

void ParamProtocol::request_list(Channel& ch) {
  // banner first, as ArduPilot does on a parameter download
  for (const char* line : {"ArduCopter V4.6.3 (skyweave)", "skyweave SITL-compatible quad", "Frame: QUAD/PLUS"}) {
    mavlink::Statustext t;
    t.severity = static_cast<uint8_t>(Severity::Info);
    mavlink::set_string(t.text, line);
    ch.send(t);
  }
  if (Download* d = downloads_.find(ch.id)) {
    if (!d->active) ++active_downloads_;
    *d = Download{true, 0};
  }
}

void ParamProtocol::request_read(Channel& ch, const mavlink::ParamRequestRead& m) const {
  const Params& p = vehicle_.params();
  std::optional<size_t> idx;
  if (m.param_index >= 0) {
    if (static_cast<size_t>(m.param_index) < p.count()) idx = static_cast<size_t>(m.param_index);
  } else {
    idx = p.find(mavlink::get_string(m.param_id));
  }
  if (!idx) return;  // unknown: no reply
  ch.send(param_value(*idx, false));
}

void ParamProtocol::set(const mavlink::ParamSet& m) {
  Params& p = vehicle_.params();
  const std::string name = mavlink::get_string(m.param_id);
  const auto idx = p.find(name);
  if (!idx || !std::isfinite(m.param_value)) return;  // no reply
  if (p.def(*idx).read_only) {
    vehicle_.send_text(Severity::Warning, "Param write denied (" + name + ")");
  } else {
    p.set(*idx, m.param_value);
    if (on_set_) on_set_(name, p.value(*idx));
  }
  channels_.broadcast(param_value(*idx, true));
}

void ParamProtocol::pump_downloads() {
  const size_t n = vehicle_.params().count();
  downloads_.for_each([&](int id, Download& d) {
    Channel* ch = channels_.find(id);
    if (!d.active || ch == nullptr) return;
    for (size_t k = 0; k < kParamsPerStep && d.next < n; ++k) ch->send(param_value(d.next++, false));
    if (d.next >= n) {
      d.active = false;
      --active_downloads_;
    }
  });
}

}  // namespace skyweave::autopilot
