// fly-mission end to end against a scripted ArduCopter-like autopilot: the agent's real Mcu and MissionClient on
// one side, MAVLink frames only in between, and a fake agent runtime (time, timers, log) on the other.
#include "fly_mission.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::agent {
namespace {

using mavlink::to_wire;
using mavlink::MavCmd;

/// Enough of ArduCopter for fly-mission: modes, arming, MISSION_START, the mission protocol (server side, with
/// MISSION_REQUEST re-requests after 1 s) and a mission "flown" one item per second, ending in LAND -> disarm.
class ScriptedCopter : public MavlinkTransport {
 public:
  // knobs
  int arm_failures = 0;           // refuse arming this many times (EKF not ready)
  bool drop_first_request2 = false;  // lose our MISSION_REQUEST for seq 2 once
  std::optional<uint8_t> upload_error;  // answer MISSION_COUNT with this MISSION_ACK error
  std::optional<uint16_t> disarm_at;    // disarm (crash) when this item becomes current

  // observed
  std::vector<mission::MissionItem> stored;
  std::vector<uint16_t> commands;  // COMMAND_LONG ids in arrival order
  int arm_attempts = 0;

  // state
  uint32_t mode = 0;  // STABILIZE
  bool armed = false;
  bool in_air = false;

  void write(std::span<const uint8_t> bytes) override {
    parser_.feed(bytes, [&](const mavlink::Frame& f) { inbox_.push_back(f); });
  }

  /// Handles what the agent sent and advances the fake flight; returns the bytes for the MCU.
  std::vector<uint8_t> step(SimTime now) {
    now_ = now;
    std::vector<mavlink::Frame> frames;
    frames.swap(inbox_);
    for (const auto& f : frames) handle(f);
    if (now - last_heartbeat_ >= Duration::s(1) || !heartbeat_sent_) {
      heartbeat();
      last_heartbeat_ = now;
      heartbeat_sent_ = true;
    }
    if (receiving_ && now >= request_deadline_) request(expected_);  // re-request, as ArduPilot after 1000 ms
    fly();
    std::vector<uint8_t> out;
    out.swap(outbox_);
    return out;
  }

  void set_flying_in(uint32_t new_mode) {
    mode = new_mode;
    armed = true;
    in_air = true;
    heartbeat();
    if (mode == 3) begin_auto();
  }

 private:
  template <class M>
  void send(const M& m) {
    const auto bytes = mavlink::encode(m, mavlink::Header{1, 1, seq_++});
    outbox_.insert(outbox_.end(), bytes.begin(), bytes.end());
  }

  void heartbeat() {
    mavlink::Heartbeat hb{};
    hb.type = 2;
    hb.autopilot = 3;
    hb.base_mode = static_cast<uint8_t>(81 | (armed ? 128 : 0));
    hb.custom_mode = mode;
    hb.system_status = in_air ? 4 : 3;
    send(hb);
    mavlink::ExtendedSysState e{};
    e.landed_state = in_air ? 2 : 1;
    send(e);
  }

  void ack(uint16_t command, uint8_t result) {
    mavlink::CommandAck a{};
    a.command = command;
    a.result = result;
    a.target_system = 1;
    a.target_component = 191;
    send(a);
  }

  void mission_ack(uint8_t type) {
    mavlink::MissionAck a{};
    a.target_system = 1;
    a.target_component = 191;
    a.type = type;
    send(a);
  }

  void request(uint16_t seq) {
    request_deadline_ = now_ + Duration::ms(1000);
    if (drop_first_request2 && seq == 2) {
      drop_first_request2 = false;
      return;  // lost on the link
    }
    mavlink::MissionRequest r{};
    r.target_system = 1;
    r.target_component = 191;
    r.seq = seq;
    send(r);
  }

  void handle(const mavlink::Frame& f) {
    if (auto c = mavlink::decode<mavlink::CommandLong>(f)) {
      if (c->confirmation == 0) commands.push_back(c->command);
      command(*c);
    } else if (auto n = mavlink::decode<mavlink::MissionCount>(f)) {
      if (upload_error) return mission_ack(*upload_error);
      stored.clear();
      count_ = n->count;
      expected_ = 0;
      receiving_ = true;
      request(0);
    } else if (auto it = mavlink::decode<mavlink::MissionItemInt>(f)) {
      if (!receiving_ || it->seq != expected_) return;
      mission::MissionItem m;
      m.seq = it->seq;
      m.frame = it->frame;
      m.command = it->command;
      m.current = it->current;
      m.autocontinue = it->autocontinue;
      m.param1 = it->param1;
      m.param2 = it->param2;
      m.param3 = it->param3;
      m.param4 = it->param4;
      m.x = it->x;
      m.y = it->y;
      m.z = it->z;
      stored.push_back(m);
      if (++expected_ == count_) {
        receiving_ = false;
        mission_ack(0);
      } else {
        request(expected_);
      }
    }
  }

