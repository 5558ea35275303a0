#include "command_service.hpp"

#include <utility>

#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {
namespace {

CommandRequest from_long(const mavlink::CommandLong& m) {
  CommandRequest c;
  c.command = m.command;
  c.param1 = m.param1;
  c.param2 = m.param2;
  c.param3 = m.param3;
  c.param4 = m.param4;
  c.x = m.param5;
  c.y = m.param6;
  c.z = m.param7;
  c.is_int = false;
  return c;
}

CommandRequest from_int(const mavlink::CommandInt& m) {
  CommandRequest c;
  c.command = m.command;
  c.param1 = m.param1;
  c.param2 = m.param2;
  c.param3 = m.param3;
  c.param4 = m.param4;
  c.x = m.x * 1e-7;
  c.y = m.y * 1e-7;
  c.z = m.z;
  c.frame = m.frame;
  c.is_int = true;
  return c;
}

}  // namespace

CommandService::CommandService(MessageRouter& router) {
  router.on_addressed<mavlink::CommandLong>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::CommandLong& m) {
        handle(CommandSource{ch, f.sysid, f.compid}, from_long(m));
      });
  router.on_addressed<mavlink::CommandInt>([this](Channel& ch, const mavlink::Frame& f, const mavlink::CommandInt& m) {
    handle(CommandSource{ch, f.sysid, f.compid}, from_int(m));
  });
}

void CommandService::add(uint16_t command, Handler handler) {
  const bool inserted = handlers_.emplace(command, std::move(handler)).second;
  SKYWEAVE_ASSERT(inserted, "two handlers registered for one MAV_CMD");
}

MavResult CommandService::run(const CommandSource& src, const CommandRequest& cmd) const {
  const auto it = handlers_.find(cmd.command);
  return it == handlers_.end() ? MavResult::Unsupported : it->second(src, cmd);
}

void CommandService::handle(const CommandSource& src, const CommandRequest& cmd) const {
  mavlink::CommandAck ack;
  ack.command = cmd.command;
  ack.result = static_cast<uint8_t>(run(src, cmd));
  ack.progress = 0;
  ack.result_param2 = 0;
  ack.target_system = src.sysid;
  ack.target_component = src.compid;
  src.channel.send(ack);
}

}  // namespace skyweave::autopilot
