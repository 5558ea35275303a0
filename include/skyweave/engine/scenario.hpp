#pragma once
// The typed scenario: parsed and validated once from YAML (see docs/scenario-format.md), immutable after.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "skyweave/autopilot/battery_config.hpp"
#include "skyweave/autopilot/companion_failsafe.hpp"
#include "skyweave/core/linear_energy.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::engine {

/// A vehicle's flight controller (`fc:`): the built-in autopilot::Copter, or an external one (ArduPilot or PX4
/// SITL, hardware, another skyweave's ground-station port) whose MAVLink bytes the io layer carries.
struct FcConfig {
  std::string connect;  // endpoint text as written ("tcp:127.0.0.1:5760", io::parse_endpoint); empty = built-in
  std::string where;    // "file:line: field 'vehicles.N.fc.connect'", for errors about the endpoint
  bool external() const { return !connect.empty(); }
};

/// A vehicle's NCU on a real UDP socket instead of the network model (`net: {bridge: udp:ADDR:PORT, peer:
/// ADDR:PORT}`, progressive emulation; docs/scenario-format.md). Packets travel in the NCU framing of
/// docs/ncu-protocol.md.
struct NetBridgeConfig {
  std::string bind_host;  // the local socket
  uint16_t bind_port = 0;
  std::string peer_host;  // where this MAV's bridged packets go
  uint16_t peer_port = 0;
  std::string where;      // "file:line: field 'vehicles.N.net'"
};

struct VehicleConfig {
  MavId id = 0;
  double north_m = 0.0;  // start offset from the scenario home
  double east_m = 0.0;
  double yaw_deg = 0.0;
  std::string mission;   // registered mission name; empty = none (vehicle waits for a ground station)
  Settings mission_params;
  Duration start_delay;  // agent start time
  std::vector<std::pair<std::string, double>> autopilot_params;  // ArduPilot NAME -> value
  std::string where;     // "file:line" of the vehicle entry
  std::string mission_where;  // "file:line: field 'vehicles.N.mission'", for errors about the mission name
  FcConfig fc;
  std::optional<NetBridgeConfig> bridge;  // none = `net: simulated`
  /// `ncu_port: PORT`: the vehicle's NCU on UDP 127.0.0.1:PORT for an agent outside skyweave (docs/ncu-protocol.md
  /// framing). None = not exposed.
  std::optional<uint16_t> ncu_port;
  std::string ncu_port_where;  // "file:line: field 'vehicles.N.ncu_port'"
  /// What the built-in flight controller does when the agent stops sending HEARTBEAT (`companion_failsafe:`, the
  /// scenario's, overridden per vehicle). Not applied to an external flight controller.
  autopilot::CompanionFailsafe companion_failsafe;
  /// `ekf_warmup_s: S` (the scenario's, overridden per vehicle): the built-in flight controller refuses arming for S
  /// seconds after boot, as ArduCopter SITL does while its GPS/EKF start up (autopilot::CopterConfig). 0 = off.
  double ekf_warmup_s = 0.0;
  /// The simulated battery pack (`battery:`, the scenario's, overridden per vehicle). Not applied to an external
  /// flight controller.
  autopilot::BatteryConfig battery;
};

/// `follow:`: how well followers keep their distance, reported in summary.json ("follow"). Distances are 3-D,
/// between the vehicles' true positions at the telemetry rate, inside the steady-flight window: from `settle_s`
/// after MAV `steady_mav` logs `from_event` until it logs `to_event` (both first occurrences).
struct FollowMetricsConfig {
  struct Pair {
    MavId follower = 0;
    MavId leader = 0;
  };
  std::vector<Pair> pairs;
  MavId steady_mav = 0;
  std::string from_event = "route_start";
  std::string to_event = "route_end";
  double settle_s = 0.0;
  std::optional<double> gap_m;  // when set, also the distances' error from it
};

/// A mission plug-in library named by the scenario's `missions:` list (include/skyweave/agent/plugin.hpp).
struct MissionLibraryRef {
  std::string path;   // as written, resolved against the scenario's folder when relative
  std::string where;  // "file:line: field 'missions.N'", for errors about loading it
};

struct ScenarioConfig {
  std::string name;
  std::string description;
  std::string source_path;
  std::string base_dir;  // folder of source_path with its '/' ("" for text): relative file names resolve here
  uint64_t seed = 1;
  std::optional<Duration> duration;  // none = run until stopped (or until every mission is done)
  bool stop_when_done = true;        // end once every agent has finished and every vehicle is disarmed
  GeoPoint home{43.000755, -78.776023, 180.0};
  double loop_rate_hz = 400.0;
  double telemetry_rate_hz = 10.0;
  std::string network_model = "range";
  Settings network{"network"};
  std::vector<VehicleConfig> vehicles;  // sorted by id, ids unique
  std::vector<MissionLibraryRef> mission_libraries;  // loaded before the vehicles' mission names are checked
  /// MAVLink 2 signing secret for every vehicle (`signing_key: <64 hex digits>`): ground-station links then accept
  /// only frames signed with it. None = no signing.
  std::optional<std::array<uint8_t, 32>> signing_key;
  autopilot::CompanionFailsafe companion_failsafe;  // every vehicle's unless its entry says otherwise
  double ekf_warmup_s = 0.0;                         // every vehicle's unless its entry says otherwise
  autopilot::BatteryConfig battery;                 // every vehicle's unless its entry says otherwise
  /// The paper's linear model (`energy_model: {a_j_per_m, b_j_per_deg}`) whose prediction for each flown path
  /// summary.json reports beside the simulated energy.
  LinearEnergyModel energy_model;
  /// True when any vehicle has an external flight controller (the run must then be paced to real time).
  bool has_external_fc() const;
  std::optional<FollowMetricsConfig> follow;  // summary.json "follow" (none without a `follow:` section)
};

/// `--set key=value` overrides, applied to the YAML tree before validation ("network.range_m=80",
/// "vehicles.0.params.loiter_s=10").
struct Override {
  std::string key;
  std::string value;
};

/// Loads and validates a scenario. Throws ConfigError "file:line: field 'x': problem" on bad input.
ScenarioConfig load_scenario(const std::string& path, const std::vector<Override>& overrides = {},
                             std::optional<uint64_t> seed_override = std::nullopt);
/// The same from YAML text (tests); `name_for_errors` stands in for the file name.
ScenarioConfig parse_scenario(const std::string& yaml_text, const std::string& name_for_errors,
                              const std::vector<Override>& overrides = {},
                              std::optional<uint64_t> seed_override = std::nullopt);
/// A seed as written in a scenario or on the command line: decimal digits only, 0 .. 2^64-1; ConfigError otherwise
/// (never a wrapped "-1" or a saturated overflow).
uint64_t parse_seed(const std::string& text);
/// 64 hex digits (either case) -> the 32-byte signing key they spell; nullopt for any other text.
std::optional<std::array<uint8_t, 32>> parse_signing_key_hex(const std::string& hex);
/// Reads an ArduPilot .parm file ("NAME VALUE" or "NAME,VALUE", '#' comments).
std::vector<std::pair<std::string, double>> load_parm_file(const std::string& path);
/// The same for a .parm file's text; `path` names it in errors.
std::vector<std::pair<std::string, double>> parse_parm_text(const std::string& text, const std::string& path);

}  // namespace skyweave::engine
