#include "telemetry_service.hpp"

#include <algorithm>
#include <utility>

#include "skyweave/core/assert.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

using mavlink::MavCmd;


// SRn_ suffixes and their MAV_DATA_STREAM ids (ArduPilot GCS_MAVLINK streamRates)
struct SrStream {
  const char* suffix;
  uint8_t stream_id;
};
constexpr SrStream kSrStreams[] = {{"RAW_SENS", 1}, {"EXT_STAT", 2}, {"RC_CHAN", 3}, {"RAW_CTRL", 4},
                                   {"POSITION", 6}, {"EXTRA1", 10},  {"EXTRA2", 11}, {"EXTRA3", 12}};

}  // namespace

TelemetryService::TelemetryService(const Vehicle& vehicle, MessageRouter& router, CommandService& commands)
    : vehicle_(vehicle) {
  router.on_addressed<mavlink::RequestDataStream>(
      [this](Channel& ch, const mavlink::Frame&, const mavlink::RequestDataStream& m) {
        if (Link* link = links_.find(ch.id)) {
          link->streams.request_stream(m.req_stream_id, m.req_message_rate, m.start_stop != 0, vehicle_.now());
          recheck_ = true;
        }
      });
  register_commands(commands);
}

void TelemetryService::register_commands(CommandService& commands) {
  commands.add(to_wire(MavCmd::SetMessageInterval), [this](const CommandSource& src, const CommandRequest& cmd) {
    Link* link = links_.find(src.channel.id);
    const auto id = param_as<uint32_t>(cmd.param1);
    if (cmd.param3 != 0.0f || link == nullptr || !id) return MavResult::Denied;
    recheck_ = true;
    return link->streams.set_interval_us(*id, cmd.param2, vehicle_.now()) ? MavResult::Accepted : MavResult::Denied;
  });
  commands.add(to_wire(MavCmd::GetMessageInterval), [this](const CommandSource& src, const CommandRequest& cmd) {
    const Link* link = links_.find(src.channel.id);
    const auto id = param_as<uint16_t>(cmd.param1);  // MESSAGE_INTERVAL.message_id is a uint16
    if (!id) return MavResult::Denied;
    mavlink::MessageInterval mi;
    mi.message_id = *id;
    mi.interval_us = link != nullptr ? link->streams.interval_us(*id) : 0;
    src.channel.send(mi);
    return MavResult::Accepted;
  });
  commands.add(to_wire(MavCmd::RequestMessage), [this](const CommandSource& src, const CommandRequest& cmd) {
    return request_message(src.channel, cmd);
  });
  commands.add(to_wire(MavCmd::RequestAutopilotCapabilities), [this](const CommandSource& src, const CommandRequest& cmd) {
    if (cmd.param1 != 1.0f) return MavResult::Failed;
    return queue(src.channel, mavlink::AutopilotVersion::kId);
  });
  commands.add(to_wire(MavCmd::GetHomePosition), [this](const CommandSource& src, const CommandRequest&) {
    if (!vehicle_.home().set) return MavResult::Failed;
    return queue(src.channel, mavlink::HomePosition::kId);
  });
}

void TelemetryService::add_responder(uint32_t msgid, Responder responder) {
  const bool inserted = responders_.emplace(msgid, std::move(responder)).second;
  SKYWEAVE_ASSERT(inserted, "two REQUEST_MESSAGE responders for one message");
}

MavResult TelemetryService::request_message(Channel& ch, const CommandRequest& cmd) {
  const auto requested = param_as<uint32_t>(cmd.param1);
  if (!requested) return MavResult::Denied;
  const uint32_t id = *requested;
  const auto it = responders_.find(id);
  if (it != responders_.end()) return it->second(ch, cmd);
  if (!telemetry_supported(id)) return MavResult::Failed;
  return queue(ch, id);
}

MavResult TelemetryService::queue(Channel& ch, uint32_t msgid) {
  Link* link = links_.find(ch.id);
  if (link == nullptr) return MavResult::Failed;
  link->queued.push_back(msgid);
  recheck_ = true;
  return MavResult::Accepted;
}

void TelemetryService::queue_everywhere(uint32_t msgid) {
  links_.for_each([msgid](int, Link& link) { link.queued.push_back(msgid); });
  recheck_ = true;
}

void TelemetryService::send_now(Channel& ch, uint32_t msgid) {
  send_telemetry(msgid, vehicle_, cache_, ch.sender, ch.outbox_to_fill());
}

void TelemetryService::apply_stream_param(const std::string& name, double value) {
  // SRn_<stream>: n is the channel id
  if (name.size() < 5 || name.compare(0, 2, "SR") != 0 || name[3] != '_') return;
  Link* link = links_.find(name[2] - '0');
  if (link == nullptr) return;
  const std::string suffix = name.substr(4);
  for (const SrStream& s : kSrStreams) {
    if (suffix != s.suffix) continue;
    const uint16_t rate = static_cast<uint16_t>(std::clamp(value, 0.0, 400.0));
    link->streams.request_stream(s.stream_id, rate, rate > 0, vehicle_.now());
    recheck_ = true;
  }
}

void TelemetryService::reschedule() {
  SimTime next = SimTime::max();
  bool queued = false;
  links_.for_each([&](int, const Link& link) {
    queued = queued || !link.queued.empty();
    next = std::min(next, link.streams.next_due());
  });
  recheck_ = queued;  // emit() sends what is queued at once, so only a message queued after it is left
  next_due_ = next;
}

void TelemetryService::emit_due(Channel& ch, Link& link, SimTime now) {
  for (uint32_t id : link.queued) send_now(ch, id);
  link.queued.clear();
  link.streams.poll(now, [&](uint32_t id) { send_now(ch, id); });
}

}  // namespace skyweave::autopilot
