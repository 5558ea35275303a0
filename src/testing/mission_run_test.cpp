// MissionRun flies real missions on the engine: a built-in by name, coroutines written here, a refused command.
#include "skyweave/testing/mission_test.hpp"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr auto kLimit = std::chrono::seconds(120);

std::vector<std::string> event_names(const RunResult& r, MavId mav) {
  std::vector<std::string> out;
  for (const auto& e : r.events(mav)) out.push_back(e.event);
  return out;
}

/// Index of the first `event` in `names` (names.size() if absent), for order checks.
size_t index_of(const std::vector<std::string>& names, const std::string& event) {
  return static_cast<size_t>(std::find(names.begin(), names.end(), event) - names.begin());
}

TEST(MissionRun, FliesTheBuiltInTakeoffLoiterLandOnTwoVehicles) {
  MissionRun run;
  run.vehicle(1).mission("takeoff-loiter-land").param("loiter_s", "3").param("altitude_m", "4");
  run.vehicle(2).mission("takeoff-loiter-land").at(0, 10).param("loiter_s", "2").param("wait_for_message", "true")
      .param("notify", "0");
  const RunResult r = run.fly(kLimit);

  for (MavId id : {1, 2}) {
    EXPECT_EQ(r.outcome(id), "completed") << "MAV " << id;
    const auto names = event_names(r, id);
    EXPECT_LT(index_of(names, "ARM"), index_of(names, "TAKEOFF")) << "MAV " << id;
    EXPECT_LT(index_of(names, "TAKEOFF"), index_of(names, "LAND")) << "MAV " << id;
    EXPECT_LT(index_of(names, "LAND"), index_of(names, "DISARM")) << "MAV " << id;
    EXPECT_TRUE(r.has_event(id, "loiter_start")) << "MAV " << id;  // the mission's own log line
    EXPECT_FALSE(r.final_state(id).armed);
    EXPECT_NEAR(r.final_state(id).east_m, 5.0, 1.0);  // east_m default: 5 m from where it took off
    EXPECT_LT(r.final_state(id).altitude_m, 0.2);
  }
  // MAV 2 waits for MAV 1's loiter messages, so it takes off after MAV 1 reached its loiter point
  EXPECT_GT(*r.first_event_s(2, "TAKEOFF"), *r.first_event_s(1, "loiter_start"));
  EXPECT_FALSE(r.packets_from(1).empty());
  EXPECT_TRUE(r.packets_from(2).empty());  // notify: 0 sends nothing
  EXPECT_LT(r.sim_time_s(), 120.0);       // ended because every mission finished and disarmed
}

agent::Task<void> hop_and_ping(agent::MissionContext& m) {
  co_await m.vehicle().arm_and_takeoff(3.0);
  m.net().send(2, std::string_view("ping"));
  co_await m.sleep(Duration::s(2));
  co_await m.vehicle().land();
}

agent::Task<void> listen(agent::MissionContext& m) {
  const auto p = co_await m.net().receive(Duration::s(60));
  if (!p) throw agent::MissionError("nothing heard");
  m.log("heard", std::string(p->payload.begin(), p->payload.end()));
}

TEST(MissionRun, FliesCoroutinesWrittenInTheTest) {
  MissionRun run;
  run.vehicle(1).mission(hop_and_ping);
  run.vehicle(2).mission(listen).at(5, 0);
  const RunResult r = run.fly(kLimit);

  EXPECT_EQ(r.outcome(1), "completed");
  EXPECT_EQ(r.outcome(2), "completed");
  ASSERT_TRUE(r.has_event(2, "heard"));
  for (const auto& e : r.events(2)) {
    if (e.event == "heard") {
      EXPECT_EQ(e.detail, "ping");
    }
  }
  EXPECT_TRUE(r.has_event(1, "LAND"));
  EXPECT_FALSE(r.has_event(2, "ARM"));  // the listener never flies
  ASSERT_EQ(r.packets_from(1).size(), 1u);
  EXPECT_EQ(r.packets_from(1)[0].dst, 2);
  EXPECT_TRUE(r.packets_from(1)[0].rx_time_s.has_value());
}

agent::Task<void> take_off_disarmed(agent::MissionContext& m) { co_await m.vehicle().takeoff(5.0); }