  void command(const mavlink::CommandLong& c) {
    switch (c.command) {
      case 176:
        mode = static_cast<uint32_t>(c.param2);
        ack(176, 0);
        heartbeat();
        break;
      case 400:
        ++arm_attempts;
        if (arm_failures > 0) {
          --arm_failures;
          return ack(400, 4);  // FAILED
        }
        armed = c.param1 == 1.0f;
        ack(400, 0);
        heartbeat();
        break;
      case 300: {
        const bool takeoff_first = stored.size() > 1 && stored[1].command == to_wire(MavCmd::NavTakeoff);
        if (mode != 4 || !armed || !takeoff_first) return ack(300, 4);
        ack(300, 0);
        mode = 3;
        heartbeat();
        begin_auto();
        break;
      }
      default:
        ack(c.command, 3);
    }
  }

  void begin_auto() {
    current_ = 1;
    next_item_at_ = now_ + Duration::s(1);
    mission_current();
  }

  void mission_current() {
    mavlink::MissionCurrent m{};
    m.seq = current_;
    m.total = static_cast<uint16_t>(stored.size() - 1);
    m.mission_state = 3;
    m.mission_mode = 1;
    send(m);
  }

  void fly() {
    if (mode != 3 || !armed || current_ == 0 || now_ < next_item_at_) return;
    next_item_at_ = now_ + Duration::s(1);
    const mission::MissionItem& it = stored[current_];
    if (it.command == to_wire(MavCmd::NavTakeoff)) in_air = true;
    if (it.command == to_wire(MavCmd::NavLand)) {
      // landed: ArduCopter disarms and leaves LAND current (no MISSION_ITEM_REACHED)
      in_air = false;
      armed = false;
      current_ = 0;
      heartbeat();
      return;
    }
    mavlink::MissionItemReached r{};
    r.seq = current_;
    send(r);
    if (current_ + 1u < stored.size()) ++current_;
    mission_current();
    if (disarm_at && current_ == *disarm_at) {
      armed = false;
      in_air = false;
      current_ = 0;
      heartbeat();
    }
  }

  mavlink::Parser parser_;
  std::vector<mavlink::Frame> inbox_;
  std::vector<uint8_t> outbox_;
  uint8_t seq_ = 0;
  SimTime now_;
  SimTime last_heartbeat_;
  bool heartbeat_sent_ = false;
  uint16_t count_ = 0;
  uint16_t expected_ = 0;
  bool receiving_ = false;
  SimTime request_deadline_;
  uint16_t current_ = 0;
  SimTime next_item_at_;
};

/// The agent's world for one MAV: real Mcu over the scripted copter, timers, a log.
class FakeRuntime final : public AgentContext, private Ncu, private Scu, private Lu {
 public:
  FakeRuntime(std::unique_ptr<Agent> agent, ScriptedCopter& copter) : agent_(std::move(agent)), copter_(copter) {
    Mcu::Options o;
    mcu_ = std::make_unique<Mcu>(copter_, o, [this] { return now_; });
    mcu_->on_state_change([this](const VehicleState& a, const VehicleState& b) {
      if (!finished_) agent_->on_vehicle_state(*this, a, b);
    });
  }

  /// Runs until the agent finishes or `limit` of simulated time passes; 10 ms steps.
  void run(Duration limit, Duration start_delay = Duration::s(2),
           std::function<void(SimTime)> each_step = {}) {
    const SimTime end = now_ + limit;
    if (!started_ && start_at_ == SimTime()) start_at_ = now_ + start_delay;
    while (now_ < end && !finished_) {
      now_ += Duration::ms(10);
      const auto bytes = copter_.step(now_);
      mcu_->on_bytes(bytes);
      mcu_->poll();
      for (size_t i = 0; i < timers_.size(); ++i) {
        if (timers_[i].first <= now_ && timers_[i].second) {
          auto fn = std::move(timers_[i].second);
          timers_[i].second = nullptr;
          if (!finished_) fn();
        }
      }
      if (!started_ && now_ >= start_at_) {
        started_ = true;
        agent_->on_start(*this);
        next_tick_ = now_ + agent_->tick_period();
      }
      if (started_ && now_ >= next_tick_ && !finished_) {
        agent_->on_tick(*this);
        next_tick_ = now_ + agent_->tick_period();
      }
      if (each_step) each_step(now_);
    }
  }

