// A mission that throws affects only its own MAV: every place mission code runs (factory, on_start, on_tick,
// on_packet, on_vehicle_state, timers, MCU callbacks, tick_period, coroutine bodies and their subscriptions) is
// caught, logged with the MAV id, finishes that mission failed and stops its companion, whose flight controller
// then lands it (the lost-companion failsafe); the other MAV flies its mission to the end.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/testing/mission_test.hpp"

namespace skyweave::engine {
namespace {

using testing::MissionRun;
using testing::RunResult;

constexpr auto kLimit = std::chrono::seconds(150);
constexpr double kThrowS = 8.0;  // mid-flight: the thrower is at 5 m by then
constexpr int kNotStd = 42;  // thrown as a plain int

enum class ThrowIn { OnStart, OnTick, OnPacket, OnVehicleState, Timer, CommandCallback, TickPeriod };

/// Takes off to 5 m in GUIDED and hovers; throws from one of its callbacks.
class Thrower final : public agent::Agent {
 public:
  Thrower(ThrowIn where, bool not_std) : where_(where), not_std_(not_std) {}
  void on_start(agent::AgentContext& ctx) override {
    if (where_ == ThrowIn::OnStart) raise();
    ctx.mcu().set_mode(agent::CopterMode::Guided);
    ctx.mcu().arm([this, &ctx](agent::CommandResult) {
      ctx.mcu().takeoff(5.0, [this](agent::CommandResult) {
        if (where_ == ThrowIn::CommandCallback) raise();
      });
    });
    if (where_ == ThrowIn::Timer) ctx.schedule_after(Duration::from_seconds(kThrowS), [this] { raise(); });
  }
  void on_tick(agent::AgentContext& ctx) override {
    if (where_ == ThrowIn::OnTick && ctx.now() >= SimTime::from_seconds(kThrowS)) raise();
  }
  Duration tick_period() const override {
    if (where_ == ThrowIn::TickPeriod && ++periods_asked_ > 80) raise();
    return Duration::ms(100);
  }
  void on_packet(agent::AgentContext&, const agent::ReceivedPacket&) override {
    if (where_ == ThrowIn::OnPacket) raise();
  }
  void on_vehicle_state(agent::AgentContext&, const agent::VehicleState& prev, const agent::VehicleState& cur) override {
    if (where_ == ThrowIn::OnVehicleState && !prev.armed && cur.armed) raise();
  }

