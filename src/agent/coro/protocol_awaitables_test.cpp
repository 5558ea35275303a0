// The mission and parameter protocol awaitables of MissionContext (upload_mission, start_mission,
// wait_item_reached, get_param, set_param) against the real Mcu and its MissionClient / ParamClient, with a
// scripted flight controller that answers over MAVLink 10 ms after each request, as a link would.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "../protocol_test_support.hpp"
#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/core/event_queue.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::MavMissionResult;
using mavlink::to_wire;

constexpr Duration kReplyDelay = Duration::ms(10);
constexpr uint8_t kOwnCompid = 191;  // the Mcu's MAV_COMP_ID_ONBOARD_COMPUTER

mavlink::Frame reply_frame(const auto& msg) { return test::from_autopilot(msg); }

std::array<char, 16> param_id(const std::string& name) {
  std::array<char, 16> id{};
  std::copy_n(name.begin(), std::min(name.size(), id.size()), id.begin());
  return id;
}

/// One agent's world (timers on an event queue, ticks every 100 ms, a log) and a scripted ArduCopter: it accepts
/// every COMMAND_LONG, drives a mission upload with MISSION_REQUEST_INT (or refuses it with `refuse_upload`),
/// and answers parameter reads and sets from `params` (names in `read_only` echo their old value).
class ScriptedWorld final : public AgentContext, Ncu, Scu, Lu, MavlinkTransport {
 public:
  ScriptedWorld() : mcu_(static_cast<MavlinkTransport&>(*this), Mcu::Options{}, [this] { return now_; }) {
    // as the engine's AgentHost: state changes seen in the autopilot's telemetry reach the agent
    mcu_.on_state_change([this](const VehicleState& prev, const VehicleState& cur) {
      if (agent_ && !outcome) agent_->on_vehicle_state(*this, prev, cur);
    });
  }

  void start(Agent& a) {
    agent_ = &a;
    a.on_start(*this);
    schedule_tick();
  }
  void run_until(SimTime t) { events_.run_until(t, now_); }
  void from_autopilot(const mavlink::Frame& f) { mcu_.on_bytes(f.bytes()); }

  std::optional<MavMissionResult> refuse_upload;
  std::map<std::string, float> params;
  std::vector<std::string> read_only;
  std::vector<uint16_t> commands;      // COMMAND_LONG ids received
  std::vector<uint16_t> items_sent;    // MISSION_ITEM_INT seqs received
  std::vector<std::string> lines;      // "<ms> event detail"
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

 private:
  void schedule_tick() {
    events_.schedule(now_ + Duration::ms(100), [this] {
      if (!agent_ || outcome) return;
      mcu_.poll();
      agent_->on_tick(*this);
      schedule_tick();
    });
  }
  void reply(mavlink::Frame f) {
    events_.schedule(now_ + kReplyDelay, [this, f = std::move(f)] { from_autopilot(f); });
  }
  void request_item(uint16_t seq) {
    mavlink::MissionRequestInt r{};
    r.target_system = 1;
    r.target_component = kOwnCompid;
    r.seq = seq;
    reply(reply_frame(r));
  }
  void mission_ack(MavMissionResult result) {
    mavlink::MissionAck a{};
    a.target_system = 1;
    a.target_component = kOwnCompid;
    a.type = to_wire(result);
    reply(reply_frame(a));
  }
  void param_value(const std::string& name) {
    mavlink::ParamValue v{};
    v.param_id = param_id(name);
    v.param_value = params.at(name);
    v.param_type = to_wire(mavlink::MavParamType::Real32);
    v.param_count = static_cast<uint16_t>(params.size());
    v.param_index = static_cast<uint16_t>(std::distance(params.begin(), params.find(name)));
    reply(reply_frame(v));
  }
  void on_mission_frame(const mavlink::Frame& f) {
    if (auto c = mavlink::decode<mavlink::MissionCount>(f)) {
      count_ = c->count;
      if (refuse_upload) return mission_ack(*refuse_upload);
      return request_item(0);
    }
    if (auto item = mavlink::decode<mavlink::MissionItemInt>(f)) {
      items_sent.push_back(item->seq);
      if (item->seq + 1 < count_) return request_item(static_cast<uint16_t>(item->seq + 1));
      return mission_ack(MavMissionResult::Accepted);
    }
  }
  void on_param_frame(const mavlink::Frame& f) {
    if (auto r = mavlink::decode<mavlink::ParamRequestRead>(f)) return param_value(mavlink::get_string(r->param_id));
    if (auto s = mavlink::decode<mavlink::ParamSet>(f)) {
      const std::string name = mavlink::get_string(s->param_id);
      if (std::find(read_only.begin(), read_only.end(), name) == read_only.end()) params[name] = s->param_value;
      param_value(name);
    }
  }
  void on_command(const mavlink::Frame& f) {
    const auto c = mavlink::decode<mavlink::CommandLong>(f);
    if (!c) return;
    commands.push_back(c->command);
    mavlink::CommandAck a{};
    a.command = c->command;
    a.result = to_wire(mavlink::MavResult::Accepted);
    a.target_system = 1;
    a.target_component = kOwnCompid;
    reply(reply_frame(a));
  }
  void write(std::span<const uint8_t> bytes) override {
    parser_.feed(bytes, [&](const mavlink::Frame& f) {
      on_command(f);
      on_mission_frame(f);
      on_param_frame(f);
    });
  }
  uint64_t send(MavId, std::span<const uint8_t>) override { return 0; }
  uint64_t broadcast(std::span<const uint8_t>) override { return 0; }
  const SensorReadings& readings() const override { return readings_; }
  void log(std::string_view event, std::string_view detail) override {
    lines.push_back(std::to_string(now_.millis()) + " " + std::string(event) + (detail.empty() ? "" : " ") +
                    std::string(detail));
  }

