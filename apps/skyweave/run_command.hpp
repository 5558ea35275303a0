#pragma once
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace skyweave::apps {

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  std::optional<std::string> speed;  // --speed as given; none = max, or 1 with an external flight controller
  std::optional<std::string> seed;  // parsed by engine::parse_seed: CLI11 would wrap "-1" to 2^64-1
  std::vector<std::string> sets;
  std::vector<std::string> ns3;  // --ns3 NAME=VALUE
  bool quiet = false;
  bool no_tlog = false;
  std::string threads = "1";
  std::string gcs_udp;            // --gcs udp:HOST:PORT
  std::optional<int> gcs_tcp_port; // --gcs-tcp-port BASE
  std::string gcs_bind = "127.0.0.1";
  std::string signing_links;  // empty: every kind (tcp,udp)
  bool no_gcs = false;
  std::vector<std::string> defaults;  // --defaults FILE: ArduPilot .parm files for every vehicle
  std::string signing_key;            // --signing-key HEX: MAVLink 2 signing key (64 hex digits), overrides the scenario's
  std::optional<std::string> view;    // --view [PORT]: the live web view ("" = a free port)
  std::vector<std::string> missions;  // --missions FILE.so: mission plug-in libraries, after the scenario's `missions:`
};

/// `--missions FILE.so` (repeatable) on run, validate and list.
void add_missions_option(CLI::App& cmd, std::vector<std::string>& missions);

/// `skyweave run`'s status when the run completed but at least one MAV's mission failed (README, "Exit status").
inline constexpr int kExitMissionFailed = 3;

void add_run_options(CLI::App& cmd, RunArgs& args);
/// 0 done, 2 bad input, 1 other failure, kExitMissionFailed, 128 + signal when a signal stopped it.
int run_scenario(const RunArgs& args);
/// Every check `run` makes before it creates its run folder (scenario and overrides, speed, ground stations,
/// sockets); throws ConfigError with the message `run` would print. `sweep` checks each combination with it.
void check_run(const RunArgs& args);
int validate_scenario(const std::string& path, const std::vector<std::string>& missions);

}  // namespace skyweave::apps
