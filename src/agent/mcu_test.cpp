// The MCU against a scripted peer: only MAVLink frames cross the transport.
#include "skyweave/agent/mcu.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::agent {
namespace {

class Capture : public MavlinkTransport {
 public:
  void write(std::span<const uint8_t> frame) override {
    parser.feed(frame, [&](const mavlink::Frame& f) { frames.push_back(f); });
  }
  std::vector<mavlink::CommandLong> commands() const {
    std::vector<mavlink::CommandLong> out;
    for (const auto& f : frames)
      if (auto c = mavlink::decode<mavlink::CommandLong>(f)) out.push_back(*c);
    return out;
  }
  mavlink::Parser parser;
  std::vector<mavlink::Frame> frames;
};

template <class M>
std::vector<uint8_t> from_autopilot(const M& m) {
  return mavlink::encode(m, mavlink::Header{1, 1, 0});
}

TEST(Mcu, TracksHeartbeatStateAndTelemetry) {
  Capture cap;
  Mcu mcu(cap, Mcu::Options{});
  std::vector<std::pair<VehicleState, VehicleState>> changes;
  mcu.on_state_change([&](const VehicleState& a, const VehicleState& b) { changes.emplace_back(a, b); });
  mavlink::Heartbeat hb{};
  hb.custom_mode = 4;
  hb.base_mode = 209;
  hb.system_status = 4;
  hb.type = 2;
  hb.autopilot = 3;
  mcu.on_bytes(from_autopilot(hb), SimTime::from_seconds(1));
  EXPECT_TRUE(mcu.state().armed);
  EXPECT_EQ(mcu.state().custom_mode, 4u);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].first.connected);
  EXPECT_TRUE(changes[0].second.connected);

  mavlink::GlobalPositionInt g{};
  g.lat = 430007550;
  g.lon = -787760230;
  g.alt = 185000;
  g.relative_alt = 5000;
  g.vx = 120;
  mcu.on_bytes(from_autopilot(g), SimTime::from_seconds(1.1));
  EXPECT_NEAR(mcu.telemetry().position.lat_deg, 43.000755, 1e-9);
  EXPECT_NEAR(mcu.telemetry().relative_alt_m, 5.0, 1e-9);
  EXPECT_NEAR(mcu.telemetry().velocity_ned_m_s.x(), 1.2, 1e-9);

  // frames from another system are ignored
  mavlink::Heartbeat other = hb;
  other.base_mode = 81;
  mcu.on_bytes(mavlink::encode(other, mavlink::Header{7, 1, 0}), SimTime::from_seconds(1.2));
  EXPECT_TRUE(mcu.state().armed);

  // link loss after 3.5 s without heartbeat
  mcu.poll(SimTime::from_seconds(5.0));
  EXPECT_FALSE(mcu.state().connected);
}

TEST(Mcu, CommandsAreQueuedAckedAndRetried) {
  Capture cap;
  Mcu mcu(cap, Mcu::Options{});
  std::vector<CommandResult> results;
  mcu.poll(SimTime());
  mcu.arm([&](CommandResult r) { results.push_back(r); });
  mcu.takeoff(5.0, [&](CommandResult r) { results.push_back(r); });
  ASSERT_EQ(cap.commands().size(), 1u);  // takeoff waits for the arm ack
  EXPECT_EQ(cap.commands()[0].command, 400);
  EXPECT_FLOAT_EQ(cap.commands()[0].param1, 1.0f);

  mavlink::CommandAck ack{};
  ack.command = 400;
  ack.result = 0;
  mcu.on_bytes(from_autopilot(ack), SimTime::from_seconds(0.1));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0], CommandResult::Accepted);
  ASSERT_EQ(cap.commands().size(), 2u);
  EXPECT_EQ(cap.commands()[1].command, 22);
  EXPECT_FLOAT_EQ(cap.commands()[1].param7, 5.0f);

  // no ack: retried with rising confirmation, then Timeout
  for (int i = 1; i <= 10; ++i) mcu.poll(SimTime::from_seconds(0.1 + 1.6 * i));
  const auto cmds = cap.commands();
  ASSERT_EQ(cmds.size(), 5u);  // arm + takeoff + 3 retries
  EXPECT_EQ(cmds[4].confirmation, 3);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[1], CommandResult::Timeout);
}

TEST(Mcu, DeniedResultIsReported) {
  Capture cap;
  Mcu mcu(cap, Mcu::Options{});
  CommandResult got = CommandResult::Accepted;
  mcu.takeoff(5.0, [&](CommandResult r) { got = r; });
  mavlink::CommandAck ack{};
  ack.command = 22;
  ack.result = 4;
  mcu.on_bytes(from_autopilot(ack), SimTime::from_seconds(0.1));
  EXPECT_EQ(got, CommandResult::Failed);
}

TEST(Mcu, GoToSendsPositionTarget) {
  Capture cap;
  Mcu mcu(cap, Mcu::Options{});
  mcu.go_to_relative(43.0001, -78.0002, 5.0);
  ASSERT_EQ(cap.frames.size(), 1u);
  const auto t = mavlink::decode<mavlink::SetPositionTargetGlobalInt>(cap.frames[0]);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->lat_int, 430001000);
  EXPECT_EQ(t->lon_int, -780002000);
  EXPECT_EQ(t->coordinate_frame, 6);
  EXPECT_EQ(t->type_mask, 0x0DF8);
}

}  // namespace
}  // namespace skyweave::agent
