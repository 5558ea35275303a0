#pragma once
// A test fixture for mission authors: one mission (a registered name, a factory or a coroutine function) flown on
// one or more built-in vehicles by the real engine, in deterministic simulated time, in a few lines of a test:
//   skyweave::testing::MissionRun run;                 // default home, "range" network, seed 1
//   run.vehicle(1).mission("takeoff-loiter-land").param("loiter_s", "3");
//   const auto result = run.fly(std::chrono::seconds(120));  // or until every mission finished and disarmed
//   EXPECT_EQ(result.outcome(1), "completed");
//   EXPECT_TRUE(result.has_event(1, "LAND"));
// The run writes its usual folder (events.csv, packets.csv, summary.json; no tlogs) and the result reads it back.
// No test framework is needed: the fixture only runs and reports.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/agent/agent.hpp"
#include "skyweave/agent/mission_context.hpp"
#include "skyweave/agent/task.hpp"
#include "skyweave/analysis/run_data.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/engine/scenario.hpp"

namespace skyweave::testing {

/// A coroutine mission body (as CoroutineMission runs it).
using MissionBody = std::function<agent::Task<void>(agent::MissionContext&)>;

/// One vehicle of the run: its mission and the scenario's per-vehicle fields. Setters chain.
class VehicleSpec {
 public:
  explicit VehicleSpec(MavId id) : id_(id) {}

  /// A mission registered by name (the built-ins, or one added with MissionRun::add_mission).
  VehicleSpec& mission(std::string registered_name);
  /// A coroutine mission written in the test; it reads no `params:`.
  VehicleSpec& mission(MissionBody body);
  /// A factory, as MissionRegistry::add takes it (for callback Agents, or coroutines that read params).
  VehicleSpec& mission_factory(agent::MissionRegistry::Factory factory);
  /// One `params:` entry, as the scenario file would spell it ("5", "true", "hello").
  VehicleSpec& param(const std::string& key, std::string value);
  /// Start offset from the run's home.
  VehicleSpec& at(double north_m, double east_m);
  /// The agent's start time (`start_s`).
  VehicleSpec& start_after(Duration delay);
  /// An ArduPilot parameter applied at boot (e.g. "WPNAV_SPEED", 500).
  VehicleSpec& autopilot_param(std::string name, double value);

  MavId id() const { return id_; }

 private:
  friend class MissionRun;
  MavId id_;
  std::string mission_name_;
  MissionBody body_;
  agent::MissionRegistry::Factory factory_;
  std::vector<std::pair<std::string, std::string>> params_;
  double north_m_ = 0.0, east_m_ = 0.0;
  Duration start_delay_;
  std::vector<std::pair<std::string, double>> autopilot_params_;
};

/// A vehicle's ground truth when the run ended.
struct FinalState {
  bool armed = false;
  bool airborne = false;
  std::string mode_name;  // e.g. "LAND"
  double north_m = 0.0, east_m = 0.0;  // from the vehicle's own start point
  double altitude_m = 0.0;             // above the ground
};

class RunResult {
 public:
  RunResult(analysis::RunData data, std::map<MavId, FinalState> final_states)
      : data_(std::move(data)), final_states_(std::move(final_states)) {}

  /// The mission's outcome ("completed", "failed: ...", a callback mission's own text); "" if it never finished.
  std::string outcome(MavId mav) const;
  bool finished(MavId mav) const;
  /// Every recorded event of one vehicle, in time order: flight events (ARM, TAKEOFF, LAND, DISARM, ...), the
  /// mission's log lines and MISSION_END.
  std::vector<analysis::EventRow> events(MavId mav) const;
  bool has_event(MavId mav, const std::string& event) const;
  /// Time of the first `event` of `mav`, if any.
  std::optional<double> first_event_s(MavId mav, const std::string& event) const;
  /// Every datagram the network carried (delivered or lost), as packets.csv lists them.
  const std::vector<analysis::PacketRow>& packets() const { return data_.packets; }
  std::vector<analysis::PacketRow> packets_from(MavId src) const;
  /// The vehicle's ground truth at the end; throws std::out_of_range for a vehicle not in the run.
  const FinalState& final_state(MavId mav) const { return final_states_.at(mav); }
  double sim_time_s() const { return data_.sim_time_s; }
  /// The run folder, for reading what the result does not expose (telemetry, summary.json).
  const std::string& out_dir() const { return data_.dir; }
  const analysis::RunData& data() const { return data_; }

 private:
  analysis::RunData data_;
  std::map<MavId, FinalState> final_states_;
};

/// One run: vehicles, their missions and the scenario's global fields. The built-in missions are registered.
class MissionRun {
 public:
  MissionRun();

  /// The vehicle with this id (added on first use).
  VehicleSpec& vehicle(MavId id);
  /// Registers a mission under `name` for this run (for vehicle().mission(name)).
  MissionRun& add_mission(std::string name, agent::MissionRegistry::Factory factory);
  /// Registers a whole set, e.g. a plug-in's register function (the one SKYWEAVE_MISSION_PLUGIN names).
  MissionRun& add_missions(const std::function<void(agent::MissionRegistry&)>& register_fn);
  MissionRun& seed(uint64_t seed);
  MissionRun& home(GeoPoint home);
  /// A registered network model ("range", "wifi", ...) and its settings.
  MissionRun& network(std::string model);
  MissionRun& network_setting(const std::string& key, std::string value);
  MissionRun& loop_rate_hz(double hz);
  /// The run folder; default: a fresh folder under the system temp dir, one per run.
  MissionRun& out_dir(std::string dir);

  /// Flies until every mission finished and every vehicle disarmed, or `limit` of simulated time. Throws
  /// ConfigError for what a scenario file would be refused for (unknown mission, unread params, ...).
  RunResult fly(Duration limit);
  template <class Rep, class Period>
  RunResult fly(std::chrono::duration<Rep, Period> limit) {
    return fly(Duration::ns(std::chrono::duration_cast<std::chrono::nanoseconds>(limit).count()));
  }

 private:
  std::string fresh_out_dir() const;
  /// The scenario a file would give, with the in-code missions registered under generated names.
  engine::ScenarioConfig scenario(Duration limit);
  engine::VehicleConfig vehicle_config_for(const VehicleSpec& spec);
  agent::MissionRegistry missions_;
  std::map<MavId, VehicleSpec> vehicles_;
  uint64_t seed_ = 1;
  std::optional<GeoPoint> home_;
  std::string network_model_ = "range";
  std::vector<std::pair<std::string, std::string>> network_settings_;
  double loop_rate_hz_ = 400.0;
  std::string out_dir_;
};

}  // namespace skyweave::testing
