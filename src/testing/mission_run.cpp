// MissionRun: builds a ScenarioConfig in code (as a scenario file would give it), flies it with the engine and
// reads the run folder back.
#include "skyweave/testing/mission_test.hpp"

#include <filesystem>
#include <unistd.h>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::testing {
namespace {

constexpr const char* kWhere = "skyweave::testing::MissionRun";

/// The name an in-code mission is registered under for this run (never a valid scenario file name clash:
/// built-in names have no '#').
std::string in_code_mission_name(MavId id) { return "test-mission#" + std::to_string(id); }

agent::MissionRegistry::Factory coroutine_factory(MissionBody body) {
  return [body = std::move(body)](const agent::MissionSetup&) {
    return std::make_unique<agent::CoroutineMission>(body);
  };
}

engine::VehicleConfig vehicle_config(MavId id, const std::string& mission,
                                     const std::vector<std::pair<std::string, std::string>>& params) {
  engine::VehicleConfig v;
  v.id = id;
  v.mission = mission;
  v.mission_params = Settings("vehicle " + std::to_string(id) + " mission");
  for (const auto& [key, value] : params) v.mission_params.set(key, value, kWhere);
  v.where = std::string(kWhere) + " vehicle " + std::to_string(id);
  return v;
}

FinalState final_state_of(autopilot::Copter& copter) {
  const autopilot::VehicleTruth& t = copter.truth();
  FinalState s;
  s.armed = t.armed;
  s.airborne = t.airborne;
  s.mode_name = t.mode_name;
  s.north_m = t.position_ned_m.x();
  s.east_m = t.position_ned_m.y();
  s.altitude_m = -t.position_ned_m.z();  // NED: z down, 0 at the ground
  return s;
}

}  // namespace

VehicleSpec& VehicleSpec::mission(std::string registered_name) {
  mission_name_ = std::move(registered_name);
  body_ = nullptr;
  factory_ = nullptr;
  return *this;
}

VehicleSpec& VehicleSpec::mission(MissionBody body) {
  mission_name_.clear();
  body_ = std::move(body);
  factory_ = nullptr;
  return *this;
}

VehicleSpec& VehicleSpec::mission_factory(agent::MissionRegistry::Factory factory) {
  mission_name_.clear();
  body_ = nullptr;
  factory_ = std::move(factory);
  return *this;
}

VehicleSpec& VehicleSpec::param(const std::string& key, std::string value) {
  params_.emplace_back(key, std::move(value));
  return *this;
}

VehicleSpec& VehicleSpec::at(double north_m, double east_m) {
  north_m_ = north_m;
  east_m_ = east_m;
  return *this;
}

VehicleSpec& VehicleSpec::start_after(Duration delay) {
  start_delay_ = delay;
  return *this;
}

VehicleSpec& VehicleSpec::autopilot_param(std::string name, double value) {
  autopilot_params_.emplace_back(std::move(name), value);
  return *this;
}

MissionRun::MissionRun() { agent::register_builtin_missions(missions_); }

VehicleSpec& MissionRun::vehicle(MavId id) { return vehicles_.try_emplace(id, id).first->second; }

MissionRun& MissionRun::add_mission(std::string name, agent::MissionRegistry::Factory factory) {
  missions_.add(std::move(name), "added by the test", std::move(factory));
  return *this;
}

MissionRun& MissionRun::add_missions(const std::function<void(agent::MissionRegistry&)>& register_fn) {
  register_fn(missions_);
  return *this;
}

MissionRun& MissionRun::seed(uint64_t seed) {
  seed_ = seed;
  return *this;
}

MissionRun& MissionRun::home(GeoPoint home) {
  home_ = home;
  return *this;
}

MissionRun& MissionRun::network(std::string model) {
  network_model_ = std::move(model);
  return *this;
}

MissionRun& MissionRun::network_setting(const std::string& key, std::string value) {
  network_settings_.emplace_back(key, std::move(value));
  return *this;
}

MissionRun& MissionRun::loop_rate_hz(double hz) {
  loop_rate_hz_ = hz;
  return *this;
}

MissionRun& MissionRun::out_dir(std::string dir) {
  out_dir_ = std::move(dir);
  return *this;
}

std::string MissionRun::fresh_out_dir() const {
  // one folder per process and run: test runners fly cases of one binary in parallel processes
  static unsigned runs = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("skyweave-mission-run-" + std::to_string(::getpid()) + "-" + std::to_string(++runs));
  return dir.string();
}

engine::ScenarioConfig MissionRun::scenario(Duration limit) {
  engine::ScenarioConfig sc;
  sc.name = "mission-run";
  sc.seed = seed_;
  sc.duration = limit;
  sc.stop_when_done = true;
  if (home_) sc.home = *home_;
  sc.loop_rate_hz = loop_rate_hz_;
  sc.network_model = network_model_;
  for (const auto& [key, value] : network_settings_) sc.network.set(key, value, kWhere);
  // vehicles_ is ordered by id, as the engine wants ScenarioConfig::vehicles
  for (const auto& [id, spec] : vehicles_) sc.vehicles.push_back(vehicle_config_for(spec));
  return sc;
}

engine::VehicleConfig MissionRun::vehicle_config_for(const VehicleSpec& spec) {
  std::string name = spec.mission_name_;
  if (spec.body_) missions_.add(in_code_mission_name(spec.id_), "in-code coroutine", coroutine_factory(spec.body_));
  if (spec.factory_) missions_.add(in_code_mission_name(spec.id_), "in-code factory", spec.factory_);
  if (spec.body_ || spec.factory_) name = in_code_mission_name(spec.id_);
  engine::VehicleConfig v = vehicle_config(spec.id_, name, spec.params_);
  v.north_m = spec.north_m_;
  v.east_m = spec.east_m_;
  v.start_delay = spec.start_delay_;
  v.autopilot_params = spec.autopilot_params_;
  return v;
}

RunResult MissionRun::fly(Duration limit) {
  const engine::ScenarioConfig sc = scenario(limit);
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
  engine::RunOptions options;
  options.out_dir = out_dir_.empty() ? fresh_out_dir() : out_dir_;
  options.write_tlogs = false;
  std::filesystem::remove_all(options.out_dir);

  std::map<MavId, FinalState> finals;
  {
    engine::Simulation sim(sc, missions_, networks, options);
    while (sim.step()) {
    }
    // read before finish(): the truth is the vehicles' state at the run's last tick
    for (MavId id : sim.vehicle_ids()) finals[id] = final_state_of(sim.copter(id));
    sim.finish(0.0);
  }
  return RunResult(analysis::load_run(options.out_dir), std::move(finals));
}

}  // namespace skyweave::testing
