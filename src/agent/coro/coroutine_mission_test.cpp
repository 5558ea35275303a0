// CoroutineMission against the real Mcu, with a fake runtime (event queue time, timers, log) and a flight
// controller the test answers by hand: sleep in simulated time, refused commands, caught errors, packets, and
// destroying the mission while a command awaits its ack.
#include "skyweave/agent/coroutine_mission.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "skyweave/core/event_queue.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::MavResult;

/// One agent's world, like the engine's AgentHost: timers on an event queue, ticks, a log, a real Mcu whose
/// COMMAND_LONGs the test reads and acknowledges.
class FakeWorld final : public AgentContext, Ncu, Scu, Lu, MavlinkTransport {
 public:
  FakeWorld() : mcu_(static_cast<MavlinkTransport&>(*this), Mcu::Options{}, [this] { return now_; }) {}

  void start(Agent& a) {
    agent_ = &a;
    a.on_start(*this);
    schedule_tick();
  }
  void run_until(SimTime t) { events_.run_until(t, now_); }
  void forget_agent() { agent_ = nullptr; }
  /// A COMMAND_ACK from the flight controller for `command`.
  void ack(MavCmd command, MavResult result) {
    mavlink::CommandAck a{};
    a.command = mavlink::to_wire(command);
    a.result = mavlink::to_wire(result);
    a.target_system = 1;
    a.target_component = 191;
    const auto bytes = mavlink::encode(a, mavlink::Header{1, 1, seq_++});
    mcu_.on_bytes(bytes);
  }
  void packet(MavId src, std::string text) {
    ReceivedPacket p;
    p.src = src;
    p.payload.assign(text.begin(), text.end());
    if (agent_) agent_->on_packet(*this, p);
  }

  std::vector<uint16_t> commands;  // COMMAND_LONG ids the MCU sent
  std::vector<std::string> lines;  // "<seconds> event detail"
  std::vector<std::pair<MavId, std::string>> sent;
  std::optional<std::string> outcome;

  MavId id() const override { return 1; }
  SimTime now() const override { return now_; }
  Mcu& mcu() override { return mcu_; }
  Ncu& ncu() override { return *this; }
  const Scu& scu() const override { return *this; }
  Lu& lu() override { return *this; }
  TimerId schedule_after(Duration d, std::function<void()> fn) override { return events_.schedule(now_ + d, std::move(fn)); }
  void cancel(TimerId id) override { events_.cancel(id); }
  void finish(std::string_view o) override {
    if (!outcome) outcome = std::string(o);
  }
  bool finished() const override { return outcome.has_value(); }
  void fail(std::string_view what) override {
    failed_with = std::string(what);
    AgentContext::fail(what);
  }
  std::optional<std::string> failed_with;  // what the mission's uncaught exception said (AgentContext::fail)

 private:
  void schedule_tick() {
    events_.schedule(now_ + Duration::ms(100), [this] {
      if (!agent_ || outcome) return;
      agent_->on_tick(*this);
      schedule_tick();
    });
  }
  uint64_t send(MavId dst, std::span<const uint8_t> p) override {
    sent.emplace_back(dst, std::string(p.begin(), p.end()));
    return sent.size();
  }
  uint64_t broadcast(std::span<const uint8_t> p) override { return send(kBroadcastId, p); }
  const SensorReadings& readings() const override { return readings_; }
  void log(std::string_view event, std::string_view detail) override {
    lines.push_back(std::to_string(now_.millis()) + " " + std::string(event) + (detail.empty() ? "" : " ") +
                    std::string(detail));
  }
  void write(std::span<const uint8_t> bytes) override {
    parser_.feed(bytes, [&](const mavlink::Frame& f) {
      if (f.msgid == mavlink::CommandLong::kId) commands.push_back(mavlink::decode<mavlink::CommandLong>(f)->command);
    });
  }