TEST(MissionRun, ARefusedCommandFailsTheMission) {
  MissionRun run;
  run.vehicle(1).mission(take_off_disarmed);
  const RunResult r = run.fly(kLimit);
  EXPECT_THAT(r.outcome(1), StartsWith("failed: takeoff"));
  EXPECT_FALSE(r.has_event(1, "TAKEOFF"));
  EXPECT_FALSE(r.final_state(1).armed);
}

agent::Task<void> take_off_disarmed_unchecked(agent::MissionContext& m) {
  const agent::CommandResult result = co_await m.vehicle().takeoff(5.0).unchecked();
  m.log("takeoff_result", agent::to_string(result));
}

TEST(MissionRun, AnUncheckedCommandReportsItsResultAndTheMissionGoesOn) {
  MissionRun run;
  run.vehicle(1).mission(take_off_disarmed_unchecked);
  const RunResult r = run.fly(kLimit);
  EXPECT_EQ(r.outcome(1), "completed");
  const auto events = r.events(1);
  const auto it = std::find_if(events.begin(), events.end(), [](const auto& e) { return e.event == "takeoff_result"; });
  ASSERT_NE(it, events.end());
  EXPECT_NE(it->detail, "ACCEPTED");  // ArduCopter refuses NAV_TAKEOFF while disarmed
  EXPECT_FALSE(r.has_event(1, "TAKEOFF"));
}

TEST(MissionRun, TheSameRunGivesTheSameEvents) {
  const auto fly_once = [] {
    MissionRun run;
    run.vehicle(1).mission("takeoff-loiter-land").param("loiter_s", "1").param("notify", "0");
    return run.fly(kLimit);
  };
  const RunResult a = fly_once();
  const RunResult b = fly_once();
  ASSERT_EQ(a.events(1).size(), b.events(1).size());
  for (size_t i = 0; i < a.events(1).size(); ++i) {
    EXPECT_EQ(a.events(1)[i].time_s, b.events(1)[i].time_s);
    EXPECT_EQ(a.events(1)[i].event, b.events(1)[i].event);
    EXPECT_EQ(a.events(1)[i].detail, b.events(1)[i].detail);
  }
  EXPECT_NE(a.out_dir(), b.out_dir());
}

TEST(MissionRun, StopsAtTheLimitWhenTheMissionDoesNotFinish) {
  MissionRun run;
  run.vehicle(1).mission([](agent::MissionContext& m) -> agent::Task<void> { co_await m.sleep(Duration::s(3600)); });
  const RunResult r = run.fly(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome(1), "");
  EXPECT_FALSE(r.finished(1));
  EXPECT_NEAR(r.sim_time_s(), 5.0, 0.01);
}

TEST(MissionRun, FliesMissionsAddedByARegisterFunction) {
  MissionRun run;
  run.add_missions([](agent::MissionRegistry& r) {
    r.add("hop", "test: hop and land", [](const agent::MissionSetup& s) {
      const double altitude_m = s.params.get_double("altitude_m", 2.0);
      return std::make_unique<agent::CoroutineMission>([altitude_m](agent::MissionContext& m) -> agent::Task<void> {
        co_await m.vehicle().arm_and_takeoff(altitude_m);
        m.log("hop_top", std::to_string(m.vehicle().telemetry().relative_alt_m));
        co_await m.vehicle().land();
      });
    });
  });
  run.vehicle(3).mission("hop").param("altitude_m", "6");
  const RunResult r = run.fly(kLimit);
  EXPECT_EQ(r.outcome(3), "completed");
  ASSERT_TRUE(r.has_event(3, "hop_top"));
  for (const auto& e : r.events(3)) {
    if (e.event == "hop_top") {
      EXPECT_NEAR(std::stod(e.detail), 6.0, 0.3);
    }
  }
}

// the when_any example of docs/missions.md
agent::Task<void> beacon(agent::MissionContext& m) {
  for (;;) {
    m.net().broadcast("here");
    co_await m.sleep(Duration::s(1));
  }
}
agent::Task<void> fly_leg(agent::MissionContext& m) { co_await m.vehicle().go_to(m.start().offset(0, 20), 5.0); }

