// CommandService without a Copter: COMMAND_LONG and COMMAND_INT reach the handler of their MAV_CMD in one shape,
// each gets exactly one COMMAND_ACK addressed to its sender, unregistered commands are UNSUPPORTED and commands
// for another vehicle get nothing.
#include "command_service.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "skyweave/mavlink/parser.hpp"

namespace skyweave::autopilot {
namespace {

struct Bench {
  MessageRouter router{1};
  CommandService commands{router};
  ChannelSet channels;
  Channel& ch = channels.open(1);
  mavlink::Sender tx{255, 190};
  std::optional<CommandRequest> last;

  template <class M>
  std::vector<mavlink::CommandAck> send(const M& m) {
    mavlink::FrameBuffer fb;
    tx.send(m, fb);
    mavlink::Parser in;
    in.feed(fb.bytes(), [&](const mavlink::Frame& f) { router.dispatch(ch, f); });
    std::vector<mavlink::CommandAck> acks;
    mavlink::Parser out;
    out.feed(ch.outbox.bytes(), [&](const mavlink::Frame& f) {
      if (auto a = mavlink::decode<mavlink::CommandAck>(f)) acks.push_back(*a);
    });
    ch.outbox.clear();
    return acks;
  }
};

mavlink::CommandLong command_long(uint16_t command, uint8_t target_system = 1) {
  mavlink::CommandLong c;
  c.target_system = target_system;
  c.target_component = 1;
  c.command = command;
  c.param1 = 1.5f;
  c.param5 = 12.5f;
  c.param6 = -3.0f;
  c.param7 = 42.0f;
  return c;
}

TEST(CommandService, UnregisteredCommandIsUnsupportedWithOneAckToTheSender) {
  Bench b;
  const auto acks = b.send(command_long(31000));
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].command, 31000);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(MavResult::Unsupported));
  EXPECT_EQ(acks[0].target_system, 255);
  EXPECT_EQ(acks[0].target_component, 190);
}

TEST(CommandService, CommandLongParamsReachTheHandlerUnscaled) {
  Bench b;
  b.commands.add(300, [&](const CommandSource& src, const CommandRequest& cmd) {
    EXPECT_EQ(&src.channel, &b.ch);
    b.last = cmd;
    return MavResult::Denied;
  });
  const auto acks = b.send(command_long(300));
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(MavResult::Denied));
  ASSERT_TRUE(b.last);
  EXPECT_FALSE(b.last->is_int);
  EXPECT_FLOAT_EQ(b.last->param1, 1.5f);
  EXPECT_DOUBLE_EQ(b.last->x, 12.5);
  EXPECT_DOUBLE_EQ(b.last->y, -3.0);
  EXPECT_FLOAT_EQ(b.last->z, 42.0f);
}

TEST(CommandService, CommandIntCoordinatesAreDegrees) {
  Bench b;
  b.commands.add(192, [&](const CommandSource&, const CommandRequest& cmd) {
    b.last = cmd;
    return MavResult::Accepted;
  });
  mavlink::CommandInt c;
  c.target_system = 1;
  c.target_component = 0;
  c.command = 192;
  c.frame = 6;
  c.x = -353632610;
  c.y = 1491652300;
  c.z = 20.0f;
  const auto acks = b.send(c);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(MavResult::Accepted));
  ASSERT_TRUE(b.last);
  EXPECT_TRUE(b.last->is_int);
  EXPECT_EQ(b.last->frame, 6);
  EXPECT_NEAR(b.last->x, -35.363261, 1e-9);
  EXPECT_NEAR(b.last->y, 149.16523, 1e-9);
  EXPECT_FLOAT_EQ(b.last->z, 20.0f);
}

TEST(CommandService, CommandForAnotherVehicleGetsNoAck) {
  Bench b;
  int calls = 0;
  b.commands.add(400, [&](const CommandSource&, const CommandRequest&) {
    ++calls;
    return MavResult::Accepted;
  });
  EXPECT_TRUE(b.send(command_long(400, 2)).empty());
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(b.send(command_long(400, 0)).size(), 1u);  // broadcast target
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace skyweave::autopilot