  EventQueue events_;
  SimTime now_;
  Mcu mcu_;
  mavlink::Parser parser_;
  SensorReadings readings_;
  Agent* agent_ = nullptr;
  uint8_t seq_ = 0;
};

SimTime at_s(double s) { return SimTime::from_seconds(s); }

TEST(CoroutineMission, SleepsInSimulatedTimeAndCompletes) {
  FakeWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    m.log("a");
    co_await m.sleep(Duration::ms(1500));
    m.log("b");
    const Deadline d = m.after(Duration::s(2));
    co_await m.wait_until([&] { return d.done(); });
    m.log("c");
  });
  w.start(mission);
  w.run_until(at_s(10));
  // the predicate wait is judged on ticks (every 100 ms from the start): 1.5 + 2.0 lands on a tick
  EXPECT_EQ(w.lines, (std::vector<std::string>{"0 a", "1500 b", "3500 c"}));
  EXPECT_EQ(w.outcome, "completed");
}

TEST(CoroutineMission, WhenAllRunsBranchesConcurrentlyInTimeOrder) {
  FakeWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    auto branch = [](MissionContext& mc, std::string name, int64_t ms) -> Task<void> {
      co_await mc.sleep(Duration::ms(ms));
      mc.log(name);
    };
    co_await when_all(branch(m, "slow", 300), branch(m, "fast", 100), branch(m, "mid", 200));
    m.log("joined");
  });
  w.start(mission);
  w.run_until(at_s(1));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"100 fast", "200 mid", "300 slow", "300 joined"}));
}

TEST(CoroutineMission, RefusedCommandEndsTheMissionNamingIt) {
  FakeWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.vehicle().set_mode(CopterMode::Guided);
    co_await m.vehicle().arm();
    m.log("unreachable");
  });
  w.start(mission);
  EXPECT_EQ(w.commands, (std::vector<uint16_t>{mavlink::to_wire(MavCmd::DoSetMode)}));
  w.ack(MavCmd::DoSetMode, MavResult::Accepted);
  w.ack(MavCmd::ComponentArmDisarm, MavResult::Denied);
  EXPECT_EQ(w.outcome, "failed: arm DENIED");
  EXPECT_EQ(w.lines, (std::vector<std::string>{"0 command_failed arm DENIED"}));
  EXPECT_TRUE(mission.done());
}

// an exception out of the mission body is a failure the runtime hears of as such (AgentHost then stops the
// companion); a mission that returns only finishes
TEST(CoroutineMission, EscapingExceptionsReachTheRuntimeAsFailures) {
  FakeWorld refused;
  CoroutineMission arm([](MissionContext& m) -> Task<void> { co_await m.vehicle().arm(); });
  refused.start(arm);
  refused.ack(MavCmd::ComponentArmDisarm, MavResult::Denied);
  EXPECT_EQ(refused.failed_with, "arm DENIED");

  struct Case {
    std::function<void()> raise;
    std::string what;
    std::string line;
  };
  const std::vector<Case> cases = {
      {[] { throw std::runtime_error("boom"); }, "boom", "0 mission_error boom"},
      {[] { throw std::runtime_error(""); }, "", "0 mission_error"},  // an empty what() is still a failure
      {[] { throw 7; }, "unknown exception", "0 mission_error unknown exception"},
  };
  for (const Case& c : cases) {
    FakeWorld w;
    CoroutineMission mission([&c](MissionContext&) -> Task<void> {
      c.raise();
      co_return;
    });
    w.start(mission);
    EXPECT_EQ(w.failed_with, c.what);
    EXPECT_EQ(w.outcome, "failed: " + c.what);
    EXPECT_EQ(w.lines, (std::vector<std::string>{c.line}));
  }

  FakeWorld ok;
  CoroutineMission fine([](MissionContext& m) -> Task<void> {
    m.set_outcome("completed");
    co_return;
  });
  ok.start(fine);
  EXPECT_EQ(ok.outcome, "completed");
  EXPECT_FALSE(ok.failed_with.has_value());
}

