#include "agent_command.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "registries.hpp"
#include "run_command.hpp"  // add_missions_option
#include "skyweave/companion/agent_runtime.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"  // parse_signing_key_hex
#include "stop_signals.hpp"

namespace skyweave::apps {
namespace {

std::string default_log_dir(const std::string& mission, long long id) {
  // the wall clock names the folder only, as `skyweave run` does
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  const std::string base = "runs/agent-" + mission + "-mav" + std::to_string(id) + "-" + buf;
  std::string dir = base;
  for (int i = 2; std::filesystem::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

/// --net udp:BIND_ADDR:PORT with a dotted IPv4 address (its subnet gives the broadcast address).
void read_net(const std::string& text, companion::UdpNcu::Options& net) {
  const io::Endpoint e = io::parse_endpoint(text, "--net");
  const bool ipv4 = e.host.find_first_not_of("0123456789.") == std::string::npos;
  if (e.kind != io::Endpoint::Kind::Udp || !ipv4)
    throw ConfigError("--net: '" + text + "': expected udp:BIND_ADDR:PORT with an IPv4 address, e.g. udp:10.0.0.1:14600");
  net.bind_address = e.host;
  net.port = e.port;
}

companion::RuntimeOptions runtime_options(const AgentArgs& a) {
  companion::RuntimeOptions o;
  if (a.id < 1 || a.id >= kBroadcastId) throw ConfigError("--id " + std::to_string(a.id) + ": expected a MAV id in 1..65534");
  o.id = static_cast<MavId>(a.id);
  const long long sysid = a.sysid != 0 ? a.sysid : a.id;
  if (sysid < 1 || sysid > 255)
    throw ConfigError("--sysid " + std::to_string(sysid) + ": expected the flight controller's MAVLink system id, 1..255" +
                      (a.sysid == 0 ? " (give --sysid when --id is above 255)" : ""));
  o.sysid = static_cast<uint8_t>(sysid);
  o.mission = a.mission;
  o.fc = io::parse_endpoint(a.fc, "--fc");
  o.net.id = o.id;
  read_net(a.net, o.net);
  for (const auto& p : a.peers) o.net.peers.push_back(companion::parse_peer(p));
  o.log_dir = a.log_dir.empty() ? default_log_dir(a.mission, a.id) : a.log_dir;
  if (!(a.telemetry_rate_hz > 0.0 && a.telemetry_rate_hz <= 1000.0))
    throw ConfigError("--telemetry-rate-hz: expected a rate in (0, 1000]");
  o.telemetry_rate_hz = a.telemetry_rate_hz;
  o.write_tlog = !a.no_tlog;
  if (!a.signing_key.empty()) {
    const auto secret = engine::parse_signing_key_hex(a.signing_key);
    if (!secret) throw ConfigError("--signing-key: expected 64 hex digits (a 32-byte MAVLink signing key)");
    o.signing_key = mavlink::SigningKey{*secret};
  }
  return o;
}

/// The mission with its --param values, checked as a scenario's `params:` are (undeclared keys, bad values).
std::unique_ptr<agent::Agent> make_mission(const agent::MissionRegistry& missions, const AgentArgs& a, MavId id) {
  if (!missions.has(a.mission)) {
    std::string known;
    for (const auto& [name, description] : missions.list()) known += (known.empty() ? "" : ", ") + name;
    throw ConfigError("--mission: unknown mission '" + a.mission + "'; known missions: " + known);
  }
  Settings params("mission " + a.mission);
  for (const auto& kv : a.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError("--param " + kv + ": expected key=value");
    params.set(kv.substr(0, eq), kv.substr(eq + 1), "--param " + kv);
  }
  KeyUse use;
  const Settings view = params.tracked_by(use);
  auto mission = missions.create(a.mission, agent::MissionSetup{view, "", id});
  view.reject_unused();
  return mission;
}

}  // namespace

void add_agent_options(CLI::App& cmd, AgentArgs& a) {
  cmd.add_option("--mission", a.mission, "Registered mission to fly (skyweave list)")->required();
  cmd.add_option("--param", a.params, "Mission parameter key=value, as a scenario's params: (repeatable)")
      ->allow_extra_args(false);
  cmd.add_option("--id", a.id, "This MAV's id on the network, 1..65534")->required();
  cmd.add_option("--sysid", a.sysid, "The flight controller's MAVLink system id (default: the --id)");
  cmd.add_option("--fc", a.fc,
                 "Flight controller: serial:DEVICE:BAUD, tcp:HOST:PORT, udp:HOST:PORT or udpin:ADDR:PORT "
                 "(e.g. serial:/dev/ttyACM0:115200, tcp:127.0.0.1:5760 for ArduPilot SITL)")
      ->required();
  cmd.add_option("--net", a.net, "NCU socket udp:BIND_ADDR:PORT; every MAV of the swarm uses the same PORT")->required();
  cmd.add_option("--peer", a.peers, "Where another MAV is: ID=ADDR:PORT (repeatable; others are found by hello)")
      ->allow_extra_args(false);
  cmd.add_option("--log", a.log_dir, "Log folder (default runs/agent-<mission>-mav<id>-<UTC timestamp>)");
  cmd.add_option("--telemetry-rate-hz", a.telemetry_rate_hz, "Rows per second in telemetry.csv")->default_val(10.0);
  cmd.add_flag("--no-tlog", a.no_tlog, "Do not write mav-<id>.tlog");
  cmd.add_option("--signing-key", a.signing_key,
                 "MAVLink 2 signing key of the flight controller, 64 hex digits: sign every frame sent to it and accept "
                 "only validly signed frames from it");
  add_missions_option(cmd, a.missions);
  cmd.footer(
      "Exit status: 0 the mission finished and the vehicle is disarmed; 2 bad input; 1 other failure; 128+N when "
      "signal N ended the run (SIGINT 130, SIGTERM 143, SIGHUP 129). Every log is complete in each case.\n"
      "NCU datagrams: docs/ncu-protocol.md.");
}

int run_agent(const AgentArgs& a) {
  try {
    companion::RuntimeOptions o = runtime_options(a);
    Registries reg = make_registries();
    std::vector<MissionLibrarySpec> libraries;
    for (const auto& path : a.missions) libraries.push_back({path, "--missions"});
    load_mission_libraries(reg, libraries);
    auto mission = make_mission(reg.missions, a, o.id);
    const std::string log_dir = o.log_dir;
    const std::string fc = o.fc.text;
    companion::AgentRuntime runtime(std::move(o), std::move(mission));
    catch_stop_signals();
    std::cerr << "skyweave: agent MAV " << a.id << " flying " << a.mission << ": flight controller " << fc << ", NCU "
              << a.net << ", logs in " << log_dir << "/\n";
    const companion::RunResult r = runtime.run(stop_signal());
    std::printf("skyweave: agent MAV %lld: %s%s\n", a.id,
                r.mission_finished ? ("mission " + r.outcome).c_str() : "mission not finished",
                r.signal ? " [interrupted]" : "");
    std::printf("  results: %s/ (events.csv telemetry.csv packets.csv summary.json%s)\n", log_dir.c_str(),
                a.no_tlog ? "" : " mav-<id>.tlog");
    return r.signal ? 128 + r.signal : 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace skyweave::apps