  EventQueue events_;
  SimTime now_;
  Mcu mcu_;
  mavlink::Parser parser_;
  SensorReadings readings_;
  Agent* agent_ = nullptr;
  uint16_t count_ = 0;
};

SimTime at_s(double s) { return SimTime::from_seconds(s); }

std::vector<mission::MissionItem> three_items() {
  std::vector<mission::MissionItem> items(3);
  items[1].command = to_wire(MavCmd::NavTakeoff);
  items[2].command = to_wire(MavCmd::NavLand);
  return items;
}

mavlink::Frame item_reached(uint16_t seq) {
  mavlink::MissionItemReached r{};
  r.seq = seq;
  return reply_frame(r);
}

mavlink::Frame heartbeat(bool armed, CopterMode mode) {
  mavlink::Heartbeat hb{};
  hb.type = to_wire(mavlink::MavType::Quadrotor);
  hb.autopilot = to_wire(mavlink::MavAutopilot::Ardupilotmega);
  hb.base_mode = static_cast<uint8_t>(to_wire(mavlink::MavModeFlag::CustomModeEnabled) |
                                      (armed ? to_wire(mavlink::MavModeFlag::SafetyArmed) : 0));
  hb.custom_mode = to_wire(mode);
  return reply_frame(hb);
}

mavlink::Frame statustext(mavlink::MavSeverity severity, const std::string& text) {
  mavlink::Statustext t{};
  t.severity = to_wire(severity);
  std::copy_n(text.begin(), std::min(text.size(), t.text.size()), t.text.begin());
  return reply_frame(t);
}

TEST(ProtocolAwaitables, UploadCompletesWithTheMissionAck) {
  ScriptedWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    const MissionResult r = co_await m.vehicle().upload_mission(three_items());
    m.log("uploaded", to_string(r));
  });
  w.start(mission);
  w.run_until(at_s(0.5));
  EXPECT_EQ(w.items_sent, (std::vector<uint16_t>{0, 1, 2}));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"40 uploaded success"}));  // 4 replies 10 ms apart
  EXPECT_EQ(w.outcome, "completed");
}

TEST(ProtocolAwaitables, RefusedUploadThrowsAnErrorNamingTheMissionResult) {
  ScriptedWorld w;
  w.refuse_upload = MavMissionResult::NoSpace;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.vehicle().upload_mission(three_items());
    m.log("unreachable");
  });
  w.start(mission);
  w.run_until(at_s(0.5));
  ASSERT_TRUE(w.outcome);
  EXPECT_EQ(w.outcome->rfind("failed: mission upload rejected: NoSpace", 0), 0u) << *w.outcome;
  EXPECT_TRUE(w.items_sent.empty());
}

TEST(ProtocolAwaitables, UncheckedUploadReturnsTheRefusal) {
  ScriptedWorld w;
  w.refuse_upload = MavMissionResult::Denied;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    const MissionResult r = co_await m.vehicle().upload_mission(three_items()).unchecked();
    m.log("ack", std::to_string(r.ack));
  });
  w.start(mission);
  w.run_until(at_s(0.5));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"10 ack 14"}));  // MAV_MISSION_DENIED
  EXPECT_EQ(w.outcome, "completed");
}

TEST(ProtocolAwaitables, ParamSetThenReadRoundTrips) {
  ScriptedWorld w;
  w.params = {{"WPNAV_SPEED", 500.0f}, {"RTL_ALT", 1500.0f}};
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    const ParamReply before = co_await m.vehicle().get_param("WPNAV_SPEED");
    const ParamReply set = co_await m.vehicle().set_param("WPNAV_SPEED", 750.0f);
    const ParamReply after = co_await m.vehicle().get_param("WPNAV_SPEED");
    m.log("param", std::to_string(static_cast<int>(before.entry.value)) + " " +
                       std::to_string(static_cast<int>(set.entry.value)) + " " +
                       std::to_string(static_cast<int>(after.entry.value)));
  });
  w.start(mission);
  w.run_until(at_s(0.5));
  EXPECT_EQ(w.params["WPNAV_SPEED"], 750.0f);
  EXPECT_EQ(w.lines, (std::vector<std::string>{"30 param 500 750 750"}));
  EXPECT_EQ(w.outcome, "completed");
}