 private:
  void raise() const {
    if (not_std_) throw kNotStd;
    throw std::runtime_error("boom");
  }
  ThrowIn where_;
  bool not_std_;
  mutable int periods_asked_ = 0;
};

/// MAV 1 flies takeoff-loiter-land and sends MAV 2 messages while it loiters; MAV 2 runs `factory`.
RunResult fly_with(const agent::MissionRegistry::Factory& factory) {
  MissionRun run;
  run.vehicle(1).mission("takeoff-loiter-land").param("loiter_s", "10").param("notify", "2");
  run.vehicle(2).mission_factory(factory).at(10, 0);
  return run.fly(kLimit);
}

RunResult fly_thrower(ThrowIn where, bool not_std = false) {
  return fly_with([=](const agent::MissionSetup&) { return std::make_unique<Thrower>(where, not_std); });
}

std::optional<std::string> detail_of(const RunResult& r, MavId mav, const std::string& event) {
  for (const auto& e : r.events(mav))
    if (e.event == event) return e.detail;
  return std::nullopt;
}

nlohmann::json summary_of(const RunResult& r) {
  std::ifstream in(r.out_dir() + "/summary.json");
  return nlohmann::json::parse(in);
}

/// The failure stayed with MAV 2: logged, outcome failed, companion stopped, summary says so; MAV 1 completed.
void expect_only_mav2_failed(const RunResult& r, const std::string& detail) {
  EXPECT_EQ(detail_of(r, 2, "mission_error"), detail);
  EXPECT_EQ(r.outcome(2), "failed: " + detail);
  EXPECT_TRUE(r.has_event(2, "COMPANION_STOPPED"));
  EXPECT_EQ(r.outcome(1), "completed");
  EXPECT_FALSE(r.has_event(1, "mission_error"));
  EXPECT_LT(r.sim_time_s(), 150.0) << "the run ends once both are done and disarmed";
  const nlohmann::json s = summary_of(r);
  EXPECT_EQ(s["failed_mavs"], nlohmann::json::array({2}));
  EXPECT_EQ(s["mavs"][1]["outcome"], "failed: " + detail);
}

/// MAV 2 was flying when its companion stopped: 5 s later (the default timeout) its flight controller landed it.
void expect_failsafe_landing(const RunResult& r) {
  const auto stopped = r.first_event_s(2, "COMPANION_STOPPED");
  const auto failsafe = r.first_event_s(2, "FAILSAFE");
  const auto disarm = r.first_event_s(2, "DISARM");
  ASSERT_TRUE(stopped && failsafe && disarm);
  EXPECT_EQ(detail_of(r, 2, "FAILSAFE"), "COMPANION");
  // the last HEARTBEAT went out up to 1 s before the companion stopped
  EXPECT_GT(*failsafe - *stopped, 4.0);
  EXPECT_LT(*failsafe - *stopped, 5.1);
  EXPECT_LT(*disarm - *failsafe, 20.0) << "5 m at LAND_SPEED 0.5 m/s, then the land detector";
  EXPECT_FALSE(r.final_state(2).armed);
  EXPECT_LT(r.final_state(2).altitude_m, 0.2);
  EXPECT_EQ(r.final_state(2).mode_name, "LAND");
}

TEST(MissionFailure, OnStartFailsBeforeTheCompanionsFirstHeartbeat) {
  const RunResult r = fly_thrower(ThrowIn::OnStart);
  expect_only_mav2_failed(r, "on_start threw: boom");
  EXPECT_FALSE(r.has_event(2, "ARM"));
  EXPECT_FALSE(r.has_event(2, "FAILSAFE")) << "a flight controller that never heard its companion has nothing to miss";
}

struct MidFlightThrow {
  const char* name;  // the test's name
  ThrowIn where;
  bool not_std;
  const char* detail;  // the mission_error line
};

void PrintTo(const MidFlightThrow& t, std::ostream* os) { *os << t.name; }

class MissionFailureInFlight : public ::testing::TestWithParam<MidFlightThrow> {};

// in the air (or climbing) when the mission throws: logged, failed, and landed by the failsafe
TEST_P(MissionFailureInFlight, IsLoggedFailsTheMissionAndLands) {
  const RunResult r = fly_thrower(GetParam().where, GetParam().not_std);
  expect_only_mav2_failed(r, GetParam().detail);
  expect_failsafe_landing(r);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCallback, MissionFailureInFlight,
    ::testing::Values(MidFlightThrow{"OnTick", ThrowIn::OnTick, false, "on_tick threw: boom"},
                      MidFlightThrow{"NotAStdException", ThrowIn::OnTick, true,
                                     "on_tick threw: an exception that is not a std::exception"},
                      MidFlightThrow{"Timer", ThrowIn::Timer, false, "a timer callback threw: boom"},
                      MidFlightThrow{"OnPacket", ThrowIn::OnPacket, false, "on_packet threw: boom"},
                      MidFlightThrow{"CommandResult", ThrowIn::CommandCallback, false, "an MCU callback threw: boom"},
                      MidFlightThrow{"TickPeriod", ThrowIn::TickPeriod, false, "tick_period threw: boom"}),
    [](const ::testing::TestParamInfo<MidFlightThrow>& case_info) { return std::string(case_info.param.name); });

TEST(MissionFailure, OnTickAtTheMomentItThrows) {
  const RunResult r = fly_thrower(ThrowIn::OnTick);
  EXPECT_NEAR(*r.first_event_s(2, "COMPANION_STOPPED"), kThrowS, 0.11);
  EXPECT_GT(*r.first_event_s(2, "mission_error"), *r.first_event_s(2, "TAKEOFF"));
}

TEST(MissionFailure, OnPacketWhenMav1sMessageArrives) {
  const RunResult r = fly_thrower(ThrowIn::OnPacket);
  EXPECT_GT(*r.first_event_s(2, "COMPANION_STOPPED"), *r.first_event_s(1, "loiter_start"));
}

TEST(MissionFailure, OnVehicleStateArmedOnTheGroundDisarms) {
  const RunResult r = fly_thrower(ThrowIn::OnVehicleState);
  expect_only_mav2_failed(r, "on_vehicle_state threw: boom");
  EXPECT_EQ(detail_of(r, 2, "FAILSAFE"), "COMPANION");
  EXPECT_FALSE(r.final_state(2).armed);
}

TEST(MissionFailure, FactoryThatThrowsFailsTheMissionAtTheStart) {
  const RunResult r = fly_with([](const agent::MissionSetup&) -> std::unique_ptr<agent::Agent> {
    throw std::runtime_error("no map loaded");
  });
  expect_only_mav2_failed(r, "the mission's constructor threw: no map loaded");
  EXPECT_EQ(*r.first_event_s(2, "mission_error"), 0.0);
  EXPECT_FALSE(r.has_event(2, "ARM"));
}

TEST(MissionFailure, FactoryConfigErrorIsStillBadInput) {
  MissionRun run;
  run.vehicle(1).mission_factory([](const agent::MissionSetup&) -> std::unique_ptr<agent::Agent> {
    throw ConfigError("vehicle 1: params.x: bad");
  });
  EXPECT_THROW(run.fly(kLimit), ConfigError);
}

agent::Task<void> climb_and_throw(agent::MissionContext& m) {
  co_await m.vehicle().arm_and_takeoff(5.0);
  co_await m.sleep(Duration::s(2));
  throw agent::MissionError("survey area unknown");
}

TEST(MissionFailure, CoroutineBodyStopsTheCompanion) {
  const RunResult r = fly_with([](const agent::MissionSetup&) {
    return std::make_unique<agent::CoroutineMission>(climb_and_throw);
  });
  // the coroutine runtime logs it in its own words (docs/missions.md); the engine then stops the companion
  EXPECT_EQ(detail_of(r, 2, "mission_error"), "survey area unknown");
  EXPECT_EQ(r.outcome(2), "failed: survey area unknown");
  EXPECT_EQ(r.outcome(1), "completed");
  expect_failsafe_landing(r);
}

agent::Task<void> subscribe_and_throw(agent::MissionContext& m) {
  const agent::Subscription s = m.vehicle().on_state_change([](const agent::VehicleState& prev, const agent::VehicleState& cur) {
    if (!prev.armed && cur.armed) throw std::logic_error("subscriber bug");
  });
  co_await m.vehicle().arm_and_takeoff(5.0);
  co_await m.sleep(Duration::s(30));
}

TEST(MissionFailure, CoroutineSubscriptionCallback) {
  const RunResult r = fly_with([](const agent::MissionSetup&) {
    return std::make_unique<agent::CoroutineMission>(subscribe_and_throw);
  });
  expect_only_mav2_failed(r, "on_vehicle_state threw: subscriber bug");
  EXPECT_FALSE(r.final_state(2).armed);
}

TEST(MissionFailure, FailedRunsAreDeterministic) {
  const RunResult a = fly_thrower(ThrowIn::OnTick);
  const RunResult b = fly_thrower(ThrowIn::OnTick);
  ASSERT_EQ(a.events(2).size(), b.events(2).size());
  for (size_t i = 0; i < a.events(2).size(); ++i) {
    EXPECT_EQ(a.events(2)[i].time_s, b.events(2)[i].time_s);
    EXPECT_EQ(a.events(2)[i].event, b.events(2)[i].event);
  }
}

}  // namespace
}  // namespace skyweave::engine
