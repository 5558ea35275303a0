// Coroutine missions in the real engine (built-in autopilot, range network): a command the autopilot refuses
// ends that MAV's mission with an outcome naming it, in summary.json and events.csv, and the other MAVs finish.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::agent {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Asks for a flight mode ArduCopter does not have (custom_mode 99): the autopilot refuses the command.
Task<void> refused_mode(MissionContext& m) {
  m.log("asking", "for mode 99");
  co_await m.sleep(Duration::s(1));
  co_await m.vehicle().set_mode(static_cast<CopterMode>(99));
  m.log("unreachable");
}

Task<void> throws(MissionContext& m) {
  co_await m.sleep(Duration::ms(500));
  throw std::runtime_error("survey grid is empty");
}

TEST(CoroutineMissionInEngine, RefusedCommandEndsOneMissionTheOthersFinish) {
  MissionRegistry missions;
  register_builtin_missions(missions);
  missions.add("refused-mode", "test: asks for an unknown mode",
               [](const MissionSetup&) { return std::make_unique<CoroutineMission>(refused_mode); });
  missions.add("throws", "test: throws a plain exception",
               [](const MissionSetup&) { return std::make_unique<CoroutineMission>(throws); });
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
  // MAV 1 runs the refused mission; MAV 2 flies at once and wakes MAV 3, as in three-mav.yaml
  const std::string dir = ::testing::TempDir() + "/skyweave-coro-" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/refused.yaml") << R"(name: refused
seed: 1
duration_s: 200
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
network: {model: range, range_m: 100, latency_ms: 1.0}
vehicles:
  - {id: 1, north_m: 0, mission: refused-mode}
  - {id: 2, north_m: 9, mission: takeoff-loiter-land, params: {loiter_s: 3, notify: 3}}
  - {id: 3, north_m: 18, mission: takeoff-loiter-land, params: {loiter_s: 3, wait_for_message: true, notify: 0}}
  - {id: 4, north_m: 27, mission: throws}
)";
  const auto scenario = engine::load_scenario(dir + "/refused.yaml");
  engine::RunOptions o;
  o.out_dir = dir + "/run";
  o.write_tlogs = false;
  {
    engine::Simulation sim(scenario, missions, networks, o);
    while (sim.step()) {
    }
    sim.finish(0.0);
  }
  const std::string summary = slurp(o.out_dir + "/summary.json");
  const std::string events = slurp(o.out_dir + "/events.csv");
  const std::string failure = "failed: set UNKNOWN FAILED";  // copter_mode_name(99), the autopilot's MAV_RESULT
  EXPECT_NE(summary.find("\"outcome\": \"" + failure + "\""), std::string::npos) << summary;
  // the COMMAND_ACK comes back one loop period (2.5 ms) after the command
  EXPECT_NE(events.find("1.0025,1,command_failed,set UNKNOWN FAILED\n"), std::string::npos) << events;
  EXPECT_NE(events.find(",1,MISSION_END," + failure + "\n"), std::string::npos) << events;
  EXPECT_EQ(events.find("unreachable"), std::string::npos);
  EXPECT_NE(events.find(",2,MISSION_END,completed"), std::string::npos) << events;
  EXPECT_NE(events.find(",3,MISSION_END,completed"), std::string::npos) << events;
  EXPECT_NE(events.find("0.5000,4,mission_error,survey grid is empty\n"), std::string::npos) << events;
  EXPECT_NE(summary.find("\"outcome\": \"failed: survey grid is empty\""), std::string::npos) << summary;
}

}  // namespace
}  // namespace skyweave::agent