TEST(ProtocolAwaitables, ParamSetTheVehicleDoesNotTakeThrowsNamingTheParameter) {
  ScriptedWorld w;
  w.params = {{"SYSID_THISMAV", 1.0f}};
  w.read_only = {"SYSID_THISMAV"};
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.vehicle().set_param("SYSID_THISMAV", 7.0f);
  });
  w.start(mission);
  w.run_until(at_s(2.5));
  EXPECT_FALSE(w.outcome);  // an indexed echo of another value may be stale: the client retries PARAM_SET first
  w.run_until(at_s(4.0));
  ASSERT_TRUE(w.outcome);
  EXPECT_EQ(w.outcome->rfind("failed: set_param SYSID_THISMAV rejected", 0), 0u) << *w.outcome;
}

TEST(ProtocolAwaitables, WaitItemReachedSeesTheReportOrTimesOut) {
  ScriptedWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.vehicle().upload_mission(three_items());
    const bool first = co_await m.vehicle().wait_item_reached(1, Duration::s(2));
    m.log("item1", first ? "reached" : "timeout");
    const bool second = co_await m.vehicle().wait_item_reached(2, Duration::s(1));
    m.log("item2", second ? "reached" : "timeout");
  });
  w.start(mission);
  w.run_until(at_s(0.25));
  w.from_autopilot(item_reached(1));  // judged as the report arrives (the world's time: its last event, 200 ms)
  w.run_until(at_s(3.0));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"200 item1 reached", "1200 item2 timeout"}));
  EXPECT_EQ(w.outcome, "completed");
}

TEST(ProtocolAwaitables, VehicleWaitResumesAtTheReportNotTheTickAndTimesOut) {
  ScriptedWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    Vehicle& v = m.vehicle();
    const bool armed = co_await v.wait([&v] { return v.armed(); }, Duration::s(1));
    m.log("first", armed ? "armed" : "timeout");
    const bool disarmed = co_await v.wait([&v] { return !v.armed(); }, Duration::ms(500));
    m.log("second", disarmed ? "disarmed" : "timeout");
  });
  w.start(mission);
  w.from_autopilot(heartbeat(false, CopterMode::Stabilize));  // connected, disarmed: not yet
  w.run_until(at_s(0.25));
  w.from_autopilot(heartbeat(true, CopterMode::Guided));  // at the world's time, 200 ms, between ticks
  w.run_until(at_s(2.0));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"200 first armed", "700 second timeout"}));
  EXPECT_EQ(w.outcome, "completed");
}

TEST(ProtocolAwaitables, SubscriptionsSeeReportsAsTheyArriveUntilDestroyed) {
  ScriptedWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    Vehicle& v = m.vehicle();
    {
      const Subscription text = v.on_statustext([&m](uint8_t severity, std::string_view t) {
        m.log("statustext", std::to_string(severity) + " " + std::string(t));
      });
      const Subscription modes = v.on_state_change([&m](const VehicleState& prev, const VehicleState& cur) {
        m.log("mode", std::string(copter_mode_name(prev.custom_mode)) + " -> " + copter_mode_name(cur.custom_mode));
      });
      const Subscription items = v.on_item_reached([&m](uint16_t seq) { m.log("reached", std::to_string(seq)); });
      co_await v.wait_item_reached(2);
    }
    m.log("unsubscribed");
    co_await m.sleep(Duration::s(1));
  });
  w.start(mission);
  w.from_autopilot(heartbeat(false, CopterMode::Stabilize));
  w.from_autopilot(statustext(mavlink::MavSeverity::Warning, "PreArm: test"));
  w.from_autopilot(heartbeat(false, CopterMode::Guided));
  w.from_autopilot(item_reached(1));
  w.from_autopilot(item_reached(2));
  w.from_autopilot(statustext(mavlink::MavSeverity::Info, "not heard"));
  w.from_autopilot(item_reached(3));
  w.from_autopilot(heartbeat(false, CopterMode::Land));
  w.run_until(at_s(2.0));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"0 mode STABILIZE -> STABILIZE", "0 statustext 4 PreArm: test",
                                               "0 mode STABILIZE -> GUIDED", "0 reached 1", "0 reached 2",
                                               "0 unsubscribed"}));
  EXPECT_EQ(w.outcome, "completed");
}

TEST(ProtocolAwaitables, StartMissionOnTheGroundSetsGuidedArmsAndSendsMissionStart) {
  ScriptedWorld w;
  CoroutineMission mission([](MissionContext& m) -> Task<void> {
    co_await m.vehicle().upload_mission(three_items());
    co_await m.vehicle().start_mission();
    m.log("started");
  });
  w.start(mission);
  w.run_until(at_s(0.5));
  EXPECT_EQ(w.commands, (std::vector<uint16_t>{to_wire(MavCmd::DoSetMode), to_wire(MavCmd::ComponentArmDisarm),
                                               to_wire(MavCmd::MissionStart)}));
  EXPECT_EQ(w.lines, (std::vector<std::string>{"70 started"}));
}

}  // namespace
}  // namespace skyweave::agent