TEST(CoroutineMission, MissionCanCatchACommandErrorOrAskForTheResult) {
  FakeWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    try {
      co_await m.vehicle().arm();
    } catch (const CommandError& e) {
      m.log("caught", e.command() + " " + to_string(e.result()));
    }
    const CommandResult r = co_await m.vehicle().command_long(MavCmd::NavLand, {}).unchecked();
    m.log("land", to_string(r));
  });
  w.start(mission);
  w.ack(MavCmd::ComponentArmDisarm, MavResult::TemporarilyRejected);
  w.ack(MavCmd::NavLand, MavResult::Unsupported);
  EXPECT_EQ(w.lines, (std::vector<std::string>{"0 caught arm TEMPORARILY_REJECTED", "0 land UNSUPPORTED"}));
  EXPECT_EQ(w.outcome, "completed");
}

TEST(CoroutineMission, ArmAndTakeoffRetriesArmingWhilePreArmChecksFail) {
  FakeWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.vehicle().arm_and_takeoff(5.0, TakeoffOptions{.arm_attempts = 2, .arm_retry = Duration::s(1), .arm_timeout = std::nullopt});
  });
  w.start(mission);
  w.ack(MavCmd::DoSetMode, MavResult::Accepted);
  w.ack(MavCmd::ComponentArmDisarm, MavResult::Failed);
  w.run_until(at_s(0.9));
  EXPECT_EQ(w.commands.size(), 2u);  // no second arm before the retry interval
  w.run_until(at_s(1.0));
  ASSERT_EQ(w.commands.size(), 3u);
  EXPECT_EQ(w.commands[2], mavlink::to_wire(MavCmd::ComponentArmDisarm));
  w.ack(MavCmd::ComponentArmDisarm, MavResult::Failed);
  EXPECT_EQ(w.outcome, "failed: arm FAILED");  // attempts used up
}

TEST(CoroutineMission, ReceiveGetsBufferedAndLaterPacketsOrTimesOut) {
  FakeWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.sleep(Duration::s(1));
    for (int i = 0; i < 3; ++i) {
      const auto p = co_await m.net().receive(Duration::s(2));
      m.log("rx", p ? std::to_string(p->src) + ":" + std::string(p->payload.begin(), p->payload.end()) : "timeout");
    }
    m.net().send(7, "bye");
  });
  w.start(mission);
  w.packet(2, "early");  // buffered while the mission sleeps
  w.run_until(at_s(1.5));
  w.packet(3, "late");
  w.run_until(at_s(10));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"1000 rx 2:early", "1500 rx 3:late", "3500 rx timeout"}));
  EXPECT_EQ(w.sent, (std::vector<std::pair<MavId, std::string>>{{7, "bye"}}));
}

TEST(CoroutineMission, DestroyedWhileACommandAwaitsItsAckNothingRunsLater) {
  FakeWorld w;
  auto mission = std::make_unique<CoroutineMission>([](MissionContext& m) -> Task<void> {
    co_await when_all(
        [](MissionContext& mc) -> Task<void> {
          co_await mc.vehicle().arm();
          mc.log("armed");
        }(m),
        [](MissionContext& mc) -> Task<void> {
          co_await mc.sleep(Duration::s(1));
          mc.log("slept");
        }(m));
  });
  w.start(*mission);
  ASSERT_EQ(w.commands.size(), 1u);
  mission.reset();  // the vehicle is removed mid-command: the MCU still holds the ack callback, the queue a timer
  w.forget_agent();
  w.ack(MavCmd::ComponentArmDisarm, MavResult::Accepted);
  w.run_until(at_s(5));
  EXPECT_TRUE(w.lines.empty());
  EXPECT_FALSE(w.outcome.has_value());
}

}  // namespace
}  // namespace skyweave::agent