  std::vector<std::pair<std::string, std::string>> logs;
  std::string outcome;
  size_t count_log(const std::string& event) const {
    size_t n = 0;
    for (const auto& l : logs) n += l.first == event;
    return n;
  }

  MavId id() const override { return 1; }
  SimTime now() const override { return now_; }
  Mcu& mcu() override { return *mcu_; }
  Ncu& ncu() override { return *this; }
  const Scu& scu() const override { return *this; }
  Lu& lu() override { return *this; }
  TimerId schedule_after(Duration delay, std::function<void()> fn) override {
    timers_.emplace_back(now_ + delay, std::move(fn));
    return timers_.size();
  }
  void cancel(TimerId id) override { timers_[id - 1].second = nullptr; }
  void finish(std::string_view o) override {
    finished_ = true;
    outcome = std::string(o);
  }
  bool finished() const override { return finished_; }

 private:
  uint64_t send(MavId, std::span<const uint8_t>) override { return 0; }
  uint64_t broadcast(std::span<const uint8_t>) override { return 0; }
  const SensorReadings& readings() const override { return readings_; }
  void log(std::string_view event, std::string_view detail) override {
    logs.emplace_back(std::string(event), std::string(detail));
  }

  std::unique_ptr<Agent> agent_;
  ScriptedCopter& copter_;
  std::unique_ptr<Mcu> mcu_;
  SimTime now_;
  std::vector<std::pair<SimTime, std::function<void()>>> timers_;
  SensorReadings readings_;
  bool finished_ = false;
  bool started_ = false;
  SimTime start_at_;
  SimTime next_tick_;
};

std::string source_dir() {
  const char* d = std::getenv("SKYWEAVE_SOURCE_DIR");
  return d ? d : ".";
}

// relative `file:` values resolve against the shipped scenarios folder, as for a scenario file there
std::unique_ptr<Agent> make(const std::map<std::string, std::string>& params) {
  MissionRegistry registry;
  register_fly_mission(registry);
  Settings s("test mission params");
  for (const auto& [k, v] : params) s.set(k, v, "test.yaml:7");
  KeyUse use;
  const Settings view = s.tracked_by(use);
  auto agent = registry.create("fly-mission", MissionSetup{view, source_dir() + "/scenarios", 1});
  view.reject_unused();
  return agent;
}

std::unique_ptr<Agent> square(const std::string& file = "missions/square.plan") {
  return make({{"file", file}});
}

TEST(FlyMission, FliesTheSquarePlanToCompletion) {
  for (const char* file : {"missions/square.plan", "missions/square.waypoints"}) {
    ScriptedCopter copter;
    copter.drop_first_request2 = true;
    FakeRuntime rt(square(file), copter);
    rt.run(Duration::s(120));
    EXPECT_EQ(rt.outcome, "completed") << file;
    const auto plan = mission::read_mission_file(source_dir() + "/scenarios/" + file);
    EXPECT_EQ(copter.stored, plan.items);
    EXPECT_EQ(copter.commands, (std::vector<uint16_t>{176, 400, 300}));  // GUIDED, arm, MISSION_START
    EXPECT_EQ(rt.count_log("item_reached"), 5u);  // takeoff and the four corners; the final LAND ends in a disarm
    std::vector<std::string> reached;
    for (const auto& l : rt.logs)
      if (l.first == "item_reached") reached.push_back(l.second);
    ASSERT_EQ(reached.size(), 5u);
    EXPECT_EQ(reached[0], "seq 1 NAV_TAKEOFF (of 6)");
    EXPECT_EQ(reached[4], "seq 5 NAV_WAYPOINT (of 6)");
    EXPECT_EQ(rt.count_log("plan_uploaded"), 1u);
    EXPECT_EQ(rt.count_log("mission_end"), 1u);
  }
}

// The shipped scenario's vehicle parameters are what the mission accepts, and its plan flies.
TEST(FlyMission, ShippedScenarioParamsFly) {
  const YAML::Node root = YAML::LoadFile(source_dir() + "/scenarios/fly-mission.yaml");
  const YAML::Node v = root["vehicles"][0];
  ASSERT_EQ(v["mission"].as<std::string>(), "fly-mission");
  std::map<std::string, std::string> params{};
  for (const auto& kv : v["params"]) params[kv.first.as<std::string>()] = kv.second.as<std::string>();
  ScriptedCopter copter;
  FakeRuntime rt(make(params), copter);
  rt.run(Duration::s(120));
  EXPECT_EQ(rt.outcome, "completed");
}

TEST(FlyMission, RetriesArmingUntilTheAutopilotIsReady) {
  ScriptedCopter copter;
  copter.arm_failures = 3;
  FakeRuntime rt(square(), copter);
  rt.run(Duration::s(120));
  EXPECT_EQ(rt.outcome, "completed");
  EXPECT_EQ(copter.arm_attempts, 4);
}

TEST(FlyMission, GivesUpArmingAfterArmTimeout) {
  ScriptedCopter copter;
  copter.arm_failures = 1000;
  FakeRuntime rt(make({{"file", "missions/square.plan"},
                       {"arm_timeout_s", "10"}}),
                 copter);
  rt.run(Duration::s(60));
  EXPECT_EQ(rt.outcome, "failed: arm FAILED");
  EXPECT_GE(copter.arm_attempts, 4);
  EXPECT_LE(copter.arm_attempts, 6);
}

TEST(FlyMission, MissionStartRefusedWithoutTakeoff) {
  mission::MissionPlan plan = mission::read_mission_file(source_dir() + "/scenarios/missions/square.waypoints");
  plan.items.erase(plan.items.begin() + 1);  // drop the takeoff
  mission::renumber(plan.items);
  const std::string path = ::testing::TempDir() + "fly_mission_no_takeoff.waypoints";
  mission::write_mission_file(plan, path);
  ScriptedCopter copter;
  FakeRuntime rt(make({{"file", path}}), copter);
  rt.run(Duration::s(60));
  EXPECT_EQ(rt.outcome, "failed: MISSION_START FAILED (the first item after home is not NAV_TAKEOFF)");
  EXPECT_EQ(rt.count_log("warning"), 1u);
  std::remove(path.c_str());
}

TEST(FlyMission, UploadRejectionEndsTheMission) {
  ScriptedCopter copter;
  copter.upload_error = 4;  // NO_SPACE
  FakeRuntime rt(square(), copter);
  rt.run(Duration::s(60));
  EXPECT_EQ(rt.outcome.rfind("failed: mission upload rejected: NoSpace", 0), 0u) << rt.outcome;
  EXPECT_TRUE(copter.commands.empty());  // never armed
}

TEST(FlyMission, DisarmBeforeTheEndIsAFailure) {
  ScriptedCopter copter;
  copter.disarm_at = 3;
  FakeRuntime rt(square(), copter);
  rt.run(Duration::s(120));
  EXPECT_EQ(rt.outcome, "failed: disarmed at seq 3 NAV_WAYPOINT (of 6) in AUTO before the mission's end");
}

TEST(FlyMission, StartAutoWaitsForAGroundStation) {
  ScriptedCopter copter;
  FakeRuntime rt(make({{"file", "missions/square.plan"},
                       {"start", "auto"}}),
                 copter);
  rt.run(Duration::s(20));
  EXPECT_FALSE(rt.finished());
  EXPECT_EQ(copter.stored.size(), 7u);
  EXPECT_TRUE(copter.commands.empty());  // the agent does not start it
  copter.set_flying_in(3);               // a ground station switches to AUTO (here: already airborne)
  rt.run(Duration::s(60));
  EXPECT_EQ(rt.outcome, "completed");
}

TEST(FlyMission, BadParametersAreConfigErrors) {
  try {
    make({});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'file'"), std::string::npos) << e.what();
  }
  const std::string path = ::testing::TempDir() + "fly_mission_bad.waypoints";
  {
    std::ofstream out(path);
    out << "QGC WPL 110\n0\t1\t0\t16\t0\t0\t0\t0\t1\t2\t3\t1\n1\t0\t3\t22\t0\t0\t0\t0\t1\t2\n";
  }
  try {
    make({{"file", path}});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.yaml:7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("field 'file'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(path + ":3:"), std::string::npos) << msg;
  }
  std::remove(path.c_str());
  try {
    make({{"file", "missions/square.plan"}, {"start", "later"}});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("start"), std::string::npos) << e.what();
  }
  // the scenario folder is the engine's fact (MissionSetup), not a parameter a scenario can write
  try {
    make({{"file", "missions/square.plan"}, {"scenario_dir", "/elsewhere"}});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'scenario_dir'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown field"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skyweave::agent