agent::Task<void> leg_with_beacon(agent::MissionContext& m) {
  co_await m.vehicle().arm_and_takeoff(5.0);
  const size_t first = co_await agent::when_any(fly_leg(m), beacon(m));
  m.log("leg_done", std::to_string(first));
  co_await m.vehicle().land();
}

TEST(MissionRun, WhenAnyEndsTheBeaconWithTheLeg) {
  MissionRun run;
  run.vehicle(1).mission(leg_with_beacon);
  run.vehicle(2).at(5, 0);  // no mission: a vehicle to hear the broadcasts
  const RunResult r = run.fly(kLimit);
  EXPECT_EQ(r.outcome(1), "completed");
  ASSERT_TRUE(r.first_event_s(1, "leg_done").has_value());
  const double leg_done_s = *r.first_event_s(1, "leg_done");
  EXPECT_EQ(r.events(1).back().event, "MISSION_END");
  EXPECT_NEAR(r.final_state(1).east_m, 20.0, 1.0);
  ASSERT_FALSE(r.packets_from(1).empty());
  for (const auto& p : r.packets_from(1)) EXPECT_LE(p.tx_time_s, leg_done_s + 0.1);  // no beacon after the leg
  EXPECT_GE(r.packets_from(1).size(), 3u);  // a 20 m leg takes seconds: one broadcast a second meanwhile
}

// the callback side of docs/missions.md's side-by-side
class Hop final : public agent::Agent {
 public:
  void on_start(agent::AgentContext& ctx) override {
    ctx.mcu().set_mode(agent::CopterMode::Guided);
    ctx.mcu().arm([&](agent::CommandResult r) {
      if (r != agent::CommandResult::Accepted) return ctx.finish("failed: arm");
      ctx.mcu().takeoff(5.0, [&](agent::CommandResult r2) {
        if (r2 == agent::CommandResult::Accepted) phase_ = Phase::Climbing;
      });
    });
  }
  void on_tick(agent::AgentContext& ctx) override {
    const auto& t = ctx.mcu().telemetry();
    if (phase_ == Phase::Climbing && t.relative_alt_m >= 4.75) {
      phase_ = Phase::Hovering;
      ctx.schedule_after(Duration::s(10), [&] {
        phase_ = Phase::Landing;
        ctx.mcu().land();
      });
    } else if (phase_ == Phase::Landing && !ctx.mcu().state().armed) {
      phase_ = Phase::Done;
      ctx.finish("completed");
    }
  }

 private:
  enum class Phase { Starting, Climbing, Hovering, Landing, Done };
  Phase phase_ = Phase::Starting;
};

agent::Task<void> hop(agent::MissionContext& m) {
  co_await m.vehicle().arm_and_takeoff(5.0);
  co_await m.sleep(Duration::s(10));
  co_await m.vehicle().land();
}

TEST(MissionRun, TheCallbackAndCoroutineHopsFlyAlike) {
  MissionRun run;
  run.vehicle(1).mission_factory([](const agent::MissionSetup&) { return std::make_unique<Hop>(); });
  run.vehicle(2).mission(hop).at(10, 0);
  const RunResult r = run.fly(kLimit);
  for (MavId id : {1, 2}) {
    EXPECT_EQ(r.outcome(id), "completed") << "MAV " << id;
    EXPECT_FALSE(r.final_state(id).armed) << "MAV " << id;
  }
  // both hover 10 s at 5 m: landing starts within a tick or two of each other
  const double land_gap_s = *r.first_event_s(1, "LAND") - *r.first_event_s(2, "LAND");
  EXPECT_LT(std::abs(land_gap_s), 0.5);
}

TEST(MissionRun, RefusesWhatAScenarioFileWouldBeRefusedFor) {
  MissionRun unknown;
  unknown.vehicle(1).mission("no-such-mission");
  EXPECT_THROW(unknown.fly(kLimit), ConfigError);
  MissionRun typo;
  typo.vehicle(1).mission("takeoff-loiter-land").param("altitud_m", "5");
  try {
    typo.fly(kLimit);
    FAIL() << "an unread parameter must be refused";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("altitud_m"));
  }
}

}  // namespace
}  // namespace skyweave::testing
